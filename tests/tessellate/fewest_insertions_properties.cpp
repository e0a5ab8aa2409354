// Rule 3 of Algorithm 3 (fewest_settling_insertions) against a brute force written from its definition:
// every set of two, then three, missing edge midpoints and face centres tried, with no pruning and no
// order. The library's search skips the sets that leave a plane failing Theorem 4 without a new point
// and stops at the first cost that settles the leaf; neither may change what it returns.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>

#include "metree/tessellate.hpp"

namespace metree {
namespace {

using element::Element;
using element::Element_type;
using element::Lattice_box;
using tessellate::Leaf_key;
using tessellate::Leaf_position;
using tessellate::leaf_position_count;
using tessellate::leaf_position_offsets;
using tessellate::Tessellation_cache;

std::int64_t squared_length(const Leaf_key& key, Leaf_position p) {
  const auto o = leaf_position_offsets(p);
  std::int64_t sum = 0;
  for (std::size_t a = 0; a < 3; ++a)
    if (o[a] == 1) sum += 4 * key.half_extents[a] * key.half_extents[a];
  return sum;
}

std::vector<Leaf_position> brute_force(std::uint32_t candidates, const Leaf_key& key, Tessellation_cache& cache) {
  std::vector<Leaf_position> c;
  for (Leaf_position p = 0; p < leaf_position_count; ++p)
    if ((candidates >> p & 1u) != 0) c.push_back(p);
  for (std::size_t size = 2; size <= tessellate::max_points_inserted_together; ++size) {
    std::vector<std::pair<std::int64_t, std::uint32_t>> settling;
    for (std::uint32_t subset = 0; subset < (1u << c.size()); ++subset) {
      if (static_cast<std::size_t>(std::popcount(subset)) != size) continue;
      std::uint32_t mask = 0;
      std::int64_t cost = 0;
      for (std::size_t i = 0; i < c.size(); ++i)
        if ((subset >> i & 1u) != 0) mask |= 1u << c[i], cost += squared_length(key, c[i]);
      if (cache.get(Leaf_key{key.half_extents, key.points | mask}).splittable()) settling.emplace_back(cost, mask);
    }
    if (settling.empty()) continue;
    const auto least = std::min_element(settling.begin(), settling.end())->first;
    std::uint32_t chosen = 0;
    for (const auto& [cost, mask] : settling)
      if (cost == least) chosen |= mask;
    if (!cache.get(Leaf_key{key.half_extents, key.points | chosen}).splittable()) return {};
    std::vector<Leaf_position> out;
    for (const auto p : c)
      if ((chosen >> p & 1u) != 0) out.push_back(p);
    return out;
  }
  return {};
}

// TESS-14: on bricks of random proportions with their corners and a random subset of their edge
// midpoints and face centres, the search returns what the brute force does.
RC_GTEST_PROP(FewestInsertions, TheSearchReturnsWhatTheBruteForceDoes, ()) {
  const auto h = *rc::gen::container<std::array<std::int64_t, 3>>(rc::gen::inRange<std::int64_t>(1, 9));
  const Element brick{Element_type::brick, 0, Lattice_box{{{0, 0, 0}}, {{4 * h[0], 4 * h[1], 4 * h[2]}}}};
  const std::uint32_t optional = tessellate::edge_midpoint_positions(brick.type, 0) |
                                 tessellate::face_centre_positions(brick.type, 0);
  std::uint32_t points = 0;
  for (Leaf_position p = 0; p < leaf_position_count; ++p) {
    const auto o = leaf_position_offsets(p);
    if (o[0] != 1 && o[1] != 1 && o[2] != 1) points |= 1u << p;
  }
  points |= *rc::gen::inRange<std::uint32_t>(0, 1u << 27) & optional;
  const Leaf_key key{h, points};
  Tessellation_cache cache;
  RC_PRE(!cache.get(key).splittable());
  RC_TAG(cache.get(key).violations.empty() ? "no Theorem 4 failure" : "Theorem 4 fails");
  const auto fast = tessellate::fewest_settling_insertions(brick, key, cache);
  RC_TAG(fast.empty() ? "no set" : "a set");
  RC_ASSERT(fast == brute_force(optional & ~points, key, cache));
}

}  // namespace
}  // namespace metree
