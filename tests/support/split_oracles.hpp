#pragma once
// The closure and tiling oracles of a split (Section 3.3, Theorem 5 (ii)), shared by the property
// tests and the fuzz harness. Each returns an empty string when it holds, else what failed. They use
// only the exact kernel's polytopes and the element's own geometry, never the split table.
#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "metree/element.hpp"
#include "metree/kernel.hpp"

namespace metree::testing {

inline std::vector<Rational_point> sorted_rational_vertices(const Element& e) {
  std::vector<Rational_point> v;
  for (const auto& p : vertices(e)) v.push_back(to_rational(p));
  std::sort(v.begin(), v.end());
  return v;
}

inline Convex_polytope box_polytope(const Lattice_box& b) {
  return Convex_polytope::box(to_rational(b.min), to_rational(b.max));
}

inline bool interiors_overlap(const Lattice_box& a, const Lattice_box& b) {
  for (int axis = 0; axis < 3; ++axis)
    if (a.max[axis] <= b.min[axis] || b.max[axis] <= a.min[axis]) return false;
  return true;
}

/// Children tile the parent: volumes add up, every child lies in the parent, interiors are disjoint.
inline std::string check_tiling(const Element& parent, const std::vector<Element>& children) {
  Rational sum = 0;
  for (const auto& c : children) sum += volume(c);
  if (sum != volume(parent))
    return "children volumes sum to " + to_exact_string(sum) + ", parent volume is " + to_exact_string(volume(parent));
  for (const auto& c : children)
    for (const auto& v : vertices(c))
      if (side_of(parent, to_rational(v)) > 0) return "vertex " + to_string(v) + " of " + to_string(c) + " lies outside the parent";
  for (std::size_t i = 0; i < children.size(); ++i)
    for (std::size_t j = i + 1; j < children.size(); ++j)
      if (interiors_overlap(children[i].box, children[j].box) &&
          polytope(children[i]).intersection(polytope(children[j])).volume() != 0)
        return "interiors of " + to_string(children[i]) + " and " + to_string(children[j]) + " overlap";
  return {};
}

/// The points a child's vertex may be: parent vertices, midpoints of parent edges, centres of parent
/// quadrilateral faces, and the centre of the parent's box.
inline std::set<Rational_point> admissible_child_vertices(const Element& parent) {
  std::set<Rational_point> allowed;
  const auto v = vertices(parent);
  for (const auto& p : v) allowed.insert(to_rational(p));
  const auto& t = topology(parent.type);
  auto average = [](const std::vector<Lattice_point>& points) {
    Rational_point a{0, 0, 0};
    for (const auto& p : points)
      for (int k = 0; k < 3; ++k) a[static_cast<std::size_t>(k)] += static_cast<long>(p[k]);
    for (auto& x : a) x /= static_cast<long>(points.size());
    return a;
  };
  for (int k = 0; k < t.edge_count; ++k) {
    const auto& e = t.edges[static_cast<std::size_t>(k)];
    allowed.insert(average({v[e[0]], v[e[1]]}));
  }
  for (int f = 0; f < t.face_count; ++f)
    if (t.face_size[static_cast<std::size_t>(f)] == 4) allowed.insert(average(face_vertices(parent, f)));
  allowed.insert(average({parent.box.min, parent.box.max}));
  return allowed;
}

/// Closure: every child is a valid macro-element whose box is one of the parent's sub-boxes across
/// `axes`, which is exactly the parent's piece in that sub-box, and whose vertices are admissible.
inline std::string check_closure(const Element& parent, Axis_set axes, const std::vector<Element>& children) {
  const auto allowed = admissible_child_vertices(parent);
  const auto parent_polytope = polytope(parent);
  for (const auto& c : children) {
    try {
      validate(c);
    } catch (const std::exception& e) {
      return std::string("invalid child: ") + e.what();
    }
    for (int axis = 0; axis < 3; ++axis) {
      const Lattice_coordinate lo = parent.box.min[axis], hi = parent.box.max[axis], mid = lo + (hi - lo) / 2;
      const bool full = c.box.min[axis] == lo && c.box.max[axis] == hi;
      const bool lower = c.box.min[axis] == lo && c.box.max[axis] == mid;
      const bool upper = c.box.min[axis] == mid && c.box.max[axis] == hi;
      if (axes.contains(axis) ? !(lower || upper) : !full)
        return "box of " + to_string(c) + " is not a sub-box of the split across " + axes.to_string();
    }
    if (parent_polytope.intersection(box_polytope(c.box)).vertices() != sorted_rational_vertices(c))
      return to_string(c) + " is not the parent's piece in its box";
    for (const auto& v : vertices(c))
      if (!allowed.count(to_rational(v))) return "vertex " + to_string(v) + " of " + to_string(c) + " is not admissible";
  }
  return {};
}

/// All oracles of one split.
inline std::string check_split(const Element& parent, Axis_set axes, const std::vector<Element>& children) {
  if (auto failure = check_tiling(parent, children); !failure.empty()) return failure;
  return check_closure(parent, axes, children);
}

}  // namespace metree::testing
