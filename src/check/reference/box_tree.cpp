// The exact bounding-box hierarchy: median splits on the longest axis of the node's box, by box centres
// compared as lo + hi (no division). Leaves hold at most leaf_size items.
#include "box_tree.hpp"

#include <algorithm>
#include <cstddef>

namespace metree::check::detail {

namespace {

constexpr std::uint32_t leaf_size = 8;

Box merged(const Box& a, const Box& b) {
  Box m = a;
  for (std::size_t i = 0; i < 3; ++i) {
    if (b.lo[i] < m.lo[i]) m.lo[i] = b.lo[i];
    if (b.hi[i] > m.hi[i]) m.hi[i] = b.hi[i];
  }
  return m;
}

/// The squared distance from a point to a closed box.
Rational squared_distance_to_box(const Rational_point& p, const Box& box) {
  Rational sum = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    if (p[i] < box.lo[i]) {
      const Rational d = box.lo[i] - p[i];
      sum += d * d;
    } else if (p[i] > box.hi[i]) {
      const Rational d = p[i] - box.hi[i];
      sum += d * d;
    }
  }
  return sum;
}

bool contains(const Box& box, const Rational_point& p) {
  for (std::size_t i = 0; i < 3; ++i)
    if (p[i] < box.lo[i] || p[i] > box.hi[i]) return false;
  return true;
}

bool meets(const Box& a, const Box& b) {
  for (std::size_t i = 0; i < 3; ++i)
    if (a.hi[i] < b.lo[i] || b.hi[i] < a.lo[i]) return false;
  return true;
}

}  // namespace

Box bounding_box(const std::vector<Rational_point>& points) {
  Box box{points.at(0), points.at(0)};
  for (const Rational_point& p : points) box = merged(box, Box{p, p});
  return box;
}

Box_tree::Box_tree(std::vector<Box> boxes) : boxes_(std::move(boxes)) {
  order_.resize(boxes_.size());
  for (std::uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
  if (!boxes_.empty()) {
    nodes_.reserve(2 * (boxes_.size() / leaf_size + 1));
    build(0, static_cast<std::uint32_t>(boxes_.size()));
  }
}

std::uint32_t Box_tree::build(std::uint32_t begin, std::uint32_t end) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back(Node{boxes_[order_[begin]], begin, end, 0, 0});
  Box box = boxes_[order_[begin]];
  for (std::uint32_t i = begin + 1; i < end; ++i) box = merged(box, boxes_[order_[i]]);
  nodes_[index].box = box;
  if (end - begin <= leaf_size) return index;

  std::size_t axis = 0;
  Rational longest = box.hi[0] - box.lo[0];
  for (std::size_t i = 1; i < 3; ++i) {
    const Rational extent = box.hi[i] - box.lo[i];
    if (extent > longest) longest = extent, axis = i;
  }
  const std::uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                   [&](std::uint32_t a, std::uint32_t b) {
                     return boxes_[a].lo[axis] + boxes_[a].hi[axis] < boxes_[b].lo[axis] + boxes_[b].hi[axis];
                   });
  // Children are built depth first; the second child's index is only known after the first subtree.
  const std::uint32_t first = build(begin, middle);
  const std::uint32_t second = build(middle, end);
  nodes_[index].first_child = first;
  nodes_[index].second_child = second;
  return index;
}

template <class Meets>
void Box_tree::visit(const Meets& node_meets, const std::function<void(std::uint32_t)>& visit_item) const {
  if (nodes_.empty()) return;
  std::vector<std::uint32_t> stack{0};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (!node_meets(node.box)) continue;
    if (node.first_child == 0) {
      for (std::uint32_t i = node.begin; i < node.end; ++i)
        if (node_meets(boxes_[order_[i]])) visit_item(order_[i]);
    } else {
      stack.push_back(node.second_child);
      stack.push_back(node.first_child);
    }
  }
}

void Box_tree::visit_ball(const Rational_point& centre, const Rational& squared_radius,
                          const std::function<void(std::uint32_t)>& visit_item) const {
  visit([&](const Box& box) { return squared_distance_to_box(centre, box) < squared_radius; }, visit_item);
}

void Box_tree::visit_point(const Rational_point& point, const std::function<void(std::uint32_t)>& visit_item) const {
  visit([&](const Box& box) { return contains(box, point); }, visit_item);
}

void Box_tree::visit_box(const Box& query, const std::function<void(std::uint32_t)>& visit_item) const {
  visit([&](const Box& box) { return meets(box, query); }, visit_item);
}

}  // namespace metree::check::detail
