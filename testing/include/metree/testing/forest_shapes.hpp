#pragma once
// The small forests that the forest, balance, tessellate and voronoi tests and fuzz harnesses start from:
// a few macro-elements on lattice cubes that share whole faces, and the frames of exact grid spacings
// that give their leaves random edge-length ratios. One builder for the RapidCheck generators
// (forest_generators.hpp) and the fuzz decoders (fuzz/decode_forest.h), so both meet the same shapes.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "metree/element.hpp"
#include "metree/forest/forest.hpp"
#include "metree/kernel/lattice.hpp"

namespace metree::testing {

/// The side of the lattice cube every shape is built from: room for 20 halvings per axis.
inline constexpr Lattice_coordinate forest_cube_side = Lattice_coordinate{1} << 20;

/// The lattice cube (i, j, k) of side forest_cube_side.
element::Lattice_box cube_at(Lattice_coordinate i, Lattice_coordinate j, Lattice_coordinate k);

/// The prism that fills the rest of the box of prism orientation `orientation`: together they cover
/// every corner, and they meet in their diagonal face only (no common volume). Sharing four corners is
/// not enough: prisms v <= u and u + v >= 1 share four corners and overlap.
int complementary_prism(int orientation);

/// The three pyramids with apex at box corner `apex` whose bases are the three faces away from it.
std::vector<int> pyramids_around(int apex);

struct Forest_case {
  std::string shape;
  std::vector<forest::Forest::Root> roots;
};

inline constexpr int forest_shape_count = 6;

/// Shape 0 a brick, 1 a prism (orientation modulo 12), 2 a pyramid (orientation 0..23), 3 a 2x2x1 block
/// of bricks (region 0 for x in the first cube, 1 for the second), 4 a cube cut into two prisms along a
/// diagonal plane (regions 0 and 1), 5 a cube cut into three pyramids around corner `apex` (0..7).
/// \pre 0 <= shape < forest_shape_count, 0 <= orientation < 24, 0 <= apex < 8
Forest_case forest_shape(int shape, int orientation, int apex);

/// Whether splitting `leaf` across the smallest closed superset of `requested` would take it past
/// `max_level` splits along one of those axes (the generators and decoders skip such requests).
bool would_pass_level(const forest::Forest& forest, forest::Node_index leaf, element::Axis_set requested, int max_level);

/// A refinement step: a leaf by its index into the depth-first leaves (modulo their number) and the axis
/// bits 1..7 it asks for.
using Refinement_step = std::pair<std::uint32_t, unsigned>;

/// A step that was applied, in the frame of the roots: the refined leaf's element and the axes.
struct Applied_request {
  element::Element element;
  element::Axis_set axes;
};

/// Applies the steps, skipping those that would_pass_level(max_level) and empty axis sets.
std::vector<Applied_request> apply_steps(forest::Forest& forest, const std::vector<Refinement_step>& steps, int max_level = 5);

/// The leaves as a sorted list of (element, region): equal for two forests with the same leaves.
std::vector<std::pair<element::Element, std::uint32_t>> sorted_leaves(const forest::Forest& forest);

/// Two cells per axis, grid lines 0, s1 / 4, s1 / 4 + s2 / 3 from spacing[axis] = (s1, s2), all shifted
/// by `shift`, at lattice depth 20: the shapes' leaves get exact edge-length ratios.
Lattice_frame spacing_frame(const std::array<std::array<int, 2>, 3>& spacing, const Rational& shift = 0);

}  // namespace metree::testing
