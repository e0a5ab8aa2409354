#pragma once
// VTK's linear cells against Gmsh's node orderings (metree/kernel/mesh.hpp). Tetrahedron, hexahedron and
// pyramid number their vertices alike. VTK's wedge runs its triangles the other way: vtkWedge's
// parametric corners are 0 (0,0,0), 1 (0,1,0), 2 (1,0,0), 3 (0,0,1), 4 (0,1,1), 5 (1,0,1), so the normal of
// its triangle (0,1,2) points away from (3,4,5), where Gmsh's points towards it. Swapping 1 and 2, 4 and 5
// converts either way (meshio's vtk_to_meshio_order does the same).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "metree/kernel/mesh.hpp"

namespace metree::io {

/// Position i of a VTK cell holds Gmsh vertex vtk_order(type)[i] (an involution, so also the inverse).
constexpr std::array<std::uint8_t, 8> vtk_order(Cell_type type) {
  if (type == Cell_type::prism) return {0, 2, 1, 3, 5, 4, 6, 7};
  return {0, 1, 2, 3, 4, 5, 6, 7};
}

constexpr int vtk_cell_type(Cell_type type) {
  switch (type) {
    case Cell_type::tetrahedron: return 10;
    case Cell_type::hexahedron: return 12;
    case Cell_type::prism: return 13;
    case Cell_type::pyramid: return 14;
  }
  return 0;
}

constexpr std::optional<Cell_type> cell_type_of_vtk(long type) {
  for (Cell_type t : all_cell_types)
    if (vtk_cell_type(t) == type) return t;
  return std::nullopt;
}

/// The cells of a VTK unstructured grid, as both VTK formats give them: `ends[c]` is where cell c's
/// vertices end in `connectivity` (VTK 9's offsets without the leading 0). The lines name the arrays in
/// messages.
struct Vtk_cells {
  std::vector<std::int64_t> connectivity, ends, types;
  int connectivity_line = 0, ends_line = 0, types_line = 0;
};

/// Appends the volume cells (VTK types 10, 12, 13, 14) to mesh.cells in Gmsh order, region 0, and
/// returns for each the index of its cell in the file. Linear cells of dimension 0 to 2 (and quadratic
/// edges, triangles and quadrangles) are skipped, as the MSH reader skips them; any other type is E1007,
/// a vertex outside the mesh's points E1006, offsets that do not fit E1009.
std::vector<std::size_t> append_vtk_cells(Mesh& mesh, const Vtk_cells& cells, const std::string& file);

/// Regions by index into `name_bytes`, VTK's field data region_names (each name's bytes, then 0; metree
/// writes them typed UInt8 or unsigned_char): E1012 for a bad name list, E1006 for an index past it.
void assign_named_regions(Mesh& mesh, const std::vector<std::int64_t>& keys, const std::vector<std::int64_t>& name_bytes, const std::string& file,
                          int names_line, int keys_line);

}  // namespace metree::io
