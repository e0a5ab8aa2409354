// Fuzz harness for the voronoi stage (docs/voronoi.md): the identities of the box-method data on small
// fuzzed devices meshed by the whole pipeline.
//
// The input decodes to a forest (fuzz/decode_forest.h), random exact grid spacings and a few refinement
// requests; the forest is balanced, smoothed by Algorithm 3 (small limits: reaching them ends the input
// with -1) and assembled. Oracles on assemble_voronoi_surfaces, each aborting with a message (the
// checks are those of tests/voronoi, shared through its headers): closed boxes at interior points
// (VOR-1), box volumes summing to each region's exact volume (VOR-2), the volume identity by the
// divergence theorem (VOR-3), lambda >= 0 and V > 0 (VOR-4), interfaces splitting boxes and faces exactly
// (VOR-5), and, for meshes of at most 150 points, the couplings equal to the global Voronoi diagram of
// CGAL's exact Delaunay triangulation cut to each region (VOR-6). The same mesh twice gives the same data.
//
// Input layout (fuzz/README.md):
//   bytes 0-2   the forest (decode_forest.h)
//   bytes 3-8   grid spacings: per axis two cell widths s1 / 4 and s2 / 3, s in 1..12
//   then per request (at most 6): leaf (1 byte, modulo the depth-first leaves), axis set (1 byte, 1..7)
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "../tests/voronoi/box_data_support.hpp"
#include "../tests/voronoi/global_voronoi.hpp"
#include "decode.h"
#include "decode_forest.h"
#include "metree/balance.hpp"
#include "metree/geometry/fit.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/tessellate.hpp"
#include "metree/voronoi.hpp"

namespace {

using namespace metree;

constexpr std::size_t max_input_size = 64;
constexpr int max_requests = 6;
constexpr int max_level = 3;
constexpr std::size_t max_global_points = 150;

void check(const std::optional<std::string>& failure, const char* oracle) {
  if (failure) fuzz::fail(oracle, *failure);
}

int run(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > max_input_size) return -1;
  fuzz::Byte_decoder in(data, size);
  const auto roots = fuzz::decode_roots(in);
  std::array<std::vector<Rational>, 3> lines;
  for (auto& axis : lines) {
    const Rational s1 = make_rational(in.consume_integral_in_range<int>(1, 12), 4);
    const Rational s2 = make_rational(in.consume_integral_in_range<int>(1, 12), 3);
    axis = {Rational(0), s1, s1 + s2};
  }
  const Lattice_frame frame(lines, 20);
  Forest forest(roots);
  for (int step = 0; step < max_requests && !in.is_exhausted(); ++step) {
    const auto leaves = forest.leaves();
    const Node_index leaf = leaves[in.consume_byte() % leaves.size()];
    const Axis_set axes = fuzz::decode_axis_set(in, /*allow_empty=*/false);
    const Axis_set closed = smallest_closed_superset(forest.node(leaf).element, axes);
    bool deep = false;
    for (int axis = 0; axis < 3; ++axis)
      deep = deep || (closed.contains(axis) && forest.node(leaf).level[static_cast<std::size_t>(axis)] >= max_level);
    if (!deep) forest.refine(leaf, axes);
  }
  balance_synchronous(forest);
  Tessellation_cache cache;
  Smoothing_options limits;
  // Small: under the fuzz build's sanitizers a 13-byte forest that ends at the limit anyway took 68 s
  // at 40 loops and 5,000 points and 30 s at 12 and 2,000, past libFuzzer's 20 s timeout; 1 s now.
  limits.max_loops = 8;
  limits.max_points = 1'000;
  try {
    make_leaves_splittable(forest, frame, cache, limits);
  } catch (const Limit_error&) {
    return -1;  // a documented outcome of Algorithm 3, not of this stage
  }
  const Mesh mesh = assemble_mesh(forest, frame, cache, {"r0", "r1"});
  const Box_data box = assemble_voronoi_surfaces(mesh);
  METREE_FUZZ_CHECK(assemble_voronoi_surfaces(mesh) == box, "deterministic", "two runs on one mesh differ");
  check(testing::closed_box_failure(mesh, box), "VOR-1 closed boxes");
  check(testing::region_volume_failure(mesh, box), "VOR-2 box volumes sum to the region volumes");
  check(testing::volume_identity_failure(mesh, box), "VOR-3 volume identity");
  check(testing::admissibility_failure(box), "VOR-4 lambda >= 0, V > 0");
  Mesh merged = mesh;
  for (Cell& cell : merged.cells) cell.region = 0;
  check(testing::interface_split_failure(box, assemble_voronoi_surfaces(merged)), "VOR-5 interfaces split exactly");
  if (mesh.points.size() <= max_global_points) check(testing::global_voronoi_failure(mesh, box), "VOR-6 the global Voronoi diagram");
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return metree::fuzz::run_guarded(run, data, size);
}
