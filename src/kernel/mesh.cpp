// Plain mesh data (metree/kernel/mesh.hpp): the validation every reader of a foreign mesh starts with, and
// the vertices of a face.
#include "metree/kernel/mesh.hpp"

#include <algorithm>
#include <limits>
#include <tuple>

#include "metree/kernel/bucket_sort.hpp"
#include "metree/kernel/errors.hpp"

namespace metree {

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

std::vector<Keyed_face> faces_by_vertex_set(const Mesh& mesh) {
  const auto each_face = [&mesh](const auto& visit) {
    for (std::uint32_t c = 0; c < mesh.cells.size(); ++c) {
      const Cell& cell = mesh.cells[c];
      if (cell.vertices.size() != vertex_count(cell.type))
        throw Input_error("cell " + std::to_string(c) + " has the wrong number of vertices for its type");
      const auto local = cell_faces(cell.type);
      for (std::uint8_t f = 0; f < local.size(); ++f) {
        Keyed_face face{{local[f].size, 0, 0, 0, 0}, {c, f}};
        for (std::size_t i = 0; i < local[f].size; ++i) {  // insertion sort into key[1 .. size]
          const std::uint32_t v = cell.vertices[local[f].vertices[i]];
          std::size_t j = i + 1;
          for (; j > 1 && face.key[j - 1] > v; --j) face.key[j] = face.key[j - 1];
          face.key[j] = v;
        }
        visit(face);
      }
    }
  };
  // By the smallest vertex (key[1]), the cells' order kept in each bucket, then by key and face.
  return bucket_sorted<Keyed_face>(mesh.points.size(), each_face, [](const Keyed_face& f) { return std::size_t{f.key[1]}; },
                                   [](const Keyed_face& x, const Keyed_face& y) {
                                     return std::tie(x.key, x.face.cell, x.face.local_face) < std::tie(y.key, y.face.cell, y.face.local_face);
                                   });
}

}  // namespace metree
