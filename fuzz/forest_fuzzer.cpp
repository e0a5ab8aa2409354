// Fuzz harness for the forest stage: refinement with closure and Algorithm 2 (Section 4.4.1).
//
// The input decodes (fuzz/decode.h) to a small forest of macro-elements that share whole faces and a
// sequence of refinement requests; the forest is then balanced three ways. Oracles, each aborting with a
// message: every refine splits across the smallest closed superset of its request; the balanced forests
// are 1-irregular (overrefined_leaves, independent of the algorithms); the work list and the reference
// produce the identical forest in as many rounds as passes; the leaves tile the roots (exact volumes);
// balancing again changes nothing. Running out of lattice resolution cannot happen (roots of side 2^20,
// at most 6 requested levels per axis), so Limit_error is a failure here.
// Then the same roots are refined by size criteria (docs/refinement.md) whose limits are derived from the
// byte sum of the input: no node is split into halves below min_size, no split is made that no size
// limit asked for, and every leaf meets max_size unless min_size forbids the split of its closed set.
//
// Input layout (fuzz/README.md):
//   byte 0   shape: 0 brick, 1 prism, 2 pyramid, 3 2x2x1 bricks, 4 a cube cut into two prisms,
//            5 a cube cut into three pyramids
//   byte 1   orientation (0..23; modulo 12 for prisms)
//   byte 2   apex corner of the three pyramids (0..7)
//   then per request (at most 32): leaf (1 byte, an index into the depth-first leaves modulo their
//            number), axis set (1 byte, 1..7)
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <typeinfo>
#include <vector>

#include "decode.h"
#include "decode_forest.h"
#include "metree/element.hpp"
#include "metree/balance.hpp"
#include "metree/forest.hpp"
#include "metree/kernel.hpp"

namespace {

using metree::Axis_set;
using metree::Element;
using metree::Element_type;
using metree::Forest;
using metree::Node_index;
using metree::fuzz::fail;

constexpr std::size_t max_input_size = 128;
constexpr int max_requests = 32;
constexpr int max_level = 6;

void check_one_irregular(const Forest& forest, const char* which) {
  const auto bad = metree::overrefined_leaves(forest);
  METREE_FUZZ_CHECK(bad.empty(), "balance makes the forest 1-irregular",
                    std::string(which) + ": leaf " + (bad.empty() ? std::string() : metree::to_string(forest.node(bad.front()).element)) +
                        " has an edge bisected more than once");
}

void check_tiling(const Forest& forest, const std::vector<Forest::Root>& roots, const char* which) {
  metree::Rational total = 0, expected = 0;
  for (const auto& root : roots) expected += metree::volume(root.element);
  for (const Node_index leaf : forest.leaves()) total += metree::volume(forest.node(leaf).element);
  METREE_FUZZ_CHECK(total == expected, "the leaves tile the roots",
                    std::string(which) + ": leaf volume " + metree::to_exact_string(total) + ", roots " +
                        metree::to_exact_string(expected));
}

// The size criteria on a tensor grid of unit cells (lines 0, 1, 2): max_size per axis in {1/4 .. 1}
// from the byte sum, min_size 1/8.
void check_size_refinement(const std::vector<Forest::Root>& roots, unsigned byte_sum) {
  using metree::Rational;
  metree::Macro_grid grid{metree::Lattice_frame({std::vector<Rational>{0, 1, 2}, std::vector<Rational>{0, 1, 2},
                                                 std::vector<Rational>{0, 1}},
                                                20),
                          {}, 0};
  metree::Device device;
  for (const auto& root : roots) {
    grid.elements.push_back({root.element, root.region});
    while (device.regions.size() <= root.region)
      device.regions.push_back({"r" + std::to_string(device.regions.size()), "m", metree::Box_shape{}, {}});
  }
  metree::Refinement_input input;
  for (std::size_t k = 0; k < 3; ++k) {
    input.limits.max_size[k] = metree::make_rational(1 + ((byte_sum >> (2 * k)) & 3), 4);
    input.limits.min_size[k] = metree::make_rational(1, 8);
  }
  const metree::Refinement_criteria criteria(device, grid, input, metree::Doping_field(), {});
  Forest forest(roots);
  metree::refine_forest(forest, criteria);
  for (Node_index n = 0; n < forest.node_count(); ++n) {
    const auto& node = forest.node(n);
    const metree::Leaf_view view = criteria.view(node);
    const auto too_short = [&](int k) { return view.extent[static_cast<std::size_t>(k)] < 2 * *input.limits.min_size[static_cast<std::size_t>(k)]; };
    Axis_set asked;
    for (int k = 0; k < 3; ++k) {
      if (!(view.extent[static_cast<std::size_t>(k)] > *input.limits.max_size[static_cast<std::size_t>(k)])) continue;
      const Axis_set closed = metree::smallest_closed_superset(node.element, Axis_set::of(k));
      bool allowed = true;
      for (int j = 0; j < 3; ++j) allowed = allowed && !(closed.contains(j) && too_short(j));
      if (allowed) asked = asked | closed;
    }
    METREE_FUZZ_CHECK(node.split_axes == asked, "refinement splits exactly where the size limits ask",
                      metree::to_string(node.element) + " split across " + node.split_axes.to_string() + ", asked " +
                          asked.to_string());
  }
}

int run(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > max_input_size) return -1;
  metree::fuzz::Byte_decoder in(data, size);
  const auto roots = metree::fuzz::decode_roots(in);
  Forest forest(roots);
  for (int step = 0; step < max_requests && !in.is_exhausted(); ++step) {
    const auto leaves = forest.leaves();
    const Node_index leaf = leaves[in.consume_byte() % leaves.size()];
    const Axis_set requested = metree::fuzz::decode_axis_set(in, /*allow_empty=*/false);
    const Element element = forest.node(leaf).element;
    const Axis_set closed = metree::smallest_closed_superset(element, requested);
    bool deep = false;
    for (int axis = 0; axis < 3; ++axis)
      deep = deep || (closed.contains(axis) && forest.node(leaf).level[static_cast<std::size_t>(axis)] >= max_level);
    if (deep) continue;
    forest.refine(leaf, requested);
    METREE_FUZZ_CHECK(forest.node(leaf).split_axes == closed, "refine splits across the smallest closed superset",
                      metree::to_string(element) + " asked for " + requested.to_string() + ", split across " +
                          forest.node(leaf).split_axes.to_string());
  }

  Forest reference = forest, synchronous = forest;
  const auto f = metree::balance(forest);
  const auto r = metree::balance_reference(reference);
  metree::balance_synchronous(synchronous);
  check_one_irregular(forest, "balance");
  check_one_irregular(reference, "balance_reference");
  check_one_irregular(synchronous, "balance_synchronous");
  METREE_FUZZ_CHECK(forest.nodes() == reference.nodes(), "the work list equals the reference",
                    std::to_string(forest.node_count()) + " nodes against " + std::to_string(reference.node_count()));
  METREE_FUZZ_CHECK(f.passes == r.passes && f.splits == r.splits, "the work list needs as many rounds as passes",
                    std::to_string(f.passes) + " rounds, " + std::to_string(r.passes) + " passes");
  check_tiling(forest, roots, "balance");
  check_tiling(synchronous, roots, "balance_synchronous");
  const auto again = metree::balance(forest);
  METREE_FUZZ_CHECK(again.splits == 0 && again.passes == 1, "balance is idempotent",
                    std::to_string(again.splits) + " splits in a second balance");
  unsigned byte_sum = 0;
  for (std::size_t i = 0; i < size; ++i) byte_sum += data[i];
  check_size_refinement(roots, byte_sum);
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return metree::fuzz::run_guarded(run, data, size);
}
