#pragma once
// VTK's linear cells against Gmsh's node orderings (metree/kernel/mesh.hpp). Tetrahedron, hexahedron and
// pyramid number their vertices alike. VTK's wedge runs its triangles the other way: vtkWedge's
// parametric corners are 0 (0,0,0), 1 (0,1,0), 2 (1,0,0), 3 (0,0,1), 4 (0,1,1), 5 (1,0,1), so the normal of
// its triangle (0,1,2) points away from (3,4,5), where Gmsh's points towards it. Swapping 1 and 2, 4 and 5
// converts either way (meshio's vtk_to_meshio_order does the same).
#include <array>
#include <cstdint>
#include <optional>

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

}  // namespace metree::io
