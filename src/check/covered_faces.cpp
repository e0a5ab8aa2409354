// Partly covered faces, fast: the reference's sweep (reference/conformity.cpp) with every comparison
// and every 2-D orientation taken by the filtered predicates on the faces' own vertices. Only the plane of each face,
// which groups them, is computed in rationals, so the faces are grouped and ordered exactly as the
// reference orders them and the violations come out in the same order.
#include <algorithm>

#include "mesh_geometry.hpp"
#include "parallel.hpp"

namespace metree::check::detail {

namespace {

struct Projected_face {
  std::array<Rational, 4> plane;   // n . x = d, scaled so that the first non-zero component of n is 1
  std::size_t dropped_axis;        // n's first non-zero component
  std::vector<std::uint32_t> polygon;  // counter-clockwise seen along the dropped axis
  Face_ref face;
  std::uint32_t min_u, max_u, min_v, max_v;  // the vertices where the projection's extents are reached
};

Projected_face projected_face(const Mesh_geometry& geometry, Face_ref face) {
  const Mesh& mesh = geometry.mesh;
  Projected_face result;
  result.face = face;
  result.polygon = face_vertices(mesh, face);
  const Vector_3 normal = CGAL::cross_product(to_point_3(mesh.points[result.polygon[1]]) - to_point_3(mesh.points[result.polygon[0]]),
                                              to_point_3(mesh.points[result.polygon[2]]) - to_point_3(mesh.points[result.polygon[0]]));
  const std::array<Rational, 3> n{normal.x(), normal.y(), normal.z()};
  result.dropped_axis = n[0] != 0 ? 0 : (n[1] != 0 ? 1 : 2);
  const Rational scale = n[result.dropped_axis];
  const Rational_point& a = mesh.points[result.polygon[0]];
  result.plane = {n[0] / scale, n[1] / scale, n[2] / scale, (n[0] * a[0] + n[1] * a[1] + n[2] * a[2]) / scale};
  // A convex face's projected area has the sign of its normal's dropped component.
  if (scale < 0) std::reverse(result.polygon.begin(), result.polygon.end());
  const std::size_t u = (result.dropped_axis + 1) % 3, v = (result.dropped_axis + 2) % 3;
  result.min_u = result.max_u = result.min_v = result.max_v = result.polygon[0];
  for (std::uint32_t p : result.polygon) {
    if (geometry.points.compare(p, result.min_u, u) == CGAL::SMALLER) result.min_u = p;
    if (geometry.points.compare(p, result.max_u, u) == CGAL::LARGER) result.max_u = p;
    if (geometry.points.compare(p, result.min_v, v) == CGAL::SMALLER) result.min_v = p;
    if (geometry.points.compare(p, result.max_v, v) == CGAL::LARGER) result.max_v = p;
  }
  return result;
}

/// Whether an edge of `a` separates `b`: all of b on the closed outer side of one of a's edges.
bool separated_by_edge_of(const predicates::Point_set& points, const Projected_face& a, const Projected_face& b) {
  for (std::size_t i = 0; i < a.polygon.size(); ++i) {
    const std::uint32_t p = a.polygon[i], q = a.polygon[(i + 1) % a.polygon.size()];
    if (std::all_of(b.polygon.begin(), b.polygon.end(),
                    [&](std::uint32_t r) { return points.projected_orientation(p, q, r, a.dropped_axis) != CGAL::POSITIVE; }))
      return true;
  }
  return false;
}

bool interiors_overlap(const predicates::Point_set& points, const Projected_face& a, const Projected_face& b) {
  return !separated_by_edge_of(points, a, b) && !separated_by_edge_of(points, b, a);
}

}  // namespace

void check_partly_covered_faces(const Mesh_geometry& geometry, const std::vector<bool>& valid, Conformity_report& report) {
  const predicates::Point_set& points = geometry.points;
  std::vector<Face_ref> unmatched;
  for (const Face_group& group : geometry.faces)
    if (group.faces.size() == 1 && valid[group.faces[0].cell]) unmatched.push_back(group.faces[0]);
  std::vector<Projected_face> faces(unmatched.size());  // each face's plane in rationals, on threads
  parallel::parallel_for(unmatched.size(), geometry.threads, [&](std::size_t k) { faces[k] = projected_face(geometry, unmatched[k]); });
  const auto less = [&](std::uint32_t a, std::uint32_t b, std::size_t axis) { return points.compare(a, b, axis) == CGAL::SMALLER; };
  std::sort(faces.begin(), faces.end(), [&](const Projected_face& a, const Projected_face& b) {
    return a.plane != b.plane ? a.plane < b.plane : less(a.min_u, b.min_u, (a.dropped_axis + 1) % 3);
  });
  for (std::size_t begin = 0; begin < faces.size();) {
    std::size_t end = begin;
    while (end < faces.size() && faces[end].plane == faces[begin].plane) ++end;
    const std::size_t u = (faces[begin].dropped_axis + 1) % 3, v = (faces[begin].dropped_axis + 2) % 3;
    for (std::size_t i = begin; i < end; ++i)
      for (std::size_t j = i + 1; j < end && less(faces[j].min_u, faces[i].max_u, u); ++j) {
        if (!(less(faces[j].min_v, faces[i].max_v, v) && less(faces[i].min_v, faces[j].max_v, v))) continue;
        if (!interiors_overlap(points, faces[i], faces[j])) continue;
        Conformity_violation violation_found = violation(Conformity_problem::partly_covered_face);
        violation_found.cells = {faces[i].face.cell, faces[j].face.cell};
        violation_found.faces = {faces[i].face, faces[j].face};
        report.violations.push_back(violation_found);
      }
    begin = end;
  }
}

}  // namespace metree::check::detail
