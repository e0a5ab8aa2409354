// The paper's sufficient conditions for a well-shaped brick (Section 3.4), against the stage's exact
// decision: Theorem 6 and Corollary 7 hold on closed faces (a face centre only with all four midpoints
// of its face's edges, proofs/well_shaped THM6, COR7) and fail on open ones (ERRATUM-THM6-OPEN3,
// ERRATUM-COR7-OPEN3). Here they are stated again from the paper's text, apart from proofs/.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstdio>
#include <string>

#include "metree/testing/leaf_generators.hpp"

using namespace metree::tessellate;

namespace metree {
namespace {

using testing::uniform_in_range;

constexpr std::uint32_t bit(int i, int j, int k) { return 1u << (i + 3 * j + 9 * k); }

// The axes along which position p sits in the middle (an edge midpoint has one, a face centre two).
std::vector<std::size_t> middle_axes(Leaf_position p) {
  std::vector<std::size_t> axes;
  const auto o = leaf_position_offsets(p);
  for (std::size_t a = 0; a < 3; ++a)
    if (o[a] == 1) axes.push_back(a);
  return axes;
}

// Squared full edge lengths of the key's brick: (2 h)^2.
std::array<std::int64_t, 3> squared_lengths(const Leaf_key& key) {
  std::array<std::int64_t, 3> l{};
  for (std::size_t a = 0; a < 3; ++a) l[a] = 4 * key.half_extents[a] * key.half_extents[a];
  return l;
}

// For each point of the key that is not a corner, the axes along which it sits in the middle.
std::vector<std::vector<std::size_t>> present_middle_axes(const Leaf_key& key) {
  std::vector<std::vector<std::size_t>> out;
  for (Leaf_position p = 0; p < leaf_position_count; ++p)
    if ((key.points >> p & 1u) != 0 && !middle_axes(p).empty()) out.push_back(middle_axes(p));
  return out;
}

// Theorem 6: "no face f_ab of size a x b carries a mid-face point if 2c <= sqrt(a^2 + b^2), and no edge
// e_a carries a mid-edge point if 2b <= a or 2c <= a".
bool meets_theorem_6(const Leaf_key& key) {
  const auto l = squared_lengths(key);
  for (const auto& axes : present_middle_axes(key)) {
    if (axes.size() == 1) {
      for (std::size_t w = 0; w < 3; ++w)
        if (w != axes[0] && 4 * l[w] <= l[axes[0]]) return false;
    } else if (4 * l[3 - axes[0] - axes[1]] <= l[axes[0]] + l[axes[1]]) {
      return false;
    }
  }
  return true;
}

// Corollary 7: "no edge e_a is split unless a < sqrt(2) b and a < sqrt(2) c".
bool meets_corollary_7(const Leaf_key& key) {
  const auto l = squared_lengths(key);
  for (const auto& axes : present_middle_axes(key))
    for (std::size_t w = 0; w < 3 && axes.size() == 1; ++w)
      if (w != axes[0] && l[axes[0]] >= 2 * l[w]) return false;
  return true;
}

// The four edge midpoints of the face whose centre is the position p.
std::vector<Leaf_position> face_edge_midpoints(Leaf_position p) {
  std::vector<Leaf_position> out;
  for (const auto a : middle_axes(p))
    for (const int end : {0, 2}) {
      auto o = leaf_position_offsets(p);
      o[a] = end;
      out.push_back(static_cast<Leaf_position>(o[0] + 3 * o[1] + 9 * o[2]));
    }
  return out;
}

// A random 1-irregular brick with closed faces: each face split whole (its centre and its four edge
// midpoints) with probability 1/4, any further edge midpoints, and a face centre only where all four
// edge midpoints of its face exist; half-extents 1..12 (so that the bounds are met with equality now
// and then: 2b = a at h = (2, 1, .)).
rc::Gen<Leaf_key> closed_face_brick() {
  return rc::gen::exec([] {
    Leaf_key key;
    for (auto& h : key.half_extents) h = *rc::gen::inRange<std::int64_t>(1, 13);
    const auto edges = *rc::gen::inRange<std::uint32_t>(0, 1u << 27);
    for (Leaf_position p = 0; p < leaf_position_count; ++p) {
      const auto axes = middle_axes(p);
      if (axes.empty() || (axes.size() == 1 && (edges >> p & 1u) != 0)) key.points |= 1u << p;
    }
    for (Leaf_position p = 0; p < leaf_position_count; ++p) {
      if (middle_axes(p).size() != 2 || *rc::gen::inRange(0, 4) != 0) continue;
      key.points |= 1u << p;
      for (const auto m : face_edge_midpoints(p)) key.points |= 1u << m;
    }
    return key;
  });
}

// TESS-10: a closed-face brick that meets Theorem 6 (or Corollary 7) is decided well-shaped: Theorem 4's
// face test and Definition 6 (no Voronoi vertex outside) both pass.
// 16 bricks per case: a run (300 cases) then decides about 4,800, and a wrong bound is met in every run
// (with the face hypothesis dropped it failed after 60, 51 and 77 cases in three runs).
RC_GTEST_PROP(SufficientConditions, Theorem6AndCorollary7HoldOnClosedFaces, ()) {
  const auto keys = *rc::gen::container<std::vector<Leaf_key>>(16, closed_face_brick());
  std::size_t met = 0;
  for (const Leaf_key& key : keys) {
    const bool theorem_6 = meets_theorem_6(key), corollary_7 = meets_corollary_7(key);
    if (!theorem_6 && !corollary_7) continue;
    ++met;
    const Leaf_tessellation t = tessellate_leaf(key);
    if (!t.violations.empty() || !t.well_shaped()) {
      char pattern[16];
      std::snprintf(pattern, sizeof pattern, "0x%07x", key.points);
      RC_FAIL(std::string("pattern ") + pattern + " at half-extents " + std::to_string(key.half_extents[0]) + ", " +
              std::to_string(key.half_extents[1]) + ", " + std::to_string(key.half_extents[2]) + " meets " +
              (theorem_6 ? "Theorem 6" : "Corollary 7") + " but fails " +
              (t.violations.empty() ? "Definition 6" : "Theorem 4's face test"));
    }
  }
  RC_CLASSIFY(met == 0, "no brick of the case meets either");
}

// The errata, kept as tests: on an open face - the bottom face's centre without the midpoint of its
// edge x = 0 - both statements' hypotheses hold and the brick is not well-shaped. The side face x = 0
// is one cell with the sphere of centre (0, b/2, c/2) and r^2 = (b^2 + c^2)/4, which holds the bottom
// centre (squared distance a^2/4 + c^2/4) because a < b. Lengths (181/256, 1, 1) for Theorem 6 and
// (221/256, 1, 1) for Corollary 7: the counterexamples of proofs/well_shaped.md.
TEST(SufficientConditions, BothFailOnAnOpenFace) {
  const std::uint32_t corners = bit(0, 0, 0) | bit(2, 0, 0) | bit(0, 2, 0) | bit(2, 2, 0) | bit(0, 0, 2) | bit(2, 0, 2) |
                                bit(0, 2, 2) | bit(2, 2, 2);
  const std::uint32_t pattern = corners | bit(1, 0, 0) | bit(1, 1, 0) | bit(2, 1, 0) | bit(1, 2, 0);  // 0x51401f7
  ASSERT_EQ(pattern, 0x51401f7u);
  const Leaf_key theorem_6{{181, 256, 256}, pattern}, corollary_7{{221, 256, 256}, pattern};
  ASSERT_TRUE(meets_theorem_6(theorem_6));
  ASSERT_TRUE(meets_corollary_7(corollary_7));
  for (const Leaf_key& key : {theorem_6, corollary_7}) {
    const Leaf_tessellation t = tessellate_leaf(key);
    EXPECT_FALSE(t.violations.empty());
    EXPECT_FALSE(t.well_shaped());
  }
  // Closing the face (the missing midpoint of the edge x = 0 inserted) mends it, as THM6 and COR7 say.
  for (Leaf_key key : {theorem_6, corollary_7}) {
    key.points |= bit(0, 1, 0);
    EXPECT_TRUE(tessellate_leaf(key).well_shaped());
  }
}

}  // namespace
}  // namespace metree
