// The flat point table and the forest's other fast helpers against simple references: a std::map for
// the table, element::vertices for element_vertices, a filter over all leaves for leaves_meeting.
// Claim ids refer to docs/forest.md.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <iterator>
#include <map>

#include "metree/forest.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/testing/forest_generators.hpp"
#include "metree/testing/generators.hpp"

using namespace metree::element;
using namespace metree::forest;

namespace metree {
namespace {

using testing::apply_steps;
using testing::forest_case;
using testing::random_steps;
using testing::uniform_in_range;

// Coordinates m * 2^k with small m, as in a forest (multiples of large powers of two, many repeats),
// and any sign.
rc::Gen<Lattice_point> clustered_point() {
  const auto coordinate = rc::gen::apply([](int m, int k) { return static_cast<Lattice_coordinate>(m) * (Lattice_coordinate{1} << k); },
                                         uniform_in_range(-8, 9), uniform_in_range(0, 56));
  return rc::gen::construct<Lattice_point>(rc::gen::construct<std::array<Lattice_coordinate, 3>>(coordinate, coordinate, coordinate));
}

// FOR-5: the table numbers points in insertion order and answers membership as a std::map does, through
// any number of growths.
RC_GTEST_PROP(PointTableProperties, EqualsAMapNumberedInInsertionOrder, ()) {
  const auto inserted = *rc::gen::mapcat(uniform_in_range(0, 400), [](int count) {
    return rc::gen::container<std::vector<Lattice_point>>(static_cast<std::size_t>(count), clustered_point());
  });
  const auto asked = *rc::gen::container<std::vector<Lattice_point>>(clustered_point());
  Point_table table;
  std::map<Lattice_point, Point_number> reference;
  for (const auto& p : inserted) {
    const bool is_new = reference.emplace(p, static_cast<Point_number>(reference.size())).second;
    RC_ASSERT(table.insert(p) == is_new);
  }
  RC_CLASSIFY(reference.size() > 32, "grew");
  RC_ASSERT(table.size() == reference.size());
  for (const auto& p : inserted) RC_ASSERT(!table.insert(p));
  for (const auto& [p, number] : reference) {
    RC_ASSERT(table.find(p) == std::optional<Point_number>(number));
    RC_ASSERT(table.points()[number] == p);
  }
  for (const auto& p : asked) {
    const auto it = reference.find(p);
    RC_ASSERT(table.contains(p) == (it != reference.end()));
    RC_ASSERT(table.find(p) == (it == reference.end() ? std::nullopt : std::optional<Point_number>(it->second)));
  }
}

// FOR-6: element_vertices gives element::vertices, for every type and orientation and any box.
RC_GTEST_PROP(PointTableProperties, ElementVerticesEqualsVertices, ()) {
  const Element e = *testing::element(0);
  const auto fast = element_vertices(e);
  RC_ASSERT(std::vector<Lattice_point>(fast.begin(), fast.end()) == vertices(e));
}

// FOR-7: leaves_meeting finds exactly the leaves whose closed boxes meet the closed query box: a leaf's
// box, grown or shrunk by a random amount on each side.
RC_GTEST_PROP(PointTableProperties, LeavesMeetingEqualsAFilterOverAllLeaves, ()) {
  const auto c = *forest_case();
  Forest forest(c.roots);
  apply_steps(forest, *random_steps());
  const auto leaves = forest.leaves();
  Lattice_box query = forest.node(leaves[*uniform_in_range<std::size_t>(0, leaves.size())]).element.box;
  for (int axis = 0; axis < 3; ++axis) {
    query.min[axis] += *rc::gen::inRange<Lattice_coordinate>(-(1 << 20), 1 << 18);
    query.max[axis] = std::max(query.min[axis], query.max[axis] + *rc::gen::inRange<Lattice_coordinate>(-(1 << 18), 1 << 20));
  }
  std::vector<Node_index> expected;
  for (const Node_index leaf : leaves) {
    const Lattice_box& b = forest.node(leaf).element.box;
    bool meets = true;
    for (int axis = 0; axis < 3; ++axis) meets = meets && b.min[axis] <= query.max[axis] && query.min[axis] <= b.max[axis];
    if (meets) expected.push_back(leaf);
  }
  std::vector<Node_index> found;
  forest.leaves_meeting(query, found);
  std::sort(found.begin(), found.end());
  std::sort(expected.begin(), expected.end());
  RC_CLASSIFY(expected.empty(), "meets nothing");
  RC_ASSERT(found == expected);
}

// FOR-8: leaves_holding finds exactly the leaves whose closed boxes hold one of the points, from the roots
// and below any node, in the order leaves_meeting of their bounding box lists them. The points are
// corners and quarter positions of random leaves (on boxes' boundaries, where the pruning decides) and,
// now and then, a point outside every root.
RC_GTEST_PROP(PointTableProperties, LeavesHoldingEqualsAFilterOverAllLeaves, ()) {
  const auto c = *forest_case();
  Forest forest(c.roots);
  apply_steps(forest, *random_steps());
  const auto leaves = forest.leaves();
  const auto count = *uniform_in_range<std::size_t>(0, 6);
  std::vector<Lattice_point> points;
  for (std::size_t k = 0; k < count; ++k) {
    const Lattice_box& b = forest.node(leaves[*uniform_in_range<std::size_t>(0, leaves.size())]).element.box;
    Lattice_point p;
    for (int axis = 0; axis < 3; ++axis) {
      const int quarter = *uniform_in_range(0, 5);
      p[axis] = b.min[axis] + (b.max[axis] - b.min[axis]) / 4 * quarter;
    }
    if (*uniform_in_range(0, 8) == 0) p[0] = -(Lattice_coordinate{1} << 40);
    points.push_back(p);
  }
  const Node_index below = *uniform_in_range<Node_index>(0, static_cast<Node_index>(forest.node_count()));
  const auto holds = [&](Node_index leaf) {
    const Lattice_box& b = forest.node(leaf).element.box;
    return std::any_of(points.begin(), points.end(), [&](const Lattice_point& p) {
      for (int axis = 0; axis < 3; ++axis)
        if (p[axis] < b.min[axis] || b.max[axis] < p[axis]) return false;
      return true;
    });
  };
  // Expected: leaves_meeting of a box around everything, filtered, which keeps its order.
  const Lattice_box everything{{{-(Lattice_coordinate{1} << 41), -(Lattice_coordinate{1} << 41), -(Lattice_coordinate{1} << 41)}},
                               {{Lattice_coordinate{1} << 41, Lattice_coordinate{1} << 41, Lattice_coordinate{1} << 41}}};
  std::vector<Node_index> all, all_below, expected, expected_below;
  forest.leaves_meeting(everything, all);
  forest.leaves_meeting(everything, below, all_below);
  std::copy_if(all.begin(), all.end(), std::back_inserter(expected), holds);
  std::copy_if(all_below.begin(), all_below.end(), std::back_inserter(expected_below), holds);
  std::vector<Node_index> found, found_below;
  forest.leaves_holding(points, found);
  forest.leaves_holding(points, below, found_below);
  RC_CLASSIFY(expected.empty(), "holds nothing");
  RC_CLASSIFY(expected.size() > 4, "many");
  RC_ASSERT(found == expected);
  RC_ASSERT(found_below == expected_below);
}

// Many roots, so that the bounding-box tree over the roots has several levels: a 5x4x3 block of bricks.
TEST(PointTable, LeavesMeetingSearchesAllRoots) {
  constexpr Lattice_coordinate side = 1 << 10;
  std::vector<Forest::Root> roots;
  for (Lattice_coordinate i = 0; i < 5; ++i)
    for (Lattice_coordinate j = 0; j < 4; ++j)
      for (Lattice_coordinate k = 0; k < 3; ++k)
        roots.push_back({Element{Element_type::brick, 0,
                                 Lattice_box{{{i * side, j * side, k * side}}, {{(i + 1) * side, (j + 1) * side, (k + 1) * side}}}},
                         0});
  const Forest forest(roots);
  for (std::size_t r = 0; r < roots.size(); ++r) {
    std::vector<Node_index> found;
    forest.leaves_meeting(roots[r].element.box, found);
    const auto& b = roots[r].element.box;
    std::size_t expected = 1;
    for (int axis = 0; axis < 3; ++axis) {
      const Lattice_coordinate cells = axis == 0 ? 5 : axis == 1 ? 4 : 3;
      expected *= 1 + static_cast<std::size_t>(b.min[axis] > 0) + static_cast<std::size_t>(b.max[axis] < cells * side);
    }
    EXPECT_EQ(found.size(), expected) << "root " << r;
  }
}

}  // namespace
}  // namespace metree
