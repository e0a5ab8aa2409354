// check_mesh, which runs every checker, and the sentences `metree check` prints for each violation.
#include <sstream>

#include "mesh_geometry.hpp"

namespace metree::check {

Check_report check_mesh(const Mesh& mesh, const Conformity_options& options, unsigned threads) {
  validate_mesh(mesh);
  const detail::Mesh_geometry geometry(mesh, threads);
  Check_report report;
  report.conformity = detail::conformity_violations(geometry, options);
  report.delaunay = detail::delaunay_violations(geometry);
  report.theorem_4 = detail::theorem_4_violations(geometry);
  report.voronoi = detail::voronoi_vertices_outside(geometry);
  return report;
}

std::string to_string(Delaunay_problem problem) {
  switch (problem) {
    case Delaunay_problem::flat_cell: return "flat cell";
    case Delaunay_problem::not_cospherical: return "vertices not cospherical";
    case Delaunay_problem::point_inside: return "point inside circumsphere";
  }
  return "?";
}

std::string to_string(Theorem_4_problem problem) {
  switch (problem) {
    case Theorem_4_problem::flat_face: return "flat face";
    case Theorem_4_problem::not_concyclic: return "quadrilateral not concyclic";
    case Theorem_4_problem::point_inside: return "point inside diametral sphere";
  }
  return "?";
}

std::string to_string(Conformity_problem problem) {
  switch (problem) {
    case Conformity_problem::duplicate_point: return "duplicate point";
    case Conformity_problem::inverted_cell: return "inverted cell";
    case Conformity_problem::flat_cell: return "flat cell";
    case Conformity_problem::non_planar_face: return "non-planar face";
    case Conformity_problem::non_convex_cell: return "non-convex cell";
    case Conformity_problem::face_shared_by_many: return "face shared by three or more cells";
    case Conformity_problem::face_orientation_mismatch: return "face orientation mismatch";
    case Conformity_problem::hanging_point: return "hanging point";
    case Conformity_problem::partly_covered_face: return "partly covered face";
    case Conformity_problem::missing_declared_face: return "declared face missing";
    case Conformity_problem::region_volume_mismatch: return "region volume mismatch";
    case Conformity_problem::domain_volume_mismatch: return "domain volume mismatch";
  }
  return "?";
}

namespace {

std::string cell_text(const Mesh& mesh, std::uint32_t cell) {
  return std::string(metree::to_string(mesh.cells[cell].type)) + " " + std::to_string(cell) + " (" +
         region_name(mesh, mesh.cells[cell].region) + ")";
}

std::string face_text(const Mesh& mesh, Face_ref face) {
  std::ostringstream out;
  out << "face " << int{face.local_face} << " of " << cell_text(mesh, face.cell) << " {";
  const std::vector<std::uint32_t> vertices = face_vertices(mesh, face);
  for (std::size_t i = 0; i < vertices.size(); ++i) out << (i ? " " : "") << vertices[i];
  out << "}";
  return out.str();
}

/// Whether some cell has point p as a vertex: a point that no cell uses (an orphan node left in a file)
/// is named as such, because it is not a T-junction although it lies in a cell.
bool is_used(const Mesh& mesh, std::uint32_t p) {
  return std::any_of(mesh.cells.begin(), mesh.cells.end(), [&](const Cell& cell) {
    return std::find(cell.vertices.begin(), cell.vertices.end(), p) != cell.vertices.end();
  });
}

std::string size_text(const Rational& relative_size) {
  std::ostringstream out;
  out << "relative size " << relative_size.get_d();
  return out.str();
}

}  // namespace

std::string describe(const Mesh& mesh, const Delaunay_violation& v) {
  std::string text = cell_text(mesh, v.cell) + ": " + to_string(v.problem);
  if (v.point) text += ": " + detail::point_text(mesh, *v.point) + ", " + size_text(v.relative_size);
  return text;
}

std::string describe(const Mesh& mesh, const Theorem_4_violation& v) {
  std::string text = std::string(v.kind == Face_kind::boundary ? "boundary " : "interface ") + face_text(mesh, v.face);
  if (v.other_side) text += " against " + cell_text(mesh, v.other_side->cell);
  text += ": " + to_string(v.problem);
  if (v.point) text += ": " + detail::point_text(mesh, *v.point) + ", " + size_text(v.relative_size);
  return text;
}

std::string describe(const Mesh& mesh, const Conformity_violation& v) {
  std::string text = to_string(v.problem);
  if (v.declared_face) {
    text += ": declared face " + std::to_string(*v.declared_face) + " {";
    const std::vector<std::uint32_t>& vertices = mesh.surfaces[*v.declared_face].vertices;
    for (std::size_t i = 0; i < vertices.size(); ++i) text += (i ? " " : "") + std::to_string(vertices[i]);
    text += "} is no face of any cell";
  }
  if (!v.faces.empty()) {
    for (std::size_t i = 0; i < v.faces.size(); ++i) text += (i ? ", " : ": ") + face_text(mesh, v.faces[i]);
  } else {
    for (std::size_t i = 0; i < v.cells.size(); ++i) text += (i ? ", " : ": ") + cell_text(mesh, v.cells[i]);
  }
  if (v.point) text += (v.faces.empty() && v.cells.empty() ? ": " : ", ") + detail::point_text(mesh, *v.point);
  if (v.point && v.problem == Conformity_problem::hanging_point && !is_used(mesh, *v.point)) text += ", which no cell uses";
  if (v.other_point) text += " equals " + detail::point_text(mesh, *v.other_point);
  if (v.problem == Conformity_problem::inverted_cell || v.problem == Conformity_problem::flat_cell ||
      v.problem == Conformity_problem::non_convex_cell || v.problem == Conformity_problem::non_planar_face)
    text += ", signed volume " + to_exact_string(v.actual);
  if (v.region) text += ": " + region_name(mesh, *v.region);
  if (v.problem == Conformity_problem::region_volume_mismatch || v.problem == Conformity_problem::domain_volume_mismatch)
    text += ": expected " + to_exact_string(v.expected) + ", cells sum to " + to_exact_string(v.actual);
  return text;
}

std::string describe(const Mesh& mesh, const Voronoi_violation& v) {
  std::string text = cell_text(mesh, v.cell) + ": Voronoi vertex " + to_exact_string(v.vertex);
  if (v.found_in_cell) return text + " lies in " + cell_text(mesh, *v.found_in_cell) + ", outside its region";
  return text + " lies outside the mesh";
}

std::string describe(std::span<const Rational_point> points, const Hull_violation& v) {
  std::string text = "hull polygon {";
  for (std::size_t i = 0; i < v.polygon.size(); ++i) text += (i ? " " : "") + std::to_string(v.polygon[i]);
  return text + "}: point " + std::to_string(v.point) + " " + to_exact_string(points[v.point]) +
         " inside its diametral sphere, " + size_text(v.relative_size);
}

}  // namespace metree::check
