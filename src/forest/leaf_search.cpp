// Forest::leaves_meeting: the leaves whose boxes meet a box, by descending a bounding-box tree over
// the roots and then the trees themselves (children's boxes lie in their parent's box).
#include <algorithm>

#include "metree/forest/forest.hpp"

namespace metree::forest {
using element::Lattice_box;

namespace {

// Clusters of at most this many roots are scanned root by root.
constexpr std::size_t roots_per_cluster = 4;

bool boxes_meet(const Lattice_box& a, const Lattice_box& b) {
  for (int axis = 0; axis < 3; ++axis)
    if (a.max[axis] < b.min[axis] || b.max[axis] < a.min[axis]) return false;
  return true;
}

Lattice_box enclosing(const Lattice_box& a, const Lattice_box& b) {
  Lattice_box c;
  for (int axis = 0; axis < 3; ++axis) {
    c.min[axis] = std::min(a.min[axis], b.min[axis]);
    c.max[axis] = std::max(a.max[axis], b.max[axis]);
  }
  return c;
}

// Sums and differences of two coordinates may overflow; halves do not. Rounding only changes how the
// roots are grouped, never which roots a query finds.
Lattice_coordinate centre(const Lattice_box& box, int axis) { return (box.min[axis] >> 1) + (box.max[axis] >> 1); }
Lattice_coordinate half_extent(const Lattice_box& box, int axis) { return (box.max[axis] >> 1) - (box.min[axis] >> 1); }

// Without early exits: the points are a split's new ones (at most a few dozen), and the branches of a
// short-circuit test would be mispredicted on nearly every point.
bool box_holds_any(const Lattice_box& box, std::span<const Lattice_point> points) {
  const auto between = [](Lattice_coordinate low, Lattice_coordinate x, Lattice_coordinate high) {
    return static_cast<unsigned>(low <= x) & static_cast<unsigned>(x <= high);
  };
  unsigned any = 0;
  for (const Lattice_point& p : points)
    any |= between(box.min[0], p[0], box.max[0]) & between(box.min[1], p[1], box.max[1]) &
           between(box.min[2], p[2], box.max[2]);
  return any != 0;
}

}  // namespace

void Forest::build_root_clusters(std::size_t cluster, std::size_t begin, std::size_t end) {
  Lattice_box box = nodes_[root_order_[begin]].element.box;
  for (std::size_t k = begin + 1; k < end; ++k) box = enclosing(box, nodes_[root_order_[k]].element.box);
  if (root_clusters_.size() <= cluster) root_clusters_.resize(cluster + 1);
  root_clusters_[cluster] = box;
  if (end - begin <= roots_per_cluster) return;
  int axis = 0;  // split across the axis along which the cluster is longest
  for (int a = 1; a < 3; ++a)
    if (half_extent(box, a) > half_extent(box, axis)) axis = a;
  const std::size_t middle = begin + (end - begin) / 2;
  const auto first = root_order_.begin();
  std::nth_element(first + static_cast<std::ptrdiff_t>(begin), first + static_cast<std::ptrdiff_t>(middle),
                   first + static_cast<std::ptrdiff_t>(end), [&](Node_index a, Node_index b) {
                     const Lattice_coordinate ca = centre(nodes_[a].element.box, axis);
                     const Lattice_coordinate cb = centre(nodes_[b].element.box, axis);
                     return ca != cb ? ca < cb : a < b;
                   });
  build_root_clusters(2 * cluster + 1, begin, middle);
  build_root_clusters(2 * cluster + 2, middle, end);
}

template <class Meets>
void Forest::collect_roots(const Meets& meets, std::size_t cluster, std::size_t begin, std::size_t end,
                           std::vector<Node_index>& out) const {
  if (!meets(root_clusters_[cluster])) return;
  if (end - begin <= roots_per_cluster) {
    for (std::size_t k = begin; k < end; ++k) collect_leaves(meets, root_order_[k], out);
    return;
  }
  const std::size_t middle = begin + (end - begin) / 2;
  collect_roots(meets, 2 * cluster + 1, begin, middle, out);
  collect_roots(meets, 2 * cluster + 2, middle, end, out);
}

template <class Meets>
void Forest::collect_leaves(const Meets& meets, Node_index n, std::vector<Node_index>& out) const {
  const Forest_node& node = nodes_[n];
  if (!meets(node.element.box)) return;
  if (node.is_leaf()) {
    out.push_back(n);
    return;
  }
  for (Node_index child = node.first_child; child < node.first_child + node.child_count; ++child)
    collect_leaves(meets, child, out);
}

void Forest::leaves_meeting(const Lattice_box& box, std::vector<Node_index>& out) const {
  if (root_count_ != 0) collect_roots([&](const Lattice_box& b) { return boxes_meet(b, box); }, 0, 0, root_count_, out);
}

void Forest::leaves_meeting(const Lattice_box& box, Node_index n, std::vector<Node_index>& out) const {
  collect_leaves([&](const Lattice_box& b) { return boxes_meet(b, box); }, n, out);
}

void Forest::leaves_holding(std::span<const Lattice_point> points, std::vector<Node_index>& out) const {
  if (root_count_ != 0 && !points.empty())
    collect_roots([&](const Lattice_box& b) { return box_holds_any(b, points); }, 0, 0, root_count_, out);
}

void Forest::leaves_holding(std::span<const Lattice_point> points, Node_index n, std::vector<Node_index>& out) const {
  if (!points.empty()) collect_leaves([&](const Lattice_box& b) { return box_holds_any(b, points); }, n, out);
}

}  // namespace metree::forest
