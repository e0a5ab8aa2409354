#pragma once
// The io stage (docs/io.md, docs/formats.md): plain meshes (metree/kernel/mesh.hpp) to and from the files
// that other tools read - Gmsh MSH 4.1 and 2.2, VTK XML .vtu, VTK legacy .vtk, Medit .mesh, TetGen
// .node/.ele - and metree's own points.csv, which carries the exact coordinates that the decimal formats
// round.
//
// Writers return the file's text; nothing here touches the disk except the *_file functions and the two
// atomic writers. Readers take every coordinate exactly from its decimal text ("0.1" is 1/10) and turn
// foreign vertex orders (VTK's wedge, TetGen's tetrahedra) into Gmsh's, so that a positively oriented
// cell in the file is one in the Mesh. Every reader error is an Input_error
// `file:line: error[E10xx]: message` (the codes are listed in docs/formats.md); a file that cannot be
// read or written is an Io_error.
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "metree/kernel/box_data.hpp"
#include "metree/kernel/mesh.hpp"

namespace metree::io {

// --- Faces that the writers tag ------------------------------------------------------------------------

/// A face of exactly one cell (boundary) or of two cells of different regions (interface), by the
/// vertex sets of face_vertices. `face` is the side of the lower region for an interface face.
struct Tagged_face {
  Face_ref face;
  Face_kind kind;
  std::uint32_t region = 0;        ///< the cell's region (boundary) or the lower region (interface)
  std::uint32_t other_region = 0;  ///< the higher region (interface only)
};

/// The boundary and interface faces, in the order of the cells and their local faces.
std::vector<Tagged_face> tagged_faces(const Mesh& mesh);

// --- Writers --------------------------------------------------------------------------------------------

enum class Msh_version { v4_1, v2_2 };
/// "4.1", "2.2": the names of the command line's --msh-version and of summary.json.
const char* to_string(Msh_version version);

/// Gmsh MSH ASCII: nodes 1..N in point order, element tags 1..cells in cell order, one physical volume
/// per region named after it (tag region + 1), and physical surfaces "boundary:R" and "interface:A:B".
std::string write_msh(const Mesh& mesh, Msh_version version = Msh_version::v4_1);

/// A point data array of the .vtu, one value per point (for example net_doping, box_volume).
struct Point_data {
  std::string name;
  std::vector<double> values;
};

/// VTK XML UnstructuredGrid, ASCII: the points in order, cell data `region` (Int32) and field data
/// `region_names` (String), and the given point data arrays. Throws Internal_error when an array's
/// length is not the point count.
std::string write_vtu(const Mesh& mesh, const std::vector<Point_data>& point_data = {});

/// points.csv: `i,x,y,z,x_exact,y_exact,z_exact`, 0-based i, doubles with %.17g, exact values as p/q.
std::string write_points_csv(const Mesh& mesh);

/// volumes.csv: `i,region,volume,volume_exact`, one row per Box_data::volumes entry in its order; the
/// region by name, the volume as the nearest double with %.17g (it reads back as that double) and as p/q.
/// Throws Input_error for a point past the mesh's, or a region without a writable name free of commas.
std::string write_volumes_csv(const Mesh& mesh, const Box_data& data);
/// edges.csv: `i,j,region,coupling,coupling_exact`, one row per non-zero Box_data::couplings entry in its
/// order (i < j; degenerate edges have no row). Throws Input_error like write_volumes_csv, and for i >= j.
std::string write_edges_csv(const Mesh& mesh, const Box_data& data);

// --- Readers (the text of one file; `file` names it in messages) --------------------------------------

/// MSH 4.1 or 2.2, ASCII or binary in either byte order (the version and file type are read from
/// $MeshFormat), partitioned files (Gmsh -part) included. Volume elements (types 4, 5, 6, 7) become
/// cells in the order of their element tags; lower-dimensional elements are skipped. Regions are the
/// physical volumes in increasing tag order, named by $PhysicalNames ("region <tag>" when unnamed).
Mesh read_msh(std::string_view text, const std::string& file);

/// VTK XML UnstructuredGrid: data arrays ASCII, inline base64 or appended (raw or base64), zlib-compressed
/// or not, header type UInt32 or UInt64, either byte order. VTK cell types 10, 12, 13, 14; vertices, lines,
/// triangles and quadrangles are skipped. Regions from the cell data `region` (all 0 without it; or else
/// gmsh:physical, medit:ref, CellEntityIds), names from the field data `region_names` when present.
Mesh read_vtu(std::string_view text, const std::string& file);

/// VTK legacy .vtk, DATASET UNSTRUCTURED_GRID, ASCII or BINARY, VTK 5.1's OFFSETS/CONNECTIVITY layout or
/// the older CELLS list. Cells and regions as read_vtu (cell data SCALARS or FIELD arrays).
Mesh read_vtk(std::string_view text, const std::string& file);

/// Medit .mesh (ASCII): Vertices, and Tetrahedra, Hexahedra, Prisms, Pyramids as cells whose reference
/// is the region key ("region <ref>"); Edges, Triangles, Quadrilaterals and the other keywords skipped.
Mesh read_medit(std::string_view text, const std::string& file);

/// TetGen .node and .ele (4 or 10 nodes per tetrahedron; the first 4 are used). The first element
/// attribute, when present, is the region (regions in increasing attribute order, named "region <a>").
/// With a .face file (`face_file` not empty), its triangles and markers become Mesh::surfaces; the two
/// adjacent-tetrahedron columns that `-nn` adds are read and ignored.
Mesh read_tetgen(std::string_view node_text, const std::string& node_file, std::string_view ele_text,
                 const std::string& ele_file, std::string_view face_text = {}, const std::string& face_file = {});

/// The exact columns of a points.csv, in row order.
std::vector<Rational_point> read_points_csv(std::string_view text, const std::string& file);

// Box_volume and Edge_coupling are plain data: metree/kernel/box_data.hpp.

/// The rows of volumes.csv and edges.csv for `mesh` (points by index, regions by name; E1030, E1031).
std::vector<Box_volume> read_volumes_csv(std::string_view text, const std::string& file, const Mesh& mesh);
std::vector<Edge_coupling> read_edges_csv(std::string_view text, const std::string& file, const Mesh& mesh);

// --- Files ---------------------------------------------------------------------------------------------

/// The whole file. Throws Io_error when it cannot be opened or read.
std::string read_file(const std::filesystem::path& path);

/// Reads a mesh by its extension: .msh, .vtu, .vtk, .mesh, .node or .ele (the other of the pair beside it). When a
/// points.csv sits in the same directory, its exact coordinates replace the file's (E1022 when its rows
/// do not match the mesh's points).
Mesh read_mesh_file(const std::filesystem::path& path);

/// Writes `contents` to a temporary file in the same directory, then renames it over `path`: readers see
/// the old file or the new one, never a part. Throws Io_error; nothing is left behind on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

/// Writes every file into a new temporary directory beside `dir`, then puts it in `dir`'s place. On any
/// error the temporary directory is removed and an existing `dir` is untouched (Io_error). On success an
/// existing `dir` is replaced (moved aside, then removed).
void write_directory_atomically(const std::filesystem::path& dir, const std::map<std::string, std::string>& files);

}  // namespace metree::io
