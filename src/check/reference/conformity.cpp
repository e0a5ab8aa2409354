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

using Point_2d = std::array<Rational, 2>;

// --- partly covered faces: unmatched faces overlapping in one plane -----------------------------------

struct Planar_face {
  std::array<Rational, 4> plane;  // n . x = d, scaled so that the first non-zero component of n is 1
  std::size_t dropped_axis;       // the projection to 2-D drops this axis (n's first non-zero component)
  std::vector<Point_2d> polygon;  // counter-clockwise in the projection
  Face_ref face;
  Rational min_u, max_u, min_v, max_v;
};

Planar_face planar_face(const Mesh& mesh, Face_ref face) {
  const std::vector<std::uint32_t> vertices = face_vertices(mesh, face);
  const Vector_3 normal = CGAL::cross_product(to_point_3(mesh.points[vertices[1]]) - to_point_3(mesh.points[vertices[0]]),
                                              to_point_3(mesh.points[vertices[2]]) - to_point_3(mesh.points[vertices[0]]));
  Planar_face result;
  result.face = face;
  const std::array<Rational, 3> n{normal.x(), normal.y(), normal.z()};
  result.dropped_axis = n[0] != 0 ? 0 : (n[1] != 0 ? 1 : 2);
  const Rational scale = n[result.dropped_axis];
  const Rational_point& a = mesh.points[vertices[0]];
  result.plane = {n[0] / scale, n[1] / scale, n[2] / scale, (n[0] * a[0] + n[1] * a[1] + n[2] * a[2]) / scale};
  const std::size_t u = (result.dropped_axis + 1) % 3, v = (result.dropped_axis + 2) % 3;
  for (std::uint32_t vertex : vertices) result.polygon.push_back({mesh.points[vertex][u], mesh.points[vertex][v]});
  Rational twice_area = 0;
  for (std::size_t i = 0; i < result.polygon.size(); ++i) {
    const Point_2d& p = result.polygon[i];
    const Point_2d& q = result.polygon[(i + 1) % result.polygon.size()];
    twice_area += p[0] * q[1] - q[0] * p[1];
  }
  if (twice_area < 0) std::reverse(result.polygon.begin(), result.polygon.end());
  result.min_u = result.max_u = result.polygon[0][0];
  result.min_v = result.max_v = result.polygon[0][1];
  for (const Point_2d& p : result.polygon) {
    result.min_u = std::min(result.min_u, p[0]), result.max_u = std::max(result.max_u, p[0]);
    result.min_v = std::min(result.min_v, p[1]), result.max_v = std::max(result.max_v, p[1]);
  }
  return result;
}

/// Whether an edge of `a` separates `b`: all of b on the closed outer side of one of a's edges.
bool separated_by_edge_of(const std::vector<Point_2d>& a, const std::vector<Point_2d>& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Point_2d& p = a[i];
    const Point_2d& q = a[(i + 1) % a.size()];
    const bool all_outside = std::all_of(b.begin(), b.end(), [&](const Point_2d& r) {
      return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]) <= 0;
    });
    if (all_outside) return true;
  }
  return false;
}

/// Convex polygons' interiors meet iff no edge of either separates them (separating axis theorem).
bool interiors_overlap(const Planar_face& a, const Planar_face& b) {
  return !separated_by_edge_of(a.polygon, b.polygon) && !separated_by_edge_of(b.polygon, a.polygon);
}

void check_partly_covered_faces(const Mesh& mesh, const std::vector<detail::Face_group>& groups, const std::vector<bool>& valid,
                                Conformity_report& report) {
  std::vector<Planar_face> faces;
  for (const detail::Face_group& group : groups)
    if (group.faces.size() == 1 && valid[group.faces[0].cell]) faces.push_back(planar_face(mesh, group.faces[0]));
  std::sort(faces.begin(), faces.end(), [](const Planar_face& a, const Planar_face& b) {
    return a.plane != b.plane ? a.plane < b.plane : a.min_u < b.min_u;
  });
  for (std::size_t begin = 0; begin < faces.size();) {
    std::size_t end = begin;
    while (end < faces.size() && faces[end].plane == faces[begin].plane) ++end;
    // Sweep along u within one plane: only faces whose u-intervals overlap (strictly) are compared.
    for (std::size_t i = begin; i < end; ++i)
      for (std::size_t j = i + 1; j < end && faces[j].min_u < faces[i].max_u; ++j) {
        if (!(faces[j].min_v < faces[i].max_v && faces[i].min_v < faces[j].max_v)) continue;
        if (!interiors_overlap(faces[i], faces[j])) continue;
        Conformity_violation v = detail::violation(Conformity_problem::partly_covered_face);
        v.cells = {faces[i].face.cell, faces[j].face.cell};
        v.faces = {faces[i].face, faces[j].face};
        report.violations.push_back(v);
      }
    begin = end;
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
  check_partly_covered_faces(mesh, groups, valid, report);
  detail::check_declared_faces(mesh, groups, report);
  detail::check_volumes(options, report);
  return report;
}


}  // namespace metree::check::reference
