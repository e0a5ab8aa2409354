#pragma once
// The mixed element forest (Section 4.1, Definition 7) and its point hash table (Section 4.1.2).
//
// Every macro-element is the root of a tree. All nodes live in one vector with 32-bit indices; the
// children of a node are contiguous and in the order split() returns them. Every corner of every node
// is entered once in one hash table keyed by its lattice coordinates (point_table.hpp), which gives it a
// point number (numbers count up in insertion order) and answers "does the midpoint of this edge exist"
// in O(1). docs/forest.md describes the layout and its measured size.
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "metree/element/element.hpp"
#include "metree/element/split.hpp"
#include "metree/element/symmetry.hpp"
#include "metree/forest/point_table.hpp"
#include "metree/kernel/lattice.hpp"

namespace metree::forest {

using Node_index = std::uint32_t;
inline constexpr Node_index no_node = std::numeric_limits<Node_index>::max();

/// One tree node (Fig. 9, without the flags and cut information of later stages).
struct Forest_node {
  element::Element element;
  std::uint32_t region = 0;
  Node_index parent = no_node;       // no_node for a root
  Node_index first_child = no_node;  // no_node for a leaf; children are first_child .. first_child + child_count - 1
  element::Axis_set split_axes;               // global axes; empty for a leaf
  std::uint8_t child_count = 0;
  /// How often the node's ancestors were split across each global axis (0 for a root).
  std::array<std::uint8_t, 3> level{};
  /// The number of its ancestors (0 for a root); it fits in the padding, so precedes need not count.
  std::uint16_t depth = 0;

  bool is_leaf() const { return first_child == no_node; }
  friend bool operator==(const Forest_node&, const Forest_node&) = default;
};

/// A good 64-bit mix of the three coordinates (splitmix64 finaliser on each, combined), for
/// std::unordered_map keyed by lattice points; the forest's own table uses point_table_hash.
struct Lattice_point_hash {
  std::size_t operator()(const Lattice_point& p) const noexcept;
};

/// The vertices of an element in local order, equal to element::vertices, without allocating.
struct Element_vertices {
  std::array<Lattice_point, 8> points;
  int count = 0;
  const Lattice_point* begin() const { return points.data(); }
  const Lattice_point* end() const { return points.data() + count; }
  const Lattice_point& operator[](std::size_t k) const { return points[k]; }
  std::size_t size() const { return static_cast<std::size_t>(count); }
};
Element_vertices element_vertices(const element::Element& element);

/// The midpoint of a and b when it is a lattice point (every coordinate sum even), without overflow.
std::optional<Lattice_point> lattice_midpoint(const Lattice_point& a, const Lattice_point& b);

/// The global axes along which a and b differ: the axes "parallel" to the edge ab (two for a face
/// diagonal, three for a space diagonal).
element::Axis_set axes_of_edge(const Lattice_point& a, const Lattice_point& b);

/// Leaves by element type, points and memory, as the stage prints them.
struct Forest_counts {
  std::size_t nodes = 0;
  std::size_t leaves = 0;
  std::array<std::size_t, 3> leaves_by_type{};  // indexed by Element_type
  std::size_t points = 0;
  std::size_t node_bytes = 0;         // sizeof(Forest_node) * nodes
  std::size_t point_table_bytes = 0;  // the slot array and the point list (capacities)
  double bytes_per_leaf = 0;          // node_bytes / leaves
  double bytes_per_point = 0;         // point_table_bytes / points
};

class Forest {
 public:
  struct Root {
    element::Element element;
    std::uint32_t region = 0;
  };

  /// A forest whose roots are these macro-elements, in this order (e.g. Macro_grid::elements).
  /// Neighbouring roots must share whole faces (a conforming macro-grid); this is not checked.
  /// \throws Input_error for an invalid element, Limit_error for more than 2^32 - 2 roots or points.
  explicit Forest(const std::vector<Root>& roots);

  std::size_t root_count() const { return root_count_; }
  std::size_t node_count() const { return nodes_.size(); }
  const Forest_node& node(Node_index n) const { return nodes_[n]; }
  const std::vector<Forest_node>& nodes() const { return nodes_; }

  /// The leaves in depth-first order: roots in order, children in split-table order. This order depends
  /// only on the tree, not on the order in which it was refined.
  std::vector<Node_index> leaves() const;

  /// Splits a leaf across the smallest closed superset of `requested` (global axes; a prism asked for
  /// one triangle axis splits across both, a pyramid across all three) and enters the children's corners
  /// in the point table. Returns the index of the first child.
  /// \throws std::invalid_argument when `leaf` is not a leaf or `requested` is empty; Limit_error, with
  ///         the forest unchanged, when a split extent is odd (the lattice resolution is exhausted), a
  ///         level would pass 255 or the 32-bit node numbers would overflow; Limit_error after the
  ///         children were added but not all their corners entered when the 32-bit point numbers overflow.
  Node_index refine(Node_index leaf, element::Axis_set requested);

  /// Enters a point that is not a corner of any node (Algorithm 3 inserts edge midpoints of leaves).
  /// Returns whether it was new. \throws Limit_error when the 32-bit point numbers overflow.
  bool add_point(const Lattice_point& p) { return points_.insert(p); }

  /// The point number of a lattice point, if it is in the table.
  std::optional<Point_number> find_point(const Lattice_point& p) const { return points_.find(p); }
  bool contains_point(const Lattice_point& p) const { return points_.contains(p); }
  const Point_table& point_table() const { return points_; }
  std::size_t point_count() const { return points_.size(); }
  /// The points in order of their numbers.
  const std::vector<Lattice_point>& points() const { return points_.points(); }

  /// Appends to `out` every leaf whose closed box meets the closed box `box` (a superset of the leaves
  /// whose closed element meets it), in no particular order. Balance uses it to find the leaves a split
  /// can have put new points on. Roots are found through a bounding-box tree built by the constructor.
  void leaves_meeting(const element::Lattice_box& box, std::vector<Node_index>& out) const;
  /// The same below node n (n included): the leaves of n's subtree whose closed boxes meet `box`.
  void leaves_meeting(const element::Lattice_box& box, Node_index n, std::vector<Node_index>& out) const;

  /// Appends to `out` every leaf whose closed box holds one of `points`, in the order of leaves_meeting.
  /// The descent enters only nodes whose boxes hold one of them: a split's neighbours that hold none of
  /// its new points are never visited, where leaves_meeting of its box lists them all.
  void leaves_holding(std::span<const Lattice_point> points, std::vector<Node_index>& out) const;
  /// The same below node n (n included).
  void leaves_holding(std::span<const Lattice_point> points, Node_index n, std::vector<Node_index>& out) const;

  /// Depth-first order of two leaves (or of any two nodes neither of which is an ancestor of the other).
  bool precedes(Node_index a, Node_index b) const;

  Forest_counts counts() const;

 private:
  void enter_corners(const element::Lattice_box& parent_box, const element::Children& children);
  void build_root_clusters(std::size_t cluster, std::size_t begin, std::size_t end);
  // The leaves below the roots, or below n, whose boxes pass `meets` (true for every ancestor's box of a
  // box it is true for). Defined and instantiated in leaf_search.cpp only.
  template <class Meets>
  void collect_roots(const Meets& meets, std::size_t cluster, std::size_t begin, std::size_t end,
                     std::vector<Node_index>& out) const;
  template <class Meets>
  void collect_leaves(const Meets& meets, Node_index n, std::vector<Node_index>& out) const;

  std::vector<Forest_node> nodes_;
  std::size_t root_count_ = 0;
  Point_table points_;
  // The roots as a binary tree of bounding boxes: cluster c covers root_order_[begin, end), its halves
  // are clusters 2c + 1 and 2c + 2 (leaf_search.cpp).
  std::vector<Node_index> root_order_;
  std::vector<element::Lattice_box> root_clusters_;
};

}  // namespace metree::forest
