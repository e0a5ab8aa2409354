#pragma once
// Plain mesh data: exact points, cells that index them, region names. What tessellation produces, what
// io writes and reads, and what the checkers (metree/check.hpp) judge - ours or any other tool's mesh.
//
// Cell vertex lists follow Gmsh's node orderings (the Gmsh reference manual, "Node ordering"), so a
// cell can be written to MSH as is. In the reference cells below, vertex i sits at the listed corner:
//
//   tetrahedron (Gmsh type 4)      0 (0,0,0)  1 (1,0,0)  2 (0,1,0)  3 (0,0,1)
//   hexahedron  (Gmsh type 5)      0 (0,0,0)  1 (1,0,0)  2 (1,1,0)  3 (0,1,0)
//                                  4 (0,0,1)  5 (1,0,1)  6 (1,1,1)  7 (0,1,1)
//   prism       (Gmsh type 6)      0 (0,0,0)  1 (1,0,0)  2 (0,1,0)
//                                  3 (0,0,1)  4 (1,0,1)  5 (0,1,1)
//   pyramid     (Gmsh type 7)      0 (0,0,0)  1 (1,0,0)  2 (1,1,0)  3 (0,1,0)  4 apex above the base
//
// A cell is positively oriented when it is an orientation-preserving image of its reference cell; then
// every face in `cell_faces` below runs counter-clockwise seen from outside (its right-hand normal points
// out of the cell). Meshes written by Gmsh are positively oriented in this sense; other formats (VTK's
// wedge, TetGen's tetrahedra) may number differently and are converted by io, not here.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "metree/kernel/polytope.hpp"

namespace metree {

enum class Cell_type : std::uint8_t { tetrahedron, pyramid, prism, hexahedron };

inline constexpr std::array<Cell_type, 4> all_cell_types{Cell_type::tetrahedron, Cell_type::pyramid, Cell_type::prism,
                                                         Cell_type::hexahedron};

/// One cell: its type, its vertices (indices into Mesh::points, Gmsh order, vertex_count(type) of them)
/// and its region (an index into Mesh::region_names when that list is not empty).
struct Cell {
  Cell_type type = Cell_type::tetrahedron;
  std::vector<std::uint32_t> vertices;
  std::uint32_t region = 0;

  friend bool operator==(const Cell&, const Cell&) = default;
};

/// A face that the mesh file itself declares (TetGen's .face): its vertices (3) and the file's marker.
/// The checkers require every declared face to be a face of a cell, and treat a declared face with a
/// non-zero marker between two cells of one region as an interface: a facet of the input that the
/// mesher had to keep, such as a material boundary of a TetGen run without region attributes.
struct Surface_face {
  std::vector<std::uint32_t> vertices;
  std::int64_t marker = 0;
  friend bool operator==(const Surface_face&, const Surface_face&) = default;
};

struct Mesh {
  std::vector<Rational_point> points;
  std::vector<Cell> cells;
  std::vector<std::string> region_names;
  std::vector<Surface_face> surfaces;  ///< declared faces; empty for most formats

  friend bool operator==(const Mesh&, const Mesh&) = default;
};

/// "tetrahedron", "pyramid", "prism", "hexahedron".
constexpr const char* to_string(Cell_type type) {
  switch (type) {
    case Cell_type::tetrahedron: return "tetrahedron";
    case Cell_type::pyramid: return "pyramid";
    case Cell_type::prism: return "prism";
    case Cell_type::hexahedron: return "hexahedron";
  }
  return "?";
}

constexpr std::size_t vertex_count(Cell_type type) {
  switch (type) {
    case Cell_type::tetrahedron: return 4;
    case Cell_type::pyramid: return 5;
    case Cell_type::prism: return 6;
    case Cell_type::hexahedron: return 8;
  }
  return 0;
}

/// Gmsh's element type number (MSH 2.2 and 4.1): 4 tet, 5 hex, 6 prism, 7 pyramid.
constexpr int gmsh_element_type(Cell_type type) {
  switch (type) {
    case Cell_type::tetrahedron: return 4;
    case Cell_type::pyramid: return 7;
    case Cell_type::prism: return 6;
    case Cell_type::hexahedron: return 5;
  }
  return 0;
}

/// A face of a cell as local vertex numbers (positions in Cell::vertices), counter-clockwise seen from
/// outside a positively oriented cell. `size` is 3 (triangle) or 4 (quadrilateral); unused slots are 0.
struct Local_face {
  std::uint8_t size;
  std::array<std::uint8_t, 4> vertices;
};

namespace detail {
inline constexpr std::array<Local_face, 4> tetrahedron_faces{{
    {3, {0, 2, 1, 0}}, {3, {0, 1, 3, 0}}, {3, {0, 3, 2, 0}}, {3, {1, 2, 3, 0}}}};
inline constexpr std::array<Local_face, 5> pyramid_faces{{
    {4, {0, 3, 2, 1}}, {3, {0, 1, 4, 0}}, {3, {1, 2, 4, 0}}, {3, {2, 3, 4, 0}}, {3, {3, 0, 4, 0}}}};
inline constexpr std::array<Local_face, 5> prism_faces{{
    {3, {0, 2, 1, 0}}, {3, {3, 4, 5, 0}}, {4, {0, 1, 4, 3}}, {4, {1, 2, 5, 4}}, {4, {2, 0, 3, 5}}}};
inline constexpr std::array<Local_face, 6> hexahedron_faces{{
    {4, {0, 3, 2, 1}}, {4, {4, 5, 6, 7}}, {4, {0, 1, 5, 4}}, {4, {1, 2, 6, 5}}, {4, {2, 3, 7, 6}}, {4, {3, 0, 4, 7}}}};
}  // namespace detail

/// The one table of faces per cell type (outward orientation, see above).
constexpr std::span<const Local_face> cell_faces(Cell_type type) {
  switch (type) {
    case Cell_type::tetrahedron: return detail::tetrahedron_faces;
    case Cell_type::pyramid: return detail::pyramid_faces;
    case Cell_type::prism: return detail::prism_faces;
    case Cell_type::hexahedron: return detail::hexahedron_faces;
  }
  return {};
}

/// A face of a mesh: face `local_face` of cell_faces(cells[cell].type).
struct Face_ref {
  std::uint32_t cell = 0;
  std::uint8_t local_face = 0;
  friend bool operator==(const Face_ref&, const Face_ref&) = default;
};

/// A face with its vertex set as a key: the vertex count, then the vertices in increasing order (the
/// unused slot 0). Faces with the same vertex set have the same key.
struct Keyed_face {
  std::array<std::uint32_t, 5> key;
  Face_ref face;
};

/// Every face of every cell, grouped by vertex set: the faces of a group are consecutive and in the
/// order of their cells and local faces; the groups are ordered by their smallest vertex, then by key.
/// Linear: a counting sort by the smallest vertex, then a sort of the few faces around each vertex.
/// \throws Input_error for a cell with a wrong vertex count for its type.
std::vector<Keyed_face> faces_by_vertex_set(const Mesh& mesh);

/// Calls visit(first, end) for each group of `faces`, a result of faces_by_vertex_set, in order: the
/// faces [first, end) are those of one vertex set.
template <class Visit>
void for_each_face_group(const std::vector<Keyed_face>& faces, Visit&& visit) {
  for (std::size_t first = 0, end = 0; first < faces.size(); first = end) {
    end = first + 1;
    while (end < faces.size() && faces[end].key == faces[first].key) ++end;
    visit(first, end);
  }
}

/// A face of exactly one cell is on the boundary; one of two cells of different regions (or declared
/// as an interface, Surface_face) is on an interface.
enum class Face_kind { boundary, interface };

/// The mesh vertex indices of a face, in the cell's outward order.
/// \throws Input_error when the face does not exist.
std::vector<std::uint32_t> face_vertices(const Mesh& mesh, Face_ref face);

/// Throws Input_error naming the first cell that has a wrong vertex count for its type, a vertex index
/// past the points, or a region past region_names (when the mesh names its regions), and the first
/// declared face with a wrong vertex count or index; also when the mesh has more than 2^32 - 1 points or
/// cells. Every stage that reads a Mesh it did not make calls it first.
void validate_mesh(const Mesh& mesh);

/// The name of a region: region_names[region], or "region <n>" when the mesh names none.
inline std::string region_name(const Mesh& mesh, std::uint32_t region) {
  if (region < mesh.region_names.size()) return mesh.region_names[region];
  return "region " + std::to_string(region);
}

}  // namespace metree
