// The final mesh: every leaf's template, placed on the leaf's points.
#include <string>

#include "encroachment.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/tessellate.hpp"

namespace metree::tessellate {
using forest::Forest;
using forest::Forest_node;
using forest::Node_index;

Mesh detail::assemble_leaves(const Forest& forest, const Lattice_frame& frame, Tessellation_cache& cache,
                             std::vector<std::string> region_names, Tessellation_counts* counts,
                             std::vector<Node_index>* cell_leaf) {
  Mesh mesh;
  mesh.region_names = std::move(region_names);
  mesh.points.reserve(forest.point_count());
  for (const auto& p : forest.points()) {
    const Point_3 q = frame.physical(p);
    mesh.points.push_back({q.x(), q.y(), q.z()});
  }
  Tessellation_counts local;
  std::vector<bool> used(forest.point_count(), false);
  const auto leaves = forest.leaves();
  const auto keys = leaf_keys(forest, frame, leaves);
  const Leaf_edge_table edges(forest, leaves, keys, cache);
  if (!edges.crossings().empty())
    throw Internal_error("tessellate: the leaf edges cross at " + to_string(edges.crossings().front()) +
                         ", which is no point (Algorithm 3 did not run?)");
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    const Node_index leaf = leaves[i];
    const Forest_node& node = forest.node(leaf);
    const Leaf_key& key = keys[i];
    const Leaf_tessellation& t = cache.get(key);
    ++local.leaves;
    local.leaves_not_well_shaped += !t.well_shaped();
    if (!t.uncut_cells.empty() || !edges.missing_edges(node, key, t).empty())
      throw Internal_error("tessellate: the leaf " + to_string(node.element) +
                           " has a Delaunay cell that cannot be cut face to face or a face that does not meet its neighbours' (Algorithm 3 did not run?)");
    std::array<std::uint32_t, leaf_position_count> number{};
    for (Leaf_position p = 0; p < leaf_position_count; ++p)
      if ((key.points >> p & 1u) != 0) {
        number[p] = *forest.find_point(*position_point(node.element.box, p));
        used[number[p]] = true;
      }
    for (const auto& cell : t.cells) {
      Cell c{cell.type, {}, node.region};
      for (const auto p : cell.vertices) c.vertices.push_back(number[p]);
      mesh.cells.push_back(std::move(c));
      if (cell_leaf != nullptr) cell_leaf->push_back(leaf);
      ++local.cells_by_type[static_cast<std::size_t>(cell.type)];
    }
  }
  for (std::size_t i = 0; i < used.size(); ++i)
    if (!used[i])
      throw Internal_error("tessellate: the point " + to_string(forest.points()[i]) +
                           " of the table is in no leaf's point set (the forest is not 1-irregular)");
  if (counts != nullptr) *counts = local;
  return mesh;
}

Mesh assemble_mesh(const Forest& forest, const Lattice_frame& frame, Tessellation_cache& cache,
                   std::vector<std::string> region_names, Tessellation_counts* counts) {
  return detail::assemble_leaves(forest, frame, cache, std::move(region_names), counts, nullptr);
}

}  // namespace metree::tessellate
