#pragma once
// The pipeline after refinement on the small forests of the tests and fuzz harnesses (forest_shapes.hpp),
// within small limits, with what their oracles look at.
#include <string>
#include <vector>

#include "metree/check.hpp"
#include "metree/pipeline.hpp"

namespace metree::testing {

/// What the tests of the stages after refinement look at.
struct Meshed_case {
  Mesh mesh;
  tessellate::Smoothing_statistics smoothing;
  check::Conformity_options volumes;  ///< the roots' exact volumes, per region and in all
  bool limit_reached = false;         ///< Algorithm 3 stopped at its limits (a documented outcome, exit 4)
  /// The number of cells of each leaf, in the order of assemble_mesh (the forest's leaves): the mesh's
  /// cells are the leaves' cells one leaf after the other.
  std::vector<std::size_t> leaf_cell_counts;
};

/// Small limits of Algorithm 3: it can grow a forest far (docs/tessellate.md, "Limits"). The fuzz
/// harnesses take smaller ones still, to stay within libFuzzer's time per input under the sanitizers.
struct Case_limits {
  std::size_t max_loops = 40;
  std::uint64_t max_points = 20'000;
  unsigned threads = 0;  ///< of every stage (0: one per core)
};

/// The pipeline after refinement (pipeline::mesh_forest) within `limits`. No checks and no box data:
/// the tests judge the mesh themselves.
Meshed_case mesh_forest_case(forest::Forest forest, const Lattice_frame& frame, std::vector<std::string> region_names = {"r0", "r1"},
                             const Case_limits& limits = {});

}  // namespace metree::testing
