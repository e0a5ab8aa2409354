// Lattice coordinates (Section 4.1.2): exact midpoints, explicit depth, checked overflow, and the
// exact map to physical coordinates.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <limits>

#include "metree/kernel.hpp"
#include "metree/testing/generators.hpp"

namespace metree {
namespace {

Lattice_point lattice_point(Lattice_coordinate x, Lattice_coordinate y, Lattice_coordinate z) { return {{x, y, z}}; }

TEST(Lattice, MidpointIsTheIntegerAverage) {
  EXPECT_EQ(midpoint(lattice_point(0, 0, 0), lattice_point(0, 0, 1 << 20)), lattice_point(0, 0, 1 << 19));
  EXPECT_EQ(midpoint(lattice_point(-4, 2, 6), lattice_point(4, 10, 6)), lattice_point(0, 6, 6));
}

TEST(Lattice, OddMidpointMeansDepthExhausted) {
  EXPECT_THROW(midpoint(lattice_point(0, 0, 0), lattice_point(1, 0, 0)), Limit_error);
  try {
    midpoint(lattice_point(0, 0, 0), lattice_point(0, 3, 0));
  } catch (const Limit_error& e) {
    EXPECT_NE(std::string(e.what()).find("maximum depth"), std::string::npos);
  }
}

TEST(Lattice, OverflowIsAnErrorNotWrapAround) {
  constexpr auto big = std::numeric_limits<Lattice_coordinate>::max();
  // The midpoint of two representable points is representable, even where their sum is not.
  EXPECT_EQ(midpoint(lattice_point(big - 1, 0, 0), lattice_point(big - 1, 0, 0)), lattice_point(big - 1, 0, 0));
  EXPECT_EQ(midpoint(lattice_point(big, -big, 0), lattice_point(big - 2, -big + 2, 0)), lattice_point(big - 1, -big + 1, 0));
  EXPECT_EQ(midpoint(lattice_point(-big - 1, 0, 0), lattice_point(-big + 1, 0, 0)), lattice_point(-big, 0, 0));
  EXPECT_THROW(checked_mul(big / 2 + 1, 2, "test"), Limit_error);
  EXPECT_THROW(checked_add(big, 1, "test"), Limit_error);
  EXPECT_EQ(checked_add(big - 1, 1, "test"), big);
}

TEST(Lattice, FrameMapsToExactPhysicalCoordinates) {
  // Lines 0, 1/10, 1 along x; depth 2: lattice coordinate 6 is line 1 plus 2/4 of the next cell,
  // 1/10 + (9/10) * (1/2) = 11/20.
  const Lattice_frame frame({{{make_rational(0, 1), make_rational(1, 10), make_rational(1, 1)},
                              {make_rational(-1, 1), make_rational(2, 1)},
                              {make_rational(0, 1), make_rational(1, 3)}}},
                            2);
  EXPECT_EQ(frame.coordinate(0, 1, 2), 6);
  EXPECT_EQ(frame.physical(0, 6), make_rational(11, 20));
  EXPECT_EQ(frame.physical(0, 8), make_rational(1, 1));
  EXPECT_EQ(frame.physical(1, 1), make_rational(-1, 4));  // -1 + 3 * 1/4
  EXPECT_EQ(frame.physical(2, 3), make_rational(1, 4));   // 1/3 * 3/4
  EXPECT_EQ(frame.physical(frame.corner(2, 1, 1)), Point_3(1, 2, make_rational(1, 3)));
  EXPECT_THROW(frame.physical(0, 9), Input_error);
  EXPECT_THROW(frame.physical(0, -1), Input_error);
  EXPECT_THROW(frame.coordinate(0, 2, 1), Input_error);
  EXPECT_THROW(frame.coordinate(0, 0, 4), Input_error);
}

TEST(Lattice, FrameRefusesBadGrids) {
  using Lines = std::array<std::vector<Rational>, 3>;
  const std::vector<Rational> ok{0, 1};
  EXPECT_THROW(Lattice_frame(Lines{{{0}, ok, ok}}, 20), Input_error);
  EXPECT_THROW(Lattice_frame(Lines{{ok, {0, 1, 1}, ok}}, 20), Input_error);
  EXPECT_THROW(Lattice_frame(Lines{{ok, ok, {1, 0}}}, 20), Input_error);
  EXPECT_THROW(Lattice_frame(Lines{{ok, ok, ok}}, max_supported_depth + 1), Limit_error);
  EXPECT_THROW(Lattice_frame(Lines{{ok, ok, ok}}, -1), Limit_error);
}

// KER-LATTICE-1: the midpoint of two points with even coordinate sums is exact and equidistant.
RC_GTEST_PROP(Kernel, MidpointIsExact, ()) {
  const auto c = rc::gen::inRange<Lattice_coordinate>(-(Lattice_coordinate{1} << 60), Lattice_coordinate{1} << 60);
  Lattice_point a, b;
  for (int axis = 0; axis < 3; ++axis) {
    a[axis] = *c;
    b[axis] = 2 * (*c / 2) + (a[axis] & 1);  // same parity as a
  }
  const Lattice_point m = midpoint(a, b);
  for (int axis = 0; axis < 3; ++axis) RC_ASSERT(2 * m[axis] == a[axis] + b[axis]);
}

// KER-LATTICE-2: the physical map is monotone and exact at the grid lines, for random grids.
RC_GTEST_PROP(Kernel, PhysicalMapIsMonotoneAndHitsLines, ()) {
  const int depth = *rc::gen::inRange(0, 21);
  std::array<std::vector<Rational>, 3> lines;
  for (auto& l : lines) {
    Rational x = *testing::rational();
    const int count = *rc::gen::inRange(2, 6);
    for (int i = 0; i < count; ++i) {
      l.push_back(x);
      x += *testing::positive_rational();
    }
  }
  const Lattice_frame frame(lines, depth);
  const int axis = *rc::gen::inRange(0, 3);
  const auto cells = static_cast<std::int64_t>(lines[static_cast<std::size_t>(axis)].size()) - 1;
  const std::int64_t i = *rc::gen::inRange<std::int64_t>(0, cells);
  const std::int64_t r = *rc::gen::inRange<std::int64_t>(0, std::int64_t{1} << depth);
  const Lattice_coordinate c = frame.coordinate(axis, i, r);
  RC_ASSERT(frame.physical(axis, frame.coordinate(axis, i)) == lines[static_cast<std::size_t>(axis)][static_cast<std::size_t>(i)]);
  const Rational x = frame.physical(axis, c);
  RC_ASSERT(lines[static_cast<std::size_t>(axis)][static_cast<std::size_t>(i)] <= x);
  RC_ASSERT(x < lines[static_cast<std::size_t>(axis)][static_cast<std::size_t>(i + 1)]);
  if (r + 1 < (std::int64_t{1} << depth)) RC_ASSERT(x < frame.physical(axis, c + 1));
}

}  // namespace
}  // namespace metree
