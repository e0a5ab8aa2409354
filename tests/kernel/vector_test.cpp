// The exact vector algebra of kernel/vector.hpp: values worked out by hand, every degenerate case of the
// 2-D predicates, and properties that relate them (KER-VEC-1 to KER-VEC-3).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "metree/kernel.hpp"
#include "metree/testing/generators.hpp"
#include "metree/testing/meshes.hpp"

namespace metree {
namespace {

using testing::point;
Rational_point_2 p2(long x, long y) { return {Rational(x), Rational(y)}; }

TEST(Vector, ProductsAndDeterminant) {
  EXPECT_EQ(subtract(point(3, 5, 7), point(1, 1, 1)), point(2, 4, 6));
  EXPECT_EQ(dot(point(1, 2, 3), point(4, -5, 6)), 12);
  EXPECT_EQ(cross(point(1, 0, 0), point(0, 1, 0)), point(0, 0, 1));
  EXPECT_EQ(cross(point(1, 2, 3), point(4, 5, 6)), point(-3, 6, -3));
  EXPECT_EQ(determinant(point(1, 0, 0), point(0, 1, 0), point(0, 0, 1)), 1);
  EXPECT_EQ(determinant(point(0, 1, 0), point(1, 0, 0), point(0, 0, 1)), -1);
  EXPECT_EQ(squared_distance(point(1, 2, 3), point(4, 6, 3)), 25);
  EXPECT_TRUE(is_zero(point(0, 0, 0)));
  EXPECT_FALSE(is_zero(point(0, 0, -1)));
  EXPECT_EQ(centroid({point(0, 0, 0), point(1, 0, 0), point(0, 2, 0)}), (Rational_point{make_rational(1, 3), make_rational(2, 3), 0}));
}

TEST(Vector, PrimitiveDirectionAndAxes) {
  EXPECT_EQ(primitive_direction({make_rational(2, 3), 0, make_rational(-4, 3)}), point(1, 0, -2));
  EXPECT_EQ(primitive_direction(point(0, 0, 0)), point(0, 0, 0));
  EXPECT_EQ(primitive_direction(point(6, -9, 3)), point(2, -3, 1));
  EXPECT_EQ(dominant_axis(point(1, -3, 2)), 1u);
  EXPECT_EQ(dominant_axis(point(2, -2, 2)), 0u);  // the first of equals
  EXPECT_EQ(drop_axis(point(1, 2, 3), 0), p2(2, 3));
  EXPECT_EQ(drop_axis(point(1, 2, 3), 1), p2(1, 3));
  EXPECT_EQ(drop_axis(point(1, 2, 3), 2), p2(1, 2));
}

TEST(Vector, OrientationAndSegments) {
  EXPECT_EQ(orientation_2d(p2(0, 0), p2(1, 0), p2(0, 1)), 1);
  EXPECT_EQ(orientation_2d(p2(0, 0), p2(0, 1), p2(1, 0)), -1);
  EXPECT_EQ(orientation_2d(p2(0, 0), p2(1, 1), p2(3, 3)), 0);
  EXPECT_TRUE(is_on_segment_2d(p2(0, 0), p2(2, 2), p2(1, 1)));
  EXPECT_TRUE(is_on_segment_2d(p2(0, 0), p2(2, 2), p2(2, 2)));
  EXPECT_FALSE(is_on_segment_2d(p2(0, 0), p2(2, 2), p2(3, 3)));
  EXPECT_TRUE(is_on_segment_2d(p2(1, 1), p2(1, 1), p2(1, 1)));
}

TEST(Vector, SegmentIntersectionInEveryCase) {
  // A proper crossing, at its exact point.
  EXPECT_EQ(segment_intersection_2d(p2(0, 0), p2(2, 2), p2(0, 2), p2(2, 0)), p2(1, 1));
  EXPECT_EQ(segment_intersection_2d(p2(0, 0), p2(3, 0), p2(1, -1), p2(1, 2)), p2(1, 0));
  EXPECT_TRUE(segments_cross_2d(p2(0, 0), p2(2, 2), p2(0, 2), p2(2, 0)));
  // Each end of either segment on the other: a touch, not a crossing.
  EXPECT_EQ(segment_intersection_2d(p2(0, 0), p2(2, 0), p2(1, 0), p2(1, 5)), p2(1, 0));  // c on ab
  EXPECT_EQ(segment_intersection_2d(p2(0, 0), p2(2, 0), p2(1, 5), p2(1, 0)), p2(1, 0));  // d on ab
  EXPECT_EQ(segment_intersection_2d(p2(1, 0), p2(1, 5), p2(0, 0), p2(2, 0)), p2(1, 0));  // a on cd
  EXPECT_EQ(segment_intersection_2d(p2(1, 5), p2(1, 0), p2(0, 0), p2(2, 0)), p2(1, 0));  // b on cd
  EXPECT_FALSE(segments_cross_2d(p2(0, 0), p2(2, 0), p2(1, 0), p2(1, 5)));
  // Disjoint: apart, parallel, collinear with a gap.
  EXPECT_FALSE(segment_intersection_2d(p2(0, 0), p2(1, 0), p2(2, 1), p2(3, 5)));
  EXPECT_FALSE(segment_intersection_2d(p2(0, 0), p2(1, 0), p2(0, 1), p2(1, 1)));
  EXPECT_FALSE(segment_intersection_2d(p2(0, 0), p2(1, 0), p2(2, 0), p2(3, 0)));
  // Collinear and overlapping: a common point.
  EXPECT_TRUE(segment_intersection_2d(p2(0, 0), p2(2, 0), p2(1, 0), p2(3, 0)));
}

TEST(Vector, PointAgainstPolygon) {
  const std::vector<Rational_point_2> square{p2(0, 0), p2(2, 0), p2(2, 2), p2(0, 2)};
  std::vector<Rational_point_2> clockwise(square.rbegin(), square.rend());
  for (const auto& polygon : {square, clockwise}) {
    EXPECT_EQ(side_of_polygon_2d(polygon, p2(1, 1)), -1);
    EXPECT_EQ(side_of_polygon_2d(polygon, p2(2, 1)), 0);  // on an edge
    EXPECT_EQ(side_of_polygon_2d(polygon, p2(2, 2)), 0);  // a vertex
    EXPECT_EQ(side_of_polygon_2d(polygon, p2(3, 1)), 1);
    EXPECT_EQ(side_of_polygon_2d(polygon, p2(-1, 2)), 1);  // level with the top edge, left of it
  }
  // A bow tie is inside by the even-odd rule in each of its triangles.
  const std::vector<Rational_point_2> bow_tie{p2(0, 0), p2(4, 4), p2(4, 0), p2(0, 4)};
  EXPECT_EQ(side_of_polygon_2d(bow_tie, p2(1, 2)), -1);
  EXPECT_EQ(side_of_polygon_2d(bow_tie, p2(2, 1)), 1);
  // In space, through each dominant axis.
  EXPECT_EQ(side_of_polygon_3d({point(0, 0, 5), point(2, 0, 5), point(2, 2, 5), point(0, 2, 5)}, point(0, 0, 1), point(1, 1, 5)), -1);
  EXPECT_EQ(side_of_polygon_3d({point(0, 7, 0), point(2, 7, 0), point(2, 7, 2), point(0, 7, 2)}, point(0, -4, 0), point(3, 7, 1)), 1);
  EXPECT_EQ(side_of_polygon_3d({point(1, 0, 0), point(1, 2, 0), point(1, 2, 2), point(1, 0, 2)}, point(3, 0, 0), point(1, 2, 1)), 0);
}

TEST(Vector, PolygonAreasAndText) {
  EXPECT_EQ(twice_signed_area({p2(0, 0), p2(2, 0), p2(2, 3)}), 6);
  EXPECT_EQ(twice_signed_area({p2(0, 0), p2(2, 3), p2(2, 0)}), -6);
  EXPECT_EQ(polygon_normal({point(0, 0, 0), point(2, 0, 0), point(2, 3, 0)}), point(0, 0, 6));
  EXPECT_EQ(polygon_normal({point(0, 0, 0), point(1, 1, 1), point(2, 2, 2)}), point(0, 0, 0));
  EXPECT_EQ(to_exact_string(Rational_point{make_rational(1, 3), -2, 0}), "(1/3, -2, 0)");
  EXPECT_EQ(to_exact_string(Rational_point_2{make_rational(-5, 2), 7}), "(-5/2, 7)");
  EXPECT_EQ(to_rational_point(to_point_3(point(1, -2, 3))), point(1, -2, 3));
}

rc::Gen<Rational_point_2> small_point() {
  return rc::gen::apply([](long x, long y) { return p2(x, y); }, rc::gen::inRange(-4L, 5L), rc::gen::inRange(-4L, 5L));
}

// KER-VEC-1: the common point of two segments lies on both, and the answer does not depend on the order
// of the segments or of their ends.
RC_GTEST_PROP(Vector, SegmentIntersectionLiesOnBothAndIsSymmetric, ()) {
  const auto a = *small_point(), b = *small_point(), c = *small_point(), d = *small_point();
  const auto found = segment_intersection_2d(a, b, c, d);
  if (found) {
    RC_ASSERT(is_on_segment_2d(a, b, *found));
    RC_ASSERT(is_on_segment_2d(c, d, *found));
  }
  RC_ASSERT(segment_intersection_2d(c, d, a, b).has_value() == found.has_value());
  RC_ASSERT(segment_intersection_2d(b, a, d, c).has_value() == found.has_value());
  RC_ASSERT(segments_cross_2d(a, b, c, d) == segments_cross_2d(d, c, b, a));
  if (segments_cross_2d(a, b, c, d)) RC_ASSERT(found.has_value());
}

// KER-VEC-2: a point is on a polygon's boundary exactly when it is on one of its edges, and the side
// does not depend on the polygon's orientation or its first vertex.
RC_GTEST_PROP(Vector, SideOfPolygonAgreesWithItsEdges, ()) {
  std::vector<Rational_point_2> polygon = *rc::gen::container<std::vector<Rational_point_2>>(3, small_point());
  const auto p = *small_point();
  bool on_edge = false;
  for (std::size_t i = 0; i < polygon.size(); ++i) on_edge = on_edge || is_on_segment_2d(polygon[i], polygon[(i + 1) % polygon.size()], p);
  const int side = side_of_polygon_2d(polygon, p);
  RC_ASSERT((side == 0) == on_edge);
  std::vector<Rational_point_2> reversed(polygon.rbegin(), polygon.rend());
  RC_ASSERT(side_of_polygon_2d(reversed, p) == side);
  std::rotate(polygon.begin(), polygon.begin() + 1, polygon.end());
  RC_ASSERT(side_of_polygon_2d(polygon, p) == side);
  // A triangle of non-zero area holds p strictly inside exactly when p is strictly left of every edge
  // of its counter-clockwise cycle.
  if (sgn(twice_signed_area(polygon)) < 0) std::reverse(polygon.begin(), polygon.end());
  if (twice_signed_area(polygon) != 0) {
    bool left_of_all = true;
    for (std::size_t i = 0; i < 3; ++i) left_of_all = left_of_all && sgn(orientation_2d(polygon[i], polygon[(i + 1) % 3], p)) > 0;
    RC_ASSERT((side == -1) == left_of_all);
  }
}

// KER-VEC-3: the triple product is antisymmetric and agrees with dot and cross.
RC_GTEST_PROP(Vector, DeterminantIsTheTripleProduct, ()) {
  const auto r = [] { return Rational_point{*testing::rational(), *testing::rational(), *testing::rational()}; };
  const Rational_point a = r(), b = r(), c = r();
  RC_ASSERT(determinant(a, b, c) == dot(a, cross(b, c)));
  RC_ASSERT(determinant(a, b, c) == -determinant(b, a, c));
  RC_ASSERT(dot(cross(a, b), a) == 0);
}

}  // namespace
}  // namespace metree
