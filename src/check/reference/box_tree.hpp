#pragma once
// An exact bounding-box hierarchy (internal to the checkers): the spatial index that keeps the global
// checks from testing every point against every cell. Boxes and queries are exact rationals; a query
// visits every item whose box may meet the query region, the caller then decides exactly.
#include <cstdint>
#include <functional>
#include <vector>

#include "metree/kernel/polytope.hpp"

namespace metree::check::detail {

struct Box {
  Rational_point lo;
  Rational_point hi;
};

Box bounding_box(const std::vector<Rational_point>& points);

class Box_tree {
 public:
  /// Items are 0..boxes.size()-1.
  explicit Box_tree(std::vector<Box> boxes);

  /// Every item whose box has squared distance < squared_radius to `centre` (so every item holding a point
  /// strictly inside the ball).
  void visit_ball(const Rational_point& centre, const Rational& squared_radius,
                  const std::function<void(std::uint32_t)>& visit) const;
  /// Every item whose closed box contains `point`.
  void visit_point(const Rational_point& point, const std::function<void(std::uint32_t)>& visit) const;
  /// Every item whose closed box meets the closed box `query`.
  void visit_box(const Box& query, const std::function<void(std::uint32_t)>& visit) const;

 private:
  struct Node {
    Box box;
    std::uint32_t begin;  ///< the items order_[begin, end)
    std::uint32_t end;
    std::uint32_t first_child;   ///< 0 for a leaf (the root is node 0, never a child)
    std::uint32_t second_child;
  };
  std::uint32_t build(std::uint32_t begin, std::uint32_t end);
  template <class Meets>
  void visit(const Meets& meets, const std::function<void(std::uint32_t)>& visit) const;

  std::vector<Box> boxes_;
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace metree::check::detail
