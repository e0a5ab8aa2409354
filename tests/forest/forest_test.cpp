// Unit tests of the forest: closure of refine, the point table, counts and the depth limit.
#include <gtest/gtest.h>

#include <cstdio>

#include "metree/forest.hpp"
#include "metree/kernel/errors.hpp"

using namespace metree::element;
using namespace metree::forest;

namespace metree {
namespace {

constexpr Lattice_coordinate root_side = Lattice_coordinate{1} << 10;

Element cube_element(Element_type type, int orientation) {
  return Element{type, static_cast<std::uint8_t>(orientation),
                 Lattice_box{Lattice_point{{0, 0, 0}}, Lattice_point{{root_side, root_side, root_side}}}};
}

TEST(Forest, RootsEnterTheirCornersOnce) {
  // Two bricks side by side along x share four corners: 12 points.
  const Forest forest({{cube_element(Element_type::brick, 0), 0},
                       {Element{Element_type::brick, 0, Lattice_box{Lattice_point{{root_side, 0, 0}}, Lattice_point{{2 * root_side, root_side, root_side}}}}, 1}});
  EXPECT_EQ(forest.point_count(), 12u);
  EXPECT_EQ(forest.leaves(), (std::vector<Node_index>{0, 1}));
  EXPECT_EQ(forest.find_point(Lattice_point{{0, 0, 0}}), Point_number{0});
  EXPECT_FALSE(forest.contains_point(Lattice_point{{root_side / 2, 0, 0}}));
}

TEST(Forest, BrickAcrossAllAxesGivesEightLeavesAnd27Points) {
  Forest forest({{cube_element(Element_type::brick, 0), 3}});
  const Node_index first = forest.refine(0, Axis_set::all());
  EXPECT_EQ(first, 1u);
  EXPECT_EQ(forest.node(0).split_axes, Axis_set::all());
  EXPECT_EQ(forest.node(0).child_count, 8);
  EXPECT_EQ(forest.point_count(), 27u);
  const auto c = forest.counts();
  EXPECT_EQ(c.leaves, 8u);
  EXPECT_EQ(c.leaves_by_type[0], 8u);
  for (Node_index n = 1; n < 9; ++n) {
    EXPECT_EQ(forest.node(n).parent, 0u);
    EXPECT_EQ(forest.node(n).region, 3u);
    EXPECT_EQ(forest.node(n).level, (std::array<std::uint8_t, 3>{1, 1, 1}));
  }
  EXPECT_TRUE(forest.contains_point(Lattice_point{{root_side / 2, root_side / 2, root_side / 2}}));
}

// Closure (Section 3.3): a prism asked for one triangle axis splits across both, a pyramid across all.
TEST(Forest, RefineClosesThePrismsTriangleAxes) {
  Forest forest({{cube_element(Element_type::prism, 0), 0}});  // triangle axes x, y; extruded along z
  forest.refine(0, Axis_set::of(0));
  EXPECT_EQ(forest.node(0).split_axes, Axis_set(3));
  const auto c = forest.counts();
  EXPECT_EQ(c.leaves_by_type, (std::array<std::size_t, 3>{1, 2, 0}));
  EXPECT_EQ(forest.node(1).level, (std::array<std::uint8_t, 3>{1, 1, 0}));
}

TEST(Forest, RefineSplitsAPyramidAcrossAllAxes) {
  Forest forest({{cube_element(Element_type::pyramid, 0), 0}});
  forest.refine(0, Axis_set::of(2));
  EXPECT_EQ(forest.node(0).split_axes, Axis_set::all());
  EXPECT_EQ(forest.counts().leaves_by_type, (std::array<std::size_t, 3>{1, 2, 2}));
}

TEST(Forest, RefineRefusesInternalNodesAndEmptyAxes) {
  Forest forest({{cube_element(Element_type::brick, 0), 0}});
  EXPECT_THROW(forest.refine(0, Axis_set()), std::invalid_argument);
  forest.refine(0, Axis_set::of(0));
  EXPECT_THROW(forest.refine(0, Axis_set::of(1)), std::invalid_argument);
  EXPECT_THROW(forest.refine(99, Axis_set::of(1)), std::invalid_argument);
}

// The maximum depth: a root of extent 2 can be halved once; the second split throws Limit_error and
// leaves the forest as it was.
TEST(Forest, TheLatticeResolutionLimitsTheDepth) {
  Forest forest({{Element{Element_type::brick, 0, Lattice_box{Lattice_point{{0, 0, 0}}, Lattice_point{{2, 2, 2}}}}, 0}});
  const Node_index first = forest.refine(0, Axis_set::of(0));
  const auto nodes = forest.nodes();
  const auto points = forest.point_count();
  EXPECT_THROW(forest.refine(first, Axis_set::of(0)), Limit_error);
  EXPECT_EQ(forest.nodes(), nodes);
  EXPECT_EQ(forest.point_count(), points);
}

TEST(Forest, LeavesAreInDepthFirstOrder) {
  Forest forest({{cube_element(Element_type::brick, 0), 0},
                 {Element{Element_type::brick, 0, Lattice_box{Lattice_point{{root_side, 0, 0}}, Lattice_point{{2 * root_side, root_side, root_side}}}}, 0}});
  forest.refine(1, Axis_set::of(0));  // nodes 2, 3
  forest.refine(0, Axis_set::of(1));  // nodes 4, 5
  forest.refine(2, Axis_set::of(2));  // nodes 6, 7
  EXPECT_EQ(forest.leaves(), (std::vector<Node_index>{4, 5, 6, 7, 3}));
  EXPECT_TRUE(forest.precedes(5, 6));
  EXPECT_FALSE(forest.precedes(3, 7));
}

TEST(Forest, LatticeMidpointIsExactWithoutOverflow) {
  constexpr Lattice_coordinate big = std::numeric_limits<Lattice_coordinate>::max() - 1;
  EXPECT_EQ(lattice_midpoint(Lattice_point{{big, -3, 0}}, Lattice_point{{big, -5, 0}}),
            (Lattice_point{{big, -4, 0}}));
  EXPECT_FALSE(lattice_midpoint(Lattice_point{{0, 0, 0}}, Lattice_point{{1, 0, 0}}));
  EXPECT_EQ(axes_of_edge(Lattice_point{{0, 0, 0}}, Lattice_point{{1, 0, 1}}), Axis_set(5));
}

// The memory the stage reports; printed so that docs/forest.md can quote it.
TEST(Forest, MeasuresBytesPerLeafAndPoint) {
  Forest forest({{cube_element(Element_type::brick, 0), 0}});
  for (int round = 0; round < 5; ++round)
    for (const Node_index leaf : forest.leaves()) forest.refine(leaf, Axis_set::all());
  const auto c = forest.counts();
  EXPECT_EQ(c.leaves, 32768u);
  EXPECT_EQ(c.points, 33u * 33u * 33u);
  EXPECT_GT(c.bytes_per_leaf, static_cast<double>(sizeof(Forest_node)));
  EXPECT_GT(c.bytes_per_point, static_cast<double>(sizeof(Lattice_point)));
  std::printf("sizeof(Forest_node) = %zu, nodes %zu, leaves %zu, points %zu, bytes per leaf %.1f, bytes per point %.1f\n",
              sizeof(Forest_node), c.nodes, c.leaves, c.points, c.bytes_per_leaf, c.bytes_per_point);
}

}  // namespace
}  // namespace metree
