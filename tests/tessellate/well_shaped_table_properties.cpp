// The tessellation stage against the table behind Algorithm 3 (issue 8): proofs/brick_table and
// proofs/eccentricity derive, for every closed-face pattern class of the brick, prism and pyramid, the exact
// set of squared edge lengths for which the leaf passes Theorem 4's face test, prove each entry with Z3
// and check that the files of proofs/well_shaped_table.hpp hold exactly those entries. Here tessellate_leaf
// decides the same leaves with its own exact Delaunay subdivision (CGAL) and must agree, entry by entry.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstdio>
#include <numeric>
#include <string>

#include "../../proofs/well_shaped_table.hpp"
#include "metree/testing/leaf_generators.hpp"

using namespace metree::element;
using namespace metree::tessellate;

namespace metree {
namespace {

namespace table = well_shaped_table;
using testing::uniform_in_range;

std::vector<table::Entry> all_entries() {
  std::vector<table::Entry> out = table::brick_entries;
  out.insert(out.end(), table::element_entries.begin(), table::element_entries.end());
  return out;
}

// The representative's leaf in the orientation s: position offsets o'_i = o_{p(i)}, mirrored (2 - o)
// where axis i flips, and the half-extents permuted alike, h'_i = h_{p(i)} (Cube_symmetry's convention).
Leaf_key oriented_key(const table::Entry& e, Cube_symmetry s, const std::array<std::int64_t, 3>& h) {
  return image_key(Leaf_key{h, e.pattern}, s);
}

std::string hex(std::uint32_t mask) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%07x", mask);
  return text;
}

// The table's verdict for the representative at half-extents h (its squared lengths are 4 h_i^2; the
// conditions are homogeneous, so h_i^2 will do).
bool table_says(const table::Entry& e, const std::array<std::int64_t, 3>& h) {
  return table::holds(e, std::array<long, 3>{h[0] * h[0], h[1] * h[1], h[2] * h[2]});
}

// A random closed-face leaf: a class of the table, one of the 48 orientations (every closed-face pattern
// of every orientation is such an image), small half-extents so that the table's boundaries (a = b,
// a = 2 b, a^2 + b^2 = c^2, ...) are hit exactly and often.
struct Table_leaf {
  std::size_t entry = 0;
  Cube_symmetry symmetry;
  std::array<std::int64_t, 3> half_extents{};
};

rc::Gen<Table_leaf> table_leaf(std::size_t entry_count) {
  return rc::gen::exec([entry_count] {
    Table_leaf leaf{*uniform_in_range<std::size_t>(0, entry_count), *testing::cube_symmetry(), {}};
    for (auto& x : leaf.half_extents) x = *rc::gen::inRange<std::int64_t>(1, 9);
    return leaf;
  });
}

// 32 leaves per case, so that a run (300 cases, tests/CMakeLists.txt) draws about 9 600 classes: each of
// the 592 about 16 times, so a wrong entry is met in practically every run. Each leaf: the table's verdict against the stage's Theorem 4 face test on its own
// subdivision (violations) and its Definition 6 decision (no circumcentre outside).
RC_GTEST_PROP(WellShapedTable, TessellationAgreesWithTheTable, ()) {
  static const std::vector<table::Entry> entries = all_entries();
  const auto leaves = *rc::gen::container<std::vector<Table_leaf>>(32, table_leaf(entries.size()));
  for (const Table_leaf& leaf : leaves) {
    const table::Entry& e = entries[leaf.entry];
    const bool expected = table_says(e, leaf.half_extents);
    const Leaf_tessellation t = tessellate_leaf(oriented_key(e, leaf.symmetry, leaf.half_extents));
    if (t.violations.empty() != expected || t.well_shaped() != expected)
      RC_FAIL(std::string(e.element) + " entry " + std::to_string(leaf.entry) + " (pattern " + hex(e.pattern) +
              ") in orientation " + leaf.symmetry.to_string() + " at half-extents " + std::to_string(leaf.half_extents[0]) +
              ", " + std::to_string(leaf.half_extents[1]) + ", " + std::to_string(leaf.half_extents[2]) + ": table " +
              std::to_string(expected) + ", face test " + std::to_string(t.violations.empty()) + ", Definition 6 " +
              std::to_string(t.well_shaped()));
  }
}

// Every entry at every half-extent triple in {1, 2, 3, 4}^3 in its own frame: the random property above
// reaches a given class only now and then, this reaches all of them (a wrong entry is found whatever it is).
TEST(WellShapedTable, EveryClassAgreesAtSmallLengths) {
  const std::vector<table::Entry> entries = all_entries();
  ASSERT_EQ(entries.size(), 227u + 209u + 156u);
  for (const table::Entry& e : entries)
    for (std::int64_t a = 1; a <= 4; ++a)
      for (std::int64_t b = 1; b <= 4; ++b)
        for (std::int64_t c = 1; c <= 4; ++c) {
          if (std::gcd(std::gcd(a, b), c) != 1) continue;
          const Leaf_tessellation t = tessellate_leaf(oriented_key(e, Cube_symmetry{}, {a, b, c}));
          ASSERT_EQ(t.well_shaped(), table_says(e, {a, b, c}))
              << e.element << " " << hex(e.pattern) << " at half-extents " << a << ", " << b << ", " << c;
        }
}

}  // namespace
}  // namespace metree
