// Properties of the forest and of Algorithm 2 on random small forests (tests/forest/forest_generators.hpp).
// Claim ids refer to docs/forest.md.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <map>

#include "metree/testing/forest_generators.hpp"
#include "metree/balance.hpp"
#include "metree/forest.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/testing/generators.hpp"

using namespace metree::element;
using namespace metree::geometry;
using namespace metree::forest;
using namespace metree::balance;

namespace metree {
namespace {

using testing::apply_steps;
using testing::forest_case;
using testing::random_steps;
using testing::sorted_leaves;


// FOR-1: refine splits exactly across the smallest closed superset of the request, and nothing else.
RC_GTEST_PROP(ForestProperties, RefineSplitsAcrossTheClosureOfTheRequestOnly, ()) {
  const auto c = *forest_case();
  const auto steps = *random_steps();
  Forest forest(c.roots);
  RC_TAG(c.shape);
  const auto applied = apply_steps(forest, steps);
  // Every internal node was split once, by the request recorded for its element.
  std::map<Element, Axis_set> requested;
  for (const auto& a : applied) requested[a.element] = a.axes;
  for (const auto& node : forest.nodes()) {
    if (node.is_leaf()) continue;
    const auto it = requested.find(node.element);
    RC_ASSERT(it != requested.end());
    RC_ASSERT(node.split_axes == smallest_closed_superset(node.element, it->second));
  }
}

// FOR-2: the leaves are valid elements that tile the roots (exact volumes), and every leaf corner is in
// the point table.
RC_GTEST_PROP(ForestProperties, LeavesTileTheRoots, ()) {
  const auto c = *forest_case();
  Forest forest(c.roots);
  apply_steps(forest, *random_steps());
  balance::balance(forest);
  Rational roots = 0, leaves = 0;
  for (const auto& root : c.roots) roots += volume(root.element);
  for (const Node_index leaf : forest.leaves()) {
    const Element& e = forest.node(leaf).element;
    validate(e);
    leaves += volume(e);
    for (const auto& p : vertices(e)) RC_ASSERT(forest.contains_point(p));
  }
  RC_ASSERT(leaves == roots);
}

// BAL-1: after balance every leaf edge carries at most one midpoint (the independent checker).
RC_GTEST_PROP(BalanceProperties, BalanceMakesTheForestOneIrregular, ()) {
  const auto c = *forest_case();
  Forest forest(c.roots);
  apply_steps(forest, *random_steps());
  RC_CLASSIFY(!overrefined_leaves(forest).empty(), "needed balancing");
  const auto statistics = balance::balance(forest);
  RC_CLASSIFY(statistics.passes > 2, "more than two rounds");
  RC_ASSERT(overrefined_leaves(forest).empty());
}

// BAL-2: balance is idempotent: a second balance changes nothing and takes one round.
RC_GTEST_PROP(BalanceProperties, BalanceIsIdempotent, ()) {
  Forest forest((*forest_case()).roots);
  apply_steps(forest, *random_steps());
  balance::balance(forest);
  const auto nodes = forest.nodes();
  const auto points = forest.point_count();
  const auto again = balance::balance(forest);
  RC_ASSERT(forest.nodes() == nodes);
  RC_ASSERT(forest.point_count() == points);
  RC_ASSERT(again.splits == 0u);
  RC_ASSERT(again.passes == 1u);
}

// BAL-3: the work list produces the identical forest (every node, in the same order) as the reference
// version of Algorithm 2, in as many rounds as the reference needs passes and with no more leaf checks.
RC_GTEST_PROP(BalanceProperties, WorkListEqualsReference, ()) {
  const auto c = *forest_case();
  Forest fast(c.roots);
  apply_steps(fast, *random_steps());
  Forest reference = fast;
  const auto f = balance::balance(fast);
  const auto r = balance_reference(reference);
  RC_CLASSIFY(f.splits > 0, "split something");
  RC_ASSERT(fast.nodes() == reference.nodes());
  RC_ASSERT(fast.points() == reference.points());
  RC_ASSERT(f.passes == r.passes);
  RC_ASSERT(f.splits == r.splits);
  RC_ASSERT(f.leaf_checks <= r.leaf_checks);
}

// BAL-4: balance splits only across axes that an over-refined edge of the node (in the final point
// table) and the closure ask for.
RC_GTEST_PROP(BalanceProperties, BalanceSplitsOnlyWhereAnEdgeIsOverRefined, ()) {
  Forest forest((*forest_case()).roots);
  apply_steps(forest, *random_steps());
  const std::size_t before = forest.node_count();
  std::vector<bool> was_leaf(before);
  for (std::size_t n = 0; n < before; ++n) was_leaf[n] = forest.node(static_cast<Node_index>(n)).is_leaf();
  balance::balance(forest);
  for (std::size_t n = 0; n < forest.node_count(); ++n) {
    const auto index = static_cast<Node_index>(n);
    const Forest_node& node = forest.node(index);
    if (node.is_leaf() || (n < before && !was_leaf[n])) continue;  // leaves, and nodes split by the requests
    const Axis_set asked = overrefined_edge_axes(forest, index);
    RC_ASSERT(!asked.is_empty());
    RC_ASSERT(smallest_closed_superset(node.element, asked).includes(node.split_axes));
  }
}

// The image of a forest under a cube symmetry: the roots transformed, and every applied request
// repeated on the transformed leaf with the transformed axes.
Forest transformed_forest(const std::vector<Forest::Root>& roots, const std::vector<testing::Applied_request>& applied,
                          Cube_symmetry s) {
  std::vector<Forest::Root> image_roots;
  for (const auto& root : roots) image_roots.push_back({transformed(root.element, s), root.region});
  Forest image(image_roots);
  for (const auto& request : applied) {
    const Element target = transformed(request.element, s);
    Node_index found = no_node;
    for (const Node_index leaf : image.leaves())
      if (image.node(leaf).element == target) found = leaf;
    RC_ASSERT(found != no_node);
    image.refine(found, s.push_axes(request.axes));
  }
  return image;
}

std::vector<std::pair<Element, std::uint32_t>> transformed_leaves(const Forest& forest, Cube_symmetry s) {
  std::vector<std::pair<Element, std::uint32_t>> result;
  for (const auto& [e, region] : sorted_leaves(forest)) result.emplace_back(transformed(e, s), region);
  std::sort(result.begin(), result.end());
  return result;
}

// FOR-3: refinement commutes with the 48 cube symmetries.
RC_GTEST_PROP(ForestProperties, RefinementCommutesWithTheCubeSymmetries, ()) {
  const auto c = *forest_case();
  const Cube_symmetry s = *testing::cube_symmetry();
  Forest forest(c.roots);
  const auto applied = apply_steps(forest, *random_steps());
  const Forest image = transformed_forest(c.roots, applied, s);
  RC_ASSERT(sorted_leaves(image) == transformed_leaves(forest, s));
}

// BAL-5: the synchronous variant is 1-irregular and commutes with the 48 cube symmetries: transforming
// the roots and the requests, then refining and balancing, gives the transformed leaves.
RC_GTEST_PROP(BalanceProperties, SynchronousBalanceCommutesWithTheCubeSymmetries, ()) {
  const auto c = *forest_case();
  const Cube_symmetry s = *testing::cube_symmetry();
  Forest forest(c.roots);
  const auto applied = apply_steps(forest, *random_steps());
  Forest image = transformed_forest(c.roots, applied, s);
  balance_synchronous(forest);
  balance_synchronous(image);
  RC_ASSERT(overrefined_leaves(forest).empty());
  RC_ASSERT(sorted_leaves(image) == transformed_leaves(forest, s));
}

// BAL-6: Algorithm 2 itself does not commute with the symmetries (its result depends on the order of
// the leaves), but both results are 1-irregular refinements of the same forest: the image is balanced
// and tiles the transformed roots. RapidCheck finds cases where the leaves differ within ~500 tests
// (docs/forest.md); RC_CLASSIFY shows how often.
RC_GTEST_PROP(BalanceProperties, AlgorithmTwoOnTheImageIsOneIrregular, ()) {
  const auto c = *forest_case();
  const Cube_symmetry s = *testing::cube_symmetry();
  Forest forest(c.roots);
  const auto applied = apply_steps(forest, *random_steps());
  Forest image = transformed_forest(c.roots, applied, s);
  balance::balance(forest);
  balance::balance(image);
  RC_ASSERT(overrefined_leaves(image).empty());
  RC_CLASSIFY(sorted_leaves(image) != transformed_leaves(forest, s), "order-dependent result");
}

}  // namespace
}  // namespace metree
