// Fuzz harness for the forest stage: refinement with closure, and refinement by size criteria.
//
// The input decodes (fuzz/decode_forest.h) to a small forest of macro-elements that share whole faces and
// a sequence of refinement requests. Oracles, each aborting with a message: every refine splits across
// the smallest closed superset of its request; the leaves tile the roots (exact volumes). Running out of
// lattice resolution cannot happen (roots of side 2^20, at most 6 requested levels per axis), so
// Limit_error is a failure here. Algorithm 2 on the same input is the balance harness's.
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
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "decode.h"
#include "decode_forest.h"
#include "metree/element.hpp"
#include "metree/forest.hpp"
#include "metree/kernel.hpp"

using namespace metree::element;
using namespace metree::forest;

namespace {

using metree::element::Axis_set;
using metree::forest::Forest;
using metree::forest::Node_index;

constexpr std::size_t max_input_size = 128;
constexpr int max_requests = 32;
constexpr int max_level = 6;

// The size criteria on a tensor grid of unit cells (lines 0, 1, 2): max_size per axis in {1/4 .. 1}
// from the byte sum, min_size 1/8.
void check_size_refinement(const std::vector<Forest::Root>& roots, unsigned byte_sum) {
  using metree::Rational;
  metree::geometry::Macro_grid grid{metree::Lattice_frame({std::vector<Rational>{0, 1, 2}, std::vector<Rational>{0, 1, 2},
                                                 std::vector<Rational>{0, 1}},
                                                20),
                          {}, 0};
  metree::geometry::Device device;
  for (const auto& root : roots) {
    grid.elements.push_back({root.element, root.region});
    while (device.regions.size() <= root.region)
      device.regions.push_back({"r" + std::to_string(device.regions.size()), "m", metree::geometry::Box_shape{}, {}});
  }
  metree::geometry::Refinement_input input;
  for (std::size_t k = 0; k < 3; ++k) {
    input.limits.max_size[k] = metree::make_rational(1 + ((byte_sum >> (2 * k)) & 3), 4);
    input.limits.min_size[k] = metree::make_rational(1, 8);
  }
  const metree::forest::Refinement_criteria criteria(device, grid, input, metree::forest::Doping_field(), {});
  Forest forest(roots);
  metree::forest::refine_forest(forest, criteria);
  for (Node_index n = 0; n < forest.node_count(); ++n) {
    const auto& node = forest.node(n);
    const metree::forest::Leaf_view view = criteria.view(node);
    const auto too_short = [&](int k) { return view.extent[static_cast<std::size_t>(k)] < 2 * *input.limits.min_size[static_cast<std::size_t>(k)]; };
    Axis_set asked;
    for (int k = 0; k < 3; ++k) {
      if (!(view.extent[static_cast<std::size_t>(k)] > *input.limits.max_size[static_cast<std::size_t>(k)])) continue;
      const Axis_set closed = metree::element::smallest_closed_superset(node.element, Axis_set::of(k));
      bool allowed = true;
      for (int j = 0; j < 3; ++j) allowed = allowed && !(closed.contains(j) && too_short(j));
      if (allowed) asked = asked | closed;
    }
    METREE_FUZZ_CHECK(node.split_axes == asked, "refinement splits exactly where the size limits ask",
                      metree::element::to_string(node.element) + " split across " + node.split_axes.to_string() + ", asked " +
                          asked.to_string());
  }
}

int run(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > max_input_size) return -1;
  metree::fuzz::Byte_decoder in(data, size);
  const auto roots = metree::fuzz::decode_roots(in);
  Forest forest(roots);
  metree::fuzz::apply_requests(in, forest, max_requests, max_level);
  metree::fuzz::check_tiling(forest, roots, "refine");
  unsigned byte_sum = 0;
  for (std::size_t i = 0; i < size; ++i) byte_sum += data[i];
  check_size_refinement(roots, byte_sum);
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return metree::fuzz::run_guarded(run, data, size);
}
