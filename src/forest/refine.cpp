// Refine_Grid: the work list of refine.hpp.
#include "metree/forest/refine.hpp"

#include <string>
#include <vector>

#include "metree/kernel/decimal.hpp"
#include "metree/kernel/errors.hpp"

namespace metree::forest {
using element::Axis_set;
using element::smallest_closed_superset;
using geometry::Size_limits;

std::string describe_leaf(const Leaf_view& leaf, std::string_view kind) {
  std::string s = std::string(kind) + " in region " + std::to_string(leaf.node.region) + " at [";
  for (std::size_t k = 0; k < 3; ++k)
    s += (k ? "] x [" : "") + to_exact_string(leaf.min[k]) + ", " + to_exact_string(leaf.max[k]);
  return s + "]";
}

Axis_set split_axes_for(const Forest_node& node, const Leaf_view& leaf, Axis_set requested, const Size_limits& limits,
                        bool isotropic, bool& blocked) {
  blocked = false;
  if (requested.is_empty()) return {};
  const auto too_short = [&](int k) {
    const auto& min = limits.min_size[static_cast<std::size_t>(k)];
    return min && leaf.extent[static_cast<std::size_t>(k)] < 2 * *min;
  };
  const auto allowed = [&](Axis_set axes) {
    for (int k = 0; k < 3; ++k)
      if (axes.contains(k) && too_short(k)) return false;
    return true;
  };
  // Every requested axis whose own closed set is allowed; for the three types a union of closed sets
  // is closed (brick: every set; prism: {w}, {u,v}, {u,v,w}; pyramid: {u,v,w}).
  Axis_set axes;
  for (int k = 0; k < 3; ++k) {
    if (!requested.contains(k)) continue;
    const Axis_set closed = isotropic ? Axis_set::all() : smallest_closed_superset(node.element, Axis_set::of(k));
    if (allowed(closed)) axes = axes | closed;
  }
  blocked = axes.is_empty();
  return axes;
}

Refine_statistics refine_forest(Forest& forest, const Refinement_criteria& criteria, const Refine_options& options) {
  forecast_size_refinement(forest, criteria, options);
  Refine_statistics statistics;
  Criteria_cache cache;
  std::vector<Node_index> generation = forest.leaves();
  std::vector<Node_index> next;
  while (!generation.empty()) {
    ++statistics.rounds;
    next.clear();
    // A leaf's request depends on the leaf alone, so the splits of this generation change no other's.
    const std::vector<Axis_request> requests = criteria.requested(forest, generation, cache, options.threads);
    for (std::size_t i = 0; i < generation.size(); ++i) {
      const Node_index leaf = generation[i];
      const Axis_request& request = requests[i];
      ++statistics.leaf_checks;
      if (request.all().is_empty()) continue;
      const Forest_node node = forest.node(leaf);  // a copy: refine reallocates the nodes
      const Leaf_view view = criteria.view(node, cache);  // the physical coordinates requested() entered
      bool blocked = false;
      const Axis_set axes = split_axes_for(node, view, request.all(), criteria.limits(view), options.isotropic, blocked);
      if (axes.is_empty()) {
        statistics.blocked_by_min_size += blocked ? 1 : 0;
        continue;
      }
      for (int k = 0; k < 3; ++k)
        if (axes.contains(k) && node.level[static_cast<std::size_t>(k)] >= options.max_depth)
          throw Limit_error("max_depth " + std::to_string(options.max_depth) + " reached: the " + describe_leaf(view, to_string(view.node.element.type)) +
                            " still asks for a split across " + axes.to_string() +
                            " (raise max_depth, or set a min_size that stops the refinement earlier)");
      const Node_index first = forest.refine(leaf, axes);
      ++statistics.splits;
      statistics.by_size += request.size.is_empty() ? 0 : 1;
      statistics.by_doping += request.doping.is_empty() ? 0 : 1;
      statistics.by_interface += request.interface.is_empty() ? 0 : 1;
      statistics.by_field += request.field.is_empty() ? 0 : 1;
      statistics.by_custom += request.custom.is_empty() ? 0 : 1;
      for (Node_index c = first; c < first + forest.node(leaf).child_count; ++c) next.push_back(c);
      if (forest.point_count() > options.max_points)
        throw Limit_error("max_points " + std::to_string(options.max_points) + " reached: the forest has " +
                          std::to_string(forest.point_count()) + " points after " + std::to_string(statistics.splits) +
                          " splits (raise max_points or coarsen the criteria)");
      if (options.progress && statistics.splits % 65536 == 0) options.progress(statistics);
    }
    generation.swap(next);
  }
  statistics.doping_ties = cache.doping_ties;
  if (options.progress) options.progress(statistics);
  return statistics;
}

}  // namespace metree::forest
