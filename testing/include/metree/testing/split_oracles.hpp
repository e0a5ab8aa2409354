#pragma once
// The closure and tiling oracles of a split (Section 3.3, Theorem 5 (ii)), shared by the property tests
// and the element fuzz harness. Each returns an empty string when it holds, else what failed. They use
// only the exact kernel's polytopes and the element's own geometry, never the split table.
#include <span>
#include <string>
#include <vector>

#include "metree/element.hpp"
#include "metree/kernel.hpp"

namespace metree::testing {

/// The vertices of e as exact points, sorted.
std::vector<Rational_point> sorted_rational_vertices(const element::Element& e);

/// The points a child's vertex may be (Section 3.3: "split along the edge midpoints"): parent vertices,
/// midpoints of parent edges, centres of parent quadrilateral faces and the centre of the parent's box;
/// sorted.
std::vector<Rational_point> admissible_child_vertices(const element::Element& parent);

/// Children tile the parent: volumes add up, every child vertex lies in the parent, interiors are
/// pairwise disjoint (decided exactly for every pair whose boxes overlap; with check_closure, which puts
/// every child in its box, the others cannot overlap).
std::string check_tiling(const element::Element& parent, std::span<const element::Element> children);

/// Closure: every child is a valid macro-element whose box is one of the parent's sub-boxes across
/// `axes`, which is exactly the parent's piece in that sub-box, and whose vertices are admissible.
std::string check_closure(const element::Element& parent, element::Axis_set axes, std::span<const element::Element> children);

/// All oracles of one split.
std::string check_split(const element::Element& parent, element::Axis_set axes, std::span<const element::Element> children);

}  // namespace metree::testing
