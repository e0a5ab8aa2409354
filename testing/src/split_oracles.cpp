#include "metree/testing/split_oracles.hpp"

#include <algorithm>

#include "metree/kernel/vector.hpp"

namespace metree::testing {
namespace {

using element::Element;

Convex_polytope box_polytope(const element::Lattice_box& b) {
  return Convex_polytope::box(element::to_rational(b.min), element::to_rational(b.max));
}

bool interiors_overlap(const element::Lattice_box& a, const element::Lattice_box& b) {
  for (int axis = 0; axis < 3; ++axis)
    if (a.max[axis] <= b.min[axis] || b.max[axis] <= a.min[axis]) return false;
  return true;
}

/// Whether the child's box is one of the parent's sub-boxes across `axes`.
bool is_sub_box(const Element& parent, element::Axis_set axes, const element::Lattice_box& box) {
  for (int axis = 0; axis < 3; ++axis) {
    const Lattice_coordinate lo = parent.box.min[axis], hi = parent.box.max[axis], mid = lo + (hi - lo) / 2;
    const bool full = box.min[axis] == lo && box.max[axis] == hi;
    const bool lower = box.min[axis] == lo && box.max[axis] == mid;
    const bool upper = box.min[axis] == mid && box.max[axis] == hi;
    if (axes.contains(axis) ? !(lower || upper) : !full) return false;
  }
  return true;
}

}  // namespace

std::vector<Rational_point> sorted_rational_vertices(const Element& e) {
  std::vector<Rational_point> v;
  for (const auto& p : element::vertices(e)) v.push_back(element::to_rational(p));
  std::sort(v.begin(), v.end());
  return v;
}

std::vector<Rational_point> admissible_child_vertices(const Element& parent) {
  std::vector<Rational_point> v;
  for (const auto& p : element::vertices(parent)) v.push_back(element::to_rational(p));
  std::vector<Rational_point> allowed = v;
  const auto& t = element::topology(parent.type);
  for (int k = 0; k < t.edge_count; ++k) {
    const auto& edge = t.edges[static_cast<std::size_t>(k)];
    allowed.push_back(centroid({v[edge[0]], v[edge[1]]}));
  }
  for (int f = 0; f < t.face_count; ++f) {
    if (t.face_size[static_cast<std::size_t>(f)] != 4) continue;
    std::vector<Rational_point> face;
    for (std::size_t k = 0; k < 4; ++k) face.push_back(v[t.faces[static_cast<std::size_t>(f)][k]]);
    allowed.push_back(centroid(face));
  }
  allowed.push_back(centroid({element::to_rational(parent.box.min), element::to_rational(parent.box.max)}));
  std::sort(allowed.begin(), allowed.end());
  allowed.erase(std::unique(allowed.begin(), allowed.end()), allowed.end());
  return allowed;
}

std::string check_tiling(const Element& parent, std::span<const Element> children) {
  Rational sum = 0;
  for (const auto& c : children) sum += element::volume(c);
  if (sum != element::volume(parent))
    return "children volumes sum to " + to_exact_string(sum) + ", parent volume is " + to_exact_string(element::volume(parent));
  for (const auto& c : children)
    for (const auto& v : element::vertices(c))
      if (element::side_of(parent, element::to_rational(v)) > 0)
        return "vertex " + to_string(v) + " of " + element::to_string(c) + " lies outside the parent";
  for (std::size_t i = 0; i < children.size(); ++i)
    for (std::size_t j = i + 1; j < children.size(); ++j)
      if (interiors_overlap(children[i].box, children[j].box)) {
        const Rational overlap = element::polytope(children[i]).intersection(element::polytope(children[j])).volume();
        if (overlap != 0)
          return "interiors of " + element::to_string(children[i]) + " and " + element::to_string(children[j]) + " overlap in volume " +
                 to_exact_string(overlap);
      }
  return {};
}

std::string check_closure(const Element& parent, element::Axis_set axes, std::span<const Element> children) {
  const auto allowed = admissible_child_vertices(parent);
  const auto parent_polytope = element::polytope(parent);
  for (const auto& c : children) {
    try {
      element::validate(c);
    } catch (const std::exception& e) {
      return std::string("invalid child: ") + e.what();
    }
    if (!is_sub_box(parent, axes, c.box))
      return "box of " + element::to_string(c) + " is not a sub-box of the split across " + axes.to_string();
    if (parent_polytope.intersection(box_polytope(c.box)).vertices() != sorted_rational_vertices(c))
      return element::to_string(c) + " is not the parent's piece in its box";
    for (const auto& v : element::vertices(c))
      if (!std::binary_search(allowed.begin(), allowed.end(), element::to_rational(v)))
        return "vertex " + to_string(v) + " of " + element::to_string(c) +
               " is none of the parent's vertices, edge midpoints, quadrilateral face centres and box centre";
  }
  return {};
}

std::string check_split(const Element& parent, element::Axis_set axes, std::span<const Element> children) {
  if (auto failure = check_tiling(parent, children); !failure.empty()) return failure;
  return check_closure(parent, axes, children);
}

}  // namespace metree::testing
