#pragma once
// A bounding-box hierarchy of doubles (internal to the checkers): the spatial index of the fast checkers.
// Each item's box encloses it exactly (predicates::Point_set::enclosure), each query box encloses the
// query region, so a query visits a superset of the items the region may hold; the caller then decides
// exactly. Flat nodes, median splits on the longest axis.
#include <cstdint>
#include <vector>

#include "metree/kernel/predicates.hpp"

namespace metree::check::detail {

class Enclosure_tree {
 public:
  /// Items are 0..boxes.size()-1.
  explicit Enclosure_tree(std::vector<predicates::Box> boxes);

  /// visit(item) for every item whose closed box meets the closed box `query`.
  template <class Visit>
  void visit_box(const predicates::Box& query, const Visit& visit) const {
    if (nodes_.empty()) return;
    std::uint32_t stack[64];
    std::size_t depth = 0;
    stack[depth++] = 0;
    while (depth > 0) {
      const Node& node = nodes_[stack[--depth]];
      if (!meets(node.box, query)) continue;
      if (node.first_child == 0) {
        for (std::uint32_t i = node.begin; i < node.end; ++i)
          if (meets(boxes_[i], query)) visit(order_[i]);
      } else {
        stack[depth++] = node.second_child;
        stack[depth++] = node.first_child;
      }
    }
  }

 private:
  struct Node {
    predicates::Box box;
    std::uint32_t begin;  ///< the items order_[begin, end), whose boxes are boxes_[begin, end)
    std::uint32_t end;
    std::uint32_t first_child;  ///< 0 for a leaf (the root is node 0, never a child)
    std::uint32_t second_child;
  };
  static bool meets(const predicates::Box& a, const predicates::Box& b) {
    return a.lo[0] <= b.hi[0] && b.lo[0] <= a.hi[0] && a.lo[1] <= b.hi[1] && b.lo[1] <= a.hi[1] && a.lo[2] <= b.hi[2] &&
           b.lo[2] <= a.hi[2];
  }
  std::uint32_t build(std::uint32_t begin, std::uint32_t end);

  std::vector<predicates::Box> boxes_;  ///< in tree order: boxes_[i] is the box of item order_[i]
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace metree::check::detail
