#pragma once
// Regular refinement of macro-elements at the midplanes of their box (Section 3.3).
//
// Splitting across a set of axes cuts the box at its midplanes orthogonal to those axes and keeps the
// pieces of positive volume. A split is closed when every piece is a macro-element again; only closed
// splits are allowed (Theorem 5 (ii)). In the local axes of the canonical orientation:
//   brick    every non-empty axis set                 -> 2, 4 or 8 bricks
//   prism    {w}, {u,v}, {u,v,w}                      -> 2 prisms; 2 prisms + 1 brick; 4 prisms + 2 bricks
//   pyramid  {u,v,w} only                             -> 2 pyramids + 2 prisms + 1 brick
// proofs/closure derives this table from the definitions of the types; the tests check the code against it.
#include <stdexcept>

#include <boost/container/static_vector.hpp>

#include "metree/element/element.hpp"

namespace metree::element {

inline constexpr int max_children = 8;
using Children = boost::container::static_vector<Element, max_children>;

/// One child of a split in the canonical frame: which sub-box (octant bits in local axes) and which
/// corners of that sub-box it consists of.
struct Split_child {
  std::uint8_t octant;
  Element_type type;
  Corner_mask corners;
};

/// The split table entry of one type and local axis set.
struct Split_rule {
  Axis_set local_axes;
  bool is_closed;
  /// The smallest closed local axis set containing local_axes (itself when closed).
  Axis_set closed_superset;
  int child_count;
  std::array<Split_child, max_children> children;
};

/// The table entry for a type and a non-empty local axis set.
const Split_rule& split_rule(Element_type type, Axis_set local_axes);

/// Thrown when a split across an axis set that is not closed is asked for.
class Unclosed_split_error : public std::invalid_argument {
 public:
  Unclosed_split_error(const std::string& what, Axis_set suggestion)
      : std::invalid_argument(what), suggestion_(suggestion) {}
  /// The smallest closed superset of the requested axes, in global axes.
  Axis_set suggestion() const { return suggestion_; }

 private:
  Axis_set suggestion_;
};

/// Whether splitting across these global axes is closed for this element.
bool is_closed_split(const Element& element, Axis_set axes);
/// The smallest closed set of global axes containing `axes`.
Axis_set smallest_closed_superset(const Element& element, Axis_set axes);

/// The children of a closed split, in table order.
/// \throws Unclosed_split_error for an axis set that is not closed (with the closed superset),
///         std::invalid_argument for an empty axis set, Input_error for an invalid element,
///         Limit_error when a split extent is odd (the maximum depth is reached).
Children split(const Element& element, Axis_set axes);

/// The split table as text: for every type and local axis set, closed or not and the children.
std::string explain_refinement();

}  // namespace metree::element
