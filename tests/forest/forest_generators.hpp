#pragma once
// Random small forests for the forest tests: a few macro-elements side by side on the lattice that share
// whole faces, and random refinement sequences on them.
#include <rapidcheck.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "metree/element.hpp"
#include "metree/forest.hpp"
#include "../support/generators.hpp"

namespace metree::testing {

/// The side of the lattice cube every configuration is built from: room for 20 halvings per axis.
inline constexpr Lattice_coordinate forest_cube_side = Lattice_coordinate{1} << 20;

inline Lattice_box cube_at(Lattice_coordinate i, Lattice_coordinate j, Lattice_coordinate k) {
  const Lattice_coordinate s = forest_cube_side;
  return Lattice_box{Lattice_point{{i * s, j * s, k * s}}, Lattice_point{{(i + 1) * s, (j + 1) * s, (k + 1) * s}}};
}

/// The prism that fills the rest of the box of prism orientation `orientation`: together they cover
/// every corner, and they meet in their diagonal face only (no common volume). Sharing four corners is
/// not enough: prisms v <= u and u + v >= 1 share four corners and overlap (a bug of this generator
/// until the face-point property BAL-7 found it).
inline int complementary_prism(int orientation) {
  const Corner_mask mask = corner_mask(Element_type::prism, orientation);
  const Element unit{Element_type::prism, static_cast<std::uint8_t>(orientation), Lattice_box{{{0, 0, 0}}, {{1, 1, 1}}}};
  for (int o = 0; o < orientation_count(Element_type::prism); ++o) {
    const Corner_mask other = corner_mask(Element_type::prism, o);
    if (o == orientation || (mask | other) != 0xFF) continue;
    const Element candidate{Element_type::prism, static_cast<std::uint8_t>(o), unit.box};
    if (sgn(polytope(unit).intersection(polytope(candidate)).volume()) == 0) return o;
  }
  return -1;  // not reached: every diagonal plane cuts the box into two prisms
}

/// The three pyramids with apex at box corner `apex` whose bases are the three faces away from it.
inline std::vector<int> pyramids_around(int apex) {
  std::vector<int> result;
  for (int axis = 0; axis < 3; ++axis) {
    unsigned mask = 1u << apex;
    for (int c = 0; c < 8; ++c)
      if (((c >> axis) & 1) != ((apex >> axis) & 1)) mask |= 1u << c;
    if (const auto o = orientation_of(Element_type::pyramid, static_cast<Corner_mask>(mask))) result.push_back(*o);
  }
  return result;
}

struct Forest_case {
  std::string shape;
  std::vector<Forest::Root> roots;
};

/// One of: a single brick, prism or pyramid (any orientation); a 2x2x1 block of bricks; a cube cut into
/// two prisms along a diagonal plane; a cube cut into three pyramids around one corner.
inline rc::Gen<Forest_case> forest_case() {
  return rc::gen::mapcat(uniform_in_range(0, 6), [](int shape) {
    return rc::gen::apply(
        [shape](int orientation, int apex) {
          Forest_case c;
          const Lattice_box cube = cube_at(0, 0, 0);
          switch (shape) {
            case 0:
              c.shape = "brick";
              c.roots.push_back({Element{Element_type::brick, 0, cube}, 0});
              break;
            case 1:
              c.shape = "prism";
              c.roots.push_back({Element{Element_type::prism, static_cast<std::uint8_t>(orientation % 12), cube}, 0});
              break;
            case 2:
              c.shape = "pyramid";
              c.roots.push_back({Element{Element_type::pyramid, static_cast<std::uint8_t>(orientation), cube}, 0});
              break;
            case 3:
              c.shape = "2x2x1 bricks";
              for (int i = 0; i < 2; ++i)
                for (int j = 0; j < 2; ++j)
                  c.roots.push_back({Element{Element_type::brick, 0, cube_at(i, j, 0)}, static_cast<std::uint32_t>(i)});
              break;
            case 4: {
              c.shape = "two prisms";
              const int o = orientation % 12;
              c.roots.push_back({Element{Element_type::prism, static_cast<std::uint8_t>(o), cube}, 0});
              c.roots.push_back(
                  {Element{Element_type::prism, static_cast<std::uint8_t>(complementary_prism(o)), cube}, 1});
              break;
            }
            default:
              c.shape = "three pyramids";
              for (const int o : pyramids_around(apex))
                c.roots.push_back({Element{Element_type::pyramid, static_cast<std::uint8_t>(o), cube}, 0});
              break;
          }
          return c;
        },
        uniform_in_range(0, 24), uniform_in_range(0, 8));
  });
}

/// Requests that were applied, in the frame of the roots: the refined leaf's element and the axes.
struct Applied_request {
  Element element;
  Axis_set axes;
};

/// Applies the steps, skipping leaves that were refined `max_level` times along some requested axis.
inline std::vector<Applied_request> apply_steps(Forest& forest, const std::vector<std::pair<std::uint32_t, unsigned>>& steps,
                                                int max_level = 5) {
  std::vector<Applied_request> applied;
  for (const auto& [choice, bits] : steps) {
    const Axis_set axes(bits);
    if (axes.is_empty()) continue;
    const auto leaves = forest.leaves();
    const Node_index leaf = leaves[choice % leaves.size()];
    const Axis_set closed = smallest_closed_superset(forest.node(leaf).element, axes);
    bool deep = false;
    for (int axis = 0; axis < 3; ++axis)
      deep = deep || (closed.contains(axis) && forest.node(leaf).level[static_cast<std::size_t>(axis)] >= max_level);
    if (deep) continue;
    applied.push_back({forest.node(leaf).element, axes});
    forest.refine(leaf, axes);
  }
  return applied;
}

/// The leaves as a sorted list of (element, region): equal for two forests with the same leaves.
inline std::vector<std::pair<Element, std::uint32_t>> sorted_leaves(const Forest& forest) {
  std::vector<std::pair<Element, std::uint32_t>> result;
  for (const Node_index leaf : forest.leaves()) result.emplace_back(forest.node(leaf).element, forest.node(leaf).region);
  std::sort(result.begin(), result.end());
  return result;
}

/// Random steps as (leaf choice, axis bits 1..7), at most `max_steps` of them.
inline rc::Gen<std::vector<std::pair<std::uint32_t, unsigned>>> random_steps(int max_steps = 16) {
  return rc::gen::mapcat(rc::gen::inRange(0, max_steps + 1), [](int count) {
    return rc::gen::container<std::vector<std::pair<std::uint32_t, unsigned>>>(
        static_cast<std::size_t>(count), rc::gen::pair(uniform_in_range<std::uint32_t>(0, 64), uniform_in_range(1u, 8u)));
  });
}

}  // namespace metree::testing
