#pragma once
// Small forests from bytes, shared by the forest, balance and voronoi harnesses (fuzz/README.md, "forest").
//
// Layout: byte 0 shape: 0 brick, 1 prism, 2 pyramid, 3 2x2x1 bricks (regions by row), 4 a cube cut
// into two prisms (regions 0, 1), 5 a cube cut into three pyramids; byte 1 orientation (0..23; modulo
// 12 for prisms); byte 2 apex corner of the three pyramids (0..7). Roots are lattice cubes of side 2^20.
#include <string>
#include <vector>

#include "decode.h"
#include "metree/element.hpp"
#include "metree/forest.hpp"

namespace metree::fuzz {

inline constexpr Lattice_coordinate root_side = Lattice_coordinate{1} << 20;

inline Lattice_box cube_at(Lattice_coordinate i, Lattice_coordinate j) {
  return Lattice_box{Lattice_point{{i * root_side, j * root_side, 0}}, Lattice_point{{(i + 1) * root_side, (j + 1) * root_side, root_side}}};
}

inline std::vector<Forest::Root> decode_roots(fuzz::Byte_decoder& in) {
  const int shape = in.consume_integral_in_range<int>(0, 5);
  const int orientation = in.consume_integral_in_range<int>(0, 23);
  const int apex = in.consume_integral_in_range<int>(0, 7);
  const Lattice_box cube = cube_at(0, 0);
  std::vector<Forest::Root> roots;
  auto add = [&](Element_type type, int o, std::uint32_t region, Lattice_box box) {
    roots.push_back({Element{type, static_cast<std::uint8_t>(o), box}, region});
  };
  switch (shape) {
    case 0: add(Element_type::brick, 0, 0, cube); break;
    case 1: add(Element_type::prism, orientation % 12, 0, cube); break;
    case 2: add(Element_type::pyramid, orientation, 0, cube); break;
    case 3:
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) add(Element_type::brick, 0, static_cast<std::uint32_t>(j), cube_at(i, j));
      break;
    case 4: {
      const int o = orientation % 12;
      add(Element_type::prism, o, 0, cube);
      // The complementary prism covers the other corners and shares only the diagonal face: sharing
      // four corners is not enough (prisms v <= u and u + v >= 1 overlap).
      const auto mask = corner_mask(Element_type::prism, o);
      const Element first{Element_type::prism, static_cast<std::uint8_t>(o), cube};
      for (int other = 0; other < 12; ++other) {
        const auto m = corner_mask(Element_type::prism, other);
        const Element second{Element_type::prism, static_cast<std::uint8_t>(other), cube};
        if (other != o && (mask | m) == 0xFF && sgn(polytope(first).intersection(polytope(second)).volume()) == 0) {
          add(Element_type::prism, other, 1, cube);
          break;
        }
      }
      break;
    }
    default:
      for (int axis = 0; axis < 3; ++axis) {
        unsigned mask = 1u << apex;
        for (int c = 0; c < 8; ++c)
          if (((c >> axis) & 1) != ((apex >> axis) & 1)) mask |= 1u << c;
        const auto o = orientation_of(Element_type::pyramid, static_cast<Corner_mask>(mask));
        METREE_FUZZ_CHECK(o.has_value(), "three pyramids tile a cube", "apex " + std::to_string(apex));
        add(Element_type::pyramid, *o, 0, cube);
      }
      break;
  }
  return roots;
}

/// The requests after the roots (at most `max_requests`): each a leaf (one byte, an index into the
/// depth-first leaves modulo their number) and an axis set (one byte, 1..7). A request that would take
/// the leaf past `max_level` along an axis of its closed set is skipped. Oracle: every refine splits
/// across the smallest closed superset of its request.
inline void apply_requests(fuzz::Byte_decoder& in, Forest& forest, int max_requests, int max_level) {
  for (int step = 0; step < max_requests && !in.is_exhausted(); ++step) {
    const auto leaves = forest.leaves();
    const Node_index leaf = leaves[in.consume_byte() % leaves.size()];
    const Axis_set requested = decode_axis_set(in, /*allow_empty=*/false);
    const Element element = forest.node(leaf).element;
    const Axis_set closed = smallest_closed_superset(element, requested);
    bool deep = false;
    for (int axis = 0; axis < 3; ++axis)
      deep = deep || (closed.contains(axis) && forest.node(leaf).level[static_cast<std::size_t>(axis)] >= max_level);
    if (deep) continue;
    forest.refine(leaf, requested);
    METREE_FUZZ_CHECK(forest.node(leaf).split_axes == closed, "refine splits across the smallest closed superset",
                      to_string(element) + " asked for " + requested.to_string() + ", split across " +
                          forest.node(leaf).split_axes.to_string());
  }
}

/// Oracle: the leaves tile the roots (their exact volumes add up).
inline void check_tiling(const Forest& forest, const std::vector<Forest::Root>& roots, const char* which) {
  Rational total = 0, expected = 0;
  for (const auto& root : roots) expected += volume(root.element);
  for (const Node_index leaf : forest.leaves()) total += volume(forest.node(leaf).element);
  METREE_FUZZ_CHECK(total == expected, "the leaves tile the roots",
                    std::string(which) + ": leaf volume " + to_exact_string(total) + ", roots " + to_exact_string(expected));
}

}  // namespace fuzz
