#pragma once
// Admissible meshes of every numbering for the --tets-only properties (tests/tessellate, tests/voronoi):
// tensor grids of hexahedron and prism columns, and renumberings of a mesh's points.
#include <rapidcheck.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "metree/testing/meshes.hpp"

namespace metree::testing {

/// `mesh` with point i renumbered new_number[i] (cells follow; the point list is reordered).
inline Mesh renumbered(const Mesh& mesh, const std::vector<std::uint32_t>& new_number) {
  Mesh out = mesh;
  for (std::size_t i = 0; i < mesh.points.size(); ++i) out.points[new_number[i]] = mesh.points[i];
  for (Cell& cell : out.cells)
    for (std::uint32_t& v : cell.vertices) v = new_number[v];
  return out;
}

/// A random renumbering of n points (a permutation, from random sort keys).
inline std::vector<std::uint32_t> random_numbering(std::size_t n) {
  const auto keys = *rc::gen::container<std::vector<int>>(n, rc::gen::arbitrary<int>());
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
  std::vector<std::uint32_t> number(n);
  for (std::size_t k = 0; k < n; ++k) number[order[k]] = static_cast<std::uint32_t>(k);
  return number;
}

/// A tensor grid of boxes (random rational spacings, 1..3 x 1..3 x 1..2 boxes, each of a random region of
/// three) in which each column of boxes is hexahedra or prisms split along one of the two diagonal planes
/// of the column: every cell cospherical, every circumsphere empty, so the mesh is admissible, with
/// quadrilateral and triangular faces on its boundary and its interfaces.
inline Mesh random_column_mesh() {
  const int nx = *rc::gen::inRange(1, 4), ny = *rc::gen::inRange(1, 4), nz = *rc::gen::inRange(1, 3);
  std::array<std::vector<Rational>, 3> lines;
  const std::array<int, 3> n{nx, ny, nz};
  for (std::size_t a = 0; a < 3; ++a) {
    lines[a] = {Rational(*rc::gen::inRange(-3, 4))};
    for (int k = 0; k < n[a]; ++k) {
      Rational spacing(*rc::gen::inRange(1, 9), *rc::gen::inRange(1, 5));
      spacing.canonicalize();
      lines[a].push_back(lines[a].back() + spacing);
    }
  }
  Mesh mesh;
  mesh.region_names = {"r0", "r1", "r2"};
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const int kind = *rc::gen::inRange(0, 3);  // 0 hexahedra, 1 prisms split by (x0,y0)-(x1,y1), 2 by (x1,y0)-(x0,y1)
      const Rational x0 = lines[0][i], x1 = lines[0][i + 1], y0 = lines[1][j], y1 = lines[1][j + 1];
      for (int k = 0; k < nz; ++k) {
        const Rational z0 = lines[2][k], z1 = lines[2][k + 1];
        const auto region = static_cast<std::uint32_t>(*rc::gen::inRange(0, 3));
        if (kind == 0) {
          add_box(mesh, {x0, y0, z0}, {x1, y1, z1}, region);
          continue;
        }
        // Two triangles counter-clockwise seen from +z, as the prism's bottom; its top above them.
        const std::array<std::array<Rational, 2>, 6> triangles =
            kind == 1 ? std::array<std::array<Rational, 2>, 6>{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y0}, {x1, y1}, {x0, y1}}}
                      : std::array<std::array<Rational, 2>, 6>{{{x0, y0}, {x1, y0}, {x0, y1}, {x1, y0}, {x1, y1}, {x0, y1}}};
        for (std::size_t t = 0; t < 2; ++t) {
          std::vector<Rational_point> corners;
          for (const Rational& z : {z0, z1})
            for (std::size_t c = 0; c < 3; ++c) corners.push_back({triangles[3 * t + c][0], triangles[3 * t + c][1], z});
          add_cell(mesh, Cell_type::prism, corners, region);
        }
      }
    }
  std::set<Cell_type> types;
  std::set<std::uint32_t> regions;
  for (const Cell& cell : mesh.cells) types.insert(cell.type), regions.insert(cell.region);
  RC_CLASSIFY(types.size() == 2, "hexahedra and prisms");
  RC_CLASSIFY(regions.size() > 1, "interfaces");
  return renumbered(mesh, random_numbering(mesh.points.size()));
}

}  // namespace metree::testing
