#include "metree/kernel/polytope.hpp"

#include <algorithm>
#include <optional>
#include <set>

namespace metree {
namespace {

// The point where three planes meet, by Cramer's rule; none when their normals are dependent.
std::optional<Rational_point> meet(const Half_space& p, const Half_space& q, const Half_space& r) {
  const Rational d = determinant(p.normal, q.normal, r.normal);
  if (d == 0) return std::nullopt;
  // Cramer: the k-th unknown is the determinant with column k replaced by the offsets, over d.
  Rational_point x;
  const std::array<Rational, 3> rhs{p.offset, q.offset, r.offset};
  for (std::size_t k = 0; k < 3; ++k) {
    std::array<std::array<Rational, 3>, 3> columns{{{p.normal[0], q.normal[0], r.normal[0]},
                                                    {p.normal[1], q.normal[1], r.normal[1]},
                                                    {p.normal[2], q.normal[2], r.normal[2]}}};
    columns[k] = rhs;
    x[k] = determinant(columns[0], columns[1], columns[2]) / d;
  }
  return x;
}

// Vertices of a convex polygon in a plane, in angular order around their centroid.
std::vector<Rational_point> angular_order(std::vector<Rational_point> polygon, const std::array<Rational, 3>& normal) {
  // Project by dropping the coordinate where the normal is largest in magnitude (non-zero).
  std::size_t drop = 0;
  for (std::size_t k = 1; k < 3; ++k)
    if (abs(normal[k]) > abs(normal[drop])) drop = k;
  const std::size_t a = (drop + 1) % 3, b = (drop + 2) % 3;
  Rational ca = 0, cb = 0;
  for (const auto& p : polygon) {
    ca += p[a];
    cb += p[b];
  }
  ca /= static_cast<long>(polygon.size());
  cb /= static_cast<long>(polygon.size());
  auto upper = [&](const Rational_point& p) {
    const Rational y = p[b] - cb;
    return y > 0 || (y == 0 && p[a] - ca > 0);
  };
  std::sort(polygon.begin(), polygon.end(), [&](const Rational_point& p, const Rational_point& q) {
    const bool up = upper(p), uq = upper(q);
    if (up != uq) return up;
    const Rational cr = (p[a] - ca) * (q[b] - cb) - (p[b] - cb) * (q[a] - ca);
    return cr > 0;
  });
  return polygon;
}

}  // namespace

Convex_polytope Convex_polytope::box(const Rational_point& lo, const Rational_point& hi) {
  std::vector<Half_space> h;
  for (std::size_t k = 0; k < 3; ++k) {
    std::array<Rational, 3> n{0, 0, 0};
    n[k] = 1;
    h.push_back({n, hi[k]});
    n[k] = -1;
    h.push_back({n, Rational(-lo[k])});
  }
  return Convex_polytope(std::move(h));
}

Convex_polytope Convex_polytope::intersection(const Convex_polytope& other) const {
  std::vector<Half_space> h = half_spaces_;
  h.insert(h.end(), other.half_spaces_.begin(), other.half_spaces_.end());
  return Convex_polytope(std::move(h));
}

std::vector<Rational_point> Convex_polytope::vertices() const {
  std::vector<Rational_point> found;
  const std::size_t n = half_spaces_.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        auto x = meet(half_spaces_[i], half_spaces_[j], half_spaces_[k]);
        if (x && side_of(*x) <= 0) found.push_back(*x);
      }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  return found;
}

int Convex_polytope::side_of(const Rational_point& p) const {
  int side = -1;
  for (const auto& h : half_spaces_) {
    const int s = sgn(Rational(dot(h.normal, p) - h.offset));
    if (s > 0) return 1;
    if (s == 0) side = 0;
  }
  return side;
}

Rational Convex_polytope::volume() const {
  const auto v = vertices();
  if (affine_dimension(v) < 3) return 0;
  Rational_point centre{0, 0, 0};
  for (const auto& p : v)
    for (std::size_t k = 0; k < 3; ++k) centre[k] += p[k];
  for (auto& c : centre) c /= static_cast<long>(v.size());

  // Sum the tetrahedra from the (interior) centroid over a fan of every facet.
  std::set<std::vector<std::size_t>> facets_seen;
  Rational six_volume = 0;
  for (const auto& h : half_spaces_) {
    std::vector<std::size_t> on;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (dot(h.normal, v[i]) == h.offset) on.push_back(i);
    if (on.size() < 3 || !facets_seen.insert(on).second) continue;
    std::vector<Rational_point> polygon;
    for (auto i : on) polygon.push_back(v[i]);
    if (affine_dimension(polygon) < 2) continue;
    polygon = angular_order(std::move(polygon), h.normal);
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
      six_volume += abs(determinant(subtract(polygon[0], centre), subtract(polygon[i], centre), subtract(polygon[i + 1], centre)));
  }
  return Rational(six_volume / 6);
}

int affine_dimension(const std::vector<Rational_point>& points) {
  if (points.empty()) return -1;
  const auto& o = points[0];
  std::vector<Rational_point> d;
  for (const auto& p : points) d.push_back(subtract(p, o));
  int dim = 0;
  // Find one non-zero direction, then one not parallel to it, then one off their plane.
  std::optional<Rational_point> e1, e2;
  for (const auto& x : d) {
    if (!e1) {
      if (x[0] != 0 || x[1] != 0 || x[2] != 0) e1 = x, dim = 1;
    } else if (!e2) {
      const auto c = cross(*e1, x);
      if (c[0] != 0 || c[1] != 0 || c[2] != 0) e2 = x, dim = 2;
    } else if (determinant(*e1, *e2, x) != 0) {
      return 3;
    }
  }
  return dim;
}

}  // namespace metree
