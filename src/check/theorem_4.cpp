// Theorem 4 as a test on faces (Definition 4 (ii), Theorem 8): a face on the boundary of the domain or on
// a region interface must have a point-free diametral sphere - the sphere through its vertices centred at
// their circumcentre in the face's plane (CGAL's circumcenter of three points). Points on the sphere are
// allowed: the Voronoi vertex then lies on the face, not beyond it.
#include <CGAL/Sphere_3.h>

#include <algorithm>
#include <set>

#include "box_tree.hpp"
#include "exact.hpp"
#include "metree/kernel/errors.hpp"

namespace metree::check {

namespace {

struct Face_sphere {
  std::optional<Sphere> sphere;
  std::optional<Theorem_4_problem> problem;
  std::optional<std::uint32_t> point;  // the fourth vertex off the circle
  Rational relative_size = 0;
};

Face_sphere face_sphere(const Mesh& mesh, Face_ref face) {
  const std::vector<std::uint32_t> vertices = face_vertices(mesh, face);
  const Point_3 a = to_point_3(mesh.points[vertices[0]]);
  const Point_3 b = to_point_3(mesh.points[vertices[1]]);
  const Point_3 c = to_point_3(mesh.points[vertices[2]]);
  if (CGAL::collinear(a, b, c)) {
    Face_sphere result;
    result.problem = vertices.size() == 3 ? Theorem_4_problem::flat_face : Theorem_4_problem::not_concyclic;
    return result;
  }
  const Rational_point centre = to_rational_point(CGAL::circumcenter(a, b, c));
  const Rational squared_radius = squared_distance(centre, mesh.points[vertices[0]]);
  if (vertices.size() == 4) {
    const Point_3 d = to_point_3(mesh.points[vertices[3]]);
    const Rational d2 = squared_distance(centre, mesh.points[vertices[3]]);
    if (!CGAL::coplanar(a, b, c, d) || d2 != squared_radius) {
      Face_sphere result;
      result.problem = Theorem_4_problem::not_concyclic;
      result.point = vertices[3];
      result.relative_size = detail::relative_size(d2, squared_radius);
      return result;
    }
  }
  Face_sphere result;
  result.sphere = Sphere{centre, squared_radius};
  return result;
}

}  // namespace

std::optional<Sphere> diametral_sphere(const Mesh& mesh, Face_ref face) {
  validate_mesh(mesh);
  if (face.cell >= mesh.cells.size() || face.local_face >= cell_faces(mesh.cells[face.cell].type).size())
    throw Input_error("face " + std::to_string(face.local_face) + " of cell " + std::to_string(face.cell) + " does not exist");
  return face_sphere(mesh, face).sphere;
}

Theorem_4_report theorem_4_violations(const Mesh& mesh) {
  validate_mesh(mesh);
  Theorem_4_report report;
  std::vector<detail::Box> boxes;
  for (const Rational_point& p : mesh.points) boxes.push_back(detail::Box{p, p});
  const detail::Box_tree points(std::move(boxes));

  // Declared faces with a marker are interfaces even inside one region (Mesh::surfaces).
  std::set<std::vector<std::uint32_t>> declared;
  for (const Surface_face& face : mesh.surfaces) {
    if (face.marker == 0) continue;
    std::vector<std::uint32_t> sorted = face.vertices;
    std::sort(sorted.begin(), sorted.end());
    declared.insert(std::move(sorted));
  }
  for (const detail::Face_group& group : detail::group_faces(mesh)) {
    Face_kind kind;
    std::optional<Face_ref> other;
    if (group.faces.size() == 1) {
      kind = Face_kind::boundary;
      ++report.boundary_faces;
    } else if (group.faces.size() == 2 && (mesh.cells[group.faces[0].cell].region != mesh.cells[group.faces[1].cell].region ||
                                           declared.count(group.sorted_vertices))) {
      kind = Face_kind::interface;
      other = group.faces[1];
      ++report.interface_faces;
    } else {
      continue;  // an interior face, or one shared by three or more cells (conformity reports it)
    }
    const Face_ref face = group.faces[0];
    const Face_sphere found = face_sphere(mesh, face);
    if (found.problem) {
      report.violations.push_back(Theorem_4_violation{*found.problem, kind, face, other, found.point, found.relative_size});
      continue;
    }
    std::vector<std::uint32_t> inside;
    points.visit_ball(found.sphere->centre, found.sphere->squared_radius, [&](std::uint32_t p) {
      if (squared_distance(found.sphere->centre, mesh.points[p]) < found.sphere->squared_radius) inside.push_back(p);
    });
    std::sort(inside.begin(), inside.end());
    for (std::uint32_t p : inside)
      report.violations.push_back(Theorem_4_violation{
          Theorem_4_problem::point_inside, kind, face, other, p,
          detail::relative_size(squared_distance(found.sphere->centre, mesh.points[p]), found.sphere->squared_radius)});
  }
  return report;
}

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
