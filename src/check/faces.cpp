// The conformity tests on faces, shared by the fast checker and the reference: faces of three or more
// cells, faces run through the same way twice, unmatched faces overlapping in one plane, declared faces
// that no cell has, and the volume sums. They decide on boundary faces and vertex sets only, so they
// are the same code for both (docs/check.md).
#include <algorithm>
#include <set>

#include "exact.hpp"

namespace metree::check::detail {

namespace {

using Point_2d = std::array<Rational, 2>;

/// The cyclic vertex sequence rotated to start at its smallest vertex.
Face_cycle canonical_cycle(Face_cycle cycle) {
  std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
  return cycle;
}

/// Two faces with one vertex set must run through it in opposite directions: B is A reversed.
bool opposite_cycles(const Face_cycle& a, const Face_cycle& b) {
  const Face_cycle reversed(b.rbegin(), b.rend());
  return canonical_cycle(a) == canonical_cycle(reversed);
}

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

}  // namespace

void check_shared_faces(const Mesh& mesh, const std::vector<Face_group>& groups, Conformity_report& report) {
  for (const Face_group& group : groups) {
    if (group.faces.size() >= 3) {
      Conformity_violation v = violation(Conformity_problem::face_shared_by_many);
      for (const Face_ref& f : group.faces) v.cells.push_back(f.cell);
      v.faces.assign(group.faces.begin(), group.faces.end());
      report.violations.push_back(v);
    } else if (group.faces.size() == 2 &&
               !opposite_cycles(face_cycle(mesh, group.faces[0]), face_cycle(mesh, group.faces[1]))) {
      Conformity_violation v = violation(Conformity_problem::face_orientation_mismatch);
      v.cells = {group.faces[0].cell, group.faces[1].cell};
      v.faces.assign(group.faces.begin(), group.faces.end());
      report.violations.push_back(v);
    }
  }
}

void check_partly_covered_faces(const Mesh& mesh, const std::vector<Face_group>& groups, const std::vector<bool>& valid,
                                Conformity_report& report) {
  std::vector<Planar_face> faces;
  for (const Face_group& group : groups)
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
        Conformity_violation v = violation(Conformity_problem::partly_covered_face);
        v.cells = {faces[i].face.cell, faces[j].face.cell};
        v.faces = {faces[i].face, faces[j].face};
        report.violations.push_back(v);
      }
    begin = end;
  }
}

/// Every face the file declares (Mesh::surfaces) must be a face of a cell: otherwise the mesh does not
/// keep a facet its own file says it keeps.
void check_declared_faces(const Mesh& mesh, const std::vector<Face_group>& groups, Conformity_report& report) {
  for (std::uint32_t f = 0; f < mesh.surfaces.size(); ++f) {
    // The groups are sorted by key; a declared face of more than four vertices is no face of a cell.
    const std::vector<std::uint32_t>& vertices = mesh.surfaces[f].vertices;
    if (vertices.size() <= 4) {
      const auto key = face_key(vertices);
      const auto found = std::lower_bound(groups.begin(), groups.end(), key, [](const Face_group& g, const auto& k) { return g.key < k; });
      if (found != groups.end() && found->key == key) continue;
    }
    Conformity_violation v = violation(Conformity_problem::missing_declared_face);
    v.declared_face = f;
    report.violations.push_back(v);
  }
}

void check_volumes(const Conformity_options& options, Conformity_report& report) {
  for (const auto& [region, expected] : options.region_volumes) {
    const auto found = report.region_volumes.find(region);
    const Rational actual = found == report.region_volumes.end() ? Rational(0) : found->second;
    if (actual != expected) {
      Conformity_violation v = violation(Conformity_problem::region_volume_mismatch);
      v.region = region;
      v.expected = expected;
      v.actual = actual;
      report.violations.push_back(v);
    }
  }
  if (options.domain_volume && report.total_volume != *options.domain_volume) {
    Conformity_violation v = violation(Conformity_problem::domain_volume_mismatch);
    v.expected = *options.domain_volume;
    v.actual = report.total_volume;
    report.violations.push_back(v);
  }
}

}  // namespace metree::check::detail
