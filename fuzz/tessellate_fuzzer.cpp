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
#include "metree/balance.hpp"
#include "metree/check.hpp"
#include "metree/forest.hpp"
#include "metree/geometry/fit.hpp"
#include "metree/kernel.hpp"
#include "metree/tessellate.hpp"

namespace {

using metree::Rational;

constexpr std::size_t max_input_size = 64;
constexpr int max_requests = 12;
constexpr int max_level = 3;

metree::Lattice_frame decode_frame(metree::fuzz::Byte_decoder& in) {
  std::array<std::vector<Rational>, 3> lines;
  for (auto& axis : lines) {
    const Rational s1 = metree::make_rational(in.consume_integral_in_range<int>(1, 12), 4);
    const Rational s2 = metree::make_rational(in.consume_integral_in_range<int>(1, 12), 3);
    axis = {Rational(0), s1, s1 + s2};
  }
  return metree::Lattice_frame(lines, 20);
}

metree::Mesh tessellate(const metree::Forest& balanced, const metree::Lattice_frame& frame, metree::Smoothing_statistics& stats,
                        bool& limit_reached) {
  metree::Forest forest = balanced;
  metree::Tessellation_cache cache;
  metree::Smoothing_options limits;
  limits.max_loops = 12;  // small: under ASan an input must stay well below the 20 s timeout
  limits.max_points = 2'000;
  try {
    stats = metree::make_leaves_splittable(forest, frame, cache, limits);
  } catch (const metree::Limit_error&) {
    limit_reached = true;
    return {};
  }
  return metree::assemble_mesh(forest, frame, cache, {"r0", "r1"});
}

int run(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > max_input_size) return -1;
  metree::fuzz::Byte_decoder in(data, size);
  const auto roots = metree::fuzz::decode_roots(in);
  const metree::Lattice_frame frame = decode_frame(in);
  metree::Forest forest(roots);
  for (int step = 0; step < max_requests && !in.is_exhausted(); ++step) {
    const auto leaves = forest.leaves();
    const metree::Node_index leaf = leaves[in.consume_byte() % leaves.size()];
    const metree::Axis_set closed =
        metree::smallest_closed_superset(forest.node(leaf).element, metree::fuzz::decode_axis_set(in, /*allow_empty=*/false));
    bool deep = false;
    for (int axis = 0; axis < 3; ++axis)
      deep = deep || (closed.contains(axis) && forest.node(leaf).level[static_cast<std::size_t>(axis)] >= max_level);
    if (!deep) forest.refine(leaf, closed);
  }
  metree::balance_synchronous(forest);

  metree::Smoothing_statistics stats;
  bool limit_reached = false;
  const metree::Mesh mesh = tessellate(forest, frame, stats, limit_reached);
  if (limit_reached) return 0;
  METREE_FUZZ_CHECK(stats.points_before + stats.points_added == mesh.points.size(), "Algorithm 3's counts add up",
                    std::to_string(stats.points_before) + " + " + std::to_string(stats.points_added) + " points, the mesh has " +
                        std::to_string(mesh.points.size()));

  metree::check::Conformity_options expected;
  Rational total = 0;
  for (const auto& root : roots) {
    const Rational v = metree::physical_volume(root.element, frame);
    expected.region_volumes[root.region] += v;
    total += v;
  }
  expected.domain_volume = total;
  const metree::check::Check_report report = metree::check::check_mesh(mesh, expected);
  for (const auto& v : report.conformity.violations) metree::fuzz::fail("the mesh is conforming", metree::check::describe(mesh, v));
  for (const auto& v : report.delaunay.violations) metree::fuzz::fail("the mesh is Delaunay", metree::check::describe(mesh, v));
  for (const auto& v : report.theorem_4.violations)
    metree::fuzz::fail("Theorem 4 on boundary and interface faces", metree::check::describe(mesh, v));
  for (const auto& v : report.voronoi.violations)
    metree::fuzz::fail("no Voronoi vertex outside its region", metree::check::describe(mesh, v));

  metree::Smoothing_statistics again_stats;
  bool again_limit = false;
  METREE_FUZZ_CHECK(tessellate(forest, frame, again_stats, again_limit) == mesh, "the same forest gives the same mesh", "");
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return metree::fuzz::run_guarded(run, data, size);
}
