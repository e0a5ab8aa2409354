// Theorem 4 as a test on faces (Definition 4 (ii), Theorem 8): a face on the boundary of the domain or on
// a region interface must have a point-free diametral sphere - the sphere through its vertices centred at
// their circumcentre in the face's plane (CGAL's circumcenter of three points). Points on the sphere are
// allowed: the Voronoi vertex then lies on the face, not beyond it.
#include <CGAL/Sphere_3.h>

#include <algorithm>
#include <set>

#include "box_tree.hpp"
#include "../exact.hpp"
#include "metree/check/reference.hpp"
#include "metree/kernel/errors.hpp"

namespace metree::check::reference {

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
                                           declared.count(group.sorted_vertex_vector()))) {
      kind = Face_kind::interface;
      other = group.faces[1];
      ++report.interface_faces;
    } else {
      continue;  // an interior face, or one shared by three or more cells (conformity reports it)
    }
    const Face_ref face = group.faces[0];
    const detail::Face_sphere found = detail::face_sphere(mesh, face);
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

}  // namespace metree::check::reference
