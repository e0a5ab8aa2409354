#pragma once
// Hand-made meshes for the checker tests, each small enough to verify on paper. Cells are given in Gmsh
// order; `add_tetrahedron` orients a tetrahedron positively so that tests can list its vertices freely.
#include <CGAL/Simple_cartesian.h>

#include <initializer_list>
#include <map>
#include <vector>

#include "metree/kernel/mesh.hpp"
#include "metree/kernel/number.hpp"

namespace metree::testing {

inline Rational_point point(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }

/// The index of `p` in mesh.points, appended when new.
inline std::uint32_t point_index(Mesh& mesh, const Rational_point& p) {
  for (std::uint32_t i = 0; i < mesh.points.size(); ++i)
    if (mesh.points[i] == p) return i;
  mesh.points.push_back(p);
  return static_cast<std::uint32_t>(mesh.points.size() - 1);
}

inline void add_cell(Mesh& mesh, Cell_type type, const std::vector<Rational_point>& corners, std::uint32_t region = 0) {
  Cell cell{type, {}, region};
  for (const Rational_point& p : corners) cell.vertices.push_back(point_index(mesh, p));
  mesh.cells.push_back(cell);
}

inline Point_3 cgal(const Rational_point& p) { return Point_3(p[0], p[1], p[2]); }

inline void add_tetrahedron(Mesh& mesh, Rational_point a, Rational_point b, const Rational_point& c, const Rational_point& d,
                            std::uint32_t region = 0) {
  if (CGAL::orientation(cgal(a), cgal(b), cgal(c), cgal(d)) == CGAL::NEGATIVE) std::swap(a, b);
  add_cell(mesh, Cell_type::tetrahedron, {a, b, c, d}, region);
}

/// The corners of the box [lo, hi] in Gmsh hexahedron order.
inline std::vector<Rational_point> box_corners(const Rational_point& lo, const Rational_point& hi) {
  return {{lo[0], lo[1], lo[2]}, {hi[0], lo[1], lo[2]}, {hi[0], hi[1], lo[2]}, {lo[0], hi[1], lo[2]},
          {lo[0], lo[1], hi[2]}, {hi[0], lo[1], hi[2]}, {hi[0], hi[1], hi[2]}, {lo[0], hi[1], hi[2]}};
}

inline void add_box(Mesh& mesh, const Rational_point& lo, const Rational_point& hi, std::uint32_t region = 0) {
  add_cell(mesh, Cell_type::hexahedron, box_corners(lo, hi), region);
}

/// The unit cube as one hexahedron.
inline Mesh cube_as_hexahedron() {
  Mesh mesh;
  add_box(mesh, point(0, 0, 0), point(1, 1, 1));
  return mesh;
}

/// The unit cube as Kuhn's six tetrahedra around the diagonal (0,0,0)-(1,1,1): one per order of the axes.
inline Mesh cube_as_six_tetrahedra() {
  Mesh mesh;
  const std::array<std::array<int, 3>, 6> orders{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const auto& order : orders) {
    std::array<long, 3> p{0, 0, 0};
    std::vector<Rational_point> path{point(0, 0, 0)};
    for (int axis : order) {
      p[static_cast<std::size_t>(axis)] = 1;
      path.push_back(point(p[0], p[1], p[2]));
    }
    add_tetrahedron(mesh, path[0], path[1], path[2], path[3]);
  }
  return mesh;
}

/// The unit cube as five tetrahedra: four corner tetrahedra around a central regular one.
inline Mesh cube_as_five_tetrahedra() {
  Mesh mesh;
  const auto c = box_corners(point(0, 0, 0), point(1, 1, 1));
  add_tetrahedron(mesh, c[0], c[2], c[5], c[7]);
  add_tetrahedron(mesh, c[1], c[0], c[2], c[5]);
  add_tetrahedron(mesh, c[3], c[2], c[0], c[7]);
  add_tetrahedron(mesh, c[4], c[5], c[7], c[0]);
  add_tetrahedron(mesh, c[6], c[7], c[5], c[2]);
  return mesh;
}

/// The unit cube cut into two prisms by the plane x = y.
inline Mesh cube_as_two_prisms() {
  Mesh mesh;
  add_cell(mesh, Cell_type::prism, {point(0, 0, 0), point(1, 0, 0), point(1, 1, 0), point(0, 0, 1), point(1, 0, 1), point(1, 1, 1)});
  add_cell(mesh, Cell_type::prism, {point(0, 0, 0), point(1, 1, 0), point(0, 1, 0), point(0, 0, 1), point(1, 1, 1), point(0, 1, 1)});
  return mesh;
}

/// The unit cube as three pyramids with their apex at (1,1,1), each over one of the faces through the origin.
inline Mesh cube_as_three_pyramids() {
  Mesh mesh;
  const Rational_point apex = point(1, 1, 1);
  // Bases counter-clockwise seen from the apex (Gmsh: 0 1 2 3 with the apex on their positive side).
  add_cell(mesh, Cell_type::pyramid, {point(0, 0, 0), point(1, 0, 0), point(1, 1, 0), point(0, 1, 0), apex});
  add_cell(mesh, Cell_type::pyramid, {point(0, 0, 0), point(0, 1, 0), point(0, 1, 1), point(0, 0, 1), apex});
  add_cell(mesh, Cell_type::pyramid, {point(0, 0, 0), point(0, 0, 1), point(1, 0, 1), point(1, 0, 0), apex});
  return mesh;
}

/// Two tetrahedra on the triangle (0,0,0) (4,0,0) (0,4,0) with apexes (1,1,1) and (1,1,-1): each apex lies
/// inside the other tetrahedron's circumsphere (centre (2,2,-5/2), r^2 = 57/4 for the upper one).
inline Mesh non_delaunay_pair() {
  Mesh mesh;
  add_tetrahedron(mesh, point(0, 0, 0), point(4, 0, 0), point(0, 4, 0), point(1, 1, 1));
  add_tetrahedron(mesh, point(0, 0, 0), point(4, 0, 0), point(0, 4, 0), point(1, 1, -1));
  return mesh;
}

/// The same five points after the 2-3 flip: three tetrahedra around the edge (1,1,1)-(1,1,-1).
inline Mesh flipped_pair() {
  Mesh mesh;
  const Rational_point a = point(0, 0, 0), b = point(4, 0, 0), c = point(0, 4, 0), d = point(1, 1, 1), e = point(1, 1, -1);
  add_tetrahedron(mesh, a, b, d, e);
  add_tetrahedron(mesh, b, c, d, e);
  add_tetrahedron(mesh, c, a, d, e);
  return mesh;
}

/// A 2x2x2 cube next to eight unit cubes: the big cube's face x = 2 meets four small faces, and the
/// points (2,1,1), (2,1,0), ... hang on it.
inline Mesh hanging_node_mesh() {
  Mesh mesh;
  add_box(mesh, point(0, 0, 0), point(2, 2, 2));
  for (long x = 2; x < 4; ++x)
    for (long y = 0; y < 2; ++y)
      for (long z = 0; z < 2; ++z) add_box(mesh, point(x, y, z), point(x + 1, y + 1, z + 1));
  return mesh;
}

/// One tetrahedron whose face (0,0,0) (4,0,0) (2,1,0) is obtuse at (2,1,0): its diametral sphere (centre
/// (2,-3/2,0), r^2 = 25/4) holds the fourth vertex (2,0,1), at squared distance 13/4.
inline Mesh obtuse_boundary_tetrahedron() {
  Mesh mesh;
  add_tetrahedron(mesh, point(0, 0, 0), point(4, 0, 0), point(2, 1, 0), point(2, 0, 1));
  return mesh;
}

}  // namespace metree::testing
