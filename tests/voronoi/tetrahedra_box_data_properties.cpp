// --tets-only changes no box-method data (docs/tessellate.md, "Tetrahedra only"): the tetrahedra of a
// cospherical cell have its circumsphere, so the Voronoi diagram is the same, and the edges the cut adds
// (face diagonals, inner diagonals) have Voronoi faces of zero area.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <set>

#include "metree/testing/sample_mesh.hpp"
#include "metree/testing/column_meshes.hpp"
#include "metree/tessellate.hpp"
#include "metree/voronoi.hpp"

using namespace metree::tessellate;
using namespace metree::voronoi;

namespace metree {
namespace {

using namespace metree::testing;

/// TETRA-4 on one admissible mesh: the same couplings and box volumes, exactly, and every edge of the cut
/// that is not an edge of the mesh's cells is degenerate (coupling zero) in each of its regions.
void check_same_box_data(const Mesh& mesh) {
  const Mesh cut = cut_into_tetrahedra(mesh);
  const Box_data before = assemble_voronoi_surfaces(mesh), after = assemble_voronoi_surfaces(cut);
  RC_ASSERT(after.couplings == before.couplings);
  RC_ASSERT(after.volumes == before.volumes);
  std::set<std::array<std::uint32_t, 3>> old_edges, degenerate;
  for (const auto& e : before.couplings) old_edges.insert({e.i, e.j, e.region});
  for (const auto& e : before.degenerate_edges) old_edges.insert({e.i, e.j, e.region});
  for (const auto& e : after.degenerate_edges) degenerate.insert({e.i, e.j, e.region});
  for (const auto& e : before.degenerate_edges) RC_ASSERT(degenerate.count({e.i, e.j, e.region}) == 1u);
  // Each edge of a tetrahedron (all six pairs of its vertices) that no cell of the mesh has is an added
  // diagonal: its coupling is exactly zero.
  std::size_t added = 0;
  for (const Cell& tet : cut.cells)
    for (std::size_t a = 0; a < 4; ++a)
      for (std::size_t b = a + 1; b < 4; ++b) {
        const auto [i, j] = std::minmax(tet.vertices[a], tet.vertices[b]);
        if (old_edges.count({i, j, tet.region}) != 0) continue;
        ++added;
        RC_ASSERT(degenerate.count({i, j, tet.region}) == 1u);
      }
  RC_CLASSIFY(added > 0, "diagonals added");
}

RC_GTEST_PROP(TetrahedraOnlyBoxData, ColumnMeshesKeepTheirBoxData, ()) { check_same_box_data(random_column_mesh()); }

RC_GTEST_PROP(TetrahedraOnlyBoxData, TheSampleKeepsItsBoxDataUnderAnyNumbering, ()) {
  const Mesh sample = sample_mesh();
  check_same_box_data(renumbered(sample, random_numbering(sample.points.size())));
}

}  // namespace
}  // namespace metree
