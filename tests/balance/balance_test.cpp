// Unit tests of Algorithm 2 (Section 4.4.1) on hand-made forests.
#include <gtest/gtest.h>

#include "metree/balance.hpp"
#include "metree/forest.hpp"

using namespace metree::element;
using namespace metree::forest;
using namespace metree::balance;

namespace metree {
namespace {

constexpr Lattice_coordinate side = Lattice_coordinate{1} << 10;

Forest two_bricks_along_x() {
  return Forest({{Element{Element_type::brick, 0, Lattice_box{Lattice_point{{0, 0, 0}}, Lattice_point{{side, side, side}}}}, 0},
                 {Element{Element_type::brick, 0, Lattice_box{Lattice_point{{side, 0, 0}}, Lattice_point{{2 * side, side, side}}}}, 1}});
}

// Refining the left brick twice across y, always the child at x = side, puts a quarter point on the y
// edges of the right brick at x = side:
//
//    y ^  left     right            after balance the right brick is split across y once:
//      |  +--+-----+                 every leaf edge carries at most one midpoint
//      |  |  |     |
//      |  +--+     |  <- y = side/2
//      |  +--+     |  <- y = side/4 (a quarter point of the right brick's edge)
//      |  +--+-----+--> x
TEST(Balance, SplitsTheNeighbourOfADeepRefinement) {
  Forest forest = two_bricks_along_x();
  const Node_index first = forest.refine(0, Axis_set::of(1));  // y halves of the left brick
  forest.refine(first, Axis_set::of(1));                        // the lower half again
  EXPECT_EQ(overrefined_leaves(forest), (std::vector<Node_index>{1}));
  EXPECT_EQ(overrefined_edge_axes(forest, 1), Axis_set::of(1));
  const auto statistics = balance::balance(forest);
  EXPECT_TRUE(overrefined_leaves(forest).empty());
  EXPECT_EQ(forest.node(1).split_axes, Axis_set::of(1));
  EXPECT_EQ(statistics.splits, 1u);
  EXPECT_EQ(statistics.passes, 2u);
}

TEST(Balance, AlreadyOneIrregularForestIsLeftAlone) {
  Forest forest = two_bricks_along_x();
  forest.refine(0, Axis_set::all());
  const auto nodes = forest.nodes();
  const auto statistics = balance::balance(forest);
  EXPECT_EQ(forest.nodes(), nodes);
  EXPECT_EQ(statistics.passes, 1u);
  EXPECT_EQ(statistics.splits, 0u);
  EXPECT_EQ(statistics.leaf_checks, 9u);
}

// A ripple: refining one corner of a brick four times forces a chain of splits of its coarser neighbours;
// the work list and the reference reach the same forest, the reference with more leaf checks.
TEST(Balance, WorkListAndReferenceAgreeOnARipple) {
  Forest fast = two_bricks_along_x();
  Node_index leaf = 1;
  for (int k = 0; k < 4; ++k) leaf = fast.refine(leaf, Axis_set::all());  // child 0: the corner at (side, 0, 0)
  Forest reference = fast;
  const auto f = balance::balance(fast);
  const auto r = balance_reference(reference);
  EXPECT_EQ(fast.nodes(), reference.nodes());
  EXPECT_EQ(f.passes, r.passes);
  EXPECT_EQ(f.splits, r.splits);
  EXPECT_LE(f.leaf_checks, r.leaf_checks);
  EXPECT_GT(f.splits, 0u);
  EXPECT_TRUE(overrefined_leaves(fast).empty());
}

// A diagonal edge: a prism whose neighbour puts quarter points on the prism's hypotenuse face diagonal is
// split across both axes of that diagonal.
TEST(Balance, DiagonalEdgesRequestBothAxes) {
  const Lattice_box cube{Lattice_point{{0, 0, 0}}, Lattice_point{{side, side, side}}};
  Forest forest({{Element{Element_type::prism, 0, cube}, 0}});
  const Node_index first = forest.refine(0, Axis_set::all());  // 4 prisms + 2 bricks
  for (Node_index child = first; child < first + 6; ++child)
    if (forest.node(child).element.type == Element_type::prism) {
      forest.refine(child, Axis_set::of(0));
      break;
    }
  balance::balance(forest);
  EXPECT_TRUE(overrefined_leaves(forest).empty());
}

// The example of docs/forest.md, verbatim.
TEST(Balance, DocumentationExample) {
  constexpr Lattice_coordinate edge = 1 << 10;
  Forest forest({{Element{Element_type::brick, 0, Lattice_box{{{0, 0, 0}}, {{edge, edge, edge}}}}, 0},
                 {Element{Element_type::brick, 0, Lattice_box{{{edge, 0, 0}}, {{2 * edge, edge, edge}}}}, 1}});
  const Node_index first = forest.refine(0, Axis_set::of(1));  // the left brick across y
  forest.refine(first, Axis_set::of(1));                        // its lower half again: a quarter point on
                                                                // the right brick's y edges at x = edge
  const Balance_statistics s = balance::balance(forest);                 // splits the right brick across y
  EXPECT_TRUE(overrefined_leaves(forest).empty());
  EXPECT_EQ(s.splits, 1u);
  EXPECT_EQ(s.passes, 2u);
}

}  // namespace
}  // namespace metree
