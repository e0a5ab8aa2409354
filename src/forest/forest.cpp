// The mixed element forest (Sections 4.1.1 and 4.1.2); the point table is point_table.cpp.
#include "metree/forest/forest.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "metree/kernel/errors.hpp"

namespace metree::forest {
using element::Axis_set;
using element::Children;
using element::Element;
using element::smallest_closed_superset;
using element::split;
using element::validate;

namespace {

constexpr std::size_t max_count = std::numeric_limits<std::uint32_t>::max() - 1;

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finaliser
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

}  // namespace

std::size_t Lattice_point_hash::operator()(const Lattice_point& p) const noexcept {
  std::uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (int axis = 0; axis < 3; ++axis) h = mix(h ^ static_cast<std::uint64_t>(p[axis]));
  return static_cast<std::size_t>(h);
}

std::optional<Lattice_point> lattice_midpoint(const Lattice_point& a, const Lattice_point& b) {
  Lattice_point m;
  for (int axis = 0; axis < 3; ++axis) {
    const Lattice_coordinate x = a[axis], y = b[axis];
    if (((x ^ y) & 1) != 0) return std::nullopt;
    // floor(x/2) + floor(y/2) + (1 when both are odd) = (x + y) / 2 exactly, without overflow.
    m[axis] = (x >> 1) + (y >> 1) + (x & 1);
  }
  return m;
}

Axis_set axes_of_edge(const Lattice_point& a, const Lattice_point& b) {
  unsigned bits = 0;
  for (int axis = 0; axis < 3; ++axis)
    if (a[axis] != b[axis]) bits |= 1u << axis;
  return Axis_set(bits);
}

namespace {

// The box corner of every local vertex, for every type and orientation: element::vertices' formula,
// tabulated once so that the corners of a node cost no allocation and no symmetry arithmetic.
struct Vertex_corner_table {
  std::array<std::array<std::array<std::uint8_t, 8>, 24>, 3> corner{};

  Vertex_corner_table() {
    for (const auto type : element::all_element_types) {
      const auto& t = element::topology(type);
      for (int o = 0; o < element::orientation_count(type); ++o) {
        const auto s = element::orientation_symmetry(type, o);
        for (int k = 0; k < t.vertex_count; ++k)
          corner[static_cast<std::size_t>(type)][static_cast<std::size_t>(o)][static_cast<std::size_t>(k)] =
              static_cast<std::uint8_t>(s.apply_to_corner(t.vertex_corner[static_cast<std::size_t>(k)]));
      }
    }
  }
};

}  // namespace

Element_vertices element_vertices(const Element& e) {
  static const Vertex_corner_table table;
  const auto& corners = table.corner[static_cast<std::size_t>(e.type)][e.orientation];
  Element_vertices v;
  v.count = element::topology(e.type).vertex_count;
  for (int k = 0; k < v.count; ++k) {
    const unsigned c = corners[static_cast<std::size_t>(k)];
    for (int axis = 0; axis < 3; ++axis)
      v.points[static_cast<std::size_t>(k)][axis] = ((c >> axis) & 1u) != 0 ? e.box.max[axis] : e.box.min[axis];
  }
  return v;
}

Forest::Forest(const std::vector<Root>& roots) {
  if (roots.size() > max_count)
    throw Limit_error("forest: " + std::to_string(roots.size()) + " roots exceed the 32-bit node numbers (at most " +
                      std::to_string(max_count) + ")");
  nodes_.reserve(roots.size());
  for (const auto& root : roots) {
    validate(root.element);
    Forest_node node;
    node.element = root.element;
    node.region = root.region;
    nodes_.push_back(node);
  }
  root_count_ = roots.size();
  root_order_.resize(root_count_);
  for (std::size_t r = 0; r < root_count_; ++r) root_order_[r] = static_cast<Node_index>(r);
  if (root_count_ != 0) build_root_clusters(0, 0, root_count_);
  for (const auto& node : nodes_)
    for (const auto& p : element_vertices(node.element)) points_.insert(p);
}

std::vector<Node_index> Forest::leaves() const {
  std::vector<Node_index> result, stack;
  for (std::size_t r = root_count_; r-- > 0;) stack.push_back(static_cast<Node_index>(r));
  while (!stack.empty()) {
    const Node_index n = stack.back();
    stack.pop_back();
    const Forest_node& node = nodes_[n];
    if (node.is_leaf()) {
      result.push_back(n);
      continue;
    }
    for (int k = node.child_count; k-- > 0;) stack.push_back(node.first_child + static_cast<Node_index>(k));
  }
  return result;
}

Node_index Forest::refine(Node_index leaf, Axis_set requested) {
  if (leaf >= nodes_.size()) throw std::invalid_argument("Forest::refine: no node " + std::to_string(leaf));
  if (!nodes_[leaf].is_leaf())
    throw std::invalid_argument("Forest::refine: node " + std::to_string(leaf) + " is not a leaf");
  if (requested.is_empty()) throw std::invalid_argument("Forest::refine: no axes requested");
  const Element parent = nodes_[leaf].element;
  const Axis_set axes = smallest_closed_superset(parent, requested);
  const Children children = split(parent, axes);  // Limit_error here leaves the forest unchanged
  if (nodes_.size() + children.size() > max_count)
    throw Limit_error("forest: more than " + std::to_string(max_count) + " nodes exceed the 32-bit node numbers");
  const std::array<std::uint8_t, 3> parent_level = nodes_[leaf].level;
  for (int axis = 0; axis < 3; ++axis)
    if (axes.contains(axis) && parent_level[static_cast<std::size_t>(axis)] == 255)
      throw Limit_error("forest: refinement level 255 reached along axis " + std::to_string(axis));
  const auto first = static_cast<Node_index>(nodes_.size());
  for (const auto& child : children) {
    Forest_node node;
    node.element = child;
    node.region = nodes_[leaf].region;
    node.parent = leaf;
    node.level = parent_level;
    node.depth = static_cast<std::uint16_t>(nodes_[leaf].depth + 1);
    for (int axis = 0; axis < 3; ++axis)
      if (axes.contains(axis)) ++node.level[static_cast<std::size_t>(axis)];
    nodes_.push_back(node);
  }
  Forest_node& split_node = nodes_[leaf];
  split_node.first_child = first;
  split_node.child_count = static_cast<std::uint8_t>(children.size());
  split_node.split_axes = axes;
  enter_corners(parent.box, children);
  return first;
}

// Enters the children's corners in order, so that new points are numbered as a plain insertion of every
// corner of every child would number them. Corners of the parent's box are skipped: a child corner there
// is a corner of the parent element (an extreme point of it), which is in the table. The others are
// hashed and their groups requested before the first is entered, so that their cache misses overlap.
void Forest::enter_corners(const element::Lattice_box& parent_box, const Children& children) {
  std::array<Lattice_point, 64> corners;
  std::array<std::uint64_t, 64> hashes;
  std::size_t count = 0;
  for (const auto& child : children)
    for (const auto& p : element_vertices(child)) {
      bool parent_corner = true;
      for (int axis = 0; axis < 3; ++axis)
        parent_corner = parent_corner && (p[axis] == parent_box.min[axis] || p[axis] == parent_box.max[axis]);
      if (parent_corner) continue;
      if (count == corners.size()) throw Internal_error("forest: a split with more than 64 child corners");
      corners[count] = p;
      hashes[count] = point_table_hash(p);
      points_.prefetch(hashes[count]);
      ++count;
    }
  for (std::size_t k = 0; k < count; ++k) points_.insert(corners[k], hashes[k]);
}

bool Forest::precedes(Node_index a, Node_index b) const {
  // Depth-first order is the lexicographic order of the paths from the roots (an ancestor first). Lift
  // the deeper node to the other's depth, then both to just below their lowest common ancestor; siblings
  // and roots are ordered by index, since children are contiguous in split-table order. No allocation,
  // and the cost is the distance to the common ancestor, small for the neighbours balance compares.
  const int depth_a = nodes_[a].depth, depth_b = nodes_[b].depth;
  Node_index x = a, y = b;
  for (int d = depth_a; d > depth_b; --d) x = nodes_[x].parent;
  for (int d = depth_b; d > depth_a; --d) y = nodes_[y].parent;
  if (x == y) return depth_a < depth_b;  // one is an ancestor of the other (or a == b)
  while (nodes_[x].parent != nodes_[y].parent) {
    x = nodes_[x].parent;
    y = nodes_[y].parent;
  }
  return x < y;
}

Forest_counts Forest::counts() const {
  Forest_counts c;
  c.nodes = nodes_.size();
  for (const auto& node : nodes_)
    if (node.is_leaf()) {
      ++c.leaves;
      ++c.leaves_by_type[static_cast<std::size_t>(node.element.type)];
    }
  c.points = points_.size();
  c.node_bytes = sizeof(Forest_node) * nodes_.capacity();
  c.point_table_bytes = points_.bytes();
  c.bytes_per_leaf = c.leaves == 0 ? 0.0 : static_cast<double>(c.node_bytes) / static_cast<double>(c.leaves);
  c.bytes_per_point = c.points == 0 ? 0.0 : static_cast<double>(c.point_table_bytes) / static_cast<double>(c.points);
  return c;
}

}  // namespace metree::forest
