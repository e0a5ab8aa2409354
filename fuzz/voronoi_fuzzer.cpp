// Fuzz harness for the voronoi stage (docs/voronoi.md): the identities of the box-method data on small
// fuzzed devices meshed by the whole pipeline.
//
// The input decodes to a forest (fuzz/decode_forest.h), random exact grid spacings and a few refinement
// requests; the forest is balanced, smoothed by Algorithm 3 (small limits: reaching them ends the input
// with -1) and assembled. Oracles on assemble_voronoi_surfaces, each aborting with a message (the
// checks of tests/voronoi, shared through testing/box_data_oracles.hpp): closed boxes at interior
// points (VOR-1), box volumes summing to each region's exact volume (VOR-2), the volume identity by the
// divergence theorem (VOR-3), lambda >= 0 and V > 0 (VOR-4), interfaces splitting boxes and faces exactly
// (VOR-5), and, for meshes of at most 150 points, the couplings equal to the global Voronoi diagram of
// CGAL's exact Delaunay triangulation cut to each region (VOR-6). The same mesh twice gives the same data,
// and the fast path's data are its reference's, on the mesh and on it cut into tetrahedra (VOR-FAST-1).
//
// Input layout (fuzz/README.md):
//   bytes 0-2   the forest (decode_forest.h)
//   bytes 3-8   grid spacings: per axis two cell widths s1 / 4 and s2 / 3, s in 1..12
//   then per request (at most 6): leaf (1 byte, modulo the depth-first leaves), axis set (1 byte, 1..7)
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "decode.h"
#include "decode_forest.h"
#include "metree/testing/box_data_oracles.hpp"
#include "metree/testing/global_voronoi.hpp"
#include "metree/testing/meshed_forest.hpp"
#include "metree/tessellate.hpp"
#include "metree/voronoi.hpp"
#include "metree/voronoi/reference.hpp"


namespace {

using namespace metree;

constexpr std::size_t max_input_size = 64;
constexpr int max_requests = 6;
constexpr int max_level = 3;
constexpr std::size_t max_global_points = 150;
// Small: under the fuzz build's sanitizers a 13-byte forest that ends at the limit anyway took 68 s
// at 40 loops and 5,000 points and 30 s at 12 and 2,000, past libFuzzer's 20 s timeout; 1 s now.
constexpr testing::Case_limits limits{8, 1'000};

void check(const std::optional<std::string>& failure, const char* oracle) {
  if (failure) fuzz::fail(oracle, *failure);
}

int run(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > max_input_size) return -1;
  fuzz::Byte_decoder in(data, size);
  auto [forest, frame] = fuzz::decode_refined_forest(in, max_requests, max_level);
  const testing::Meshed_case r = testing::mesh_forest_case(std::move(forest), frame, {"r0", "r1"}, limits);
  if (r.limit_reached) return -1;  // a documented outcome of Algorithm 3, not of this stage
  const Mesh& mesh = r.mesh;
  const Box_data box = voronoi::assemble_voronoi_surfaces(mesh);
  METREE_FUZZ_CHECK(voronoi::assemble_voronoi_surfaces(mesh) == box, "deterministic", "two runs on one mesh differ");
  METREE_FUZZ_CHECK(voronoi::reference::assemble_voronoi_surfaces(mesh) == box, "VOR-FAST-1 fast equals reference",
                    "the fast box data differ from the reference's");
  const Mesh tetrahedra = tessellate::cut_into_tetrahedra(mesh);
  METREE_FUZZ_CHECK(voronoi::reference::assemble_voronoi_surfaces(tetrahedra) == voronoi::assemble_voronoi_surfaces(tetrahedra),
                    "VOR-FAST-1 fast equals reference", "the fast box data of the tetrahedra differ from the reference's");
  check(testing::closed_box_failure(mesh, box), "VOR-1 closed boxes");
  check(testing::region_volume_failure(mesh, box), "VOR-2 box volumes sum to the region volumes");
  check(testing::volume_identity_failure(mesh, box), "VOR-3 volume identity");
  check(testing::admissibility_failure(box), "VOR-4 lambda >= 0, V > 0");
  Mesh merged = mesh;
  for (Cell& cell : merged.cells) cell.region = 0;
  check(testing::interface_split_failure(box, voronoi::assemble_voronoi_surfaces(merged)), "VOR-5 interfaces split exactly");
  if (mesh.points.size() <= max_global_points) check(testing::global_voronoi_failure(mesh, box), "VOR-6 the global Voronoi diagram");
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return metree::fuzz::run_guarded(run, data, size);
}
