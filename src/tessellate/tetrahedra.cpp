// --tets-only: every cell cut into tetrahedra by the pulling triangulation from its smallest-numbered
// vertex (docs/tessellate.md, "Tetrahedra only"; Dompierre et al. 1999).
//
//        7-------6        the hexahedron with global numbers in place of Gmsh's local ones: v = 0
//       /|      /|        (smallest). The three faces not containing 0 - (4,5,6,7), (1,2,6,5),
//      4-------5 |        (2,3,7,6) - are each split by the diagonal through their smallest vertex
//      | 3-----|-2        (4-6, 1-6, 2-7), and each of their six triangles with 0 is a tetrahedron.
//      |/      |/         The faces containing 0 come out split through 0 (0-2, 0-5, 0-7): their
//      0-------1          smallest vertex, as the rule asks.
#include <algorithm>
#include <string>

#include "metree/kernel/errors.hpp"
#include "metree/kernel/vector.hpp"
#include "metree/tessellate.hpp"

namespace metree::tessellate {
namespace {

// Six times the signed volume of (a, b, c, d): positive when the tetrahedron is positively oriented in
// Gmsh's sense (d on the side from which (a, b, c) runs counter-clockwise).
Rational orientation(const Rational_point& a, const Rational_point& b, const Rational_point& c, const Rational_point& d) {
  return determinant(subtract(b, a), subtract(c, a), subtract(d, a));
}

}  // namespace

Mesh cut_into_tetrahedra(const Mesh& mesh) {
  Mesh out;
  out.points = mesh.points;
  out.region_names = mesh.region_names;
  out.cells.reserve(mesh.cells.size() * 3);
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
    const Cell& cell = mesh.cells[c];
    if (cell.type == Cell_type::tetrahedron) {
      out.cells.push_back(cell);
      continue;
    }
    const auto& v = cell.vertices;
    const std::uint32_t apex = *std::min_element(v.begin(), v.end());
    for (const Local_face& face : cell_faces(cell.type)) {
      std::array<std::uint32_t, 4> f{};
      for (std::size_t k = 0; k < face.size; ++k) f[k] = v[face.vertices[k]];
      if (std::find(f.begin(), f.begin() + face.size, apex) != f.begin() + face.size) continue;
      // The face's triangles, counter-clockwise from outside: a quadrilateral from its smallest vertex.
      std::size_t first = 0;
      for (std::size_t k = 1; k < face.size; ++k)
        if (f[k] < f[first]) first = k;
      for (std::size_t t = 1; t + 1 < face.size; ++t) {
        const std::uint32_t a = f[first], b = f[(first + t) % face.size], d = f[(first + t + 1) % face.size];
        // Gmsh's tetrahedron (0, 1, 2, 3) has the outward face (0, 2, 1): the outward triangle (a, b, d)
        // becomes (a, d, b) with the apex last.
        Cell tet{Cell_type::tetrahedron, {a, d, b, apex}, cell.region};
        if (sgn(orientation(mesh.points.at(a), mesh.points.at(d), mesh.points.at(b), mesh.points.at(apex))) <= 0)
          throw Internal_error("cut_into_tetrahedra: cell " + std::to_string(c) + " (" + to_string(cell.type) +
                               ") gives a flat or inverted tetrahedron: it is not convex with planar faces");
        out.cells.push_back(std::move(tet));
      }
    }
  }
  return out;
}

}  // namespace metree::tessellate
