// --tets-only (cut_into_tetrahedra, docs/tessellate.md "Tetrahedra only"), judged by the independent
// exact checkers: the cut of an admissible mesh is admissible, with the same exact volume per region,
// whatever the global numbering of its points.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "../io/sample_mesh.hpp"
#include "metree/check.hpp"
#include "metree/tessellate.hpp"

namespace metree {
namespace {

using namespace metree::testing;

/// `mesh` with point i renumbered new_number[i] (cells follow; the point list is reordered).
Mesh renumbered(const Mesh& mesh, const std::vector<std::uint32_t>& new_number) {
  Mesh out = mesh;
  for (std::size_t i = 0; i < mesh.points.size(); ++i) out.points[new_number[i]] = mesh.points[i];
  for (Cell& cell : out.cells)
    for (std::uint32_t& v : cell.vertices) v = new_number[v];
  return out;
}

/// A random renumbering of n points (a permutation, from random sort keys).
std::vector<std::uint32_t> random_numbering(std::size_t n) {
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
Mesh random_column_mesh() {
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

/// Every edge of every cell, as (smaller, larger) point number: the edges of its faces.
std::set<std::pair<std::uint32_t, std::uint32_t>> edges_of(const Mesh& mesh) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c)
    for (std::uint8_t f = 0; f < cell_faces(mesh.cells[c].type).size(); ++f) {
      const auto v = check::face_vertices(mesh, {c, f});
      for (std::size_t k = 0; k < v.size(); ++k) edges.insert(std::minmax(v[k], v[(k + 1) % v.size()]));
    }
  return edges;
}

/// The claims TETRA-1 and TETRA-2 on one admissible mesh.
void check_cut(const Mesh& mesh) {
  const check::Check_report before = check::check_mesh(mesh);
  RC_ASSERT(before.admissible());  // the generator's own claim
  check::Conformity_options volumes;
  volumes.region_volumes = before.conformity.region_volumes;
  volumes.domain_volume = before.conformity.total_volume;

  const Mesh cut = cut_into_tetrahedra(mesh);
  RC_ASSERT(cut.points == mesh.points);
  RC_ASSERT(cut.region_names == mesh.region_names);
  for (const Cell& cell : cut.cells) RC_ASSERT(cell.type == Cell_type::tetrahedron);
  // TETRA-1: conforming with the same exact volume per region, Delaunay, Theorem 4 on every boundary and
  // interface face, no Voronoi vertex outside its region.
  const check::Check_report after = check::check_mesh(cut, volumes);
  for (const auto& v : after.conformity.violations) RC_FAIL(check::describe(cut, v));
  for (const auto& v : after.delaunay.violations) RC_FAIL(check::describe(cut, v));
  for (const auto& v : after.theorem_4.violations) RC_FAIL(check::describe(cut, v));
  for (const auto& v : after.voronoi.violations) RC_FAIL(check::describe(cut, v));
  RC_ASSERT(after.conformity.region_volumes == before.conformity.region_volumes);

  // TETRA-2: every quadrilateral face is cut by its diagonal through its smallest-numbered vertex, and not
  // by the other one (so any two cells sharing it agree, whatever else they are).
  const auto edges = edges_of(cut);
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c)
    for (std::uint8_t f = 0; f < cell_faces(mesh.cells[c].type).size(); ++f) {
      const auto q = check::face_vertices(mesh, {c, f});
      if (q.size() != 4) continue;
      const std::size_t m = static_cast<std::size_t>(std::min_element(q.begin(), q.end()) - q.begin());
      RC_ASSERT(edges.count(std::minmax(q[m], q[(m + 2) % 4])) == 1u);
      RC_ASSERT(edges.count(std::minmax(q[(m + 1) % 4], q[(m + 3) % 4])) == 0u);
    }
}

RC_GTEST_PROP(TetrahedraOnly, ColumnMeshesStayAdmissible, ()) { check_cut(random_column_mesh()); }

// TETRA-1 and TETRA-2 on the io sample (a hexahedron, three pyramids with a common apex, two prisms and
// six tetrahedra; three regions) under a random numbering of its points.
RC_GTEST_PROP(TetrahedraOnly, TheSampleStaysAdmissibleUnderAnyNumbering, ()) {
  const Mesh sample = sample_mesh();
  check_cut(renumbered(sample, random_numbering(sample.points.size())));
}

// TETRA-3 (no Steiner point is ever needed): one hexahedron, one prism and one pyramid under every
// numbering of their vertices are cut into positive tetrahedra (cut_into_tetrahedra throws otherwise)
// that fill the cell exactly and conform. For the cube, whose rotations take any vertex to vertex 0, the
// 7! numberings that give vertex 0 the smallest number stand for all 8! (the cut depends only on the
// numbers); the prism and the pyramid run all 6! and 5!, and are checked admissible too (Delaunay:
// their tetrahedra share the cell's circumsphere; the cube's are, under random numberings, by TETRA-1).
void cut_under_every_numbering(const Mesh& cell, bool first_vertex_smallest = false) {
  check::Conformity_options volume;
  volume.domain_volume = check::signed_volume(cell, 0);
  std::vector<std::uint32_t> number(cell.points.size());
  std::iota(number.begin(), number.end(), 0u);
  std::size_t numberings = 0;
  do {
    const Mesh cut = cut_into_tetrahedra(renumbered(cell, number));
    ASSERT_TRUE(check::is_conforming(cut, volume)) << to_string(cell.cells[0].type) << " numbering " << numberings;
    if (!first_vertex_smallest) {
      ASSERT_TRUE(check::check_mesh(cut, volume).admissible()) << to_string(cell.cells[0].type) << " numbering " << numberings;
    }
    ++numberings;
  } while (std::next_permutation(number.begin() + (first_vertex_smallest ? 1 : 0), number.end()));
}

/// The first cell of `mesh` alone, with only its own points.
Mesh first_cell(const Mesh& mesh) {
  std::vector<Rational_point> corners;
  for (const std::uint32_t v : mesh.cells[0].vertices) corners.push_back(mesh.points[v]);
  Mesh cell;
  add_cell(cell, mesh.cells[0].type, corners);
  return cell;
}

TEST(TetrahedraOnly, EveryNumberingOfOneCellIsCut) {
  cut_under_every_numbering(cube_as_hexahedron(), true);
  cut_under_every_numbering(first_cell(cube_as_two_prisms()));
  cut_under_every_numbering(first_cell(cube_as_three_pyramids()));
}

}  // namespace
}  // namespace metree
