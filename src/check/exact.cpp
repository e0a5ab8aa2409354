// Exact helpers of the checkers: spanning vertices, convexity and orientation of a cell, face planes,
// grouping of faces by vertex set.
#include "exact.hpp"

#include <algorithm>
#include <limits>

#include "metree/kernel/errors.hpp"

namespace metree::check::detail {

std::optional<std::array<std::size_t, 4>> spanning_vertices(const Mesh& mesh, std::uint32_t cell) {
  const std::size_t n = mesh.cells[cell].vertices.size();
  std::array<std::size_t, 4> chosen{0, 0, 0, 0};
  std::size_t found = 1;
  for (std::size_t i = 1; i < n && found < 4; ++i) {
    const Point_3 p = to_point_3(vertex(mesh, cell, i));
    const Point_3 a = to_point_3(vertex(mesh, cell, chosen[0]));
    bool independent = false;
    if (found == 1) independent = p != a;
    else if (found == 2) independent = !CGAL::collinear(a, to_point_3(vertex(mesh, cell, chosen[1])), p);
    else independent = !CGAL::coplanar(a, to_point_3(vertex(mesh, cell, chosen[1])), to_point_3(vertex(mesh, cell, chosen[2])), p);
    if (independent) chosen[found++] = i;
  }
  if (found < 4) return std::nullopt;
  return chosen;
}

std::vector<Plane_3> outward_planes(const Mesh& mesh, std::uint32_t cell) {
  std::vector<Plane_3> planes;
  for (const Local_face& face : cell_faces(mesh.cells[cell].type))
    planes.emplace_back(to_point_3(vertex(mesh, cell, face.vertices[0])), to_point_3(vertex(mesh, cell, face.vertices[1])),
                        to_point_3(vertex(mesh, cell, face.vertices[2])));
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
      const Plane_3 plane(to_point_3(vertex(mesh, cell, face.vertices[k])), to_point_3(vertex(mesh, cell, face.vertices[(k + 1) % face.size])),
                          to_point_3(vertex(mesh, cell, face.vertices[(k + 2) % face.size])));
      if (plane.is_degenerate()) return false;  // collinear corner or repeated vertex
      for (std::size_t v = 0; v < c.vertices.size(); ++v) {
        const CGAL::Oriented_side side = plane.oriented_side(to_point_3(vertex(mesh, cell, v)));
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

std::string point_text(const Mesh& mesh, std::uint32_t point) {
  return "point " + std::to_string(point) + " " + to_exact_string(mesh.points[point]);
}

}  // namespace metree::check::detail
