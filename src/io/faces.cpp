// Boundary and interface faces (docs/io.md): the faces that the MSH writer tags as physical surfaces.
#include <algorithm>
#include <map>

#include "metree/io.hpp"

namespace metree::io {

std::vector<Tagged_face> tagged_faces(const Mesh& mesh) {
  // Faces are identified by their vertex sets, as the checkers identify them (docs/check.md).
  std::map<std::vector<std::uint32_t>, std::vector<Face_ref>> sharing;
  std::vector<std::vector<std::uint32_t>> order;
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c)
    for (std::uint8_t f = 0; f < cell_faces(mesh.cells[c].type).size(); ++f) {
      std::vector<std::uint32_t> key = face_vertices(mesh, {c, f});
      std::sort(key.begin(), key.end());
      auto& cells = sharing[key];
      if (cells.empty()) order.push_back(key);
      cells.push_back({c, f});
    }
  std::vector<Tagged_face> faces;
  for (const auto& key : order) {
    const auto& refs = sharing.at(key);
    if (refs.size() == 1) {
      faces.push_back({refs[0], Face_kind::boundary, mesh.cells[refs[0].cell].region, 0});
    } else if (refs.size() == 2) {
      const std::uint32_t a = mesh.cells[refs[0].cell].region, b = mesh.cells[refs[1].cell].region;
      if (a == b) continue;
      const Face_ref lower = a < b ? refs[0] : refs[1];
      faces.push_back({lower, Face_kind::interface, std::min(a, b), std::max(a, b)});
    }
  }
  return faces;
}

}  // namespace metree::io
