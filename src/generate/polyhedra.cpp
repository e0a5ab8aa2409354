// The convex hull of a few points and the conformity of region faces (polyhedra.hpp).
#include "metree/generate/polyhedra.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include "metree/kernel/vector.hpp"

namespace metree::generate::detail {
namespace {

using Indices = std::vector<int>;

/// The sign of the side of p with respect to the plane through a with normal n.
int side(const Rational_point& a, const Rational_point& n, const Rational_point& p) { return sgn(dot(n, subtract(p, a))); }

/// The points `on` of one hull face (outward normal n) as a cycle, counter-clockwise seen from outside,
/// by wrapping: the next corner is the one with no point to its right, the nearest among collinear
/// ones. Nothing when a point is inside the face or on one of its edges (no corner of it).
std::optional<Indices> face_cycle(const std::vector<Rational_point>& points, const Indices& on, const Rational_point& n) {
  Indices cycle{on.front()};
  std::set<int> used{on.front()};
  while (true) {
    const Rational_point& from = points[static_cast<std::size_t>(cycle.back())];
    std::optional<int> next;
    for (const int candidate : on) {
      if (candidate == cycle.back()) continue;
      const Rational_point edge = subtract(points[static_cast<std::size_t>(candidate)], from);
      bool leftmost = true;
      for (const int other : on) {
        const Rational_point to_other = subtract(points[static_cast<std::size_t>(other)], from);
        const int turn = sgn(dot(cross(edge, to_other), n));
        if (turn < 0 || (turn == 0 && dot(to_other, edge) > 0 && dot(to_other, to_other) < dot(edge, edge))) leftmost = false;
      }
      if (leftmost) next = candidate;
    }
    if (!next || *next == cycle.front()) break;
    if (!used.insert(*next).second) return std::nullopt;
    cycle.push_back(*next);
  }
  if (cycle.size() != on.size()) return std::nullopt;
  for (std::size_t i = 0; i < cycle.size(); ++i) {
    const auto& a = points[static_cast<std::size_t>(cycle[i])];
    const auto& b = points[static_cast<std::size_t>(cycle[(i + 1) % cycle.size()])];
    const auto& c = points[static_cast<std::size_t>(cycle[(i + 2) % cycle.size()])];
    if (is_zero(cross(subtract(b, a), subtract(c, b)))) return std::nullopt;  // b lies on the edge ac
  }
  return cycle;
}

}  // namespace

std::optional<geometry::Polyhedron_shape> convex_hull(const std::vector<Rational_point>& points) {
  const int count = static_cast<int>(points.size());
  std::set<Indices> planes;  // the points on each supporting plane, sorted
  geometry::Polyhedron_shape hull{points, {}};
  std::set<int> on_faces;
  for (int i = 0; i < count; ++i)
    for (int j = i + 1; j < count; ++j)
      for (int k = j + 1; k < count; ++k) {
        const auto& a = points[static_cast<std::size_t>(i)];
        Rational_point n = cross(subtract(points[static_cast<std::size_t>(j)], a), subtract(points[static_cast<std::size_t>(k)], a));
        if (is_zero(n)) continue;
        Indices on;
        int below = 0, above = 0;
        for (int p = 0; p < count; ++p) {
          const int s = side(a, n, points[static_cast<std::size_t>(p)]);
          if (s == 0) on.push_back(p);
          if (s < 0) ++below;
          if (s > 0) ++above;
        }
        if ((below > 0 && above > 0) || !planes.insert(on).second) continue;
        if (below == 0 && above == 0) return std::nullopt;  // all coplanar: no solid
        if (above > 0) n = Rational_point{-n[0], -n[1], -n[2]};
        auto cycle = face_cycle(points, on, n);
        if (!cycle) return std::nullopt;
        on_faces.insert(on.begin(), on.end());
        hull.faces.push_back(std::move(*cycle));
      }
  if (static_cast<int>(on_faces.size()) != count) return std::nullopt;
  return hull;
}

namespace {

/// A face of a region in the projection that drops its plane's dominant axis, counter-clockwise.
struct Projected_face {
  std::size_t region;
  std::vector<Rational_point> corners;
  std::vector<Rational_point_2> polygon;
};

/// Whether every point of q lies on or outside the line of some edge of the counter-clockwise convex
/// polygon p: then p and q share no area (the separating axis test, with the edges of p).
bool separated_by_an_edge_of(const std::vector<Rational_point_2>& p, const std::vector<Rational_point_2>& q) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    if (std::all_of(q.begin(), q.end(), [&](const Rational_point_2& x) { return orientation_2d(a, b, x) <= 0; })) return true;
  }
  return false;
}

bool share_area(const Projected_face& f, const Projected_face& g) {
  return !separated_by_an_edge_of(f.polygon, g.polygon) && !separated_by_an_edge_of(g.polygon, f.polygon);
}

/// The plane of a face as a key: the normal scaled so that its first non-zero component is 1, and the
/// offset along it; the same for both orientations.
std::tuple<Rational_point, Rational> plane_key(const Rational_point& normal, const Rational_point& corner) {
  Rational_point n = normal;
  const std::size_t first = n[0] != 0 ? 0 : n[1] != 0 ? 1 : 2;
  const Rational scale = n[first];
  for (auto& c : n) c /= scale;
  return {n, dot(n, corner)};
}

}  // namespace

void require_conforming_faces(const geometry::Device& device) {
  std::map<std::tuple<Rational_point, Rational>, std::vector<Projected_face>> by_plane;
  for (std::size_t r = 0; r < device.regions.size(); ++r) {
    const geometry::Region_polyhedron polyhedron = geometry::boundary(device.regions[r].shape);
    for (const auto& face : polyhedron.faces) {
      Projected_face f{r, {}, {}};
      for (const int v : face) f.corners.push_back(polyhedron.vertices[static_cast<std::size_t>(v)]);
      const Rational_point normal = polygon_normal(f.corners);
      const std::size_t axis = dominant_axis(normal);
      for (const auto& c : f.corners) f.polygon.push_back(drop_axis(c, axis));
      if (twice_signed_area(f.polygon) < 0) std::reverse(f.polygon.begin(), f.polygon.end());
      by_plane[plane_key(normal, f.corners.front())].push_back(std::move(f));
    }
  }
  for (auto& [plane, faces] : by_plane)
    for (std::size_t i = 0; i < faces.size(); ++i)
      for (std::size_t j = i + 1; j < faces.size(); ++j) {
        const auto& f = faces[i];
        const auto& g = faces[j];
        if (f.region == g.region || !share_area(f, g)) continue;
        if (std::set<Rational_point>(f.corners.begin(), f.corners.end()) == std::set<Rational_point>(g.corners.begin(), g.corners.end()))
          continue;
        throw std::logic_error("a face of region '" + device.regions[f.region].name + "' and a face of region '" +
                               device.regions[g.region].name + "' share part of a plane without being the same face");
      }
}

}  // namespace metree::generate::detail
