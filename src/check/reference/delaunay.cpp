// Delaunay check (Definition 3, Definition 4 (i)): every cell's vertices on one sphere, and that sphere
// empty - no mesh point strictly inside. The sphere is CGAL's exact Sphere_3 through the first four
// vertices that span a tetrahedron; the other vertices must be on it (bounded_side == ON_BOUNDARY).
// The global emptiness test asks an exact box hierarchy over the points for candidates in the ball.
#include <CGAL/Sphere_3.h>

#include <algorithm>

#include "box_tree.hpp"
#include "../exact.hpp"
#include "metree/check/reference.hpp"
#include "metree/kernel/errors.hpp"

namespace metree::check::reference {


namespace {

detail::Box_tree point_tree(const Mesh& mesh) {
  std::vector<detail::Box> boxes;
  boxes.reserve(mesh.points.size());
  for (const Rational_point& p : mesh.points) boxes.push_back(detail::Box{p, p});
  return detail::Box_tree(std::move(boxes));
}

}  // namespace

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


}  // namespace metree::check::reference
