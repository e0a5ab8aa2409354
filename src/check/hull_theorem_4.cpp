// Theorem 4 for one point set: the Delaunay polygons on its hull facets against their diametral spheres.
// O(n^4) on purpose, all in exact rationals (docs/check.md).
#include <set>

#include "exact.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/kernel/polytope.hpp"

namespace metree::check {

std::vector<Hull_violation> hull_theorem_4_violations(std::span<const Rational_point> points) {
  const std::vector<Rational_point> all(points.begin(), points.end());
  if (all.size() < 4 || affine_dimension(all) != 3)
    throw Input_error("Theorem 4 needs a point set spanning 3-D space (" + std::to_string(all.size()) +
                      " points of affine dimension " + std::to_string(all.empty() ? -1 : affine_dimension(all)) + ")");
  if (all.size() > std::numeric_limits<std::uint32_t>::max()) throw Input_error("too many points");
  const auto n = static_cast<std::uint32_t>(all.size());
  std::vector<Point_3> p;
  for (const Rational_point& q : all) p.push_back(to_point_3(q));

  // The facets of the hull: the planes through three points with every point on one closed side, each
  // facet as the sorted set of points on it.
  std::set<std::vector<std::uint32_t>> facets;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      for (std::uint32_t k = j + 1; k < n; ++k) {
        if (CGAL::collinear(p[i], p[j], p[k])) continue;
        bool positive = false, negative = false;
        std::vector<std::uint32_t> on_plane;
        for (std::uint32_t l = 0; l < n && !(positive && negative); ++l) {
          const CGAL::Orientation o = CGAL::orientation(p[i], p[j], p[k], p[l]);
          if (o == CGAL::POSITIVE) positive = true;
          else if (o == CGAL::NEGATIVE) negative = true;
          else on_plane.push_back(l);
        }
        if (!(positive && negative)) facets.insert(on_plane);
      }

  // On each facet, the Delaunay polygons: the maximal groups of the facet's points on a circle that holds
  // none of them strictly inside. Their diametral spheres must hold no point of S strictly inside.
  std::set<std::vector<std::uint32_t>> polygons;
  std::vector<Hull_violation> violations;
  for (const std::vector<std::uint32_t>& facet : facets) {
    const std::size_t m = facet.size();
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = a + 1; b < m; ++b)
        for (std::size_t c = b + 1; c < m; ++c) {
          const std::uint32_t i = facet[a], j = facet[b], k = facet[c];
          if (CGAL::collinear(p[i], p[j], p[k])) continue;
          const Rational_point centre = to_rational_point(CGAL::circumcenter(p[i], p[j], p[k]));
          const Rational r2 = squared_distance(centre, all[i]);
          std::vector<std::uint32_t> on_circle;
          bool empty = true;
          for (std::uint32_t l : facet) {
            const Rational d2 = squared_distance(centre, all[l]);
            if (d2 < r2) {
              empty = false;
              break;
            }
            if (d2 == r2) on_circle.push_back(l);
          }
          if (!empty || !polygons.insert(on_circle).second) continue;
          for (std::uint32_t l = 0; l < n; ++l) {
            const Rational d2 = squared_distance(centre, all[l]);
            if (d2 < r2) violations.push_back(Hull_violation{on_circle, l, detail::relative_size(d2, r2)});
          }
        }
  }
  return violations;
}

bool violates_theorem_4(std::span<const Rational_point> points) { return !hull_theorem_4_violations(points).empty(); }

}  // namespace metree::check
