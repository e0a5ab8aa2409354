// Theorem 4 as a test on faces (Definition 4 (ii), Theorem 8), fast: a boundary or interface face must
// have a point-free diametral sphere. Candidates come from the index of doubles with a box that encloses
// the sphere; each is decided by the filtered diametral-sphere predicate. Faces with a problem take the
// exact rational sphere, for its relative sizes.
#include <algorithm>
#include <set>

#include "mesh_geometry.hpp"
#include "parallel.hpp"

namespace metree::check {

namespace detail {

namespace {

struct Judged_face {
  Face_kind kind;
  Face_ref face;
  std::optional<Face_ref> other;
};

/// The boundary and interface faces, in the order of the face groups, and their counts.
std::vector<Judged_face> judged_faces(const Mesh_geometry& geometry, Theorem_4_report& report) {
  const Mesh& mesh = geometry.mesh;
  // Declared faces with a marker are interfaces even inside one region (Mesh::surfaces).
  std::vector<std::array<std::uint32_t, 4>> declared;  // sorted keys (a face of more vertices is no face of a cell)
  for (const Surface_face& face : mesh.surfaces)
    if (face.marker != 0 && face.vertices.size() <= 4) declared.push_back(face_key(face.vertices));
  std::sort(declared.begin(), declared.end());
  std::vector<Judged_face> judged;
  for (const Face_group& group : geometry.faces) {
    if (group.faces.size() == 1) {
      judged.push_back(Judged_face{Face_kind::boundary, group.faces[0], std::nullopt});
      ++report.boundary_faces;
    } else if (group.faces.size() == 2 && (mesh.cells[group.faces[0].cell].region != mesh.cells[group.faces[1].cell].region ||
                                           std::binary_search(declared.begin(), declared.end(), group.key))) {
      judged.push_back(Judged_face{Face_kind::interface, group.faces[0], group.faces[1]});
      ++report.interface_faces;
    }
  }
  return judged;
}

std::vector<Theorem_4_violation> face_violations(const Mesh_geometry& geometry, const Judged_face& judged) {
  const Mesh& mesh = geometry.mesh;
  const predicates::Point_set& points = geometry.points;
  const std::vector<std::uint32_t> v = face_vertices(mesh, judged.face);
  const bool has_sphere = !points.collinear(v[0], v[1], v[2]) &&
                          (v.size() == 3 || (points.orientation(v[0], v[1], v[2], v[3]) == CGAL::COPLANAR &&
                                             points.side_of_diametral_sphere(v[0], v[1], v[2], v[3]) == CGAL::ON_BOUNDARY));
  if (!has_sphere) {
    const Face_sphere found = face_sphere(mesh, judged.face);
    return {Theorem_4_violation{*found.problem, judged.kind, judged.face, judged.other, found.point, found.relative_size}};
  }
  std::vector<std::uint32_t> inside;
  geometry.point_tree.visit_box(geometry.diametral_sphere_box(v), [&](std::uint32_t p) {
    // The face's vertices are on the sphere: the strict test never counts them.
    if (std::find(v.begin(), v.end(), p) != v.end()) return;
    if (points.side_of_diametral_sphere(v[0], v[1], v[2], p) == CGAL::ON_BOUNDED_SIDE) inside.push_back(p);
  });
  if (inside.empty()) return {};
  std::sort(inside.begin(), inside.end());
  const Sphere sphere = *face_sphere(mesh, judged.face).sphere;
  std::vector<Theorem_4_violation> violations;
  for (std::uint32_t p : inside)
    violations.push_back(Theorem_4_violation{Theorem_4_problem::point_inside, judged.kind, judged.face, judged.other, p,
                                             relative_size(squared_distance(sphere.centre, mesh.points[p]), sphere.squared_radius)});
  return violations;
}

}  // namespace

Theorem_4_report theorem_4_violations(const Mesh_geometry& geometry) {
  Theorem_4_report report;
  const std::vector<Judged_face> judged = judged_faces(geometry, report);
  report.violations = parallel_concatenation<Theorem_4_violation>(
      judged.size(), geometry.threads, [&](std::size_t f) { return face_violations(geometry, judged[f]); });
  return report;
}

}  // namespace detail

Theorem_4_report theorem_4_violations(const Mesh& mesh, unsigned threads) {
  validate_mesh(mesh);
  return detail::theorem_4_violations(detail::Mesh_geometry(mesh, threads));
}

}  // namespace metree::check
