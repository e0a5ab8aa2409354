// Delaunay check (Definition 3, Definition 4 (i)), fast: every cell's vertices on the sphere through its
// first spanning tetrahedron, and no mesh point strictly inside it. Candidates come from the index of
// doubles with a box that encloses the sphere; each is decided by the filtered in-sphere predicate. The
// exact rational sphere is built only for a cell with a violation, for its relative sizes.
#include <algorithm>

#include "mesh_geometry.hpp"
#include "parallel.hpp"

namespace metree::check {

namespace detail {

namespace {

std::vector<Delaunay_violation> cell_violations(const Mesh_geometry& geometry, std::uint32_t c) {
  const Cell_shape& shape = geometry.cells[c];
  if (!shape.spans || !shape.cospherical) return {*cell_sphere(geometry.mesh, c).problem};
  const std::vector<std::uint32_t>& vertices = geometry.mesh.cells[c].vertices;
  std::vector<std::uint32_t> inside;
  geometry.point_tree.visit_box(geometry.circumsphere_box(c), [&](std::uint32_t p) {
    // The cell's vertices are on the sphere: the strict test never counts them.
    if (std::find(vertices.begin(), vertices.end(), p) != vertices.end()) return;
    const auto [a, b, d, e] = shape.span;
    if (static_cast<int>(geometry.points.side_of_oriented_sphere(a, b, d, e, p)) == shape.orientation) inside.push_back(p);
  });
  if (inside.empty()) return {};
  std::sort(inside.begin(), inside.end());
  const Sphere sphere = geometry.exact_circumsphere(c);
  std::vector<Delaunay_violation> violations;
  for (std::uint32_t p : inside)
    violations.push_back(Delaunay_violation{Delaunay_problem::point_inside, c, p,
                                            relative_size(squared_distance(sphere.centre, geometry.mesh.points[p]), sphere.squared_radius)});
  return violations;
}

}  // namespace

Delaunay_report delaunay_violations(const Mesh_geometry& geometry) {
  Delaunay_report report;
  report.violations = parallel_concatenation<Delaunay_violation>(
      geometry.mesh.cells.size(), geometry.threads, [&](std::size_t c) { return cell_violations(geometry, static_cast<std::uint32_t>(c)); });
  return report;
}

}  // namespace detail

Delaunay_report delaunay_violations(const Mesh& mesh, unsigned threads) {
  validate_mesh(mesh);
  return detail::delaunay_violations(detail::Mesh_geometry(mesh, threads));
}

bool is_delaunay(const Mesh& mesh) { return delaunay_violations(mesh).ok(); }

}  // namespace metree::check
