#include "metree/testing/forest_shapes.hpp"

#include <algorithm>

#include "metree/kernel/errors.hpp"

namespace metree::testing {

using element::Element;
using element::Element_type;

element::Lattice_box cube_at(Lattice_coordinate i, Lattice_coordinate j, Lattice_coordinate k) {
  const Lattice_coordinate s = forest_cube_side;
  return element::Lattice_box{Lattice_point{{i * s, j * s, k * s}}, Lattice_point{{(i + 1) * s, (j + 1) * s, (k + 1) * s}}};
}

int complementary_prism(int orientation) {
  const element::Corner_mask mask = element::corner_mask(Element_type::prism, orientation);
  const Element unit{Element_type::prism, static_cast<std::uint8_t>(orientation), element::Lattice_box{{{0, 0, 0}}, {{1, 1, 1}}}};
  for (int o = 0; o < element::orientation_count(Element_type::prism); ++o) {
    const element::Corner_mask other = element::corner_mask(Element_type::prism, o);
    if (o == orientation || (mask | other) != 0xFF) continue;
    const Element candidate{Element_type::prism, static_cast<std::uint8_t>(o), unit.box};
    if (sgn(element::polytope(unit).intersection(element::polytope(candidate)).volume()) == 0) return o;
  }
  throw Internal_error("no complementary prism: every diagonal plane cuts a box into two prisms");
}

std::vector<int> pyramids_around(int apex) {
  std::vector<int> result;
  for (int axis = 0; axis < 3; ++axis) {
    unsigned mask = 1u << apex;
    for (int c = 0; c < 8; ++c)
      if (((c >> axis) & 1) != ((apex >> axis) & 1)) mask |= 1u << c;
    const auto o = element::orientation_of(Element_type::pyramid, static_cast<element::Corner_mask>(mask));
    if (!o) throw Internal_error("three pyramids tile a cube around every corner");
    result.push_back(*o);
  }
  return result;
}

Forest_case forest_shape(int shape, int orientation, int apex) {
  Forest_case c;
  const auto add = [&c](Element_type type, int o, element::Lattice_box box, std::uint32_t region) {
    c.roots.push_back({Element{type, static_cast<std::uint8_t>(o), box}, region});
  };
  const element::Lattice_box cube = cube_at(0, 0, 0);
  switch (shape) {
    case 0:
      c.shape = "brick";
      add(Element_type::brick, 0, cube, 0);
      break;
    case 1:
      c.shape = "prism";
      add(Element_type::prism, orientation % 12, cube, 0);
      break;
    case 2:
      c.shape = "pyramid";
      add(Element_type::pyramid, orientation, cube, 0);
      break;
    case 3:
      c.shape = "2x2x1 bricks";
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) add(Element_type::brick, 0, cube_at(i, j, 0), static_cast<std::uint32_t>(i));
      break;
    case 4:
      c.shape = "two prisms";
      add(Element_type::prism, orientation % 12, cube, 0);
      add(Element_type::prism, complementary_prism(orientation % 12), cube, 1);
      break;
    default:
      c.shape = "three pyramids";
      for (const int o : pyramids_around(apex)) add(Element_type::pyramid, o, cube, 0);
      break;
  }
  return c;
}

bool would_pass_level(const forest::Forest& forest, forest::Node_index leaf, element::Axis_set requested, int max_level) {
  const forest::Forest_node& node = forest.node(leaf);
  const element::Axis_set closed = element::smallest_closed_superset(node.element, requested);
  for (int axis = 0; axis < 3; ++axis)
    if (closed.contains(axis) && node.level[static_cast<std::size_t>(axis)] >= max_level) return true;
  return false;
}

std::vector<Applied_request> apply_steps(forest::Forest& forest, const std::vector<Refinement_step>& steps, int max_level) {
  std::vector<Applied_request> applied;
  for (const auto& [choice, bits] : steps) {
    const element::Axis_set axes(bits);
    if (axes.is_empty()) continue;
    const auto leaves = forest.leaves();
    const forest::Node_index leaf = leaves[choice % leaves.size()];
    if (would_pass_level(forest, leaf, axes, max_level)) continue;
    applied.push_back({forest.node(leaf).element, axes});
    forest.refine(leaf, axes);
  }
  return applied;
}

std::vector<std::pair<Element, std::uint32_t>> sorted_leaves(const forest::Forest& forest) {
  std::vector<std::pair<Element, std::uint32_t>> result;
  for (const forest::Node_index leaf : forest.leaves()) result.emplace_back(forest.node(leaf).element, forest.node(leaf).region);
  std::sort(result.begin(), result.end());
  return result;
}

Lattice_frame spacing_frame(const std::array<std::array<int, 2>, 3>& spacing, const Rational& shift) {
  std::array<std::vector<Rational>, 3> lines;
  for (std::size_t a = 0; a < 3; ++a) {
    const Rational s1 = make_rational(spacing[a][0], 4), s2 = make_rational(spacing[a][1], 3);
    lines[a] = {shift, shift + s1, shift + s1 + s2};
  }
  return Lattice_frame(lines, default_max_depth);
}

}  // namespace metree::testing
