// Properties of the box-method data on random small devices meshed by the whole pipeline
// (tests/support/pipeline.hpp), and on random single leaves (the paper's "each leaf is a grid per se").
// The ids VOR-n are listed in docs/voronoi.md.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "metree/testing/pipeline_cases.hpp"
#include "metree/testing/leaf_generators.hpp"
#include "metree/testing/box_data_oracles.hpp"
#include "metree/testing/global_voronoi.hpp"
#include "metree/voronoi.hpp"

using namespace metree::element;
using namespace metree::tessellate;
using namespace metree::voronoi;

namespace metree {
namespace {

using namespace metree::testing;

/// At most this many refinements per random device: the pipeline (Algorithm 3) is most of the cost,
/// and four steps already reach meshes of over 100 points with every shape (see RC_CLASSIFY).
constexpr int max_steps = 4;

/// A meshed random device, or nothing when Algorithm 3 reached its limits.
std::optional<Meshed_case> random_mesh() {
  const Pipeline_case c = *pipeline_case(max_steps);
  RC_TAG(c.shape.shape);
  Meshed_case r = mesh_case(c);
  if (r.limit_reached) return std::nullopt;
  RC_CLASSIFY(r.mesh.points.size() <= 27, "at most 27 points");
  RC_CLASSIFY(r.mesh.points.size() > 100, "more than 100 points");
  return r;
}

#define METREE_RC_NO_FAILURE(expression)                  \
  do {                                                    \
    if (const auto failure = (expression)) RC_FAIL(*failure); \
  } while (false)

// VOR-1 to VOR-7 on one random device each: the pipeline is almost all of the cost (Algorithm 3), so
// every identity is checked on each mesh rather than one mesh per identity; the failure message names
// the identity (and RapidCheck shrinks towards the smallest device that breaks it).
//   VOR-1 closed boxes at interior points;
//   VOR-2 the boxes of each region sum to its exact volume;
//   VOR-3 V_i^R = sum_j lambda_ij^R |e_ij|^2 / 6 is the box's volume by the divergence theorem;
//   VOR-4 admissibility: every lambda >= 0, every V > 0 (Definition 4, Theorem 8, through the box method);
//   VOR-5 interfaces split boxes and faces exactly: the regions' parts add up to the merged mesh's;
//   VOR-6 the couplings are the global Voronoi diagram of all mesh points (CGAL, exact) cut to each
//         region, and every global Delaunay edge whose face has area in the device is a mesh edge;
//   VOR-7 leaf by leaf (Section 4.5): each leaf's own data, the leaf taken as a grid per se, are
//         admissible, and the leaves' data sum to the mesh's;
//   VOR-9 the checker's own box data (check::reference_box_data, a formulation of its own) are these.
RC_GTEST_PROP(Voronoi, BoxDataIdentitiesOnMeshedDevices, ()) {
  const auto r = random_mesh();
  RC_PRE(r.has_value());
  const Mesh& mesh = r->mesh;
  const Box_data data = assemble_voronoi_surfaces(mesh);
  METREE_RC_NO_FAILURE(closed_box_failure(mesh, data));
  METREE_RC_NO_FAILURE(region_volume_failure(mesh, data));
  METREE_RC_NO_FAILURE(volume_identity_failure(mesh, data));
  METREE_RC_NO_FAILURE(admissibility_failure(data));
  Mesh merged = mesh;
  for (Cell& cell : merged.cells) cell.region = 0;
  METREE_RC_NO_FAILURE(interface_split_failure(data, assemble_voronoi_surfaces(merged)));
  METREE_RC_NO_FAILURE(global_voronoi_failure(mesh, data));
  METREE_RC_NO_FAILURE(leaf_by_leaf_failure(mesh, r->leaf_cell_counts, data));
  METREE_RC_NO_FAILURE(reference_failure(mesh, data));
}

/// Three of the 2 x 2 x 1 bricks: an L, the simplest non-convex device (a re-entrant edge along z).
Pipeline_case l_shaped_case() {
  Pipeline_case c = *pipeline_case(max_steps);
  c.shape.shape = "L of three bricks";
  c.shape.roots.clear();
  for (const auto& [i, j] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{0, 1}})
    c.shape.roots.push_back({Element{Element_type::brick, 0, cube_at(i, j, 0)}, static_cast<std::uint32_t>(j)});
  return c;
}

// VOR-6 on a non-convex device (docs/voronoi.md, "Non-convex devices"): the L.
RC_GTEST_PROP(Voronoi, NonConvexDeviceAgainstTheGlobalVoronoiDiagram, ()) {
  const Pipeline_case c = l_shaped_case();
  const Meshed_case r = mesh_case(c);
  RC_PRE(!r.limit_reached);
  RC_CLASSIFY(r.mesh.points.size() > 16, "refined");  // the L alone has 16 points
  RC_CLASSIFY(r.mesh.points.size() > 100, "more than 100 points");
  const Box_data data = assemble_voronoi_surfaces(r.mesh);
  METREE_RC_NO_FAILURE(closed_box_failure(r.mesh, data));
  METREE_RC_NO_FAILURE(admissibility_failure(data));
  METREE_RC_NO_FAILURE(global_voronoi_failure(r.mesh, data));
}

// VOR-7 on single random leaves: every splittable leaf's tessellation, as a mesh of its own, has closed
// volumes, lambda >= 0 and V > 0, and is its points' Voronoi diagram cut to the leaf.
RC_GTEST_PROP(Voronoi, SplittableLeavesAreAdmissibleGrids, ()) {
  const Leaf_key key = *random_leaf_key();
  const Leaf_tessellation t = tessellate_leaf(key);
  RC_CLASSIFY(t.splittable(), "splittable");
  if (!t.splittable()) return;  // Algorithm 3 never leaves such a leaf; most random keys are not (no RC_PRE: it would give up)
  const Mesh mesh = leaf_mesh(key, t);
  const Box_data data = assemble_voronoi_surfaces(mesh);
  METREE_RC_NO_FAILURE(admissibility_failure(data));
  METREE_RC_NO_FAILURE(region_volume_failure(mesh, data));
  METREE_RC_NO_FAILURE(global_voronoi_failure(mesh, data));
}

}  // namespace
}  // namespace metree
