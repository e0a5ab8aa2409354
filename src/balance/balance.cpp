// Algorithm 2, Section 4.4.1: make a mixed element forest 1-irregular. docs/forest.md explains why the
// work-list version produces exactly the forest of the reference version.
#include "metree/balance.hpp"

#include <algorithm>
#include <queue>
#include <unordered_map>

namespace metree::balance {
using element::Axis_set;
using element::Element;
using element::topology;
using element::vertices;
using forest::axes_of_edge;
using forest::Forest;
using forest::Forest_node;
using forest::lattice_midpoint;
using forest::Lattice_point_hash;
using forest::Node_index;


namespace {
__extension__ using Wide = __int128;  // sums of two or four 64-bit coordinates
}  // namespace

std::vector<Face_quarter_points> face_quarter_points(const Element& element) {
  std::vector<Face_quarter_points> faces;
  for (int f = 0; f < topology(element.type).face_count; ++f) {
    const auto v = face_vertices(element, f);
    Face_quarter_points face;
    for (std::size_t i = 0; i < v.size(); ++i) face.axes = face.axes | axes_of_edge(v[i], v[(i + 1) % v.size()]);
    // 4 P = 4 A + s (B - A) + t (L - A), L the last vertex: s, t in 1..3 for a parallelogram (but not
    // the centre s = t = 2), s + t <= 3 for a triangle: the positions strictly inside the face.
    const Lattice_point& a = v[0];
    const Lattice_point& b = v[1];
    const Lattice_point& l = v.back();
    for (int s = 1; s <= 3; ++s)
      for (int t = 1; t <= 3; ++t) {
        if (v.size() == 4 ? (s == 2 && t == 2) : s + t > 3) continue;
        Lattice_point x;
        bool lattice = true;
        for (int k = 0; k < 3 && lattice; ++k) {
          const Wide sum = 4 * static_cast<Wide>(a[k]) + s * (static_cast<Wide>(b[k]) - a[k]) + t * (static_cast<Wide>(l[k]) - a[k]);
          if (sum % 4 != 0) lattice = false;
          else x[k] = static_cast<Lattice_coordinate>(sum / 4);
        }
        if (lattice) face.points.push_back(x);
      }
    faces.push_back(std::move(face));
  }
  return faces;
}

Axis_set overrefined_edge_axes(const Forest& forest, Node_index leaf) {
  const Element& element = forest.node(leaf).element;
  const auto& t = topology(element.type);
  const auto v = vertices(element);
  unsigned bits = 0;
  for (int k = 0; k < t.edge_count; ++k) {
    const Lattice_point& p = v[t.edges[static_cast<std::size_t>(k)][0]];
    const Lattice_point& q = v[t.edges[static_cast<std::size_t>(k)][1]];
    const auto m = lattice_midpoint(p, q);
    if (!m || !forest.contains_point(*m)) continue;
    const auto first = lattice_midpoint(p, *m), second = lattice_midpoint(*m, q);
    if ((first && forest.contains_point(*first)) || (second && forest.contains_point(*second)))
      bits |= axes_of_edge(p, q).bits();  // "store axis parallel to edge": all axes of a diagonal
  }
  for (const auto& face : face_quarter_points(element))
    for (const auto& x : face.points)
      if (forest.contains_point(x)) bits |= face.axes.bits();
  return Axis_set(bits);
}

Balance_statistics balance_reference(Forest& forest) {
  Balance_statistics statistics;
  bool nodes_refined = true;
  while (nodes_refined) {
    nodes_refined = false;
    ++statistics.passes;
    for (const Node_index leaf : forest.leaves()) {  // the leaves at the start of the pass
      ++statistics.leaf_checks;
      const Axis_set axes = overrefined_edge_axes(forest, leaf);
      if (axes.is_empty()) continue;
      forest.refine(leaf, axes);
      ++statistics.splits;
      nodes_refined = true;
    }
  }
  return statistics;
}

Balance_statistics balance_synchronous(Forest& forest) {
  Balance_statistics statistics;
  std::vector<std::pair<Node_index, Axis_set>> decisions;
  do {
    ++statistics.passes;
    decisions.clear();
    for (const Node_index leaf : forest.leaves()) {  // decide for every leaf on the same point table ...
      ++statistics.leaf_checks;
      const Axis_set axes = overrefined_edge_axes(forest, leaf);
      if (!axes.is_empty()) decisions.emplace_back(leaf, axes);
    }
    for (const auto& [leaf, axes] : decisions) forest.refine(leaf, axes);  // ... then split them all
    statistics.splits += decisions.size();
  } while (!decisions.empty());
  return statistics;
}

namespace {

// The work list of `balance`. A leaf's verdict depends only on which of at most 36 + 48 lattice points
// (per edge: the midpoint and the two quarter points; per face: its interior quarter points) are in the
// point table, and points are never
// removed; so a leaf that was found 1-irregular can only become over-refined when one of its absent
// watched points is inserted. `watchers` maps each such absent point to the leaves watching it; the
// point observer of the forest re-queues them when the point appears.
class Work_list {
 public:
  explicit Work_list(Forest& forest) : forest_(forest) {}

  Balance_statistics run() {
    Balance_statistics statistics;
    forest_.set_point_observer(&Work_list::on_point, this);
    struct Reset {
      Forest& forest;
      ~Reset() { forest.set_point_observer(nullptr, nullptr); }
    } reset{forest_};

    for (const Node_index leaf : forest_.leaves()) {
      watch(leaf);
      push_next(leaf);
    }
    while (!next_.empty()) {
      ++statistics.passes;
      snapshot_end_ = static_cast<Node_index>(forest_.node_count());
      for (const Node_index n : next_) {
        in_next_[n] = 0;
        push_current(n);
      }
      next_.clear();
      while (!current_.empty()) {
        const Node_index leaf = current_.top();
        current_.pop();
        in_current_[leaf] = 0;
        if (!forest_.node(leaf).is_leaf()) continue;
        position_ = leaf;
        has_position_ = true;
        ++statistics.leaf_checks;
        const Axis_set axes = overrefined_edge_axes(forest_, leaf);
        if (axes.is_empty()) continue;
        const Node_index first = forest_.refine(leaf, axes);
        ++statistics.splits;
        const Forest_node& node = forest_.node(leaf);
        for (Node_index child = first; child < first + node.child_count; ++child) {
          watch(child);
          push_next(child);
        }
      }
      has_position_ = false;
    }
    return statistics;
  }

 private:
  struct Later {
    const Forest* forest;
    bool operator()(Node_index a, Node_index b) const { return forest->precedes(b, a); }  // min-heap
  };

  void grow() {
    if (in_current_.size() < forest_.node_count()) {
      in_current_.resize(forest_.node_count(), 0);
      in_next_.resize(forest_.node_count(), 0);
    }
  }

  void watch(Node_index leaf) {
    const Element& element = forest_.node(leaf).element;
    const auto& t = topology(element.type);
    const auto v = vertices(element);
    auto add = [&](const std::optional<Lattice_point>& p) {
      if (p && !forest_.contains_point(*p)) watchers_[*p].push_back(leaf);
    };
    for (int k = 0; k < t.edge_count; ++k) {
      const Lattice_point& p = v[t.edges[static_cast<std::size_t>(k)][0]];
      const Lattice_point& q = v[t.edges[static_cast<std::size_t>(k)][1]];
      const auto m = lattice_midpoint(p, q);
      if (!m) continue;
      add(m);
      add(lattice_midpoint(p, *m));
      add(lattice_midpoint(*m, q));
    }
    for (const auto& face : face_quarter_points(element))
      for (const auto& x : face.points) add(x);
  }

  // A leaf of the current round's snapshot that comes after the leaf being processed is checked in this
  // round, as the reference's traversal would reach it later in the same pass; every other leaf waits for
  // the next round.
  void requeue(Node_index leaf) {
    if (!forest_.node(leaf).is_leaf()) return;
    if (has_position_ && leaf < snapshot_end_ && forest_.precedes(position_, leaf))
      push_current(leaf);
    else
      push_next(leaf);
  }

  void push_current(Node_index leaf) {
    grow();
    if (in_current_[leaf]) return;
    in_current_[leaf] = 1;
    current_.push(leaf);
  }

  void push_next(Node_index leaf) {
    grow();
    if (in_next_[leaf]) return;
    in_next_[leaf] = 1;
    next_.push_back(leaf);
  }

  static void on_point(void* context, const Lattice_point& point) {
    auto* self = static_cast<Work_list*>(context);
    const auto it = self->watchers_.find(point);
    if (it == self->watchers_.end()) return;
    const std::vector<Node_index> leaves = std::move(it->second);
    self->watchers_.erase(it);  // the point exists from now on and is never inserted again
    for (const Node_index leaf : leaves) self->requeue(leaf);
  }

  Forest& forest_;
  std::unordered_map<Lattice_point, std::vector<Node_index>, Lattice_point_hash> watchers_;
  std::priority_queue<Node_index, std::vector<Node_index>, Later> current_{Later{&forest_}};
  std::vector<Node_index> next_;
  std::vector<std::uint8_t> in_current_, in_next_;
  Node_index snapshot_end_ = 0;
  Node_index position_ = 0;
  bool has_position_ = false;
};

}  // namespace

Balance_statistics balance(Forest& forest) { return Work_list(forest).run(); }

std::vector<Node_index> overrefined_leaves(const Forest& forest) {
  // Deliberately separate from overrefined_edge_axes: walks the leaves' edges and asks the point table
  // for every lattice point strictly inside the edge that is a dyadic position of order 2 (1/4, 3/4).
  std::vector<Node_index> bad;
  for (const Node_index leaf : forest.leaves()) {
    const Element& element = forest.node(leaf).element;
    const auto v = vertices(element);
    const auto& t = topology(element.type);
    bool over = false;
    for (int k = 0; k < t.edge_count && !over; ++k) {
      const Lattice_point& p = v[t.edges[static_cast<std::size_t>(k)][0]];
      const Lattice_point& q = v[t.edges[static_cast<std::size_t>(k)][1]];
      // The edge carries "more than one midpoint" iff some quarter point exists; a quarter point of a
      // bisected edge can only be in the table together with the midpoint in a forest (it is a corner
      // of a descendant of a node that has the midpoint as a corner), but the check asks for both.
      bool quarters[2] = {false, false};
      for (int s = 0; s < 2; ++s) {
        Lattice_point x;
        bool lattice = true;
        for (int axis = 0; axis < 3 && lattice; ++axis) {
          const Wide sum = static_cast<Wide>(3 - 2 * s) * p[axis] + static_cast<Wide>(1 + 2 * s) * q[axis];
          if (sum % 4 != 0) lattice = false;
          else x[axis] = static_cast<Lattice_coordinate>(sum / 4);
        }
        quarters[s] = lattice && forest.contains_point(x);
      }
      Lattice_point mid;
      bool mid_lattice = true;
      for (int axis = 0; axis < 3 && mid_lattice; ++axis) {
        const Wide sum = static_cast<Wide>(p[axis]) + q[axis];
        if (sum % 2 != 0) mid_lattice = false;
        else mid[axis] = static_cast<Lattice_coordinate>(sum / 2);
      }
      over = mid_lattice && forest.contains_point(mid) && (quarters[0] || quarters[1]);
    }
    if (over) bad.push_back(leaf);
  }
  return bad;
}

}  // namespace metree::balance
