// VTK cells to metree's cells (vtk_order.hpp), shared by the .vtu and legacy .vtk readers.
#include "text.hpp"
#include "vtk_order.hpp"

namespace metree::io {
namespace {

/// Vertex counts of the VTK types that are skipped: 0 for the poly types, which take any number.
std::optional<std::size_t> skipped_vertex_count(std::int64_t type) {
  switch (type) {
    case 1: return 1;   // vertex
    case 3: return 2;   // line
    case 5: return 3;   // triangle
    case 8: case 9: return 4;  // pixel, quadrangle
    case 2: case 4: case 6: case 7: return 0;  // poly-vertex, poly-line, triangle strip, polygon
    case 21: return 3;  // quadratic edge
    case 22: return 6;  // quadratic triangle
    case 23: return 8;  // quadratic quadrangle
    case 28: return 9;  // biquadratic quadrangle
    default: return std::nullopt;
  }
}

}  // namespace

std::vector<std::size_t> append_vtk_cells(Mesh& mesh, const Vtk_cells& cells, const std::string& file) {
  const std::size_t points = mesh.points.size();
  if (cells.ends.size() != cells.types.size())
    detail::fail(file, cells.types_line, "E1009", "there are " + std::to_string(cells.types.size()) + " cell types for " + std::to_string(cells.ends.size()) + " cells");
  std::vector<std::size_t> kept;
  std::size_t begin = 0;
  for (std::size_t c = 0; c < cells.ends.size(); ++c) {
    const auto type = cell_type_of_vtk(static_cast<long>(cells.types[c]));
    const auto skipped = skipped_vertex_count(cells.types[c]);
    if (!type && !skipped)
      detail::fail(file, cells.types_line, "E1007", "cell " + std::to_string(c) + " has VTK type " + std::to_string(cells.types[c]) +
                                                        "; metree reads 10 (tetrahedron), 12 (hexahedron), 13 (wedge), 14 (pyramid) and skips "
                                                        "vertices, lines, triangles and quadrangles");
    const std::size_t expected = type ? vertex_count(*type) : *skipped;
    const auto end = static_cast<std::uint64_t>(cells.ends[c]);
    if (cells.ends[c] < 0 || end < begin || end > cells.connectivity.size() || (expected != 0 ? end - begin != expected : end == begin))
      detail::fail(file, cells.ends_line, "E1009", "cell " + std::to_string(c) + ": its offset " + std::to_string(cells.ends[c]) + " does not leave " +
                                                       (expected != 0 ? std::to_string(expected) : std::string("some")) + " vertices for a " +
                                                       (type ? to_string(*type) : "cell of VTK type " + std::to_string(cells.types[c])));
    for (std::size_t i = begin; i < end; ++i)
      if (cells.connectivity[i] < 0 || static_cast<std::uint64_t>(cells.connectivity[i]) >= points)
        detail::fail(file, cells.connectivity_line, "E1006", "cell " + std::to_string(c) + " names point " + std::to_string(cells.connectivity[i]) +
                                                                 "; the mesh has " + std::to_string(points));
    if (type) {
      Cell cell{*type, {}, 0};
      const auto order = vtk_order(*type);
      for (std::size_t i = 0; i < expected; ++i) cell.vertices.push_back(static_cast<std::uint32_t>(cells.connectivity[begin + order[i]]));
      mesh.cells.push_back(std::move(cell));
      kept.push_back(c);
    }
    begin = static_cast<std::size_t>(end);
  }
  if (begin != cells.connectivity.size())
    detail::fail(file, cells.ends_line, "E1009", "the connectivity holds " + std::to_string(cells.connectivity.size()) + " entries, the offsets use " +
                                                     std::to_string(begin));
  return kept;
}

void assign_named_regions(Mesh& mesh, const std::vector<std::int64_t>& keys, const std::vector<std::int64_t>& name_bytes, const std::string& file,
                          int names_line, int keys_line) {
  std::string name;
  for (std::int64_t byte : name_bytes) {
    if (byte < 0 || byte > 255) detail::fail(file, names_line, "E1012", "region_names holds " + std::to_string(byte) + ", not a byte");
    if (byte != 0) {
      name += static_cast<char>(byte);
      continue;
    }
    if (!detail::is_writable_name(name))
      detail::fail(file, names_line, "E1012", "region name " + detail::quoted_token(name) + " is empty or holds a '\"' or a control character");
    mesh.region_names.push_back(name);
    name.clear();
  }
  if (!name.empty()) detail::fail(file, names_line, "E1012", "region_names does not end with a 0 byte");
  for (std::size_t c = 0; c < keys.size(); ++c) {
    if (keys[c] < 0 || static_cast<std::uint64_t>(keys[c]) >= mesh.region_names.size())
      detail::fail(file, keys_line, "E1006", "cell " + std::to_string(c) + " has region " + std::to_string(keys[c]) + " but region_names names " +
                                                 std::to_string(mesh.region_names.size()));
    mesh.cells[c].region = static_cast<std::uint32_t>(keys[c]);
  }
}

}  // namespace metree::io
