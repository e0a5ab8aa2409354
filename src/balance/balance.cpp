// Algorithm 2, Section 4.4.1, the simple versions: the reference leaf check and the full passes, which
// the work lists (work_list.cpp) and the tabulated leaf check (leaf_check.cpp) are tested against, and
// the checker.
#include "metree/balance.hpp"

#include <utility>

namespace metree::balance {
using element::Axis_set;
using element::Element;
using element::topology;
using element::vertices;
using forest::axes_of_edge;
using forest::Forest;
using forest::lattice_midpoint;
using forest::Node_index;

namespace {
__extension__ using Wide = __int128;  // sums of two or four 64-bit coordinates
}  // namespace

std::vector<Face_quarter_points> face_quarter_points(const Element& element) {
  std::vector<Face_quarter_points> faces;
  for (int f = 0; f < topology(element.type).face_count; ++f) {
    const auto v = face_vertices(element, f);
    Face_quarter_points face;
    for (std::size_t i = 0; i < v.size(); ++i) face.axes = face.axes | axes_of_edge(v[i], v[(i + 1) % v.size()]);
    // 4 P = 4 A + s (B - A) + t (L - A), L the last vertex: s, t in 1..3 for a parallelogram (but not
    // the centre s = t = 2), s + t <= 3 for a triangle: the positions strictly inside the face.
    const Lattice_point& a = v[0];
    const Lattice_point& b = v[1];
    const Lattice_point& l = v.back();
    for (int s = 1; s <= 3; ++s)
      for (int t = 1; t <= 3; ++t) {
        if (v.size() == 4 ? (s == 2 && t == 2) : s + t > 3) continue;
        Lattice_point x;
        bool lattice = true;
        for (int k = 0; k < 3 && lattice; ++k) {
          const Wide sum = 4 * static_cast<Wide>(a[k]) + s * (static_cast<Wide>(b[k]) - a[k]) + t * (static_cast<Wide>(l[k]) - a[k]);
          if (sum % 4 != 0) lattice = false;
          else x[k] = static_cast<Lattice_coordinate>(sum / 4);
        }
        if (lattice) face.points.push_back(x);
      }
    faces.push_back(std::move(face));
  }
  return faces;
}

Axis_set overrefined_edge_axes_reference(const Forest& forest, Node_index leaf) {
  const Element& element = forest.node(leaf).element;
  const auto& t = topology(element.type);
  const auto v = vertices(element);
  unsigned bits = 0;
  for (int k = 0; k < t.edge_count; ++k) {
    const Lattice_point& p = v[t.edges[static_cast<std::size_t>(k)][0]];
    const Lattice_point& q = v[t.edges[static_cast<std::size_t>(k)][1]];
    const auto m = lattice_midpoint(p, q);
    if (!m || !forest.contains_point(*m)) continue;
    const auto first = lattice_midpoint(p, *m), second = lattice_midpoint(*m, q);
    if ((first && forest.contains_point(*first)) || (second && forest.contains_point(*second)))
      bits |= axes_of_edge(p, q).bits();  // "store axis parallel to edge": all axes of a diagonal
  }
  for (const auto& face : face_quarter_points(element))
    for (const auto& x : face.points)
      if (forest.contains_point(x)) bits |= face.axes.bits();
  return Axis_set(bits);
}

Balance_statistics balance_reference(Forest& forest) {
  Balance_statistics statistics;
  bool nodes_refined = true;
  while (nodes_refined) {
    nodes_refined = false;
    ++statistics.passes;
    for (const Node_index leaf : forest.leaves()) {  // the leaves at the start of the pass
      ++statistics.leaf_checks;
      const Axis_set axes = overrefined_edge_axes_reference(forest, leaf);
      if (axes.is_empty()) continue;
      forest.refine(leaf, axes);
      ++statistics.splits;
      nodes_refined = true;
    }
  }
  return statistics;
}

Balance_statistics balance_synchronous_reference(Forest& forest) {
  Balance_statistics statistics;
  std::vector<std::pair<Node_index, Axis_set>> decisions;
  do {
    ++statistics.passes;
    decisions.clear();
    for (const Node_index leaf : forest.leaves()) {  // decide for every leaf on the same point table ...
      ++statistics.leaf_checks;
      const Axis_set axes = overrefined_edge_axes_reference(forest, leaf);
      if (!axes.is_empty()) decisions.emplace_back(leaf, axes);
    }
    for (const auto& [leaf, axes] : decisions) forest.refine(leaf, axes);  // ... then split them all
    statistics.splits += decisions.size();
  } while (!decisions.empty());
  return statistics;
}

std::vector<Node_index> overrefined_leaves(const Forest& forest) {
  // Deliberately separate from overrefined_edge_axes: walks the leaves' edges and asks the point table
  // for every lattice point strictly inside the edge that is a dyadic position of order 2 (1/4, 3/4).
  std::vector<Node_index> bad;
  for (const Node_index leaf : forest.leaves()) {
    const Element& element = forest.node(leaf).element;
    const auto v = vertices(element);
    const auto& t = topology(element.type);
    bool over = false;
    for (int k = 0; k < t.edge_count && !over; ++k) {
      const Lattice_point& p = v[t.edges[static_cast<std::size_t>(k)][0]];
      const Lattice_point& q = v[t.edges[static_cast<std::size_t>(k)][1]];
      // The edge carries "more than one midpoint" iff some quarter point exists; a quarter point of a
      // bisected edge can only be in the table together with the midpoint in a forest (it is a corner
      // of a descendant of a node that has the midpoint as a corner), but the check asks for both.
      bool quarters[2] = {false, false};
      for (int s = 0; s < 2; ++s) {
        Lattice_point x;
        bool lattice = true;
        for (int axis = 0; axis < 3 && lattice; ++axis) {
          const Wide sum = static_cast<Wide>(3 - 2 * s) * p[axis] + static_cast<Wide>(1 + 2 * s) * q[axis];
          if (sum % 4 != 0) lattice = false;
          else x[axis] = static_cast<Lattice_coordinate>(sum / 4);
        }
        quarters[s] = lattice && forest.contains_point(x);
      }
      Lattice_point mid;
      bool mid_lattice = true;
      for (int axis = 0; axis < 3 && mid_lattice; ++axis) {
        const Wide sum = static_cast<Wide>(p[axis]) + q[axis];
        if (sum % 2 != 0) mid_lattice = false;
        else mid[axis] = static_cast<Lattice_coordinate>(sum / 2);
      }
      over = mid_lattice && forest.contains_point(mid) && (quarters[0] || quarters[1]);
    }
    if (over) bad.push_back(leaf);
  }
  return bad;
}

}  // namespace metree::balance
