// The final mesh: every leaf's template, placed on the leaf's points.
#include <algorithm>
#include <array>
#include <string>

#include "encroachment.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/kernel/parallel.hpp"
#include "metree/tessellate.hpp"

namespace metree::tessellate {
using forest::Forest;
using forest::Forest_node;
using forest::Node_index;

namespace {

// The forest's points in physical coordinates. A tensor grid's points share few coordinates per axis,
// so each distinct coordinate is converted once (four rational operations) and then copied.
std::vector<Rational_point> physical_points(const Forest& forest, const Lattice_frame& frame, unsigned threads) {
  const std::vector<Lattice_point>& lattice = forest.points();
  std::array<std::vector<Lattice_coordinate>, 3> coordinates;
  std::array<std::vector<Rational>, 3> values;
  for (int axis = 0; axis < 3; ++axis) {
    auto& c = coordinates[static_cast<std::size_t>(axis)];
    c.reserve(lattice.size());
    for (const Lattice_point& p : lattice) c.push_back(p[axis]);
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    auto& v = values[static_cast<std::size_t>(axis)];
    v.resize(c.size());
    parallel::parallel_for(c.size(), threads, [&](std::size_t k) { v[k] = frame.physical(axis, c[k]); });
  }
  std::vector<Rational_point> points(lattice.size());
  parallel::parallel_for(points.size(), threads, [&](std::size_t i) {
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const auto& c = coordinates[axis];
      const auto k = std::lower_bound(c.begin(), c.end(), lattice[i][static_cast<int>(axis)]) - c.begin();
      points[i][axis] = values[axis][static_cast<std::size_t>(k)];
    }
  });
  return points;
}

// One leaf's cells, their vertices numbered by the forest's point table.
void place_leaf(const Forest& forest, Node_index leaf, const Leaf_key& key, const Leaf_tessellation& t,
                const Leaf_edge_table& edges, std::vector<Cell>& cells) {
  const Forest_node& node = forest.node(leaf);
  if (!t.uncut_cells.empty() || !edges.missing_edges(node, key, t).empty())
    throw Internal_error("tessellate: the leaf " + to_string(node.element) +
                         " has a Delaunay cell that cannot be cut face to face or a face that does not meet its neighbours' (Algorithm 3 did not run?)");
  std::array<std::uint32_t, leaf_position_count> number{};
  for (Leaf_position p = 0; p < leaf_position_count; ++p)
    if ((key.points >> p & 1u) != 0) number[p] = *forest.find_point(*position_point(node.element.box, p));
  for (const auto& cell : t.cells) {
    Cell c{cell.type, {}, node.region};
    c.vertices.reserve(cell.vertices.size());
    for (const auto p : cell.vertices) c.vertices.push_back(number[p]);
    cells.push_back(std::move(c));
  }
}

}  // namespace

Mesh detail::assemble_leaves(const Forest& forest, const Lattice_frame& frame, Tessellation_cache& cache,
                             const Known_leaves& known, std::vector<std::string> region_names, Tessellation_counts* counts,
                             std::vector<Node_index>* cell_leaf, unsigned threads) {
  // Named references, not a structured binding: clang 14 refuses bindings captured by a lambda.
  const std::vector<Node_index>& leaves = known.leaves;
  const std::vector<Leaf_key>& keys = known.keys;
  const Leaf_edge_table& edges = known.edges;
  if (!edges.crossings().empty())
    throw Internal_error("tessellate: the leaf edges cross at " + to_string(edges.crossings().front()) +
                         ", which is no point (Algorithm 3 did not run?)");
  Mesh mesh;
  mesh.region_names = std::move(region_names);
  mesh.points = physical_points(forest, frame, threads);
  // The cache is not shared between threads: every template is looked up first.
  std::vector<const Leaf_tessellation*> templates(leaves.size());
  for (std::size_t i = 0; i < leaves.size(); ++i) templates[i] = &cache.get(keys[i]);
  mesh.cells = parallel::concatenated(parallel::parallel_chunks<std::vector<Cell>>(
      leaves.size(), threads, [&](std::size_t begin, std::size_t end) {
        std::vector<Cell> cells;
        for (std::size_t i = begin; i < end; ++i) place_leaf(forest, leaves[i], keys[i], *templates[i], edges, cells);
        return cells;
      }));
  Tessellation_counts local;
  local.leaves = leaves.size();
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    local.leaves_not_well_shaped += !templates[i]->well_shaped();
    for (const auto& cell : templates[i]->cells) {
      ++local.cells_by_type[static_cast<std::size_t>(cell.type)];
      if (cell_leaf != nullptr) cell_leaf->push_back(leaves[i]);
    }
  }
  std::vector<char> used(forest.point_count(), 0);
  for (const auto& cell : mesh.cells)
    for (const auto v : cell.vertices) used[v] = 1;
  for (std::size_t i = 0; i < used.size(); ++i)
    if (!used[i])
      throw Internal_error("tessellate: the point " + to_string(forest.points()[i]) +
                           " of the table is in no leaf's point set (the forest is not 1-irregular)");
  if (counts != nullptr) *counts = local;
  return mesh;
}

Mesh assemble_mesh(const Forest& forest, const Lattice_frame& frame, Tessellation_cache& cache,
                   std::vector<std::string> region_names, Tessellation_counts* counts, unsigned threads) {
  const auto leaves = forest.leaves();
  const auto keys = leaf_keys(forest, frame, leaves, threads);
  const Leaf_edge_table edges(forest, leaves, keys, cache, threads);
  return detail::assemble_leaves(forest, frame, cache, {leaves, keys, edges}, std::move(region_names), counts, nullptr, threads);
}

}  // namespace metree::tessellate
