// The fast parts of Algorithm 3 against their references: the incremental passes against deciding every
// leaf in every pass, and the integer extent ratios against the rational ones.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <optional>
#include <set>

#include "metree/balance.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/tessellate.hpp"
#include "metree/testing/forest_generators.hpp"
#include "metree/testing/pipeline_cases.hpp"
#include "../../src/tessellate/changed_leaves.hpp"

namespace metree {
namespace {

using namespace metree::testing;
using tessellate::Smoothing_options;
using tessellate::Smoothing_statistics;

struct Smoothed {
  forest::Forest forest;
  std::optional<Smoothing_statistics> stats;  // nothing: a Limit_error
};

Smoothed smooth(forest::Forest forest, const Lattice_frame& frame, bool incremental) {
  Smoothing_options options;
  options.max_loops = 40;
  options.max_points = 20'000;
  options.incremental = incremental;
  tessellate::Tessellation_cache cache;
  Smoothed r{std::move(forest), std::nullopt};
  try {
    r.stats = tessellate::make_leaves_splittable(r.forest, frame, cache, options);
  } catch (const Limit_error&) {
  }
  return r;
}

// A random change between two states of Algorithm 3's forest: up to `max_steps` refinements, then up to
// `max_midpoints` edge midpoints of random leaves inserted (which change keys without splitting).
void refine_and_insert_midpoints(forest::Forest& forest, int max_steps, int max_midpoints) {
  apply_steps(forest, *random_steps(max_steps), 4);
  const auto leaves = forest.leaves();
  for (int i = *rc::gen::inRange(0, max_midpoints + 1); i > 0; --i) {
    const auto& e = forest.node(leaves[*rc::gen::inRange<std::size_t>(0, leaves.size())]).element;
    const std::uint32_t midpoints = tessellate::edge_midpoint_positions(e.type, e.orientation);
    const auto p = static_cast<tessellate::Leaf_position>(*rc::gen::inRange(0, tessellate::leaf_position_count));
    if ((midpoints >> p & 1u) == 0) continue;
    if (const auto point = tessellate::position_point(e.box, p)) forest.add_point(*point);
  }
}

// TESS-12: the incremental passes (only the leaves whose neighbourhood changed are decided again) make
// the very forest of the reference that decides every leaf in every pass: the same nodes in the same
// order, the same points in the same numbering, the same counts, and no more decisions.
RC_GTEST_PROP(Smoothing, IncrementalPassesMakeTheReferenceForest, ()) {
  const Pipeline_case c = *pipeline_case(5);
  forest::Forest forest(c.shape.roots);
  apply_steps(forest, c.steps, 3);
  balance::balance_synchronous(forest);
  const Lattice_frame frame = spacing_frame(c.spacing);
  const Smoothed reference = smooth(forest, frame, false);
  const Smoothed fast = smooth(forest, frame, true);
  RC_ASSERT(fast.stats.has_value() == reference.stats.has_value());
  if (!reference.stats) {
    RC_TAG("Algorithm 3 reached its limit");
    return;
  }
  RC_ASSERT(fast.forest.nodes() == reference.forest.nodes());
  RC_ASSERT(fast.forest.points() == reference.forest.points());
  const Smoothing_statistics& f = *fast.stats;
  const Smoothing_statistics& r = *reference.stats;
  RC_ASSERT(f.loops == r.loops);
  RC_ASSERT(f.points_inserted == r.points_inserted);
  RC_ASSERT(f.refinements == r.refinements);
  RC_ASSERT(f.settling_refinements == r.settling_refinements);
  RC_ASSERT(f.deeper_refinements == r.deeper_refinements);
  RC_ASSERT(f.boundary_refinements == r.boundary_refinements);
  RC_ASSERT(f.balance_splits == r.balance_splits);
  RC_ASSERT(f.leaf_decisions <= r.leaf_decisions);
  if (r.loops > 2) RC_TAG("three passes or more");
}

// TESS-16: the mesh that Algorithm 3's last pass assembles (Smoothing_options::final_mesh, which the
// pipeline takes instead of assembling again) is assemble_mesh's on the final forest, counts included.
RC_GTEST_PROP(Smoothing, TheLastPassesMeshIsTheAssembledOne, ()) {
  const Pipeline_case c = *pipeline_case(5);
  forest::Forest forest(c.shape.roots);
  apply_steps(forest, c.steps, 3);
  const Lattice_frame frame = spacing_frame(c.spacing);
  Smoothing_options options;
  options.max_loops = 40;
  options.max_points = 20'000;
  options.threads = *rc::gen::inRange(1u, 4u);
  tessellate::Assembled_mesh kept;
  options.final_mesh = &kept;
  tessellate::Tessellation_cache cache;
  try {
    tessellate::make_leaves_splittable(forest, frame, cache, options);
  } catch (const Limit_error&) {
    RC_DISCARD("Algorithm 3 reached its limit");
  }
  tessellate::Tessellation_counts counts;
  tessellate::Tessellation_cache fresh;
  RC_ASSERT(kept.mesh == tessellate::assemble_mesh(forest, frame, fresh, {}, &counts, 1));
  RC_ASSERT(kept.counts == counts);
}

// Rounds of Algorithm 3's states on a random case: each round but the first refines leaves and inserts
// edge midpoints (which change keys without splitting), then balances; `check` sees every state with its
// leaves and keys, and the table carried by update() on `threads` threads. Returns the rounds.
template <class Check>
int carried_table_rounds(const Check& check) {
  const Pipeline_case c = *pipeline_case(5);
  forest::Forest forest(c.shape.roots);
  apply_steps(forest, c.steps, 3);
  const Lattice_frame frame = spacing_frame(c.spacing);
  tessellate::Tessellation_cache cache;
  tessellate::Leaf_edge_table carried;
  const int rounds = *rc::gen::inRange(1, 6);
  const unsigned threads = *rc::gen::inRange(1u, 4u);
  for (int round = 0; round < rounds; ++round) {
    if (round > 0) refine_and_insert_midpoints(forest, 2, 3);
    balance::balance_synchronous(forest);
    const auto leaves = forest.leaves();
    const auto keys = tessellate::leaf_keys(forest, frame, leaves, 1);
    carried.update(forest, leaves, keys, cache, threads);
    check(forest, leaves, keys, cache, carried);
  }
  return rounds;
}

// TESS-15: the leaf edge table carried from state to state by update() equals the one built afresh, entry
// for entry and count for count, over rounds that refine leaves and insert edge midpoints (which change
// keys without splitting), balanced after each.
RC_GTEST_PROP(Smoothing, TheCarriedLeafEdgeTableIsTheRebuiltOne, ()) {
  const int rounds = carried_table_rounds([](const forest::Forest& forest, const std::vector<forest::Node_index>& leaves,
                                             const std::vector<tessellate::Leaf_key>& keys,
                                             tessellate::Tessellation_cache& cache, const tessellate::Leaf_edge_table& carried) {
    RC_ASSERT(carried == tessellate::Leaf_edge_table(forest, leaves, keys, cache));
  });
  RC_TAG(rounds > 2 ? "three rounds or more" : "one or two rounds");
}

// TESS-18: Leaf_edge_table::contains (a search among the entries of the smaller point) answers as its
// definition: a pair of lattice points is in the table exactly when it is a hull edge of some leaf's
// template, in either order. Asked of every hull edge, of every other pair of a leaf's key points, and
// of pairs with a point beyond the leaf (often no point of the forest).
RC_GTEST_PROP(Smoothing, TheLeafEdgeTableContainsExactlyTheHullEdges, ()) {
  carried_table_rounds([](const forest::Forest& forest, const std::vector<forest::Node_index>& leaves,
                          const std::vector<tessellate::Leaf_key>& keys, tessellate::Tessellation_cache& cache,
                          const tessellate::Leaf_edge_table& carried) {
    std::set<std::pair<Lattice_point, Lattice_point>> hull_edges;
    for (std::size_t i = 0; i < leaves.size(); ++i)
      for (const auto& [a, b] : cache.get(keys[i]).hull_edges) {
        const auto& box = forest.node(leaves[i]).element.box;
        const Lattice_point p = *tessellate::position_point(box, a), q = *tessellate::position_point(box, b);
        hull_edges.insert({p, q});
        hull_edges.insert({q, p});
      }
    const tessellate::Leaf_edge_table rebuilt(forest, leaves, keys, cache);
    const auto ask = [&](const Lattice_point& p, const Lattice_point& q) {
      const bool expected = hull_edges.count({p, q}) != 0;
      RC_ASSERT(carried.contains(p, q) == expected);
      RC_ASSERT(rebuilt.contains(p, q) == expected);
    };
    for (std::size_t i = 0; i < leaves.size(); ++i) {
      const auto& box = forest.node(leaves[i]).element.box;
      for (tessellate::Leaf_position a = 0; a < tessellate::leaf_position_count; ++a)
        for (tessellate::Leaf_position b = 0; b < tessellate::leaf_position_count; ++b)
          if ((keys[i].points >> a & 1u) != 0 && (keys[i].points >> b & 1u) != 0 && a != b)
            ask(*tessellate::position_point(box, a), *tessellate::position_point(box, b));
      const Lattice_point outside{{box.max[0] + 1, box.max[1] + 1, box.max[2] + 1}};  // beyond the box: often no point
      ask(*tessellate::position_point(box, 0), outside);
    }
  });
}

// TESS-17: the leaves a pass decides again, found by looking only near the changed leaves, are those
// of the reference that looks at every leaf's points, over rounds that refine leaves and insert edge
// midpoints, with random leaves recorded as decided (asking or not) between rounds.
RC_GTEST_PROP(Smoothing, TheLeavesToDecideAreTheReferencesOnes, ()) {
  const Pipeline_case c = *pipeline_case(5);
  forest::Forest forest(c.shape.roots);
  apply_steps(forest, c.steps, 3);
  const Lattice_frame frame = spacing_frame(c.spacing);
  tessellate::detail::Changed_leaves changed;
  const int rounds = *rc::gen::inRange(2, 6);
  bool skipped = false;
  for (int round = 0; round < rounds; ++round) {
    if (round > 0) refine_and_insert_midpoints(forest, 1, 2);
    balance::balance_synchronous(forest);
    const auto leaves = forest.leaves();
    const auto keys = tessellate::leaf_keys(forest, frame, leaves, 1);
    const std::vector<char> decide = changed.to_decide(forest, leaves, keys);
    RC_ASSERT(decide == changed.to_decide_reference(forest, leaves, keys));
    const bool some_left = std::find(decide.begin(), decide.end(), 0) != decide.end();
    skipped = skipped || some_left;
    for (std::size_t i = 0; i < leaves.size(); ++i)
      if (decide[i] && *rc::gen::inRange(0, 8) != 0) changed.decided(leaves[i], keys[i], *rc::gen::inRange(0, 8) == 0);
  }
  RC_TAG(skipped ? "some leaves not decided again" : "every leaf decided in every round");
}

// TESS-13: a leaf's extent ratios in 128-bit integers equal the rational computation, on frames with
// random exact spacings and on every leaf of a randomly refined forest, spans across grid lines included.
RC_GTEST_PROP(Smoothing, IntegerExtentRatiosAreTheRationalOnes, ()) {
  const Pipeline_case c = *pipeline_case(8);
  forest::Forest forest(c.shape.roots);
  apply_steps(forest, c.steps, 3);
  const Lattice_frame frame = spacing_frame(c.spacing);
  for (const auto& node : forest.nodes())
    RC_ASSERT(tessellate::extent_ratios(node.element, frame) == tessellate::reference::extent_ratios(node.element, frame));
}

// Where the widths' common denominator passes 2^62 the integers give way to rationals, with the same
// answer: here 1/3^30 and 1/2^20 (their lcm is about 2^67.6), and a brick over the whole grid cell.
TEST(Smoothing, ExtentRatiosWithWideDenominatorsTakeTheRationalPath) {
  const mpz_class three_30 = mpz_class(3) * 3 * 3 * 3 * 3 * 3 * 3 * 3 * 3 * 3 * 3 * 3 * 3 * 3 * 3 * 3 * 3 * 3 * 3 * 3 * 3 *
                             3 * 3 * 3 * 3 * 3 * 3 * 3 * 3 * 3;
  const Rational x(mpz_class(1), three_30), y(mpz_class(1), mpz_class(1) << 20), z(mpz_class(5), three_30);
  const Lattice_frame frame({std::vector<Rational>{0, x}, std::vector<Rational>{0, y}, std::vector<Rational>{0, z}}, 20);
  const Lattice_coordinate unit = Lattice_coordinate{1} << 20;
  const element::Element brick{element::Element_type::brick, 0, element::Lattice_box{{{0, 0, 0}}, {{unit, unit, unit}}}};
  // Half-extents proportional to (3^-30, 2^-20, 5 3^-30): times 2^20 3^30, (2^20, 3^30, 5 2^20).
  const std::array<std::int64_t, 3> expected{1 << 20, 205891132094649, 5 << 20};
  EXPECT_EQ(tessellate::reference::extent_ratios(brick, frame), expected);
  EXPECT_EQ(tessellate::extent_ratios(brick, frame), expected);
}

}  // namespace
}  // namespace metree
