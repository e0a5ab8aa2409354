// The hierarchy of doubles: median splits on the longest axis by box centres; leaves of at most
// leaf_size items, so that the depth stays below 64 for any 32-bit item count.
#include "enclosure_tree.hpp"

#include <algorithm>

namespace metree::check::detail {

namespace {

constexpr std::uint32_t leaf_size = 8;

predicates::Box merged(const predicates::Box& a, const predicates::Box& b) {
  predicates::Box m = a;
  for (std::size_t i = 0; i < 3; ++i) {
    m.lo[i] = std::min(m.lo[i], b.lo[i]);
    m.hi[i] = std::max(m.hi[i], b.hi[i]);
  }
  return m;
}

}  // namespace

Enclosure_tree::Enclosure_tree(std::vector<predicates::Box> boxes) : boxes_(std::move(boxes)) {
  order_.resize(boxes_.size());
  for (std::uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
  if (boxes_.empty()) return;
  nodes_.reserve(2 * (boxes_.size() / leaf_size + 1));
  build(0, static_cast<std::uint32_t>(boxes_.size()));
  std::vector<predicates::Box> sorted(boxes_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) sorted[i] = boxes_[order_[i]];
  boxes_ = std::move(sorted);
}

std::uint32_t Enclosure_tree::build(std::uint32_t begin, std::uint32_t end) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  predicates::Box box = boxes_[order_[begin]];
  for (std::uint32_t i = begin + 1; i < end; ++i) box = merged(box, boxes_[order_[i]]);
  nodes_.push_back(Node{box, begin, end, 0, 0});
  if (end - begin <= leaf_size) return index;
  std::size_t axis = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (box.hi[i] - box.lo[i] > box.hi[axis] - box.lo[axis]) axis = i;
  const std::uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end, [&](std::uint32_t a, std::uint32_t b) {
    return boxes_[a].lo[axis] + boxes_[a].hi[axis] < boxes_[b].lo[axis] + boxes_[b].hi[axis];
  });
  const std::uint32_t first = build(begin, middle);
  const std::uint32_t second = build(middle, end);
  nodes_[index].first_child = first;
  nodes_[index].second_child = second;
  return index;
}

}  // namespace metree::check::detail
