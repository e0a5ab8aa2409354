// Algorithm 3: make every irregular leaf splittable (Section 4.4.2). docs/tessellate.md argues that it
// terminates; the limits below enforce it.
//
// Each pass first makes the forest 1-irregular, then decides for every leaf on the forest as it is at
// that moment, and only then applies the decisions (a Jacobi sweep), so that neither the order of the
// leaves nor a symmetry of the device changes the result. The rules for a leaf that is not well-shaped
// are invariant sets, never "the first of several" (splittable: well-shaped and cut face to face):
//   1. the edge midpoints and face centres whose insertion alone makes it splittable: insert those on the
//      longest edges (a face centre counts with its face's diagonal);
//   2. else, if inserting all its missing edge midpoints makes it splittable, insert them all
//      (Figure 16 (c) inserts two); else the same with all missing face centres too;
//   3. else refine it across its longest axes (all of equal longest physical extent) whose closed split
//      does not deepen its tree beyond the depth the tree had before smoothing;
//   4. else across its longest axes within max_depth; else a Limit_error.
#include <algorithm>
#include <set>
#include <string>

#include "metree/balance.hpp"
#include "metree/element/split.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/tessellate.hpp"

namespace metree {
namespace {

std::int64_t squared_edge_length(const Leaf_key& key, Leaf_position midpoint) {
  const auto o = leaf_position_offsets(midpoint);
  std::int64_t sum = 0;
  for (std::size_t a = 0; a < 3; ++a)
    if (o[a] == 1) sum += 4 * key.half_extents[a] * key.half_extents[a];
  return sum;
}

// Rules 1 and 2: the positions to insert, or none.
std::vector<Leaf_position> points_to_insert(const Element& element, const Leaf_key& key, Tessellation_cache& cache) {
  // Candidates: edge midpoints (Figure 16) and the centres of quadrilateral faces.
  std::vector<Leaf_position> candidates;
  std::uint32_t all_edges = key.points, all = key.points;
  const std::uint32_t edge_midpoints = edge_midpoint_positions(element.type, element.orientation);
  const std::uint32_t wanted = (edge_midpoints | face_centre_positions(element.type, element.orientation)) & ~key.points;
  for (Leaf_position p = 0; p < leaf_position_count; ++p)
    if ((wanted >> p & 1u) != 0 && position_point(element.box, p)) {
      candidates.push_back(p);
      all |= 1u << p;
      if ((edge_midpoints >> p & 1u) != 0) all_edges |= 1u << p;
    }
  std::vector<Leaf_position> singles;
  for (const auto p : candidates)
    if (cache.get(Leaf_key{key.half_extents, key.points | 1u << p}).splittable()) singles.push_back(p);
  if (!singles.empty()) {
    std::int64_t longest = 0;
    for (const auto p : singles) longest = std::max(longest, squared_edge_length(key, p));
    std::erase_if(singles, [&](Leaf_position p) { return squared_edge_length(key, p) != longest; });
    return singles;
  }
  const auto positions_of = [&](std::uint32_t mask) {
    std::vector<Leaf_position> out;
    for (const auto p : candidates)
      if ((mask >> p & 1u) != 0) out.push_back(p);
    return out;
  };
  for (const std::uint32_t mask : {all_edges, all})
    if (mask != key.points && cache.get(Leaf_key{key.half_extents, mask}).splittable()) return positions_of(mask);
  return {};
}

// A splittable leaf whose face misses a neighbour's edge across a quadrilateral face gets that face's
// centre (the segment's midpoint); across a triangle the leaf is refined instead.
std::vector<Leaf_position> face_centres_for(const std::vector<std::array<Leaf_position, 2>>& missing) {
  std::vector<Leaf_position> centres;
  for (const auto& [a, b] : missing) {
    const auto centre = midpoint_position(a, b);
    if (!centre) return {};
    centres.push_back(*centre);
  }
  std::sort(centres.begin(), centres.end());
  centres.erase(std::unique(centres.begin(), centres.end()), centres.end());
  return centres;
}

// Rules 3 and 4: the axes to refine across (closed), or none when max_depth forbids every choice.
Axis_set axes_to_refine(const Forest_node& node, const Leaf_key& key, int tree_depth, int max_depth, bool& deeper) {
  std::set<std::int64_t, std::greater<>> extents(key.half_extents.begin(), key.half_extents.end());
  for (const int limit : {tree_depth, max_depth}) {
    for (const auto extent : extents) {
      Axis_set requested;
      for (int a = 0; a < 3; ++a)
        if (key.half_extents[static_cast<std::size_t>(a)] == extent) requested = requested | Axis_set::of(a);
      const Axis_set closed = smallest_closed_superset(node.element, requested);
      bool fits = true;
      for (int a = 0; a < 3; ++a)
        if (closed.contains(a) && node.level[static_cast<std::size_t>(a)] + 1 > limit) fits = false;
      if (fits) {
        deeper = limit != tree_depth;
        return closed;
      }
    }
  }
  return {};
}

std::vector<Node_index> roots_of_nodes(const Forest& forest) {
  std::vector<Node_index> root(forest.node_count());
  for (Node_index n = 0; n < forest.node_count(); ++n) {
    const auto parent = forest.node(n).parent;
    root[n] = parent == no_node ? n : root[parent];  // a parent always precedes its children
  }
  return root;
}

}  // namespace

Smoothing_statistics make_leaves_splittable(Forest& forest, const Lattice_frame& frame, Tessellation_cache& cache,
                                            const Smoothing_options& options) {
  Smoothing_statistics stats;
  stats.points_before = forest.point_count();
  std::vector<int> tree_depth(forest.root_count(), 0);
  {
    const auto root = roots_of_nodes(forest);
    for (const auto leaf : forest.leaves())
      for (const auto level : forest.node(leaf).level)
        tree_depth[root[leaf]] = std::max(tree_depth[root[leaf]], static_cast<int>(level));
  }
  for (;;) {
    if (stats.loops >= options.max_loops)
      throw Limit_error("tessellate: Algorithm 3 did not settle in max_loops = " + std::to_string(options.max_loops) +
                        " passes (raise it with --max-smoothing-loops)");
    ++stats.loops;
    stats.balance_splits += balance_synchronous(forest).splits;
    const auto root = roots_of_nodes(forest);
    const Leaf_edge_table edges(forest, frame, cache);

    std::set<Lattice_point> insertions(edges.crossings().begin(), edges.crossings().end());
    std::vector<std::pair<Node_index, Axis_set>> refinements;
    for (const auto leaf : forest.leaves()) {
      const Forest_node& node = forest.node(leaf);
      const Leaf_key key = leaf_key(forest, frame, leaf);
      ++stats.leaf_decisions;
      const Leaf_tessellation& t = cache.get(key);
      const auto missing = t.splittable() ? edges.missing_edges(node, key, t) : decltype(edges.missing_edges(node, key, t)){};
      if (t.splittable() && missing.empty()) continue;
      const auto points = t.splittable() ? face_centres_for(missing) : points_to_insert(node.element, key, cache);
      if (!points.empty()) {
        for (const auto p : points) insertions.insert(*position_point(node.element.box, p));
        continue;
      }
      bool deeper = false;
      const Axis_set axes = axes_to_refine(node, key, tree_depth[root[leaf]], options.max_depth, deeper);
      if (axes.is_empty())
        throw Limit_error("tessellate: the leaf " + to_string(node.element) +
                          " is not splittable and no edge midpoint helps; refining it would pass max_depth = " +
                          std::to_string(options.max_depth) + " (raise it with --max-depth)");
      refinements.emplace_back(leaf, axes);
      stats.deeper_refinements += deeper;
    }
    if (insertions.empty() && refinements.empty()) break;

    const auto before = forest.point_count();
    for (const auto& p : insertions) stats.points_inserted += forest.add_point(p);
    for (const auto& [leaf, axes] : refinements) forest.refine(leaf, axes);
    stats.refinements += refinements.size();
    stats.points_added += forest.point_count() - before;
    if (refinements.empty() && forest.point_count() == before)
      throw Internal_error("tessellate: Algorithm 3 decided to insert only points that exist already");
    if (forest.point_count() > options.max_points)
      throw Limit_error("tessellate: the forest has " + std::to_string(forest.point_count()) +
                        " points, more than max_points = " + std::to_string(options.max_points) +
                        " (raise it with --max-points)");
    if (options.progress) options.progress(stats);
  }
  // Points added by the balance splits inside the loop count too: everything since the start.
  stats.points_added = forest.point_count() - stats.points_before;
  return stats;
}

}  // namespace metree
