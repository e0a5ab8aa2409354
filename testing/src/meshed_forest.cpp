#include "metree/testing/meshed_forest.hpp"

#include "metree/kernel/errors.hpp"

namespace metree::testing {

Meshed_case mesh_forest_case(forest::Forest forest, const Lattice_frame& frame, std::vector<std::string> region_names,
                             const Case_limits& case_limits) {
  pipeline::Mesh_options options;
  options.max_smoothing_loops = case_limits.max_loops;
  options.check = pipeline::Check_policy::never;
  options.box_data = false;
  options.threads = case_limits.threads;
  pipeline::Forest_limits limits;
  limits.max_points = case_limits.max_points;
  Meshed_case r;
  std::optional<pipeline::Mesh_result> meshed;
  try {
    meshed.emplace(pipeline::mesh_forest(std::move(forest), frame, std::move(region_names), limits, options));
  } catch (const Limit_error&) {
    r.limit_reached = true;
    return r;
  }
  r.mesh = std::move(*meshed->mesh);
  r.smoothing = meshed->smoothed;
  r.volumes = pipeline::expected_volumes(meshed->forest, frame);
  for (const forest::Node_index leaf : meshed->forest.leaves())
    r.leaf_cell_counts.push_back(meshed->templates.get(tessellate::leaf_key(meshed->forest, frame, leaf)).cells.size());
  return r;
}

}  // namespace metree::testing
