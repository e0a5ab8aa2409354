// Fuzz harness for the tessellate stage: Algorithm 3 and the final mesh (docs/tessellate.md).
//
// The input decodes to a small forest (decode_forest.h), random exact grid spacings (so the leaves get
// random edge-length ratios) and refinement requests. The forest is balanced, Algorithm 3 makes every
// leaf splittable within small limits (reaching them is a documented outcome, exit 4, not a finding),
// and the assembled mesh is judged by the independent exact checkers (check::check_mesh) against the
// roots' exact volumes per region and in all. Oracles, each aborting with the checker's description:
// positive volumes that sum exactly, no hanging point, no face of three cells, no face region covered
// by different polygons on its two sides, global Delaunay, Theorem 4 on every boundary and interface
// face against all points, no Voronoi vertex outside its region; Algorithm 3's counts add up;
// tessellating the same forest again gives the same mesh.
//
// Input layout (fuzz/README.md): bytes 0-2 the roots (decode_forest.h); bytes 3-8 the spacings
// s1, s2 of each axis, each 1..12 (grid lines 0, s1/4, s1/4 + s2/3); then per request (at most 12): leaf
// (1 byte, modulo the number of leaves), axis set (1 byte, 1..7).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "decode.h"
#include "decode_forest.h"
#include "metree/check.hpp"
#include "metree/testing/meshed_forest.hpp"

namespace {

using namespace metree;

constexpr std::size_t max_input_size = 64;
constexpr int max_requests = 12;
constexpr int max_level = 3;
// Small: under ASan an input must stay well below the 20 s timeout.
constexpr testing::Case_limits limits{12, 2'000};

int run(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > max_input_size) return -1;
  fuzz::Byte_decoder in(data, size);
  const auto [forest, frame] = fuzz::decode_refined_forest(in, max_requests, max_level);
  const testing::Meshed_case r = testing::mesh_forest_case(forest, frame, {"r0", "r1"}, limits);
  if (r.limit_reached) return 0;
  METREE_FUZZ_CHECK(r.smoothing.points_before + r.smoothing.points_added == r.mesh.points.size(), "Algorithm 3's counts add up",
                    std::to_string(r.smoothing.points_before) + " + " + std::to_string(r.smoothing.points_added) +
                        " points, the mesh has " + std::to_string(r.mesh.points.size()));

  const check::Check_report report = check::check_mesh(r.mesh, r.volumes);
  for (const auto& v : report.conformity.violations) fuzz::fail("the mesh is conforming", check::describe(r.mesh, v));
  for (const auto& v : report.delaunay.violations) fuzz::fail("the mesh is Delaunay", check::describe(r.mesh, v));
  for (const auto& v : report.theorem_4.violations)
    fuzz::fail("Theorem 4 on boundary and interface faces", check::describe(r.mesh, v));
  for (const auto& v : report.voronoi.violations) fuzz::fail("no Voronoi vertex outside its region", check::describe(r.mesh, v));

  METREE_FUZZ_CHECK(testing::mesh_forest_case(forest, frame, {"r0", "r1"}, limits).mesh == r.mesh, "the same forest gives the same mesh",
                    "");
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return metree::fuzz::run_guarded(run, data, size);
}
