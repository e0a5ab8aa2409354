// TetGen .node/.ele reader (docs/formats.md, "Reading TetGen"). TetGen 1.5 writes its tetrahedra
// positively oriented in Gmsh's sense (the fourth corner on the left-hand side of the first three, as
// tests/io checks on its output), so the corners are taken as they are.
#include "metree/io.hpp"
#include "text.hpp"

namespace metree::io {

namespace {

/// The rows of a .face file: `<face> <a> <b> <c> [marker] [adjacent tetrahedron x 2]` under the header
/// `<faces> <marker flag>`. The point numbers are those of the .node file (from `first`).
void read_faces(std::string_view text, const std::string& file, std::int64_t first, std::uint64_t points, Mesh& mesh) {
  detail::Token_scanner faces(text, file, true);
  const std::uint64_t n = faces.unsigned_integer("the number of faces", detail::max_count);
  const std::uint64_t markers = faces.unsigned_integer("the boundary marker flag (0 or 1)", 1);
  for (std::uint64_t i = 0; i < n; ++i) {
    faces.integer("a face number");
    const int line = faces.line();
    Surface_face face;
    for (int k = 0; k < 3; ++k) {
      const std::int64_t v = faces.integer("a point number");
      if (v < first || v - first >= static_cast<std::int64_t>(points))
        faces.fail("E1006", "face " + std::to_string(i) + " uses point " + std::to_string(v) + ", which the .node file does not define");
      face.vertices.push_back(static_cast<std::uint32_t>(v - first));
    }
    if (markers) face.marker = faces.integer("a boundary marker");
    // -nn adds the two adjacent tetrahedra on the same line: read them so that they are not taken
    // for the next face.
    if (!faces.at_end() && faces.peek_line() == line) {
      faces.integer("an adjacent tetrahedron");
      faces.integer("an adjacent tetrahedron");
    }
    mesh.surfaces.push_back(std::move(face));
  }
  if (!faces.at_end()) {
    faces.next("the end of the file");  // the line of the first extra token, for the message
    faces.fail("E1009", "more than the " + std::to_string(n) + " faces the header declares");
  }
}

}  // namespace

Mesh read_tetgen(std::string_view node_text, const std::string& node_file, std::string_view ele_text, const std::string& ele_file,
                 std::string_view face_text, const std::string& face_file) {
  Mesh mesh;
  detail::Token_scanner nodes(node_text, node_file, true);
  const std::uint64_t n = nodes.unsigned_integer("the number of points", detail::max_count);
  if (nodes.unsigned_integer("the dimension", 3) != 3) nodes.fail("E1013", "the dimension must be 3");
  const std::uint64_t point_attributes = nodes.unsigned_integer("the number of point attributes", 1024);
  const std::uint64_t markers = nodes.unsigned_integer("the boundary marker flag (0 or 1)", 1);
  std::int64_t first = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    const std::int64_t number = nodes.integer("a point number");
    if (i == 0) first = number;
    if (i == 0 && number != 0 && number != 1) nodes.fail("E1013", "point numbers start at 0 or 1, not " + std::to_string(number));
    if (number != first + static_cast<std::int64_t>(i))
      nodes.fail("E1008", "point " + std::to_string(number) + " where point " + std::to_string(first + static_cast<std::int64_t>(i)) + " was expected");
    Rational_point p;
    for (auto& x : p) x = nodes.number("a coordinate");
    mesh.points.push_back(p);
    for (std::uint64_t a = 0; a < point_attributes + markers; ++a) nodes.number("a point attribute or marker");
  }
  if (!nodes.at_end()) {
    nodes.next("the end of the file");  // the line of the first extra token, for the message
    nodes.fail("E1009", "more than the " + std::to_string(n) + " points the header declares");
  }

  detail::Token_scanner elements(ele_text, ele_file, true);
  const std::uint64_t m = elements.unsigned_integer("the number of tetrahedra", detail::max_count);
  const std::uint64_t corners = elements.unsigned_integer("the nodes per tetrahedron", 10);
  if (corners != 4 && corners != 10) elements.fail("E1013", "nodes per tetrahedron must be 4 or 10, not " + std::to_string(corners));
  const std::uint64_t attributes = elements.unsigned_integer("the number of attributes", 1024);
  detail::Region_numbering regions;
  std::vector<std::int64_t> keys;
  for (std::uint64_t t = 0; t < m; ++t) {
    elements.integer("a tetrahedron number");
    Cell cell{Cell_type::tetrahedron, {}, 0};
    for (std::uint64_t k = 0; k < corners; ++k) {
      const std::int64_t v = elements.integer("a point number");
      if (v < first || v - first >= static_cast<std::int64_t>(n))
        elements.fail("E1006", "tetrahedron " + std::to_string(t) + " uses point " + std::to_string(v) + ", which the .node file does not define");
      if (k < 4) cell.vertices.push_back(static_cast<std::uint32_t>(v - first));  // the corners; -o2 adds edge midpoints
    }
    std::int64_t key = 0;
    for (std::uint64_t a = 0; a < attributes; ++a) {
      const std::int64_t value = elements.integer("a region attribute");
      if (a == 0) key = value;
    }
    regions.add(key);
    keys.push_back(key);
    mesh.cells.push_back(std::move(cell));
  }
  if (!elements.at_end()) {
    elements.next("the end of the file");  // the line of the first extra token, for the message
    elements.fail("E1009", "more than the " + std::to_string(m) + " tetrahedra the header declares");
  }
  if (mesh.cells.empty()) elements.fail("E1014", "the mesh has no tetrahedra");
  mesh.region_names = regions.assign(mesh.cells, keys);
  if (!face_file.empty()) read_faces(face_text, face_file, first, n, mesh);
  return mesh;
}

}  // namespace metree::io
