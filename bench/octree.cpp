#include "octree.hpp"

#include <algorithm>
#include <stdexcept>

using namespace metree::element;
using namespace metree::forest;
using namespace metree::balance;

namespace metree::bench {

std::uint64_t Rng::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

Forest make_random_octree(const Random_octree_options& options) {
  const Lattice_box root{{{0, 0, 0}}, {{root_side, root_side, root_side}}};
  Forest forest({{Element{Element_type::brick, 0, root}, 0}});
  Rng rng(options.seed);
  std::size_t leaves = 1;
  std::vector<Node_index> level{0}, next;
  for (int depth = 0; depth <= max_random_level && !level.empty(); ++depth) {
    // Fisher-Yates: the order in which this level's leaves are offered a split.
    for (std::size_t i = level.size(); i > 1; --i) std::swap(level[i - 1], level[rng.below(i)]);
    const double p = depth < options.full_levels ? 1.0 : options.split_probability;
    next.clear();
    for (const Node_index leaf : level) {
      if (leaves >= options.target_leaves) return forest;
      if (rng.unit() >= p) continue;
      const Node_index first = forest.refine(leaf, Axis_set::all());
      for (Node_index c = 0; c < 8; ++c) next.push_back(first + c);
      leaves += 7;
    }
    std::swap(level, next);
  }
  return forest;
}

Octant_key octant_key(int level, std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return (static_cast<std::uint64_t>(level) << 57) | (static_cast<std::uint64_t>(x) << 38) |
         (static_cast<std::uint64_t>(y) << 19) | static_cast<std::uint64_t>(z);
}

bool cube_key(const Forest_node& node, Octant_key& key) {
  const Lattice_box& box = node.element.box;
  const Lattice_coordinate side = box.extent(0);
  if (box.extent(1) != side || box.extent(2) != side) return false;
  int level = 0;
  while ((root_side >> level) > side) ++level;
  if ((root_side >> level) != side) return false;  // not a power-of-two fraction of the root
  key = octant_key(level, static_cast<std::uint32_t>(box.min[0] / 2), static_cast<std::uint32_t>(box.min[1] / 2),
                   static_cast<std::uint32_t>(box.min[2] / 2));
  return true;
}

namespace {

// The nodes below node_limit that were split (internal) or not (leaves) before node_limit existed.
std::vector<Octant_key> keys_at(const Forest& forest, std::size_t node_limit, bool internal) {
  std::vector<Octant_key> keys;
  for (Node_index n = 0; n < node_limit; ++n) {
    const Forest_node& node = forest.node(n);
    if ((!node.is_leaf() && node.first_child < node_limit) != internal) continue;
    Octant_key key = 0;
    if (!cube_key(node, key)) throw std::logic_error("bench: a node of the random octree is not a cube");
    keys.push_back(key);
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace

std::vector<Octant_key> internal_keys(const Forest& forest, std::size_t node_limit) {
  return keys_at(forest, node_limit, true);
}

std::vector<Octant_key> leaf_keys_at(const Forest& forest, std::size_t node_limit) {
  return keys_at(forest, node_limit, false);
}

std::vector<Octant_key> leaf_keys(const Forest& forest, std::size_t& non_cubes) {
  std::vector<Octant_key> keys;
  non_cubes = 0;
  for (const Node_index leaf : forest.leaves()) {
    Octant_key key = 0;
    if (cube_key(forest.node(leaf), key))
      keys.push_back(key);
    else
      ++non_cubes;
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

Balance_statistics balance_isotropic(Forest& forest) {
  Balance_statistics statistics;
  bool split = true;
  while (split) {
    split = false;
    ++statistics.passes;
    for (const Node_index leaf : forest.leaves()) {
      ++statistics.leaf_checks;
      if (overrefined_edge_axes(forest, leaf).is_empty()) continue;
      forest.refine(leaf, Axis_set::all());
      ++statistics.splits;
      split = true;
    }
  }
  return statistics;
}

Containment compare_with_cubes(const Forest& forest, const std::vector<Octant_key>& cubes) {
  Containment result;
  for (const Octant_key key : cubes) {
    const int level = static_cast<int>(key >> 57);
    const Lattice_coordinate half = root_side >> (level + 1);
    const std::uint64_t mask = (std::uint64_t{1} << 19) - 1;
    Lattice_point min;
    min[0] = static_cast<Lattice_coordinate>((key >> 38) & mask) * 2;
    min[1] = static_cast<Lattice_coordinate>((key >> 19) & mask) * 2;
    min[2] = static_cast<Lattice_coordinate>(key & mask) * 2;
    const Lattice_point centre{{min[0] + half, min[1] + half, min[2] + half}};
    // Descend by the centre: the child whose half-open box holds it (children tile their parent).
    Node_index n = 0;
    while (!forest.node(n).is_leaf()) {
      const Forest_node& node = forest.node(n);
      Node_index found = no_node;
      for (Node_index c = node.first_child; c < node.first_child + node.child_count && found == no_node; ++c) {
        const Lattice_box& b = forest.node(c).element.box;
        bool inside = true;
        for (int a = 0; a < 3; ++a) inside = inside && b.min[a] <= centre[a] && centre[a] < b.max[a];
        if (inside) found = c;
      }
      if (found == no_node) throw std::logic_error("bench: the children of a brick do not tile it");
      n = found;
    }
    const Lattice_box& leaf = forest.node(n).element.box;
    bool contains = true;
    for (int a = 0; a < 3; ++a) contains = contains && leaf.min[a] <= min[a] && min[a] + 2 * half <= leaf.max[a];
    ++(contains ? result.cubes_inside_one_leaf : result.cubes_split_by_forest);
  }
  return result;
}

}  // namespace metree::bench
