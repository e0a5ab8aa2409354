#pragma once
// Exact vector algebra on rational points, in space and in the plane: the few formulas that every stage
// needs (differences, dot and cross products, the 2-D orientation, a point against a polygon), written
// once. Nothing here rounds; the results are exact rationals and exact signs.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "metree/kernel/number.hpp"

namespace metree {

/// a - b.
Rational_point subtract(const Rational_point& a, const Rational_point& b);
Rational dot(const Rational_point& a, const Rational_point& b);
Rational_point cross(const Rational_point& a, const Rational_point& b);
/// The determinant of the rows a, b, c: a . (b x c), six times the signed volume of the tetrahedron
/// (0, a, b, c).
Rational determinant(const Rational_point& a, const Rational_point& b, const Rational_point& c);
bool is_zero(const Rational_point& v);
/// |a - b|^2.
Rational squared_distance(const Rational_point& a, const Rational_point& b);
/// The average of the points. \pre points is not empty
Rational_point centroid(const std::vector<Rational_point>& points);
/// The direction of v as the primitive integer vector (coprime integer components, the same signs), for
/// messages: (2/3, 0, -4/3) is (1, 0, -2). The zero vector stays zero.
Rational_point primitive_direction(const Rational_point& v);

/// The axis along which v has its largest absolute component (the first of equals): dropping it
/// projects a plane with normal v one-to-one onto a coordinate plane.
std::size_t dominant_axis(const Rational_point& v);
/// p without its coordinate `axis`: the two others in increasing axis order ((x, z) without y).
Rational_point_2 drop_axis(const Rational_point& p, std::size_t axis);

/// Twice the signed area of the triangle abc: positive when a, b, c run counter-clockwise, zero when
/// they are collinear.
Rational orientation_2d(const Rational_point_2& a, const Rational_point_2& b, const Rational_point_2& c);
/// Whether p lies on the closed segment ab (a == b allowed: then p must be a).
bool is_on_segment_2d(const Rational_point_2& a, const Rational_point_2& b, const Rational_point_2& p);
/// A common point of the closed segments ab and cd: their crossing when they cross properly, else an
/// end of one that lies on the other; nothing when they do not meet.
std::optional<Rational_point_2> segment_intersection_2d(const Rational_point_2& a, const Rational_point_2& b,
                                                        const Rational_point_2& c, const Rational_point_2& d);
/// Whether the segments ab and cd cross at one point interior to both (a proper crossing).
bool segments_cross_2d(const Rational_point_2& a, const Rational_point_2& b, const Rational_point_2& c, const Rational_point_2& d);

/// -1 when p lies strictly inside the closed polygon, 0 on its boundary, +1 outside. Any orientation;
/// a polygon that is not simple counts by the even-odd rule (crossing number, half-open edges).
int side_of_polygon_2d(const std::vector<Rational_point_2>& polygon, const Rational_point_2& p);
/// The same for a point p in the plane of a planar polygon of space with non-zero normal `normal`:
/// decided in the projection that drops the normal's dominant axis (which keeps the polygon's shape).
int side_of_polygon_3d(const std::vector<Rational_point>& polygon, const Rational_point& normal, const Rational_point& p);

/// Newell's normal of a polygon in space: for a planar polygon twice its vector area, pointing to the
/// side from which the cycle runs counter-clockwise; zero for a degenerate one.
Rational_point polygon_normal(const std::vector<Rational_point>& polygon);
/// Twice the signed area of a polygon in the plane (shoelace formula): positive when counter-clockwise.
Rational twice_signed_area(const std::vector<Rational_point_2>& polygon);

/// "(x, y, z)" and "(x, y)" with exact coordinates (to_exact_string of each), for messages.
std::string to_exact_string(const Rational_point& p);
std::string to_exact_string(const Rational_point_2& p);

/// The same point as CGAL's (metree::Kernel) and back.
inline Point_3 to_point_3(const Rational_point& p) { return Point_3(p[0], p[1], p[2]); }
inline Rational_point to_rational_point(const Point_3& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace metree
