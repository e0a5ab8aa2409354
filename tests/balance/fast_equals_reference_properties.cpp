// The fast parts of balance against their references (docs/balance.md): the tabulated leaf check
// against the leaf check as defined, and the synchronous work list against the full synchronous passes.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "metree/balance.hpp"
#include "metree/forest.hpp"
#include "metree/testing/forest_generators.hpp"
#include "metree/testing/generators.hpp"

using namespace metree::element;
using namespace metree::forest;
using namespace metree::balance;

namespace metree {
namespace {

using testing::apply_steps;
using testing::forest_case;
using testing::random_steps;
using testing::uniform_in_range;
__extension__ using Wide = __int128;

// Enters `count` points at random quarter positions of random leaves (edge, face and interior points),
// as Algorithm 3's insertions and neighbours' splits would.
void add_quarter_points(Forest& forest, int count) {
  const auto leaves = forest.leaves();
  for (int k = 0; k < count; ++k) {
    const Lattice_box& box = forest.node(leaves[*uniform_in_range<std::size_t>(0, leaves.size())]).element.box;
    Lattice_point p;
    bool lattice = true;
    for (int axis = 0; axis < 3; ++axis) {
      const Wide c = *uniform_in_range(0, 5);
      const Wide four_p = 4 * static_cast<Wide>(box.min[axis]) + c * (static_cast<Wide>(box.max[axis]) - box.min[axis]);
      lattice = lattice && four_p % 4 == 0;
      p[axis] = static_cast<Lattice_coordinate>(four_p / 4);
    }
    if (lattice) forest.add_point(p);
  }
}

bool all_leaf_checks_agree(const Forest& forest) {
  for (const Node_index leaf : forest.leaves())
    if (overrefined_edge_axes(forest, leaf) != overrefined_edge_axes_reference(forest, leaf)) return false;
  return true;
}

// BAL-8: the tabulated leaf check equals the reference on every leaf of random forests with extra points.
RC_GTEST_PROP(FastEqualsReference, LeafCheckEqualsReferenceOnForests, ()) {
  Forest forest((*forest_case()).roots);
  apply_steps(forest, *random_steps());
  add_quarter_points(forest, *uniform_in_range(0, 24));
  bool over = false;
  for (const Node_index leaf : forest.leaves()) over = over || !overrefined_edge_axes_reference(forest, leaf).is_empty();
  RC_CLASSIFY(over, "some leaf over-refined");
  RC_ASSERT(all_leaf_checks_agree(forest));
}

// BAL-8 on any box, odd extents included, where some quarter positions are not lattice points.
RC_GTEST_PROP(FastEqualsReference, LeafCheckEqualsReferenceOnAnyElement, ()) {
  Forest forest({{*testing::element(0), 0}});
  add_quarter_points(forest, *uniform_in_range(0, 40));
  RC_CLASSIFY(!overrefined_edge_axes_reference(forest, 0).is_empty(), "over-refined");
  RC_ASSERT(all_leaf_checks_agree(forest));
}

// BAL-9: the synchronous work list gives the identical forest (nodes, points and their numbers), passes
// and splits as the full synchronous passes, with no more leaf checks, also when the forest carries
// points that are no corners (the pipeline balances again after each of Algorithm 3's insertions), on
// one thread or several.
RC_GTEST_PROP(FastEqualsReference, SynchronousWorkListEqualsReference, ()) {
  Forest fast((*forest_case()).roots);
  apply_steps(fast, *random_steps());
  add_quarter_points(fast, *uniform_in_range(0, 8));
  Forest reference = fast;
  const unsigned threads = *rc::gen::inRange(1u, 4u);
  for (int round = 0; round < 2; ++round) {
    const auto f = balance_synchronous(fast, threads);
    const auto r = balance_synchronous_reference(reference);
    if (round == 0) RC_CLASSIFY(f.passes > 2, "more than two passes");
    RC_ASSERT(fast.nodes() == reference.nodes());
    RC_ASSERT(fast.points() == reference.points());
    RC_ASSERT(f.passes == r.passes);
    RC_ASSERT(f.splits == r.splits);
    RC_ASSERT(f.leaf_checks <= r.leaf_checks);
    add_quarter_points(fast, *uniform_in_range(0, 8));
    for (std::size_t k = reference.point_count(); k < fast.point_count(); ++k) reference.add_point(fast.points()[k]);
  }
}

}  // namespace
}  // namespace metree
