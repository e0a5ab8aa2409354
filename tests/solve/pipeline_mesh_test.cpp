// The solver on real meshes: the pipeline's meshes of random small devices (tests/support/pipeline.hpp)
// with the voronoi stage's box data (SOLVE-2, SOLVE-4 on real meshes; SOLVE-6 the closed form of the
// brick tests equals the voronoi stage).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "metree/testing/pipeline_cases.hpp"
#include "metree/voronoi.hpp"
#include "solve_support.hpp"

using namespace metree::voronoi;

namespace metree {
namespace {

using namespace metree::testing;

// SOLVE-4 and SOLVE-2 on the pipeline's meshes (bricks, prisms, pyramids refined at random, balanced,
// smoothed, tessellated into mixed cells): every boundary point fixed at a random linear function, the
// interior reproduces it to 1e-12; with the boundary fixed the reduced matrix is a nonsingular M-matrix.
RC_GTEST_PROP(PipelineMesh, PatchTestAndMMatrixOnRealMeshes, ()) {
  const Meshed_case r = mesh_case(*pipeline_case(4));
  if (r.limit_reached) {
    RC_TAG("Algorithm 3 reached its limit");
    return;
  }
  const Box_data data = assemble_voronoi_surfaces(r.mesh);
  const auto a = solve::assemble_box_matrix(r.mesh.points.size(), data);
  // Decided before the solve: the patch test's Dirichlet points are the boundary points.
  std::vector<bool> on_boundary(r.mesh.points.size(), false);
  for (const auto p : solve::boundary_points(r.mesh)) on_boundary[p] = true;
  const auto verdict = solve::decide_m_matrix(a, on_boundary);
  RC_CLASSIFY(verdict.free_rows > 0, "interior points");
  if (verdict.free_rows == 0) return;
  if (!verdict.is_m_matrix) RC_FAIL(verdict.reason);
  RC_ASSERT(patch_test(r.mesh, a, *linear_function()).error <= 1e-12);
}

// SOLVE-6: the closed form that the brick tests use is what the voronoi stage computes on bricks.
RC_GTEST_PROP(PipelineMesh, BrickClosedFormEqualsTheVoronoiStage, ()) {
  const Brick_case c = *brick_case(1, 3);
  const Box_data voronoi = assemble_voronoi_surfaces(c.mesh);
  RC_ASSERT(voronoi.couplings == c.data.couplings);
  RC_ASSERT(voronoi.volumes == c.data.volumes);
}

}  // namespace
}  // namespace metree
