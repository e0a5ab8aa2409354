// Delaunay check (Definition 3, Definition 4 (i)): every cell's vertices on one sphere, and that sphere
// empty - no mesh point strictly inside. The sphere is CGAL's exact Sphere_3 through the first four
// vertices that span a tetrahedron; the other vertices must be on it (bounded_side == ON_BOUNDARY).
// The global emptiness test asks an exact box hierarchy over the points for candidates in the ball.
#include <CGAL/Sphere_3.h>

#include <algorithm>

#include "box_tree.hpp"
#include "exact.hpp"
#include "metree/kernel/errors.hpp"

namespace metree::check {

namespace detail {

Cell_sphere cell_sphere(const Mesh& mesh, std::uint32_t cell) {
  const auto span = detail::spanning_vertices(mesh, cell);
  if (!span) return {std::nullopt, Delaunay_violation{Delaunay_problem::flat_cell, cell, std::nullopt, Rational(0)}};
  const Kernel::Sphere_3 sphere(to_point_3(detail::vertex(mesh, cell, (*span)[0])), to_point_3(detail::vertex(mesh, cell, (*span)[1])),
                                to_point_3(detail::vertex(mesh, cell, (*span)[2])), to_point_3(detail::vertex(mesh, cell, (*span)[3])));
  const Rational_point centre = to_rational_point(sphere.center());
  for (std::size_t v = 0; v < mesh.cells[cell].vertices.size(); ++v) {
    const Point_3 p = to_point_3(detail::vertex(mesh, cell, v));
    if (sphere.bounded_side(p) != CGAL::ON_BOUNDARY)
      return {std::nullopt, Delaunay_violation{Delaunay_problem::not_cospherical, cell, mesh.cells[cell].vertices[v],
                                               detail::relative_size(squared_distance(centre, detail::vertex(mesh, cell, v)),
                                                                     sphere.squared_radius())}};
  }
  return {Sphere{centre, sphere.squared_radius()}, std::nullopt};
}

}  // namespace detail

namespace {

detail::Box_tree point_tree(const Mesh& mesh) {
  std::vector<detail::Box> boxes;
  boxes.reserve(mesh.points.size());
  for (const Rational_point& p : mesh.points) boxes.push_back(detail::Box{p, p});
  return detail::Box_tree(std::move(boxes));
}

}  // namespace

std::optional<Sphere> circumsphere(const Mesh& mesh, std::uint32_t cell) {
  validate_mesh(mesh);
  if (cell >= mesh.cells.size()) throw Input_error("cell " + std::to_string(cell) + " out of range");
  return detail::cell_sphere(mesh, cell).sphere;
}

Delaunay_report delaunay_violations(const Mesh& mesh) {
  validate_mesh(mesh);
  Delaunay_report report;
  const detail::Box_tree points = point_tree(mesh);
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c) {
    const detail::Cell_sphere found = detail::cell_sphere(mesh, c);
    if (found.problem) {
      report.violations.push_back(*found.problem);
      continue;
    }
    const Sphere& sphere = *found.sphere;
    std::vector<std::uint32_t> inside;
    points.visit_ball(sphere.centre, sphere.squared_radius, [&](std::uint32_t p) {
      // The vertices are on the sphere, so the strict test never counts them.
      if (squared_distance(sphere.centre, mesh.points[p]) < sphere.squared_radius) inside.push_back(p);
    });
    std::sort(inside.begin(), inside.end());  // reports do not depend on the tree's visiting order
    for (std::uint32_t p : inside)
      report.violations.push_back(Delaunay_violation{
          Delaunay_problem::point_inside, c, p,
          detail::relative_size(squared_distance(sphere.centre, mesh.points[p]), sphere.squared_radius)});
  }
  return report;
}

bool is_delaunay(const Mesh& mesh) { return delaunay_violations(mesh).ok(); }

}  // namespace metree::check
