#include "metree/kernel/vector.hpp"

#include <algorithm>

namespace metree {

Rational_point subtract(const Rational_point& a, const Rational_point& b) {
  return {Rational(a[0] - b[0]), Rational(a[1] - b[1]), Rational(a[2] - b[2])};
}

Rational dot(const Rational_point& a, const Rational_point& b) { return Rational(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]); }

Rational_point cross(const Rational_point& a, const Rational_point& b) {
  return {Rational(a[1] * b[2] - a[2] * b[1]), Rational(a[2] * b[0] - a[0] * b[2]), Rational(a[0] * b[1] - a[1] * b[0])};
}

Rational determinant(const Rational_point& a, const Rational_point& b, const Rational_point& c) { return dot(a, cross(b, c)); }

bool is_zero(const Rational_point& v) { return v[0] == 0 && v[1] == 0 && v[2] == 0; }

Rational squared_distance(const Rational_point& a, const Rational_point& b) {
  const Rational_point d = subtract(a, b);
  return dot(d, d);
}

Rational_point centroid(const std::vector<Rational_point>& points) {
  Rational_point c{0, 0, 0};
  for (const auto& p : points)
    for (std::size_t k = 0; k < 3; ++k) c[k] += p[k];
  for (auto& x : c) x /= static_cast<long>(points.size());
  return c;
}

Rational_point primitive_direction(const Rational_point& v) {
  mpz_class l = 1;
  for (const auto& c : v) l = lcm(l, c.get_den());
  std::array<mpz_class, 3> n;
  mpz_class g = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    n[k] = v[k].get_num() * (l / v[k].get_den());
    g = gcd(g, n[k]);
  }
  if (g == 0) return v;
  return {Rational(n[0] / g), Rational(n[1] / g), Rational(n[2] / g)};
}

std::size_t dominant_axis(const Rational_point& v) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < 3; ++k)
    if (abs(v[k]) > abs(v[best])) best = k;
  return best;
}

Rational_point_2 drop_axis(const Rational_point& p, std::size_t axis) {
  const std::size_t a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
  return {p[a], p[b]};
}

Rational orientation_2d(const Rational_point_2& a, const Rational_point_2& b, const Rational_point_2& c) {
  return Rational((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

bool is_on_segment_2d(const Rational_point_2& a, const Rational_point_2& b, const Rational_point_2& p) {
  return orientation_2d(a, b, p) == 0 && std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) &&
         std::min(a[1], b[1]) <= p[1] && p[1] <= std::max(a[1], b[1]);
}

std::optional<Rational_point_2> segment_intersection_2d(const Rational_point_2& a, const Rational_point_2& b,
                                                        const Rational_point_2& c, const Rational_point_2& d) {
  // Disjoint bounding boxes: no common point (cheap comparisons before the orientation products).
  for (std::size_t k = 0; k < 2; ++k)
    if (std::max(a[k], b[k]) < std::min(c[k], d[k]) || std::max(c[k], d[k]) < std::min(a[k], b[k])) return std::nullopt;
  const int o1 = sgn(orientation_2d(a, b, c)), o2 = sgn(orientation_2d(a, b, d));
  const int o3 = sgn(orientation_2d(c, d, a)), o4 = sgn(orientation_2d(c, d, b));
  if (o1 * o2 < 0 && o3 * o4 < 0) {
    // Proper crossing: a + t (b - a) with t = cross(c - a, d - c) / cross(b - a, d - c).
    const Rational num = (c[0] - a[0]) * (d[1] - c[1]) - (c[1] - a[1]) * (d[0] - c[0]);
    const Rational den = (b[0] - a[0]) * (d[1] - c[1]) - (b[1] - a[1]) * (d[0] - c[0]);
    const Rational t = num / den;
    return Rational_point_2{Rational(a[0] + t * (b[0] - a[0])), Rational(a[1] + t * (b[1] - a[1]))};
  }
  if (o1 == 0 && is_on_segment_2d(a, b, c)) return c;
  if (o2 == 0 && is_on_segment_2d(a, b, d)) return d;
  if (o3 == 0 && is_on_segment_2d(c, d, a)) return a;
  if (o4 == 0 && is_on_segment_2d(c, d, b)) return b;
  return std::nullopt;
}

bool segments_cross_2d(const Rational_point_2& a, const Rational_point_2& b, const Rational_point_2& c, const Rational_point_2& d) {
  const int o1 = sgn(orientation_2d(a, b, c)), o2 = sgn(orientation_2d(a, b, d));
  const int o3 = sgn(orientation_2d(c, d, a)), o4 = sgn(orientation_2d(c, d, b));
  return o1 * o2 < 0 && o3 * o4 < 0;
}

int side_of_polygon_2d(const std::vector<Rational_point_2>& polygon, const Rational_point_2& p) {
  bool inside = false;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % polygon.size()];
    if (is_on_segment_2d(a, b, p)) return 0;
    // The edge crosses the horizontal line through p (half-open: its upper end does not count); the
    // crossing lies right of p when p is on the edge's left seen in the upward direction.
    if ((a[1] > p[1]) != (b[1] > p[1]) && (sgn(orientation_2d(a, b, p)) > 0) == (b[1] > a[1])) inside = !inside;
  }
  return inside ? -1 : 1;
}

int side_of_polygon_3d(const std::vector<Rational_point>& polygon, const Rational_point& normal, const Rational_point& p) {
  const std::size_t axis = dominant_axis(normal);
  std::vector<Rational_point_2> projected;
  projected.reserve(polygon.size());
  for (const auto& q : polygon) projected.push_back(drop_axis(q, axis));
  return side_of_polygon_2d(projected, drop_axis(p, axis));
}

Rational_point polygon_normal(const std::vector<Rational_point>& polygon) {
  Rational_point n{0, 0, 0};
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& p = polygon[i];
    const auto& q = polygon[(i + 1) % polygon.size()];
    n[0] += (p[1] - q[1]) * (p[2] + q[2]);
    n[1] += (p[2] - q[2]) * (p[0] + q[0]);
    n[2] += (p[0] - q[0]) * (p[1] + q[1]);
  }
  return n;
}

Rational twice_signed_area(const std::vector<Rational_point_2>& polygon) {
  Rational area = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& p = polygon[i];
    const auto& q = polygon[(i + 1) % polygon.size()];
    area += p[0] * q[1] - p[1] * q[0];
  }
  return area;
}

std::string to_exact_string(const Rational_point& p) {
  return "(" + to_exact_string(p[0]) + ", " + to_exact_string(p[1]) + ", " + to_exact_string(p[2]) + ")";
}

std::string to_exact_string(const Rational_point_2& p) { return "(" + to_exact_string(p[0]) + ", " + to_exact_string(p[1]) + ")"; }

}  // namespace metree
