// Medit .mesh reader, ASCII (docs/formats.md, "Reading Medit"): keywords, each followed by its count and
// that many records of a known width. Cells keep their vertex order, which is Gmsh's: Gmsh writes and
// reads .mesh with its own node orderings, tetrahedra and hexahedra number alike in every format here.
#include <optional>

#include "metree/io.hpp"
#include "text.hpp"

namespace metree::io {
namespace {

using detail::Token_scanner;

using detail::max_count;

/// A keyword's record: its integers (or reals) per entry, and the cell type it holds, if any.
struct Record {
  std::string_view keyword;
  std::size_t values;  // numbers per record, the reference included
  bool reals;
  std::optional<Cell_type> cell;
};

constexpr Record records[] = {
    {"Edges", 3, false, {}},          {"Triangles", 4, false, {}},        {"Quadrilaterals", 5, false, {}},
    {"Tetrahedra", 5, false, Cell_type::tetrahedron}, {"Pyramids", 6, false, Cell_type::pyramid}, {"Prisms", 7, false, Cell_type::prism},
    {"Hexahedra", 9, false, Cell_type::hexahedron},   {"Corners", 1, false, {}},     {"Ridges", 1, false, {}},
    {"RequiredVertices", 1, false, {}}, {"RequiredEdges", 1, false, {}}, {"RequiredTriangles", 1, false, {}},
    {"RequiredQuadrilaterals", 1, false, {}}, {"Normals", 3, true, {}}, {"NormalAtVertices", 2, false, {}},
    {"Tangents", 3, true, {}},        {"TangentAtVertices", 2, false, {}}, {"TangentAtEdges", 3, false, {}}};

class Medit_reader {
 public:
  Medit_reader(std::string_view text, const std::string& file) : in_(text, file, true) {}

  Mesh read() {
    in_.expect("MeshVersionFormatted");
    const std::uint64_t version = in_.unsigned_integer("the format version", 4);
    if (version < 1 || version > 3) in_.fail("E1005", "MeshVersionFormatted " + std::to_string(version) + " (1, 2 or 3)");
    bool have_vertices = false;
    while (!in_.at_end()) {
      const std::string_view keyword = in_.next("a keyword");
      if (keyword == "End") break;
      if (keyword == "Dimension") read_dimension();
      else if (keyword == "Vertices") read_vertices(), have_vertices = true;
      else read_records(keyword);
    }
    if (!have_vertices) detail::fail(in_.file(), in_.line(), "E1004", "the file has no Vertices");
    if (mesh_.cells.empty()) detail::fail(in_.file(), in_.line(), "E1014", "the mesh has no Tetrahedra, Pyramids, Prisms or Hexahedra");
    mesh_.region_names = detail::Region_numbering::assign_unnamed(mesh_.cells, keys_);
    return std::move(mesh_);
  }

 private:
  void read_dimension() {
    const std::uint64_t dimension = in_.unsigned_integer("the dimension");
    if (dimension != 3) in_.fail("E1013", "the dimension must be 3, it is " + std::to_string(dimension));
  }

  void read_vertices() {
    if (!mesh_.points.empty()) in_.fail("E1008", "Vertices is given twice");
    const std::uint64_t n = in_.unsigned_integer("the number of vertices", max_count);
    for (std::uint64_t i = 0; i < n; ++i) {
      Rational_point p;
      for (auto& x : p) x = in_.number("a vertex coordinate");
      in_.integer("the vertex reference");
      mesh_.points.push_back(std::move(p));
    }
  }

  void read_records(std::string_view keyword) {
    const Record* record = nullptr;
    for (const Record& r : records)
      if (r.keyword == keyword) record = &r;
    if (!record)
      in_.fail(keyword.find("P2") != std::string_view::npos ? "E1007" : "E1004",
               "keyword " + detail::quoted_token(keyword) + " is not read (Vertices, Edges, Triangles, Quadrilaterals, Tetrahedra, Pyramids, "
               "Prisms, Hexahedra and the corner, ridge, required and normal lists are)");
    const std::uint64_t n = in_.unsigned_integer("the number of entries", max_count);
    const std::size_t corners = record->cell ? vertex_count(*record->cell) : 0;
    for (std::uint64_t e = 0; e < n; ++e) {
      if (!record->cell) {
        for (std::size_t k = 0; k < record->values; ++k) record->reals ? void(in_.number("a value")) : void(in_.integer("an index"));
        continue;
      }
      Cell cell{*record->cell, {}, 0};
      for (std::size_t k = 0; k < corners; ++k) {
        const std::uint64_t v = in_.unsigned_integer("a vertex index");
        if (v < 1 || v > mesh_.points.size())
          in_.fail("E1006", std::string(keyword) + " entry " + std::to_string(e + 1) + " names vertex " + std::to_string(v) + "; Vertices defines 1 to " +
                                std::to_string(mesh_.points.size()));
        cell.vertices.push_back(static_cast<std::uint32_t>(v - 1));
      }
      keys_.push_back(in_.integer("the reference"));
      mesh_.cells.push_back(std::move(cell));
    }
  }

  Token_scanner in_;
  Mesh mesh_;
  std::vector<std::int64_t> keys_;
};

}  // namespace

Mesh read_medit(std::string_view text, const std::string& file) { return Medit_reader(text, file).read(); }

}  // namespace metree::io
