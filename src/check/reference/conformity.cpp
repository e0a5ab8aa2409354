// Conformity: the cells form one conforming, positively oriented complex. Local exact tests, each a
// clear reason when it fails (docs/check.md):
//  - every cell a strictly convex, positively oriented polyhedron with planar faces (Gmsh order);
//  - no two points at the same place;
//  - a vertex set that is a face of two cells is run through in opposite directions, and of no more;
//  - no mesh point in a closed cell unless it is one of the cell's vertices (hanging nodes, T-junctions);
//  - no two unmatched faces overlapping in one plane (a quadrilateral against two triangles);
//  - the exact volumes sum to the expected domain and region volumes, when given.
#include <algorithm>
#include <numeric>
#include <set>

#include "box_tree.hpp"
#include "../exact.hpp"
#include "metree/check/reference.hpp"
#include "metree/kernel/errors.hpp"

namespace metree::check::reference {

namespace {

void check_duplicate_points(const Mesh& mesh, Conformity_report& report) {
  std::vector<std::uint32_t> order(mesh.points.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return mesh.points[a] < mesh.points[b]; });
  for (std::size_t i = 1; i < order.size(); ++i)
    if (mesh.points[order[i]] == mesh.points[order[i - 1]]) {
      Conformity_violation v = detail::violation(Conformity_problem::duplicate_point);
      v.point = std::max(order[i], order[i - 1]);
      v.other_point = std::min(order[i], order[i - 1]);
      report.violations.push_back(v);
    }
}

/// Per cell: convex and positive, or the reason why not. Returns which cells are valid.
std::vector<bool> check_cells(const Mesh& mesh, Conformity_report& report) {
  std::vector<bool> valid(mesh.cells.size(), false);
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c) {
    const Rational volume = detail::signed_volume_of_valid(mesh, c);
    report.region_volumes[mesh.cells[c].region] += volume;
    report.total_volume += volume;
    if (!detail::has_repeated_vertex(mesh.cells[c]) && detail::is_convex_positive(mesh, c)) {
      valid[c] = true;
      continue;
    }
    Conformity_problem problem = Conformity_problem::non_convex_cell;
    if (detail::has_repeated_vertex(mesh.cells[c]) || volume == 0) problem = Conformity_problem::flat_cell;
    else if (volume < 0) problem = Conformity_problem::inverted_cell;
    else if (detail::has_non_planar_face(mesh, c)) problem = Conformity_problem::non_planar_face;
    Conformity_violation v = detail::violation(problem);
    v.cells = {c};
    v.actual = volume;
    report.violations.push_back(v);
  }
  return valid;
}

void check_hanging_points(const Mesh& mesh, const std::vector<bool>& valid, Conformity_report& report) {
  std::vector<detail::Box> boxes;
  for (const Rational_point& p : mesh.points) boxes.push_back(detail::Box{p, p});
  const detail::Box_tree points(std::move(boxes));
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c) {
    if (!valid[c]) continue;
    const Cell& cell = mesh.cells[c];
    std::vector<Rational_point> corners;
    for (std::uint32_t v : cell.vertices) corners.push_back(mesh.points[v]);
    const std::vector<Plane_3> planes = detail::outward_planes(mesh, c);
    std::vector<std::uint32_t> found;
    points.visit_box(detail::bounding_box(corners), [&](std::uint32_t p) {
      if (std::find(cell.vertices.begin(), cell.vertices.end(), p) != cell.vertices.end()) return;
      if (detail::side_of_convex(planes, to_point_3(mesh.points[p])) <= 0) found.push_back(p);
    });
    std::sort(found.begin(), found.end());
    for (std::uint32_t p : found) {
      Conformity_violation v = detail::violation(Conformity_problem::hanging_point);
      v.cells = {c};
      v.point = p;
      report.violations.push_back(v);
    }
  }
}

}  // namespace

Conformity_report conformity_violations(const Mesh& mesh, const Conformity_options& options) {
  validate_mesh(mesh);
  Conformity_report report;
  check_duplicate_points(mesh, report);
  const std::vector<bool> valid = check_cells(mesh, report);
  const std::vector<detail::Face_group> groups = detail::group_faces(mesh);
  detail::check_shared_faces(mesh, groups, report);
  check_hanging_points(mesh, valid, report);
  detail::check_partly_covered_faces(mesh, groups, valid, report);
  detail::check_declared_faces(mesh, groups, report);
  detail::check_volumes(options, report);
  return report;
}


}  // namespace metree::check::reference
