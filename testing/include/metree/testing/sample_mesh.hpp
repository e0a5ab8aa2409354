#pragma once
// The io tests' sample: every cell type, three regions, boundary and interface faces of both shapes.
//
//        y
//        2 +-------+
//          | 2 prisms (oxide), split by the plane x - y = -1
//        1 +-------+-------+               +-------+
//          | hex   | 3 pyramids (oxide),   | 6 Kuhn tetrahedra (nitride),
//          | (si)  | apex (2,1,1)          | apart from the rest
//        0 +-------+-------+ x             +-------+
//          0       1       2               3       4        all cells span z in [0, 1]
#include "metree/testing/meshes.hpp"

namespace metree::testing {

inline Mesh sample_mesh() {
  Mesh mesh;
  mesh.region_names = {"silicon", "oxide", "nitride"};
  add_box(mesh, point(0, 0, 0), point(1, 1, 1), 0);
  const Rational_point apex = point(2, 1, 1);
  // Each base counter-clockwise seen from the apex.
  add_cell(mesh, Cell_type::pyramid, {point(1, 0, 0), point(1, 1, 0), point(1, 1, 1), point(1, 0, 1), apex}, 1);
  add_cell(mesh, Cell_type::pyramid, {point(1, 0, 0), point(1, 0, 1), point(2, 0, 1), point(2, 0, 0), apex}, 1);
  add_cell(mesh, Cell_type::pyramid, {point(1, 0, 0), point(2, 0, 0), point(2, 1, 0), point(1, 1, 0), apex}, 1);
  add_cell(mesh, Cell_type::prism, {point(0, 1, 0), point(1, 1, 0), point(1, 2, 0), point(0, 1, 1), point(1, 1, 1), point(1, 2, 1)}, 1);
  add_cell(mesh, Cell_type::prism, {point(0, 1, 0), point(1, 2, 0), point(0, 2, 0), point(0, 1, 1), point(1, 2, 1), point(0, 2, 1)}, 1);
  Mesh kuhn = cube_as_six_tetrahedra();
  for (const Cell& cell : kuhn.cells) {
    std::vector<Rational_point> corners;
    for (std::uint32_t v : cell.vertices) corners.push_back({kuhn.points[v][0] + 3, kuhn.points[v][1], kuhn.points[v][2]});
    add_cell(mesh, Cell_type::tetrahedron, corners, 2);
  }
  return mesh;
}

}  // namespace metree::testing
