// --tets-only (cut_into_tetrahedra, docs/tessellate.md "Tetrahedra only"), judged by the independent
// exact checkers: the cut of an admissible mesh is admissible, with the same exact volume per region,
// whatever the global numbering of its points.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "metree/testing/sample_mesh.hpp"
#include "metree/testing/column_meshes.hpp"
#include "metree/check.hpp"
#include "metree/tessellate.hpp"

using namespace metree::element;
using namespace metree::tessellate;

namespace metree {
namespace {

using namespace metree::testing;

/// Every edge of every cell, as (smaller, larger) point number: the edges of its faces.
std::set<std::pair<std::uint32_t, std::uint32_t>> edges_of(const Mesh& mesh) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c)
    for (std::uint8_t f = 0; f < cell_faces(mesh.cells[c].type).size(); ++f) {
      const auto v = face_vertices(mesh, {c, f});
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
      const auto q = face_vertices(mesh, {c, f});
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
