// Exact helpers of the checkers: spanning vertices, convexity and orientation of a cell, face planes,
// grouping of faces by vertex set, and the validation of plain mesh data.
#include "exact.hpp"

#include <algorithm>
#include <limits>

#include "metree/kernel/errors.hpp"

namespace metree::check {

void validate_mesh(const Mesh& mesh) {
  constexpr std::size_t max_index = std::numeric_limits<std::uint32_t>::max();
  if (mesh.points.size() > max_index || mesh.cells.size() > max_index)
    throw Input_error("mesh has more than 2^32 - 1 points or cells");
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
    const Cell& cell = mesh.cells[c];
    const std::string where = "cell " + std::to_string(c);
    const auto type = static_cast<unsigned>(cell.type);
    if (type > static_cast<unsigned>(Cell_type::hexahedron))
      throw Input_error(where + ": unknown cell type " + std::to_string(type));
    if (cell.vertices.size() != vertex_count(cell.type))
      throw Input_error(where + ": a " + std::string(metree::to_string(cell.type)) + " has " +
                        std::to_string(vertex_count(cell.type)) + " vertices, not " + std::to_string(cell.vertices.size()));
    for (std::uint32_t v : cell.vertices)
      if (v >= mesh.points.size())
        throw Input_error(where + ": vertex index " + std::to_string(v) + " out of range (the mesh has " +
                          std::to_string(mesh.points.size()) + " points)");
    if (!mesh.region_names.empty() && cell.region >= mesh.region_names.size())
      throw Input_error(where + ": region " + std::to_string(cell.region) + " out of range (the mesh names " +
                        std::to_string(mesh.region_names.size()) + " regions)");
  }
  for (std::size_t f = 0; f < mesh.surfaces.size(); ++f) {
    const Surface_face& face = mesh.surfaces[f];
    const std::string where = "declared face " + std::to_string(f);
    if (face.vertices.size() != 3 && face.vertices.size() != 4)
      throw Input_error(where + ": a face has 3 or 4 vertices, not " + std::to_string(face.vertices.size()));
    for (std::uint32_t v : face.vertices)
      if (v >= mesh.points.size())
        throw Input_error(where + ": vertex index " + std::to_string(v) + " out of range (the mesh has " +
                          std::to_string(mesh.points.size()) + " points)");
  }
}

std::vector<std::uint32_t> face_vertices(const Mesh& mesh, Face_ref face) {
  if (face.cell >= mesh.cells.size() || face.local_face >= cell_faces(mesh.cells[face.cell].type).size() ||
      mesh.cells[face.cell].vertices.size() != vertex_count(mesh.cells[face.cell].type))
    throw Input_error("face " + std::to_string(face.local_face) + " of cell " + std::to_string(face.cell) + " does not exist");
  const Cell& cell = mesh.cells[face.cell];
  const Local_face& local = cell_faces(cell.type)[face.local_face];
  std::vector<std::uint32_t> vertices;
  for (std::size_t i = 0; i < local.size; ++i) vertices.push_back(cell.vertices[local.vertices[i]]);
  return vertices;
}

}  // namespace metree::check

namespace metree::check::detail {

std::optional<std::array<std::size_t, 4>> spanning_vertices(const Mesh& mesh, std::uint32_t cell) {
  const std::size_t n = mesh.cells[cell].vertices.size();
  std::array<std::size_t, 4> chosen{0, 0, 0, 0};
  std::size_t found = 1;
  for (std::size_t i = 1; i < n && found < 4; ++i) {
    const Point_3 p = to_cgal(vertex(mesh, cell, i));
    const Point_3 a = to_cgal(vertex(mesh, cell, chosen[0]));
    bool independent = false;
    if (found == 1) independent = p != a;
    else if (found == 2) independent = !CGAL::collinear(a, to_cgal(vertex(mesh, cell, chosen[1])), p);
    else independent = !CGAL::coplanar(a, to_cgal(vertex(mesh, cell, chosen[1])), to_cgal(vertex(mesh, cell, chosen[2])), p);
    if (independent) chosen[found++] = i;
  }
  if (found < 4) return std::nullopt;
  return chosen;
}

std::vector<Plane_3> outward_planes(const Mesh& mesh, std::uint32_t cell) {
  std::vector<Plane_3> planes;
  for (const Local_face& face : cell_faces(mesh.cells[cell].type))
    planes.emplace_back(to_cgal(vertex(mesh, cell, face.vertices[0])), to_cgal(vertex(mesh, cell, face.vertices[1])),
                        to_cgal(vertex(mesh, cell, face.vertices[2])));
  return planes;
}

bool is_convex_positive(const Mesh& mesh, std::uint32_t cell) {
  const Cell& c = mesh.cells[cell];
  for (const Local_face& face : cell_faces(c.type)) {
    const auto on_face = [&](std::size_t local) {
      return std::find(face.vertices.begin(), face.vertices.begin() + face.size, local) != face.vertices.begin() + face.size;
    };
    for (std::size_t k = 0; k < face.size; ++k) {
      // Every consecutive triple of the face: a reflex or collinear corner of a quadrilateral, or a
      // non-planar one, turns some triple's plane so that a vertex is no longer strictly inside.
      // The plane's positive side is where orientation(a, b, d, p) is positive: outside.
      const Plane_3 plane(to_cgal(vertex(mesh, cell, face.vertices[k])), to_cgal(vertex(mesh, cell, face.vertices[(k + 1) % face.size])),
                          to_cgal(vertex(mesh, cell, face.vertices[(k + 2) % face.size])));
      if (plane.is_degenerate()) return false;  // collinear corner or repeated vertex
      for (std::size_t v = 0; v < c.vertices.size(); ++v) {
        const CGAL::Oriented_side side = plane.oriented_side(to_cgal(vertex(mesh, cell, v)));
        if (on_face(v)) {
          if (side != CGAL::ON_ORIENTED_BOUNDARY) return false;
        } else if (side != CGAL::ON_NEGATIVE_SIDE) {
          return false;
        }
      }
    }
  }
  return true;
}

int side_of_convex(const std::vector<Plane_3>& planes, const Point_3& p) {
  int side = -1;
  for (const Plane_3& plane : planes) {
    const CGAL::Oriented_side s = plane.oriented_side(p);
    if (s == CGAL::ON_POSITIVE_SIDE) return 1;
    if (s == CGAL::ON_ORIENTED_BOUNDARY) side = 0;
  }
  return side;
}

std::vector<Face_group> group_faces(const Mesh& mesh) {
  struct Entry {
    std::array<std::uint32_t, 4> key;  // sorted vertices, padded with the largest index
    Face_ref face;
  };
  std::vector<Entry> entries;
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c) {
    const auto faces = cell_faces(mesh.cells[c].type);
    for (std::size_t f = 0; f < faces.size(); ++f) {
      Entry entry{{std::numeric_limits<std::uint32_t>::max(), std::numeric_limits<std::uint32_t>::max(),
                   std::numeric_limits<std::uint32_t>::max(), std::numeric_limits<std::uint32_t>::max()},
                  Face_ref{c, static_cast<std::uint8_t>(f)}};
      std::vector<std::uint32_t> sorted;
      for (std::size_t i = 0; i < faces[f].size; ++i) sorted.push_back(mesh.cells[c].vertices[faces[f].vertices[i]]);
      std::sort(sorted.begin(), sorted.end());
      std::copy(sorted.begin(), sorted.end(), entry.key.begin());
      entries.push_back(entry);
    }
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.key != b.key ? a.key < b.key : (a.face.cell != b.face.cell ? a.face.cell < b.face.cell : a.face.local_face < b.face.local_face);
  });
  std::vector<Face_group> groups;
  for (std::size_t i = 0; i < entries.size();) {
    Face_group group;
    for (std::uint32_t v : entries[i].key)
      if (v != std::numeric_limits<std::uint32_t>::max()) group.sorted_vertices.push_back(v);
    std::size_t j = i;
    for (; j < entries.size() && entries[j].key == entries[i].key; ++j) group.faces.push_back(entries[j].face);
    groups.push_back(std::move(group));
    i = j;
  }
  return groups;
}

std::string point_text(const Rational_point& p) {
  return "(" + to_exact_string(p[0]) + ", " + to_exact_string(p[1]) + ", " + to_exact_string(p[2]) + ")";
}

std::string point_text(const Mesh& mesh, std::uint32_t point) {
  return "point " + std::to_string(point) + " " + point_text(mesh.points[point]);
}

}  // namespace metree::check::detail
