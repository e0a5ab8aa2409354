// Algorithm 3: make every irregular leaf splittable (Section 4.4.2). docs/tessellate.md argues that it
// terminates; the limits below enforce it.
//
// Each pass first makes the forest 1-irregular, then decides for every leaf on the forest as it is at
// that moment, and only then applies the decisions (a Jacobi sweep), so that neither the order of the
// leaves nor a symmetry of the device changes the result. The rules for a leaf that is not well-shaped
// are invariant sets, never "the first of several" (splittable: well-shaped and cut face to face).
// Rules 1 to 4 are tried in two rounds: first only with points in the leaf's occupied mid-planes (a
// mid-plane is the plane halfway across one axis; it is occupied when a point of the key lies in it),
// then with all. A point that opens a mid-plane lies on the faces of the neighbours across the two
// other axes, and where those are thin across one of them, each must take the plane's points too and
// passes them on: a front through the whole layer. A point in an occupied plane completes a plane its
// neighbours have, or will need, anyway.
//   1. the edge midpoints and face centres whose insertion alone makes it splittable: insert those on the
//      longest edges (a face centre counts with its face's diagonal);
//   2. else the refinement across one axis (closed) whose children are all splittable at once, within the
//      depth the tree had before smoothing ("refinement across the problematic direction"): it adds only
//      the children's corners, where rule 4 would put a point on every edge and so into every neighbour
//      (in the first round only a refinement whose new corners lie in occupied mid-planes);
//   3. else the fewest candidates, two or three, whose insertion together makes it splittable (Figure 16
//      (c) inserts two): of those sets, the ones of least total squared edge length, their union;
//   4. else, if inserting all its missing edge midpoints makes it splittable, insert them all; else the
//      same with all missing face centres too;
//   5. else refine it across its longest axes (all of equal longest physical extent) whose closed split
//      does not deepen its tree beyond the depth the tree had before smoothing;
//   6. else across its longest axes within max_depth; else a Limit_error.
// When no leaf asks for anything, the leaves on the boundary of the domain are looked at against the
// whole mesh (encroachment.hpp): one whose sphere reaches across the outside onto a point of another
// leaf is refined as in rules 5 and 6, and the passes go on.
#include <algorithm>
#include <optional>
#include <set>
#include <string>

#include "changed_leaves.hpp"
#include "encroachment.hpp"
#include "metree/balance.hpp"
#include "metree/element/split.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/kernel/parallel.hpp"
#include "metree/tessellate.hpp"

namespace metree::tessellate {
using balance::balance_synchronous;
using element::Axis_set;
using element::Children;
using element::Element;
using element::smallest_closed_superset;
using element::split;
using element::vertices;
using forest::Forest;
using forest::Forest_node;
using forest::no_node;
using forest::Node_index;

namespace {

std::int64_t squared_edge_length(const Leaf_key& key, Leaf_position midpoint) {
  const auto o = leaf_position_offsets(midpoint);
  std::int64_t sum = 0;
  for (std::size_t a = 0; a < 3; ++a)
    if (o[a] == 1) sum += 4 * key.half_extents[a] * key.half_extents[a];
  return sum;
}

// The positions of the mid-plane across axis a: offset 1 along a.
constexpr std::uint32_t mid_plane_positions(int a) {
  std::uint32_t m = 0;
  for (Leaf_position p = 0; p < leaf_position_count; ++p)
    if (leaf_position_offsets(p)[static_cast<std::size_t>(a)] == 1) m |= 1u << p;
  return m;
}

// Whether some of these positions lie in a mid-plane of the leaf that holds no point of its key.
bool opens_mid_plane(const Leaf_key& key, std::uint32_t positions) {
  for (int a = 0; a < 3; ++a) {
    const std::uint32_t plane = mid_plane_positions(a);
    if ((key.points & plane) == 0 && (positions & plane) != 0) return true;
  }
  return false;
}

// The edge midpoints (Figure 16) and quadrilateral face centres a leaf could get: the missing ones that
// are lattice points.
struct Insertion_candidates {
  std::vector<Leaf_position> positions;
  std::uint32_t with_edge_midpoints = 0;  // the key's points and every candidate edge midpoint
  std::uint32_t with_all = 0;             // and every candidate face centre
};

Insertion_candidates insertion_candidates(const Element& element, const Leaf_key& key) {
  Insertion_candidates c;
  c.with_edge_midpoints = c.with_all = key.points;
  const std::uint32_t edge_midpoints = edge_midpoint_positions(element.type, element.orientation);
  const std::uint32_t wanted = (edge_midpoints | face_centre_positions(element.type, element.orientation)) & ~key.points;
  for (Leaf_position p = 0; p < leaf_position_count; ++p)
    if ((wanted >> p & 1u) != 0 && position_point(element.box, p)) {
      c.positions.push_back(p);
      c.with_all |= 1u << p;
      if ((edge_midpoints >> p & 1u) != 0) c.with_edge_midpoints |= 1u << p;
    }
  return c;
}

// The candidates that open no mid-plane (the first round of rules 1 to 4).
Insertion_candidates in_occupied_mid_planes(const Insertion_candidates& all, const Leaf_key& key) {
  Insertion_candidates c;
  c.with_edge_midpoints = c.with_all = key.points;
  for (const auto p : all.positions)
    if (!opens_mid_plane(key, 1u << p)) {
      c.positions.push_back(p);
      c.with_all |= 1u << p;
      c.with_edge_midpoints |= all.with_edge_midpoints & 1u << p;
    }
  return c;
}

// Rule 1: of the candidates whose insertion alone makes the leaf splittable, those on the longest edges.
std::vector<Leaf_position> single_insertions(const Insertion_candidates& c, const Leaf_key& key,
                                             Tessellation_cache& cache) {
  std::vector<Leaf_position> singles;
  for (const auto p : c.positions)
    if (cache.get(Leaf_key{key.half_extents, key.points | 1u << p}).splittable()) singles.push_back(p);
  std::int64_t longest = 0;
  for (const auto p : singles) longest = std::max(longest, squared_edge_length(key, p));
  std::erase_if(singles, [&](Leaf_position p) { return squared_edge_length(key, p) != longest; });
  return singles;
}

// Calls f(mask) for every mask of `size` bits among `bits`, from `from` on.
template <class F>
void for_each_subset(const std::vector<std::uint32_t>& bits, std::size_t size, std::size_t from, std::uint32_t mask,
                     const F& f) {
  if (size == 0) return f(mask);
  for (std::size_t i = from; i + size <= bits.size(); ++i) for_each_subset(bits, size - 1, i + 1, mask | bits[i], f);
}

std::int64_t squared_edge_lengths(const Leaf_key& key, std::uint32_t mask) {
  std::int64_t sum = 0;
  for (Leaf_position p = 0; p < leaf_position_count; ++p)
    if ((mask >> p & 1u) != 0) sum += squared_edge_length(key, p);
  return sum;
}

// A point of a polygon's plane and a normal of it, from three positions' offsets that span it (the first
// three may lie on one edge). Offsets are an affine image of the leaf, so coplanarity is kept.
struct Offset_plane {
  std::array<int, 3> point, normal;
  bool contains(const std::array<int, 3>& q) const {
    return normal[0] * (q[0] - point[0]) + normal[1] * (q[1] - point[1]) + normal[2] * (q[2] - point[2]) == 0;
  }
};

Offset_plane plane_of(const std::vector<Leaf_position>& polygon) {
  const auto a = leaf_position_offsets(polygon[0]), b = leaf_position_offsets(polygon[1]);
  const std::array<int, 3> u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  for (std::size_t i = 2; i < polygon.size(); ++i) {
    const auto c = leaf_position_offsets(polygon[i]);
    const std::array<int, 3> w{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const std::array<int, 3> n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    if (n != std::array<int, 3>{}) return {a, n};
  }
  return {a, {}};  // not reached for a polygon; a zero normal makes every candidate coplanar
}

// For each hull polygon of the leaf that fails Theorem 4, the candidates in its plane. A set of
// insertions with none of them leaves that plane's points, and so its Delaunay subdivision and the
// point inside the polygon's sphere, as they are: it cannot settle the leaf.
std::vector<std::uint32_t> candidates_in_failing_planes(const Leaf_tessellation& t, const std::vector<Leaf_position>& candidates) {
  std::vector<std::uint32_t> planes;
  for (const auto& v : t.violations) {
    const Offset_plane plane = plane_of(v.polygon);
    std::uint32_t in_plane = 0;
    for (const auto c : candidates)
      if (plane.contains(leaf_position_offsets(c))) in_plane |= 1u << c;
    planes.push_back(in_plane);
  }
  return planes;
}

// Rule 3 on the leaf's candidates (fewest_settling_insertions).
std::vector<Leaf_position> fewest_insertions(const Insertion_candidates& c, const Leaf_key& key, Tessellation_cache& cache) {
  std::vector<std::uint32_t> bits;
  for (const auto p : c.positions) bits.push_back(1u << p);
  const auto planes = candidates_in_failing_planes(cache.get(key), c.positions);
  const auto may_settle = [&](std::uint32_t mask) {
    return std::all_of(planes.begin(), planes.end(), [&](std::uint32_t in_plane) { return (mask & in_plane) != 0; });
  };
  for (std::size_t size = 2; size <= max_points_inserted_together; ++size) {
    // In order of cost, so that the search stops at the first cost that settles the leaf: most leaves
    // are settled by the cheapest sets, and each set looked at may be a leaf template to compute.
    std::vector<std::pair<std::int64_t, std::uint32_t>> sets;
    for_each_subset(bits, size, 0, 0, [&](std::uint32_t mask) { sets.emplace_back(squared_edge_lengths(key, mask), mask); });
    std::sort(sets.begin(), sets.end());
    std::int64_t least = -1;
    std::uint32_t chosen = 0;
    for (const auto& [cost, mask] : sets) {
      if (least >= 0 && cost > least) break;
      if (!may_settle(mask) || !cache.get(Leaf_key{key.half_extents, key.points | mask}).splittable()) continue;
      least = cost;
      chosen |= mask;
    }
    if (chosen == 0) continue;
    if (!cache.get(Leaf_key{key.half_extents, key.points | chosen}).splittable()) return {};
    std::vector<Leaf_position> out;
    for (const auto p : c.positions)
      if ((chosen >> p & 1u) != 0) out.push_back(p);
    return out;
  }
  return {};
}

}  // namespace

std::vector<Leaf_position> fewest_settling_insertions(const Element& element, const Leaf_key& key,
                                                      Tessellation_cache& cache) {
  return fewest_insertions(insertion_candidates(element, key), key, cache);
}

namespace {

// Rule 4: all candidate edge midpoints, if they make the leaf splittable; else all candidates, if they do.
std::vector<Leaf_position> full_insertions(const Insertion_candidates& c, const Leaf_key& key,
                                           Tessellation_cache& cache) {
  for (const std::uint32_t mask : {c.with_edge_midpoints, c.with_all})
    if (mask != key.points && cache.get(Leaf_key{key.half_extents, mask}).splittable()) {
      std::vector<Leaf_position> out;
      for (const auto p : c.positions)
        if ((mask >> p & 1u) != 0) out.push_back(p);
      return out;
    }
  return {};
}

}  // namespace

Leaf_insertion settling_insertion(const Element& element, const Leaf_key& key, Tessellation_cache& cache,
                                  const std::function<bool(bool may_open_mid_planes)>& rule_2) {
  const auto all = insertion_candidates(element, key);
  const auto occupied = in_occupied_mid_planes(all, key);
  for (const bool opening : {false, true}) {
    const auto& candidates = opening ? all : occupied;
    // Every candidate in an occupied plane: the insertions of the second round are those of the first.
    const bool tried = opening && all.positions.size() == occupied.positions.size();
    if (!tried) {
      auto points = single_insertions(candidates, key, cache);
      if (!points.empty()) return {1, std::move(points), opening};
    }
    if (rule_2 && rule_2(opening)) return {2, {}, opening};
    if (tried) continue;
    if (auto points = fewest_insertions(candidates, key, cache); !points.empty()) return {3, std::move(points), opening};
    if (auto points = full_insertions(candidates, key, cache); !points.empty()) return {4, std::move(points), opening};
  }
  return {};
}

namespace {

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

// Whether a split across these axes keeps the leaf within `limit` levels along each of them.
bool fits_depth(const Forest_node& node, Axis_set axes, int limit) {
  for (int a = 0; a < 3; ++a)
    if (axes.contains(a) && node.level[static_cast<std::size_t>(a)] + 1 > limit) return false;
  return true;
}

// Rules 5 and 6: the axes to refine across (closed), or none when max_depth forbids every choice.
Axis_set axes_to_refine(const Forest_node& node, const Leaf_key& key, int tree_depth, int max_depth, bool& deeper) {
  std::set<std::int64_t, std::greater<>> extents(key.half_extents.begin(), key.half_extents.end());
  for (const int limit : {tree_depth, max_depth}) {
    for (const auto extent : extents) {
      Axis_set requested;
      for (int a = 0; a < 3; ++a)
        if (key.half_extents[static_cast<std::size_t>(a)] == extent) requested = requested | Axis_set::of(a);
      const Axis_set closed = smallest_closed_superset(node.element, requested);
      if (fits_depth(node, closed, limit)) {
        deeper = limit != tree_depth;
        return closed;
      }
    }
  }
  return {};
}

// Rules 5 and 6 as a decision: the axes, counted as deeper when past the tree's depth, or a Limit_error
// saying why the leaf needed refining.
Axis_set longest_axes(const Forest_node& node, const Leaf_key& key, int tree_depth, int max_depth,
                      Smoothing_statistics& stats, const std::string& why) {
  bool deeper = false;
  const Axis_set axes = axes_to_refine(node, key, tree_depth, max_depth, deeper);
  if (axes.is_empty())
    throw Limit_error("tessellate: the leaf " + to_string(node.element) + why + "; refining it would pass max_depth = " +
                      std::to_string(max_depth) + " (raise it with --max-depth)");
  stats.deeper_refinements += deeper;
  return axes;
}

// The number of children, if refining the leaf across these closed axes gives children that are all
// splittable, on the forest's points and the children's corners (the points the refinement would enter).
std::optional<std::size_t> splittable_children(const Forest& forest, const Lattice_frame& frame, const Element& element,
                                               Axis_set axes, Tessellation_cache& cache) {
  Children children;
  try {
    children = split(element, axes);
  } catch (const Limit_error&) {
    return std::nullopt;  // an odd extent: the lattice resolution is exhausted
  }
  std::set<Lattice_point> corners;
  for (const auto& child : children)
    for (const auto& v : vertices(child)) corners.insert(v);
  const auto is_point = [&](const Lattice_point& q) { return forest.contains_point(q) || corners.count(q) != 0; };
  for (const auto& child : children)
    if (!cache.get(element_key(child, frame, is_point)).splittable()) return std::nullopt;
  return children.size();
}

// The positions of the corners a split across these axes gives its children that are no corners of the
// leaf: offset 1 along some of the axes, 0 or 2 along the others.
std::uint32_t new_corner_positions(Axis_set axes) {
  std::uint32_t m = 0;
  for (Leaf_position p = 0; p < leaf_position_count; ++p) {
    const auto o = leaf_position_offsets(p);
    bool halfway_across_a_split = false, at_an_end_of_the_others = true;
    for (int a = 0; a < 3; ++a)
      if (o[static_cast<std::size_t>(a)] == 1) {
        if (axes.contains(a)) halfway_across_a_split = true;
        else at_an_end_of_the_others = false;
      }
    if (halfway_across_a_split && at_an_end_of_the_others) m |= 1u << p;
  }
  return m;
}

// Rule 2: the refinement whose children are all splittable at once ("refinement across the problematic
// direction", Section 4.4.2): of the closed splits across one axis that do so within the tree's depth,
// those with the fewest children, then across the longest axis. Several left (equal extents): their
// union, if it does so too. None: {}. Unless `may_open_mid_planes`, only splits whose new corners lie in
// occupied mid-planes of the leaf are looked at.
Axis_set settling_refinement(const Forest& forest, const Lattice_frame& frame, const Forest_node& node,
                             const Leaf_key& key, int limit, bool may_open_mid_planes, Tessellation_cache& cache) {
  struct Candidate {
    Axis_set axes;
    std::size_t children;
    std::int64_t extent;
  };
  std::vector<Candidate> working;
  for (int a = 0; a < 3; ++a) {
    const Axis_set axes = smallest_closed_superset(node.element, Axis_set::of(a));
    if (!fits_depth(node, axes, limit)) continue;
    if (!may_open_mid_planes && opens_mid_plane(key, new_corner_positions(axes))) continue;
    if (std::any_of(working.begin(), working.end(), [&](const Candidate& c) { return c.axes == axes; })) continue;
    const auto children = splittable_children(forest, frame, node.element, axes, cache);
    if (!children) continue;
    std::int64_t extent = 0;
    for (int b = 0; b < 3; ++b)
      if (axes.contains(b)) extent = std::max(extent, key.half_extents[static_cast<std::size_t>(b)]);
    working.push_back({axes, *children, extent});
  }
  if (working.empty()) return {};
  const auto best = *std::min_element(working.begin(), working.end(), [](const Candidate& x, const Candidate& y) {
    return std::make_pair(x.children, -x.extent) < std::make_pair(y.children, -y.extent);
  });
  Axis_set chosen;
  for (const auto& c : working)
    if (c.children == best.children && c.extent == best.extent) chosen = chosen | c.axes;
  if (chosen == best.axes) return chosen;
  chosen = smallest_closed_superset(node.element, chosen);
  return fits_depth(node, chosen, limit) && splittable_children(forest, frame, node.element, chosen, cache) ? chosen
                                                                                                            : Axis_set{};
}

std::vector<Node_index> roots_of_nodes(const Forest& forest) {
  std::vector<Node_index> root(forest.node_count());
  for (Node_index n = 0; n < forest.node_count(); ++n) {
    const auto parent = forest.node(n).parent;
    root[n] = parent == no_node ? n : root[parent];  // a parent always precedes its children
  }
  return root;
}

// What one pass decided.
struct Pass_decisions {
  std::set<Lattice_point> insertions;
  std::vector<std::pair<Node_index, Axis_set>> refinements;
};

// A leaf to decide with its template and, when the template is splittable, the segments across its
// faces that other leaves have and it lacks (Leaf_edge_table::missing_edges).
struct Leaf_to_decide {
  std::size_t index;  // in the pass's leaves
  const Leaf_tessellation* tessellation;
  std::vector<std::array<Leaf_position, 2>> missing;
};

// The leaves marked in `decide`, their templates looked up on this thread (the cache is not
// thread-safe), their missing edges found on `threads` threads (the edge table is only read).
std::vector<Leaf_to_decide> leaves_to_decide(const Forest& forest, const std::vector<Node_index>& leaves,
                                             const std::vector<Leaf_key>& keys, const std::vector<char>& decide,
                                             const Leaf_edge_table& edges, Tessellation_cache& cache, unsigned threads) {
  std::vector<Leaf_to_decide> result;
  for (std::size_t i = 0; i < leaves.size(); ++i)
    if (decide[i]) result.push_back({i, &cache.get(keys[i]), {}});
  parallel::parallel_for(result.size(), threads, [&](std::size_t k) {
    Leaf_to_decide& d = result[k];
    if (d.tessellation->splittable()) d.missing = edges.missing_edges(forest.node(leaves[d.index]), keys[d.index], *d.tessellation);
  });
  return result;
}

// Rules 1 to 6 for one leaf; true when the leaf asked for anything.
bool decide_leaf(const Forest& forest, const Lattice_frame& frame, const Leaf_to_decide& to_decide, Node_index leaf,
                 const Leaf_key& key, int tree_depth, const Smoothing_options& options, Tessellation_cache& cache,
                 Smoothing_statistics& stats, Pass_decisions& out) {
  const Forest_node& node = forest.node(leaf);
  ++stats.leaf_decisions;
  const Leaf_tessellation& t = *to_decide.tessellation;
  if (t.splittable()) {  // well-shaped; does every face match its neighbours'?
    const auto& missing = to_decide.missing;
    if (missing.empty()) return false;
    const auto centres = face_centres_for(missing);
    for (const auto p : centres) out.insertions.insert(*position_point(node.element.box, p));
    if (!centres.empty()) return true;
  } else {
    const auto insertion = settling_insertion(node.element, key, cache, [&](bool may_open_mid_planes) {
      const Axis_set axes = settling_refinement(forest, frame, node, key, tree_depth, may_open_mid_planes, cache);
      if (axes.is_empty()) return false;
      out.refinements.emplace_back(leaf, axes);
      ++stats.settling_refinements;
      return true;
    });
    if (insertion.rule == 2) return true;
    for (const auto p : insertion.points) out.insertions.insert(*position_point(node.element.box, p));
    if (!insertion.points.empty()) return true;
  }
  out.refinements.emplace_back(leaf, longest_axes(node, key, tree_depth, options.max_depth, stats,
                                                  " is not splittable and no edge midpoint helps"));
  return true;
}

// The leaf keys of a pass, carried from the pass before: points are never removed, so a leaf's key
// changes only when the leaf is new or a point appeared in its closed box; only those are keyed again
// (leaf_key throws for a point strictly inside a leaf, which lies in its box, as before).
class Carried_keys {
 public:
  std::vector<Leaf_key> keys(const Forest& forest, const Lattice_frame& frame, const std::vector<Node_index>& leaves,
                             unsigned threads) {
    key_.resize(forest.node_count());
    known_.resize(forest.node_count(), 0);
    std::vector<Node_index> meeting;
    for (auto n = static_cast<forest::Point_number>(points_seen_); n < forest.point_count(); ++n) {
      const Lattice_point& p = forest.points()[n];
      forest.leaves_meeting(element::Lattice_box{p, p}, meeting);
    }
    for (const Node_index leaf : meeting) known_[leaf] = 0;
    std::vector<Node_index> stale;
    for (const Node_index leaf : leaves)
      if (!known_[leaf]) stale.push_back(leaf);
    const auto fresh = leaf_keys(forest, frame, stale, threads);
    for (std::size_t i = 0; i < stale.size(); ++i) key_[stale[i]] = fresh[i], known_[stale[i]] = 1;
    points_seen_ = forest.point_count();
    std::vector<Leaf_key> result;
    result.reserve(leaves.size());
    for (const Node_index leaf : leaves) result.push_back(key_[leaf]);
    return result;
  }

 private:
  std::vector<Leaf_key> key_;  // by node
  std::vector<char> known_;    // by node: key_ holds its key on the forest as it is
  std::size_t points_seen_ = 0;
};

// The leaves that the changes since a balance can have made over-refined: the new ones (nodes from
// `first_node` on) and those whose closed box holds a new point (from `first_point` on), each once. A
// leaf's verdict depends only on the points on its own boundary, so every other leaf still passes.
std::vector<Node_index> leaves_changed_since(const Forest& forest, std::size_t first_node, std::size_t first_point) {
  std::vector<Node_index> result;
  for (auto n = static_cast<Node_index>(first_node); n < forest.node_count(); ++n)
    if (forest.node(n).is_leaf()) result.push_back(n);
  const auto& points = forest.points();
  for (std::size_t k = first_point; k < points.size(); ++k)
    forest.leaves_meeting(element::Lattice_box{points[k], points[k]}, result);
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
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
  detail::Changed_leaves changed;
  Leaf_edge_table edges;
  Carried_keys carried_keys;
  std::size_t balanced_nodes = 0, balanced_points = 0;  // the forest's size after the last balance
  for (;;) {
    if (stats.loops >= options.max_loops)
      throw Limit_error("tessellate: Algorithm 3 did not settle in max_loops = " + std::to_string(options.max_loops) +
                        " passes (raise it with --max-smoothing-loops)");
    ++stats.loops;
    stats.balance_splits += options.incremental && stats.loops > 1
                                ? balance_synchronous(forest, leaves_changed_since(forest, balanced_nodes, balanced_points),
                                                      options.threads)
                                      .splits
                                : balance_synchronous(forest, options.threads).splits;
    balanced_nodes = forest.node_count();
    balanced_points = forest.point_count();
    const auto root = roots_of_nodes(forest);
    const auto leaves = forest.leaves();
    const auto keys = options.incremental ? carried_keys.keys(forest, frame, leaves, options.threads)
                                          : leaf_keys(forest, frame, leaves, options.threads);
    if (options.incremental) edges.update(forest, leaves, keys, cache, options.threads);
    else edges = Leaf_edge_table(forest, leaves, keys, cache, options.threads);
    const std::vector<char> decide =
        options.incremental ? changed.to_decide(forest, leaves, keys) : std::vector<char>(leaves.size(), 1);

    Pass_decisions pass;
    pass.insertions.insert(edges.crossings().begin(), edges.crossings().end());
    for (const Leaf_to_decide& d : leaves_to_decide(forest, leaves, keys, decide, edges, cache, options.threads)) {
      const std::size_t i = d.index;
      const bool asked = decide_leaf(forest, frame, d, leaves[i], keys[i], tree_depth[root[leaves[i]]], options, cache, stats, pass);
      if (options.incremental) changed.decided(leaves[i], keys[i], asked);
    }
    auto& insertions = pass.insertions;
    auto& refinements = pass.refinements;
    if (insertions.empty() && refinements.empty()) {
      std::vector<Node_index> cell_leaf;
      Tessellation_counts counts;
      Mesh mesh = detail::assemble_leaves(forest, frame, cache, {leaves, keys, edges}, {}, &counts, &cell_leaf, options.threads);
      for (const auto leaf : detail::leaves_encroached_across_the_boundary(mesh, cell_leaf, options.threads)) {
        refinements.emplace_back(leaf, longest_axes(forest.node(leaf), leaf_key(forest, frame, leaf), tree_depth[root[leaf]],
                                                    options.max_depth, stats,
                                                    " has a sphere that holds another leaf's point across the boundary"));
        ++stats.boundary_refinements;
      }
      if (refinements.empty()) {
        if (options.final_mesh != nullptr) *options.final_mesh = {std::move(mesh), counts};
        break;
      }
    }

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

}  // namespace metree::tessellate
