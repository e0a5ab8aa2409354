// The leaf edge table: every leaf's hull edges by point numbers in one sorted array, and the points
// where leaf edges cross, for Algorithm 3's face-to-face test.
#include <algorithm>
#include <numeric>

#include "metree/element/element.hpp"
#include "metree/kernel/parallel.hpp"
#include "metree/tessellate.hpp"
#include "leaf_positions.hpp"

namespace metree::tessellate {
using element::Element;
using element::Element_topology;
using element::topology;
using element::vertices;
using forest::Forest;
using forest::Forest_node;
using forest::Node_index;

namespace {

std::uint64_t edge_code(forest::Point_number a, forest::Point_number b) {
  return static_cast<std::uint64_t>(std::min(a, b)) << 32 | std::max(a, b);
}

// A leaf edge's midpoint that is no point, with the edge's primitive direction (first nonzero
// coordinate positive): where two such entries share the midpoint but not the direction, edges cross.
struct Open_midpoint {
  Lattice_point midpoint;
  std::array<Lattice_coordinate, 3> direction;
  friend auto operator<=>(const Open_midpoint&, const Open_midpoint&) = default;
};

void add_open_midpoints(const Forest& forest, const Element& e, std::vector<Open_midpoint>& out) {
  const auto v = vertices(e);
  const Element_topology& top = topology(e.type);
  for (int k = 0; k < top.edge_count; ++k) {
    const Lattice_point& p = v[top.edges[static_cast<std::size_t>(k)][0]];
    const Lattice_point& q = v[top.edges[static_cast<std::size_t>(k)][1]];
    std::array<Lattice_coordinate, 3> d{q[0] - p[0], q[1] - p[1], q[2] - p[2]};
    if ((d[0] | d[1] | d[2]) & 1) continue;  // no lattice midpoint: at the lattice's resolution
    const Lattice_point m{{p[0] + d[0] / 2, p[1] + d[1] / 2, p[2] + d[2] / 2}};
    if (forest.contains_point(m)) continue;
    const Lattice_coordinate g = std::gcd(std::gcd(d[0], d[1]), d[2]);
    for (auto& x : d) x /= g;
    if (d < std::array<Lattice_coordinate, 3>{}) for (auto& x : d) x = -x;
    out.push_back({m, d});
  }
}

// Sorted `part` merged into sorted `all`.
template <class T>
void merge_into(std::vector<T>& all, const std::vector<T>& part) {
  const auto middle = static_cast<std::ptrdiff_t>(all.size());
  all.insert(all.end(), part.begin(), part.end());
  std::inplace_merge(all.begin(), all.begin() + middle, all.end());
}

}  // namespace

Leaf_edge_table::Leaf_edge_table(const Forest& forest, const std::vector<Node_index>& leaves,
                                 const std::vector<Leaf_key>& keys, Tessellation_cache& cache, unsigned threads)
    : forest_(&forest) {
  // The cache is not thread-safe: its look-ups come first, in one thread (after Algorithm 3's first
  // pass nearly all are hits); the rest is per leaf and runs in chunks, each chunk's entries in order.
  std::vector<const Leaf_tessellation*> templates;
  templates.reserve(leaves.size());
  for (const auto& key : keys) templates.push_back(&cache.get(key));
  struct Chunk {
    std::vector<std::uint64_t> edges;
    std::vector<Open_midpoint> open;
  };
  auto chunks = parallel::parallel_chunks<Chunk>(leaves.size(), threads, [&](std::size_t begin, std::size_t end) {
    Chunk c;
    for (std::size_t i = begin; i < end; ++i) {
      const Element& e = forest.node(leaves[i]).element;
      std::array<forest::Point_number, leaf_position_count> number{};
      for (Leaf_position p = 0; p < leaf_position_count; ++p)
        if ((keys[i].points >> p & 1u) != 0) number[p] = *forest.find_point(*position_point(e.box, p));
      for (const auto& [a, b] : templates[i]->hull_edges) c.edges.push_back(edge_code(number[a], number[b]));
      add_open_midpoints(forest, e, c.open);
    }
    std::sort(c.edges.begin(), c.edges.end());
    std::sort(c.open.begin(), c.open.end());
    return c;
  });
  std::vector<Open_midpoint> open;
  for (auto& c : chunks) {
    merge_into(edges_, c.edges);
    merge_into(open, c.open);
  }
  edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
  open.erase(std::unique(open.begin(), open.end()), open.end());
  for (std::size_t i = 0; i + 1 < open.size(); ++i)
    if (open[i].midpoint == open[i + 1].midpoint && (crossings_.empty() || crossings_.back() != open[i].midpoint))
      crossings_.push_back(open[i].midpoint);
}

bool Leaf_edge_table::contains(const Lattice_point& a, const Lattice_point& b) const {
  const auto i = forest_->find_point(a), j = forest_->find_point(b);
  return i && j && std::binary_search(edges_.begin(), edges_.end(), edge_code(*i, *j));
}

std::vector<std::array<Leaf_position, 2>> Leaf_edge_table::missing_edges(const Forest_node& leaf, const Leaf_key& key,
                                                                         const Leaf_tessellation& t) const {
  const auto is_edge = [&](Leaf_position a, Leaf_position b) {
    return std::binary_search(t.hull_edges.begin(), t.hull_edges.end(), std::array{std::min(a, b), std::max(a, b)});
  };
  std::vector<std::array<Leaf_position, 2>> missing;
  const auto& across = detail::across_face_pairs(leaf.element.type, leaf.element.orientation);
  for (const auto& [a, b] : across) {
    if ((key.points >> a & 1u) == 0 || (key.points >> b & 1u) == 0 || is_edge(a, b)) continue;
    // Or split at its midpoint into two edges (the neighbour's segment passes through a point of ours).
    const auto m = midpoint_position(a, b);
    if (m && (key.points >> *m & 1u) != 0 && is_edge(a, *m) && is_edge(*m, b)) continue;
    if (contains(*position_point(leaf.element.box, a), *position_point(leaf.element.box, b))) missing.push_back({a, b});
  }
  return missing;
}

}  // namespace metree::tessellate
