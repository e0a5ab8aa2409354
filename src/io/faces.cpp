// Boundary and interface faces (docs/io.md): the faces that the MSH writer tags as physical surfaces.
#include <algorithm>
#include <tuple>
#include <utility>

#include "metree/io.hpp"

namespace metree::io {

std::vector<Tagged_face> tagged_faces(const Mesh& mesh) {
  const std::vector<Keyed_face> entries = faces_by_vertex_set(mesh);
  // Each vertex set once, by its first face in the order of the cells and their local faces; a set of
  // more than two faces is tagged nowhere (the mesh does not conform there, which the checkers report).
  std::vector<std::pair<Face_ref, Tagged_face>> found;  // with the group's first face
  for_each_face_group(entries, [&](std::size_t first, std::size_t end) {
    const Face_ref a = entries[first].face;
    if (end - first == 1) {
      found.emplace_back(a, Tagged_face{a, Face_kind::boundary, mesh.cells[a.cell].region, 0});
    } else if (end - first == 2) {
      const Face_ref b = entries[first + 1].face;
      const std::uint32_t ra = mesh.cells[a.cell].region, rb = mesh.cells[b.cell].region;
      if (ra != rb) found.emplace_back(a, Tagged_face{ra < rb ? a : b, Face_kind::interface, std::min(ra, rb), std::max(ra, rb)});
    }
  });
  std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) {
    return std::tie(x.first.cell, x.first.local_face) < std::tie(y.first.cell, y.first.local_face);
  });
  std::vector<Tagged_face> faces;
  faces.reserve(found.size());
  for (const auto& [first, face] : found) faces.push_back(face);
  return faces;
}

}  // namespace metree::io
