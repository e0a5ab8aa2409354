#pragma once
// Small forests from bytes, shared by the forest, balance, tessellate and voronoi harnesses
// (fuzz/README.md, "forest"). The shapes and frames are testing/forest_shapes.hpp's, the property
// tests' own.
//
// Layout: byte 0 shape (0 brick, 1 prism, 2 pyramid, 3 2x2x1 bricks with regions by x, 4 a cube cut
// into two prisms (regions 0, 1), 5 a cube cut into three pyramids); byte 1 orientation (0..23; modulo
// 12 for prisms); byte 2 apex corner of the three pyramids (0..7). Roots are lattice cubes of side 2^20.
#include <string>
#include <vector>

#include "decode.h"
#include "metree/element.hpp"
#include "metree/forest.hpp"
#include "metree/testing/forest_shapes.hpp"

namespace metree::fuzz {

inline std::vector<forest::Forest::Root> decode_roots(fuzz::Byte_decoder& in) {
  const int shape = in.consume_integral_in_range<int>(0, testing::forest_shape_count - 1);
  const int orientation = in.consume_integral_in_range<int>(0, 23);
  const int apex = in.consume_integral_in_range<int>(0, 7);
  return testing::forest_shape(shape, orientation, apex).roots;
}

/// Grid spacings after the roots: per axis two cell widths s1 / 4 and s2 / 3, s in 1..12 (1 byte each;
/// testing::spacing_frame).
inline Lattice_frame decode_spacing_frame(fuzz::Byte_decoder& in) {
  std::array<std::array<int, 2>, 3> spacing{};
  for (auto& axis : spacing) axis = {in.consume_integral_in_range<int>(1, 12), in.consume_integral_in_range<int>(1, 12)};
  return testing::spacing_frame(spacing);
}

/// The requests after the roots (at most `max_requests`): each a leaf (one byte, an index into the
/// depth-first leaves modulo their number) and an axis set (one byte, 1..7). A request that would take
/// the leaf past `max_level` along an axis of its closed set is skipped. Oracle: every refine splits
/// across the smallest closed superset of its request.
inline void apply_requests(fuzz::Byte_decoder& in, forest::Forest& forest, int max_requests, int max_level) {
  for (int step = 0; step < max_requests && !in.is_exhausted(); ++step) {
    const auto leaves = forest.leaves();
    const forest::Node_index leaf = leaves[in.consume_byte() % leaves.size()];
    const element::Axis_set requested = decode_axis_set(in, /*allow_empty=*/false);
    const element::Element element = forest.node(leaf).element;
    if (testing::would_pass_level(forest, leaf, requested, max_level)) continue;
    forest.refine(leaf, requested);
    const element::Axis_set closed = element::smallest_closed_superset(element, requested);
    METREE_FUZZ_CHECK(forest.node(leaf).split_axes == closed, "refine splits across the smallest closed superset",
                      element::to_string(element) + " asked for " + requested.to_string() + ", split across " +
                          forest.node(leaf).split_axes.to_string());
  }
}

/// A refined forest on its grid: the roots, the spacings, then the requests (at most `max_requests`,
/// max_level as for apply_requests), in that order: the layout of the tessellate and voronoi harnesses.
struct Refined_forest {
  forest::Forest forest;
  Lattice_frame frame;
};
inline Refined_forest decode_refined_forest(fuzz::Byte_decoder& in, int max_requests, int max_level) {
  const auto roots = decode_roots(in);
  Lattice_frame frame = decode_spacing_frame(in);
  forest::Forest forest(roots);
  apply_requests(in, forest, max_requests, max_level);
  return {std::move(forest), std::move(frame)};
}

/// Oracle: the leaves tile the roots (their exact volumes add up).
inline void check_tiling(const forest::Forest& forest, const std::vector<forest::Forest::Root>& roots, const char* which) {
  Rational total = 0, expected = 0;
  for (const auto& root : roots) expected += element::volume(root.element);
  for (const forest::Node_index leaf : forest.leaves()) total += element::volume(forest.node(leaf).element);
  METREE_FUZZ_CHECK(total == expected, "the leaves tile the roots",
                    std::string(which) + ": leaf volume " + to_exact_string(total) + ", roots " + to_exact_string(expected));
}

}  // namespace metree::fuzz
