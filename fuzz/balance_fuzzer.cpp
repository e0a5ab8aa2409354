// Fuzz harness for the balance stage: Algorithm 2 (Section 4.4.1), three ways.
//
// The input decodes (fuzz/decode_forest.h) to a small forest of macro-elements that share whole faces
// and a sequence of refinement requests, as for the forest harness; the forest is then balanced by the
// work list (`balance`), the reference (`balance_reference`), the synchronous work list
// (`balance_synchronous`) and its reference (`balance_synchronous_reference`). Oracles, each aborting
// with a message: each balanced forest is 1-irregular (overrefined_leaves, independent of the
// algorithms); balancing only splits leaves (the input's nodes stay, with their elements, and its inner
// nodes unchanged); each work list and its reference produce the identical forest, in as many rounds as
// passes; the tabulated leaf check equals the reference check on every leaf of the input; the leaves
// tile the roots (exact volumes); balancing again changes nothing. Running out of lattice resolution cannot happen (roots of side 2^20, at most 6
// requested levels per axis), so Limit_error is a failure here.
//
// Input layout (fuzz/README.md): that of the forest harness.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "decode.h"
#include "decode_forest.h"
#include "metree/balance.hpp"
#include "metree/element.hpp"
#include "metree/forest.hpp"
#include "metree/kernel.hpp"

using namespace metree::forest;

namespace {

using metree::forest::Forest;
using metree::forest::Node_index;

constexpr std::size_t max_input_size = 128;
constexpr int max_requests = 32;
constexpr int max_level = 6;

void check_one_irregular(const Forest& forest, const char* which) {
  const auto bad = metree::balance::overrefined_leaves(forest);
  METREE_FUZZ_CHECK(bad.empty(), "balance makes the forest 1-irregular",
                    std::string(which) + ": leaf " + (bad.empty() ? std::string() : metree::element::to_string(forest.node(bad.front()).element)) +
                        " has an edge bisected more than once");
}

// Balance appends children to leaves and touches nothing else.
void check_only_splits(const Forest& before, const Forest& after, const char* which) {
  METREE_FUZZ_CHECK(after.node_count() >= before.node_count(), "balance only splits leaves",
                    std::string(which) + ": " + std::to_string(after.node_count()) + " nodes from " +
                        std::to_string(before.node_count()));
  for (Node_index n = 0; n < before.node_count(); ++n) {
    const auto& old_node = before.node(n);
    const auto& new_node = after.node(n);
    const bool kept = old_node.is_leaf() ? new_node.element == old_node.element && new_node.parent == old_node.parent
                                         : new_node == old_node;
    METREE_FUZZ_CHECK(kept, "balance only splits leaves",
                      std::string(which) + ": node " + std::to_string(n) + " " + metree::element::to_string(old_node.element) +
                          " became " + metree::element::to_string(new_node.element) + " split across " +
                          new_node.split_axes.to_string());
  }
}

int run(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > max_input_size) return -1;
  metree::fuzz::Byte_decoder in(data, size);
  const auto roots = metree::fuzz::decode_roots(in);
  Forest input(roots);
  metree::fuzz::apply_requests(in, input, max_requests, max_level);

  for (const Node_index leaf : input.leaves())
    METREE_FUZZ_CHECK(metree::balance::overrefined_edge_axes(input, leaf) ==
                          metree::balance::overrefined_edge_axes_reference(input, leaf),
                      "the tabulated leaf check equals the reference", metree::element::to_string(input.node(leaf).element));
  Forest forest = input, reference = input, synchronous = input, synchronous_reference = input;
  const auto f = metree::balance::balance(forest);
  const auto r = metree::balance::balance_reference(reference);
  const auto synchronous_stats = metree::balance::balance_synchronous(synchronous);
  const auto synchronous_reference_stats = metree::balance::balance_synchronous_reference(synchronous_reference);
  check_one_irregular(forest, "balance");
  check_one_irregular(reference, "balance_reference");
  check_one_irregular(synchronous, "balance_synchronous");
  check_only_splits(input, forest, "balance");
  check_only_splits(input, synchronous, "balance_synchronous");
  METREE_FUZZ_CHECK(forest.nodes() == reference.nodes(), "the work list equals the reference",
                    std::to_string(forest.node_count()) + " nodes against " + std::to_string(reference.node_count()));
  METREE_FUZZ_CHECK(f.passes == r.passes && f.splits == r.splits, "the work list needs as many rounds as passes",
                    std::to_string(f.passes) + " rounds, " + std::to_string(r.passes) + " passes");
  METREE_FUZZ_CHECK(synchronous.nodes() == synchronous_reference.nodes() && synchronous.points() == synchronous_reference.points() &&
                        synchronous_stats.passes == synchronous_reference_stats.passes &&
                        synchronous_stats.splits == synchronous_reference_stats.splits,
                    "the synchronous work list equals its reference",
                    std::to_string(synchronous.node_count()) + " nodes against " + std::to_string(synchronous_reference.node_count()));
  metree::fuzz::check_tiling(forest, roots, "balance");
  metree::fuzz::check_tiling(synchronous, roots, "balance_synchronous");
  const auto again = metree::balance::balance(forest);
  METREE_FUZZ_CHECK(again.splits == 0 && again.passes == 1, "balance is idempotent",
                    std::to_string(again.splits) + " splits in a second balance");
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return metree::fuzz::run_guarded(run, data, size);
}
