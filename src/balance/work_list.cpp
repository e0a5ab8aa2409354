// Algorithm 2 (Section 4.4.1) driven by work lists: `balance` (the reference's Gauss-Seidel passes) and
// `balance_synchronous` (Jacobi passes). docs/balance.md argues why each gives its reference's forest.
//
// A leaf's verdict depends only on which lattice points on its own boundary are in the point table
// (its edges' midpoints and quarter points, its faces' interior quarter points), and points are never
// removed. During balance, points appear only as corners of the children of a split leaf S, so they lie
// in S: a leaf whose verdict was empty can change its mind only after a split of a leaf S whose new
// points touch it. So after each split the work list re-queues the leaves whose boxes hold one of the
// split's new points (Forest::leaves_holding).
#include <algorithm>
#include <iterator>
#include <queue>
#include <vector>

#include "metree/balance.hpp"
#include "metree/kernel/parallel.hpp"

namespace metree::balance {
using element::Axis_set;
using element::Lattice_box;
using forest::Forest;
using forest::Node_index;

namespace {

bool box_holds_inside(const Lattice_box& outer, const Lattice_box& inner) {
  for (int axis = 0; axis < 3; ++axis)
    if (inner.min[axis] <= outer.min[axis] || outer.max[axis] <= inner.max[axis]) return false;
  return true;
}

// The leaves whose verdict the points [first_point, end_point) can have changed, all of them lying in
// the split leaf `split`: the leaves whose boxes hold one of the points (Forest::leaves_holding).
//
// They are looked for below the lowest brick ancestor A of the split whose box holds the split's
// closed box in its interior, and among all leaves when there is none. A leaf X whose element holds a
// point p of the split's box is below A: p is interior to A's element (a brick is its box), so X's
// interior meets A's, and nodes of a forest are nested or interior-disjoint. Below A the same leaves
// are found as from the roots, in another order, which the work lists do not depend on (they sort or
// heap what they queue). The descent from A is shorter than from the roots.
class Touched_leaves {
 public:
  const std::vector<Node_index>& find(const Forest& forest, Node_index split, std::size_t first_point,
                                      std::size_t end_point) {
    touched_.clear();
    const std::span<const Lattice_point> points(forest.points().data() + first_point, end_point - first_point);
    const Lattice_box& box = forest.node(split).element.box;
    Node_index ancestor = forest.node(split).parent;
    while (ancestor != forest::no_node) {
      const auto& node = forest.node(ancestor);
      if (node.element.type == element::Element_type::brick && box_holds_inside(node.element.box, box)) break;
      ancestor = node.parent;
    }
    if (ancestor == forest::no_node)
      forest.leaves_holding(points, touched_);
    else
      forest.leaves_holding(points, ancestor, touched_);
    return touched_;
  }

 private:
  std::vector<Node_index> touched_;
};

// Membership flags for a queue of nodes, growing with the forest.
class Node_flags {
 public:
  bool set(Node_index n) {
    if (flags_.size() <= n) flags_.resize(std::max<std::size_t>(2 * flags_.size(), n + 1), 0);
    if (flags_[n] != 0) return false;
    flags_[n] = 1;
    return true;
  }
  void clear(Node_index n) {
    if (n < flags_.size()) flags_[n] = 0;
  }

 private:
  std::vector<std::uint8_t> flags_;
};

// The work list of `balance`: rounds that mirror the reference's passes. Round k checks, in depth-first
// order, the leaves queued before it started; a leaf touched by a split joins round k when it existed at
// the start of the round and comes after the leaf being processed (the reference reaches it later in the
// same pass), and round k + 1 otherwise; children always wait for round k + 1.
//
// Most of a round is known when it starts: the children queued in the previous round arrive in
// depth-first order already (leaves are split in that order, children in split-table order), so only the
// touched leaves need sorting. The leaves that join a round while it runs go into a small heap, and the
// round takes the earlier of the sorted list's head and the heap's top.
class Work_list {
 public:
  explicit Work_list(Forest& forest) : forest_(forest) {}

  Balance_statistics run() {
    Balance_statistics statistics;
    for (const Node_index leaf : forest_.leaves()) push_next(leaf, next_in_order_);
    while (!next_in_order_.empty() || !next_touched_.empty()) {
      ++statistics.passes;
      start_round();
      while (pop(position_)) {
        ++statistics.leaf_checks;
        const Axis_set axes = overrefined_edge_axes(forest_, position_);
        if (axes.is_empty()) continue;
        split(position_, axes);
        ++statistics.splits;
      }
    }
    return statistics;
  }

 private:
  struct Later {
    const Forest* forest;
    bool operator()(Node_index a, Node_index b) const { return forest->precedes(b, a); }  // min-heap
  };

  bool precedes(Node_index a, Node_index b) const { return forest_.precedes(a, b); }

  void start_round() {
    snapshot_end_ = static_cast<Node_index>(forest_.node_count());
    const auto by_order = [this](Node_index a, Node_index b) { return precedes(a, b); };
    std::sort(next_touched_.begin(), next_touched_.end(), by_order);
    round_.clear();
    std::merge(next_in_order_.begin(), next_in_order_.end(), next_touched_.begin(), next_touched_.end(),
               std::back_inserter(round_), by_order);
    next_in_order_.clear();
    next_touched_.clear();
    for (const Node_index n : round_) {
      in_next_.clear(n);
      in_current_.set(n);
    }
    cursor_ = 0;
  }

  // The next leaf of the round in depth-first order, if any.
  bool pop(Node_index& leaf) {
    const bool from_list = cursor_ < round_.size();
    if (!from_list && joined_.empty()) return false;
    if (from_list && (joined_.empty() || precedes(round_[cursor_], joined_.top()))) {
      leaf = round_[cursor_++];
    } else {
      leaf = joined_.top();
      joined_.pop();
    }
    in_current_.clear(leaf);
    return true;
  }

  void split(Node_index leaf, Axis_set axes) {
    const std::size_t first_point = forest_.point_count();
    const Node_index first = forest_.refine(leaf, axes);
    for (Node_index child = first; child < first + forest_.node(leaf).child_count; ++child)
      push_next(child, next_in_order_);
    for (const Node_index touched : touched_.find(forest_, leaf, first_point, forest_.point_count()))
      if (touched < snapshot_end_ && precedes(position_, touched)) {
        if (in_current_.set(touched)) joined_.push(touched);
      } else {
        push_next(touched, next_touched_);
      }
  }

  void push_next(Node_index leaf, std::vector<Node_index>& list) {
    if (in_next_.set(leaf)) list.push_back(leaf);
  }

  Forest& forest_;
  std::vector<Node_index> round_;  // the round's leaves known at its start, in depth-first order
  std::size_t cursor_ = 0;
  std::priority_queue<Node_index, std::vector<Node_index>, Later> joined_{Later{&forest_}};
  std::vector<Node_index> next_in_order_, next_touched_;
  Node_flags in_current_, in_next_;
  Touched_leaves touched_;
  Node_index snapshot_end_ = 0;
  Node_index position_ = 0;
};

}  // namespace

Balance_statistics balance(Forest& forest) { return Work_list(forest).run(); }

// Each pass decides on the leaves that can have changed their minds since the previous pass (all of
// them in the first), then splits the decided leaves in depth-first order, the order in which the
// reference's traversal meets them, so that nodes and points get the reference's numbers.
Balance_statistics balance_synchronous(Forest& forest, unsigned threads) {
  return balance_synchronous(forest, forest.leaves(), threads);
}

Balance_statistics balance_synchronous(Forest& forest, std::vector<Node_index> candidates, unsigned threads) {
  Balance_statistics statistics;
  std::vector<std::pair<Node_index, Axis_set>> decisions;
  struct Split {
    Node_index leaf;
    std::size_t first_point, end_point;  // the points the split entered
  };
  std::vector<Split> splits;
  Touched_leaves touched;
  Node_flags queued;
  for (;;) {
    ++statistics.passes;
    std::vector<Axis_set> verdicts(candidates.size());  // the checks only read the forest
    parallel::parallel_for(candidates.size(), threads, [&](std::size_t i) { verdicts[i] = overrefined_edge_axes(forest, candidates[i]); });
    decisions.clear();
    for (std::size_t i = 0; i < candidates.size(); ++i)
      if (!verdicts[i].is_empty()) decisions.emplace_back(candidates[i], verdicts[i]);
    statistics.leaf_checks += candidates.size();
    if (decisions.empty()) return statistics;
    std::sort(decisions.begin(), decisions.end(),
              [&](const auto& a, const auto& b) { return forest.precedes(a.first, b.first); });
    splits.clear();
    for (const auto& [leaf, axes] : decisions) {
      const std::size_t first_point = forest.point_count();
      forest.refine(leaf, axes);
      splits.push_back({leaf, first_point, forest.point_count()});
    }
    statistics.splits += decisions.size();
    for (const Node_index n : candidates) queued.clear(n);
    candidates.clear();
    const auto queue = [&](Node_index n) {
      if (queued.set(n)) candidates.push_back(n);
    };
    for (const Split& s : splits) {
      const auto& node = forest.node(s.leaf);
      for (Node_index child = node.first_child; child < node.first_child + node.child_count; ++child) queue(child);
      for (const Node_index t : touched.find(forest, s.leaf, s.first_point, s.end_point)) queue(t);
    }
  }
}

}  // namespace metree::balance
