// The leaf edge table: every leaf's hull edges by point numbers in one sorted array, and the points
// where leaf edges cross, for Algorithm 3's face-to-face test. Built from scratch by the constructor (the
// reference), or carried from pass to pass by update(), which looks only at the leaves that changed.
#include <algorithm>
#include <limits>
#include <numeric>

#include "metree/element/element.hpp"
#include "metree/kernel/errors.hpp"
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
using Open_midpoint = Leaf_edge_table::Open_midpoint;

namespace {

std::uint64_t edge_code(forest::Point_number a, forest::Point_number b) {
  return static_cast<std::uint64_t>(std::min(a, b)) << 32 | std::max(a, b);
}

// The position of a corner of the element's box.
Leaf_position corner_position(const Element& e, const Lattice_point& v) {
  int p = 0;
  for (int axis = 2; axis >= 0; --axis) p = 3 * p + (v[axis] == e.box.max[axis] ? 2 : 0);
  return static_cast<Leaf_position>(p);
}

// The open midpoints of the element's edges; `is_point(m, position)` says whether the midpoint m, at
// that position of the leaf, is a point.
template <class Is_point>
void add_open_midpoints(const Element& e, const Is_point& is_point, std::vector<Open_midpoint>& out) {
  const auto v = vertices(e);
  const Element_topology& top = topology(e.type);
  for (int k = 0; k < top.edge_count; ++k) {
    const Lattice_point& p = v[top.edges[static_cast<std::size_t>(k)][0]];
    const Lattice_point& q = v[top.edges[static_cast<std::size_t>(k)][1]];
    std::array<Lattice_coordinate, 3> d{q[0] - p[0], q[1] - p[1], q[2] - p[2]};
    if ((d[0] | d[1] | d[2]) & 1) continue;  // no lattice midpoint: at the lattice's resolution
    const Lattice_point m{{p[0] + d[0] / 2, p[1] + d[1] / 2, p[2] + d[2] / 2}};
    if (is_point(m, *midpoint_position(corner_position(e, p), corner_position(e, q)))) continue;
    const Lattice_coordinate g = std::gcd(std::gcd(d[0], d[1]), d[2]);
    for (auto& x : d) x /= g;
    if (d < std::array<Lattice_coordinate, 3>{}) for (auto& x : d) x = -x;
    out.push_back({m, d});
  }
}

// One leaf's entries: its hull edges (by the template of its key) and its edges' open midpoints.
struct Entries {
  std::vector<std::uint64_t> edges;
  std::vector<Open_midpoint> open;
};

template <class Is_point>
void add_entries(const Forest& forest, const Element& e, const Leaf_key& key, const Leaf_tessellation& t,
                 const Is_point& is_point, Entries& out) {
  std::array<forest::Point_number, leaf_position_count> number{};
  for (Leaf_position p = 0; p < leaf_position_count; ++p)
    if ((key.points >> p & 1u) != 0) number[p] = *forest.find_point(*position_point(e.box, p));
  for (const auto& [a, b] : t.hull_edges) out.edges.push_back(edge_code(number[a], number[b]));
  add_open_midpoints(e, is_point, out.open);
}

// Sorted entries with their counts from unsorted entries.
template <class T>
std::vector<std::pair<T, std::uint32_t>> counted(std::vector<T> entries) {
  std::sort(entries.begin(), entries.end());
  std::vector<std::pair<T, std::uint32_t>> result;
  for (auto& x : entries)
    if (!result.empty() && result.back().first == x) ++result.back().second;
    else result.emplace_back(std::move(x), 1u);
  return result;
}

// `table` with the counts of `added` added and those of `removed` taken away (each a sorted, counted
// list; every removed entry is in the table at least that often).
template <class T>
void apply(std::vector<std::pair<T, std::uint32_t>>& table, const std::vector<std::pair<T, std::uint32_t>>& added,
           const std::vector<std::pair<T, std::uint32_t>>& removed) {
  std::vector<std::pair<T, std::uint32_t>> merged;
  merged.reserve(table.size() + added.size());
  auto r = removed.begin();
  auto a = added.begin();
  for (auto t = table.begin(); t != table.end() || a != added.end();) {
    std::pair<T, std::uint32_t> entry = (t != table.end() && (a == added.end() || t->first <= a->first)) ? *t++ : std::pair{a->first, 0u};
    if (a != added.end() && a->first == entry.first) entry.second += a++->second;
    if (r != removed.end() && r->first == entry.first) entry.second -= r++->second;
    if (entry.second != 0) merged.push_back(std::move(entry));
  }
  if (r != removed.end()) throw Internal_error("tessellate: the leaf edge table lost an entry it was to remove");
  table.swap(merged);
}

// Entries sorted, each with the number of leaves that have it.
struct Counted_entries {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> edges;
  std::vector<std::pair<Open_midpoint, std::uint32_t>> open;
};

// The counted entries of leaves 0 to n - 1: one contiguous range of leaves per thread, whose entries that
// thread sorts and counts; then the ranges' lists are merged in order. Counts do not depend on the split.
template <class Entries_of>
Counted_entries counted_entries(std::size_t n, unsigned threads, const Entries_of& entries_of) {
  const std::size_t parts = parallel::thread_count(threads);
  auto ranges = parallel::parallel_chunks<Counted_entries>(parts, threads, [&](std::size_t begin, std::size_t end) {
    Entries c;
    for (std::size_t i = n * begin / parts; i < n * end / parts; ++i) entries_of(i, c);
    return Counted_entries{counted(std::move(c.edges)), counted(std::move(c.open))};
  });
  Counted_entries all = std::move(ranges.front());
  for (std::size_t k = 1; k < ranges.size(); ++k) {
    apply(all.edges, ranges[k].edges, {});
    apply(all.open, ranges[k].open, {});
  }
  return all;
}

}  // namespace

Leaf_edge_table::Leaf_edge_table(const Forest& forest, const std::vector<Node_index>& leaves,
                                 const std::vector<Leaf_key>& keys, Tessellation_cache& cache, unsigned threads)
    : forest_(&forest) {
  // The cache is not thread-safe: its look-ups come first, in one thread (after Algorithm 3's first
  // pass nearly all are hits); the rest is per leaf and runs in chunks.
  std::vector<const Leaf_tessellation*> templates;
  templates.reserve(leaves.size());
  for (const auto& key : keys) templates.push_back(&cache.get(key));
  const auto is_point = [&](const Lattice_point& m, Leaf_position) { return forest.contains_point(m); };
  Counted_entries all = counted_entries(leaves.size(), threads, [&](std::size_t i, Entries& out) {
    add_entries(forest, forest.node(leaves[i]).element, keys[i], *templates[i], is_point, out);
  });
  edges_ = std::move(all.edges);
  open_ = std::move(all.open);
  find_crossings();
  index_edges(forest.point_count());
}

void Leaf_edge_table::update(const Forest& forest, const std::vector<Node_index>& leaves,
                             const std::vector<Leaf_key>& keys, Tessellation_cache& cache, unsigned threads) {
  forest_ = &forest;
  entered_.resize(forest.node_count());
  struct Change {
    Node_index node;
    Entered entered;
  };
  std::vector<Change> gone, come;  // leaves whose entries are to be removed, and to be added
  for (Node_index n = 0; n < forest.node_count(); ++n)
    if (entered_[n].tessellation != nullptr && !forest.node(n).is_leaf()) gone.push_back({n, entered_[n]});
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    const Entered& was = entered_[leaves[i]];
    if (was.tessellation != nullptr && was.points == keys[i].points) continue;
    if (was.tessellation != nullptr) gone.push_back({leaves[i], was});
    come.push_back({leaves[i], {keys[i].points, &cache.get(keys[i])}});  // the cache in this thread
  }
  const auto entries_of = [&](const std::vector<Change>& changes) {
    return counted_entries(changes.size(), threads, [&](std::size_t i, Entries& out) {
      const Entered& entered = changes[i].entered;
      const auto is_point = [&](const Lattice_point&, Leaf_position p) { return (entered.points >> p & 1u) != 0; };
      add_entries(forest, forest.node(changes[i].node).element, Leaf_key{{}, entered.points}, *entered.tessellation,
                  is_point, out);
    });
  };
  const Counted_entries removed = entries_of(gone), added = entries_of(come);
  apply(edges_, added.edges, removed.edges);
  apply(open_, added.open, removed.open);
  for (const auto& c : gone) entered_[c.node] = {};
  for (const auto& c : come) entered_[c.node] = c.entered;
  find_crossings();
  index_edges(forest.point_count());
}

bool Leaf_edge_table::contains(const Lattice_point& a, const Lattice_point& b) const {
  const auto i = forest_->find_point(a), j = forest_->find_point(b);
  if (!i || !j) return false;
  const auto code = edge_code(*i, *j);
  const auto smaller = std::min(*i, *j);
  if (smaller + 1 >= first_edge_.size()) return false;  // a point newer than the table
  const auto end = edges_.begin() + first_edge_[smaller + 1];
  const auto it = std::lower_bound(edges_.begin() + first_edge_[smaller], end, code,
                                   [](const auto& e, std::uint64_t c) { return e.first < c; });
  return it != end && it->first == code;
}

void Leaf_edge_table::index_edges(std::size_t point_count) {
  if (edges_.size() > std::numeric_limits<std::uint32_t>::max())
    throw Limit_error("tessellate: the leaf edge table has more than 2^32 entries");
  first_edge_.assign(point_count + 1, 0);
  for (const auto& [code, count] : edges_) {
    const auto smaller = code >> 32;
    if (smaller >= point_count) throw Internal_error("tessellate: a leaf edge has a point the forest lacks");
    ++first_edge_[smaller + 1];
  }
  std::partial_sum(first_edge_.begin(), first_edge_.end(), first_edge_.begin());
}

void Leaf_edge_table::find_crossings() {
  crossings_.clear();
  for (std::size_t i = 0; i + 1 < open_.size(); ++i)
    if (open_[i].first.midpoint == open_[i + 1].first.midpoint &&
        (crossings_.empty() || crossings_.back() != open_[i].first.midpoint))
      crossings_.push_back(open_[i].first.midpoint);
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
