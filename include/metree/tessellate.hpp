#pragma once
// Make_Irregular_Leaves_Splittable, second half (Algorithm 3, Sections 3.4, 3.5 and 4.4.2), and the
// tessellation of the leaves into the final mesh (Definition 6, Theorem 4, Theorem 8). docs/tessellate.md.
//
// A 1-irregular leaf's point set S (Definition 6) lies on the leaf's own 3 x 3 x 3 lattice: its corners,
// edge midpoints and face centres that are in the forest's point table (and, for a brick, never its
// centre). So a leaf is, for tessellation, its pattern (a 27-bit mask of those lattice positions) and the
// exact ratios of its three physical edge lengths: the Leaf_key. Everything below is a function of that
// key alone, which is why one cache of templates serves the whole forest.
//
// For a key, `tessellate_leaf` computes the Delaunay subdivision of S exactly (cells are the maximal
// cospherical groups of points: bricks and prisms come out whole), decides well-shapedness by Theorem 4
// (no point of S strictly inside the diametral sphere of a subdivision polygon on S's hull), and cuts
// every cell that is not a tetrahedron, pyramid, prism or hexahedron by a rule that depends only on the
// cell's own vertices in the global lexicographic order (so two neighbours cut a shared face alike).
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "metree/forest/forest.hpp"
#include "metree/forest/refine.hpp"
#include "metree/kernel/lattice.hpp"
#include "metree/kernel/mesh.hpp"

namespace metree::tessellate {

/// Lattice position (i, j, k), each 0 (the box's lower end), 1 (the middle) or 2 (the upper end), as
/// the number i + 3 j + 9 k.
using Leaf_position = std::uint8_t;
inline constexpr int leaf_position_count = 27;
constexpr std::array<int, 3> leaf_position_offsets(Leaf_position p) { return {p % 3, (p / 3) % 3, p / 9}; }
/// The position halfway between two positions, when it is one (every offset sum even).
constexpr std::optional<Leaf_position> midpoint_position(Leaf_position a, Leaf_position b) {
  const auto pa = leaf_position_offsets(a), pb = leaf_position_offsets(b);
  int m = 0;
  for (int k = 2; k >= 0; --k) {
    const auto i = static_cast<std::size_t>(k);
    if ((pa[i] + pb[i]) % 2 != 0) return std::nullopt;
    m = 3 * m + (pa[i] + pb[i]) / 2;
  }
  return static_cast<Leaf_position>(m);
}

struct Leaf_key {
  /// The leaf's physical half-extents along x, y, z scaled to coprime positive integers: position
  /// (i, j, k) sits at (i * half_extents[0], j * half_extents[1], k * half_extents[2]).
  std::array<std::int64_t, 3> half_extents{};
  /// Bit p set: position p is a point of S.
  std::uint32_t points = 0;
  friend bool operator==(const Leaf_key&, const Leaf_key&) = default;
};

/// The position p of a leaf in the leaf's image under the cube symmetry s: offsets o'_i = o_{p(i)},
/// mirrored (2 - o) where axis i flips (Cube_symmetry's convention).
Leaf_position image_position(Leaf_position p, element::Cube_symmetry s);
/// The key of the leaf's image under s: its points moved by image_position, its half-extents permuted
/// alike (h'_i = h_{p(i)}).
Leaf_key image_key(const Leaf_key& key, element::Cube_symmetry s);

struct Leaf_key_hash {
  std::size_t operator()(const Leaf_key& key) const noexcept;
};

/// One cell of a leaf's tessellation: vertices as lattice positions in Gmsh order, positively oriented.
struct Leaf_cell {
  Cell_type type = Cell_type::tetrahedron;
  std::vector<Leaf_position> vertices;
  friend bool operator==(const Leaf_cell&, const Leaf_cell&) = default;
};

/// A polygon of the Delaunay subdivision on S's hull whose diametral sphere holds a point of S strictly
/// inside (Theorem 4): then S has a Voronoi vertex outside the leaf.
struct Leaf_hull_violation {
  std::vector<Leaf_position> polygon;  // sorted
  Leaf_position point;
  friend bool operator==(const Leaf_hull_violation&, const Leaf_hull_violation&) = default;
};

struct Leaf_tessellation {
  /// The Delaunay subdivision: each cell's vertex set, sorted; cells sorted.
  std::vector<std::vector<Leaf_position>> delaunay_cells;
  /// The final cells (Delaunay cells, cut where they are of no final type), sorted.
  std::vector<Leaf_cell> cells;
  std::vector<Leaf_hull_violation> violations;
  /// Delaunay cells that no cut by the rule turns into final cells while keeping their quadrilaterals
  /// whole (a cube without one corner: all its vertices lie on quadrilaterals), here or in an image of
  /// the leaf under a cube symmetry (the rule follows the lattice order, which the symmetry changes):
  /// so that being splittable does not depend on the leaf's orientation. Where no cut exists here, the
  /// cell's final cells are missing from `cells`.
  std::vector<std::vector<Leaf_position>> uncut_cells;
  /// The edges of the subdivision's polygons on the leaf's hull, each as (smaller, larger) position;
  /// sorted. A neighbour's leaf edge that runs across this leaf's face must be one of them, or the two
  /// would meet in different patterns (a diamond against two rectangles): see Leaf_edge_table.
  std::vector<std::array<Leaf_position, 2>> hull_edges;
  /// Delaunay cells (indices into delaunay_cells) whose circumcentre - a Voronoi vertex of S - lies
  /// strictly outside the leaf although every hull polygon passes Theorem 4's test: Theorem 4 is not
  /// complete in 3-D (proofs/theorem_4, ERRATUM-THM4-3D), so Definition 6 is also checked directly.
  std::vector<std::size_t> centres_outside;
  /// Definition 6: no Voronoi vertex of S outside the leaf.
  bool well_shaped() const { return violations.empty() && centres_outside.empty(); }
  /// Theorem 8 (ii) and (iii): well-shaped, and tessellated into tetrahedra, pyramids, prisms and
  /// hexahedra that meet every neighbour face to face. Algorithm 3 makes every leaf splittable.
  /// (Face to face also needs the leaf's faces to agree with its neighbours: Leaf_edge_table.)
  bool splittable() const { return well_shaped() && uncut_cells.empty(); }
  friend bool operator==(const Leaf_tessellation&, const Leaf_tessellation&) = default;
};

/// The direct computation for one key (no cache). Exact: CGAL's filtered predicates on the key's
/// integer coordinates, which are exactly representable as doubles (half-extents below 2^50).
/// \throws Input_error for a key whose points are coplanar or whose extents are not positive,
///         Limit_error for half-extents of 2^50 or more.
Leaf_tessellation tessellate_leaf(const Leaf_key& key);

/// Memoised tessellate_leaf. Not thread-safe; one per thread, or fill it before sharing it read-only.
class Tessellation_cache {
 public:
  const Leaf_tessellation& get(const Leaf_key& key);
  std::size_t hits() const { return hits_; }
  std::size_t misses() const { return table_.size(); }

 private:
  std::unordered_map<Leaf_key, Leaf_tessellation, Leaf_key_hash> table_;
  std::size_t hits_ = 0;
};

/// The lattice positions of the closed element of this type and orientation (a 27-bit mask).
std::uint32_t element_positions(element::Element_type type, int orientation);
/// The positions that are edge midpoints of the element.
std::uint32_t edge_midpoint_positions(element::Element_type type, int orientation);
/// The positions that are centres of the element's quadrilateral faces.
std::uint32_t face_centre_positions(element::Element_type type, int orientation);
/// The lattice point at position p of a box; nothing when the box extent along an axis is odd and p
/// asks for the middle.
std::optional<Lattice_point> position_point(const element::Lattice_box& box, Leaf_position p);

/// The key of a leaf: its physical half-extents and the positions of its element that are in the
/// forest's point table. \throws Internal_error when a point of the table lies strictly inside the leaf.
Leaf_key leaf_key(const forest::Forest& forest, const Lattice_frame& frame, forest::Node_index leaf);
/// The key of an element whose points are those for which is_point holds (leaf_key with the forest's
/// point table; Algorithm 3 asks it of the children a refinement would make).
Leaf_key element_key(const element::Element& element, const Lattice_frame& frame,
                     const std::function<bool(const Lattice_point&)>& is_point);
/// leaf_key of every one of `leaves`, in their order, on `threads` threads (0: one per core).
std::vector<Leaf_key> leaf_keys(const forest::Forest& forest, const Lattice_frame& frame,
                                const std::vector<forest::Node_index>& leaves, unsigned threads = 1);
/// Leaf_key::half_extents of an element: its physical half-extents scaled to coprime positive integers.
/// \throws Limit_error when they need more than 50 bits.
std::array<std::int64_t, 3> extent_ratios(const element::Element& element, const Lattice_frame& frame);
namespace reference {
/// extent_ratios in rational arithmetic throughout, for any span (extent_ratios takes 128-bit integers
/// when the element lies in one grid interval per axis).
std::array<std::int64_t, 3> extent_ratios(const element::Element& element, const Lattice_frame& frame);
}  // namespace reference

/// Every edge of every leaf's hull polygons (Leaf_tessellation::hull_edges, in lattice points), for
/// the face-to-face test: a segment across a leaf's face - between two of its points on one face, not
/// along one of its edges - that is such an edge of another leaf must be one of this leaf's too, whole
/// or split at its midpoint. Otherwise the two leaves cover their common face region with different
/// polygons: a diamond against two rectangles, two different diagonals of a square, a square against
/// two triangles.
class Leaf_edge_table {
 public:
  /// An empty table, for update().
  Leaf_edge_table() = default;
  /// The table of `leaves` = forest.leaves() with `keys` = leaf_keys(forest, frame, leaves), built on
  /// `threads` threads (0: one per core); the table does not depend on their number. The reference
  /// that update() is tested against.
  Leaf_edge_table(const forest::Forest& forest, const std::vector<forest::Node_index>& leaves,
                  const std::vector<Leaf_key>& keys, Tessellation_cache& cache, unsigned threads = 1);
  /// The table of `leaves` and `keys` as the constructor makes it, from the table of an earlier state of
  /// the same forest (or an empty one): only the leaves that are new, whose key changed or that are no
  /// leaves any more are looked at. A leaf's entries depend on its element and key alone (its points
  /// keep their numbers, and an edge midpoint is a point exactly when its position is in the key).
  /// `cache` must be the one of every earlier update (the table keeps pointers to its templates).
  void update(const forest::Forest& forest, const std::vector<forest::Node_index>& leaves,
              const std::vector<Leaf_key>& keys, Tessellation_cache& cache, unsigned threads = 1);

  bool contains(const Lattice_point& a, const Lattice_point& b) const;
  /// Where two leaf edges cross: the common midpoint, not a point of the table, of two non-parallel
  /// leaf edges (two neighbours split a common face region across different axes, a "+" of edges with
  /// no point at its centre). Sorted. Each must become a point before the leaves can meet face to face.
  const std::vector<Lattice_point>& crossings() const { return crossings_; }
  /// The segments across the leaf's faces that are other leaves' hull edges but not edges of its
  /// subdivision t (sorted pairs of positions).
  std::vector<std::array<Leaf_position, 2>> missing_edges(const forest::Forest_node& leaf, const Leaf_key& key,
                                                          const Leaf_tessellation& t) const;
  /// The same entries, each with the same count of leaves (for the tests: update() against the constructor).
  friend bool operator==(const Leaf_edge_table& a, const Leaf_edge_table& b) {
    return a.edges_ == b.edges_ && a.open_ == b.open_ && a.crossings_ == b.crossings_;
  }

  /// A leaf edge's midpoint that is no point, with the edge's primitive direction (first nonzero
  /// coordinate positive): where two such entries share the midpoint but not the direction, edges cross.
  struct Open_midpoint {
    Lattice_point midpoint;
    std::array<Lattice_coordinate, 3> direction;
    friend auto operator<=>(const Open_midpoint&, const Open_midpoint&) = default;
    friend bool operator==(const Open_midpoint& a, const Open_midpoint& b) {  // no memcmp (see Lattice_point)
      return a.midpoint == b.midpoint && a.direction[0] == b.direction[0] && a.direction[1] == b.direction[1] &&
             a.direction[2] == b.direction[2];
    }
  };

 private:
  void find_crossings();
  void index_edges(std::size_t point_count);

  const forest::Forest* forest_ = nullptr;
  // Each entry with the number of leaves that have it (update() removes a leaf's entries when the leaf
  // changes); sorted, every count positive.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> edges_;  // point numbers, (smaller << 32) | larger
  // By point number p: the entries of edges_ whose smaller point is p are first_edge_[p] up to
  // first_edge_[p + 1], so that contains() searches a few entries, not the whole table.
  std::vector<std::uint32_t> first_edge_;
  std::vector<std::pair<Open_midpoint, std::uint32_t>> open_;
  struct Entered {  // a leaf whose entries are in the table: its key's points and template then
    std::uint32_t points = 0;
    const Leaf_tessellation* tessellation = nullptr;  // none: not in the table
  };
  std::vector<Entered> entered_;  // by node
  std::vector<Lattice_point> crossings_;
};

/// The default of the most passes of Algorithm 3's outer loop (--max-smoothing-loops).
inline constexpr std::size_t default_max_smoothing_loops = 200;

struct Smoothing_options {
  /// The most passes of Algorithm 3's outer loop (each: balance, then every leaf decided).
  std::size_t max_loops = default_max_smoothing_loops;
  /// The most levels below a macro-element along an axis; refinements beyond the tree's depth before
  /// smoothing ("no element is refined beyond the level attained before", Section 5) are made only when
  /// no point insertion and no refinement within that depth helps, and never beyond this.
  int max_depth = default_max_depth;
  std::uint64_t max_points = forest::default_max_points;
  /// After the first pass, decide only the leaves whose key changed or that share a point with a leaf
  /// that is new or whose key changed (smoothing.cpp argues that the others would ask for nothing), and
  /// those that asked for something. false: every leaf in every pass, the reference; the forest is the same.
  bool incremental = true;
  /// Threads for the per-leaf work of each pass (keys, the edge table); 0: one per core. The forest does
  /// not depend on it.
  unsigned threads = 0;
  std::function<void(const struct Smoothing_statistics&)> progress;
  /// When set, receives the mesh that the last pass assembles to look for encroachment across the
  /// boundary, with its counts: assemble_mesh's on the final forest without region names, so that the
  /// caller need not assemble it again.
  struct Assembled_mesh* final_mesh = nullptr;
};

struct Smoothing_statistics {
  std::size_t loops = 0;            // passes of the outer loop, the last of which changes nothing
  std::size_t points_before = 0;    // points of the forest before smoothing (Table 1's reference)
  std::size_t points_added = 0;     // all points the smoothing added: inserted and by refinement
  std::size_t points_inserted = 0;  // edge midpoints inserted without refinement (Figure 16)
  std::size_t refinements = 0;      // leaves refined (rules 2, 4 and 5 of smoothing.cpp)
  std::size_t settling_refinements = 0;  // of those, across one axis whose children are all splittable
  std::size_t deeper_refinements = 0;  // of those, refinements past the tree's depth before smoothing
  std::size_t boundary_refinements = 0;  // of those, leaves whose sphere reached another leaf's point across the boundary
  std::size_t balance_splits = 0;      // splits made by the 1-irregular step inside the loop
  std::size_t leaf_decisions = 0;      // leaves decided (rules 1 to 5), over all passes
  double added_percent() const {
    return points_before == 0 ? 0.0 : 100.0 * static_cast<double>(points_added) / static_cast<double>(points_before);
  }
};

/// Algorithm 3: repeat { make the forest 1-irregular (balance_synchronous); for every leaf that is not
/// splittable, insert an edge midpoint that makes it so, else refine it across one axis if that makes
/// all its children splittable, else insert the fewest (two or three) points that make it so together,
/// else insert all its edge midpoints if that makes it so, else refine it
/// across its longest edge that does not deepen its tree, else across its longest edge } until a pass
/// changes nothing and no boundary leaf's sphere holds another leaf's point across the outside of the
/// domain (such a leaf is refined across its longest edge; docs/tessellate.md). Each pass decides
/// for every leaf on the forest as it was at the start of the pass, so the result does not depend on
/// the order of the leaves. \throws Limit_error naming max_loops, max_depth or max_points.
Smoothing_statistics make_leaves_splittable(forest::Forest& forest, const Lattice_frame& frame, Tessellation_cache& cache,
                                            const Smoothing_options& options = {});

/// The most points Algorithm 3 inserts together into one leaf to settle it (its rule 3), before it
/// inserts all missing edge midpoints.
inline constexpr std::size_t max_points_inserted_together = 3;

/// Rule 3 of Algorithm 3 (smoothing.cpp) for a leaf with this element and key: of the missing edge
/// midpoints and quadrilateral face centres that are lattice points, the fewest (two, then three) whose
/// insertion together makes the leaf splittable; of such sets, those of least total squared edge length
/// (a face centre counts with its face's diagonal), their union if that makes it splittable too. Else {}.
std::vector<Leaf_position> fewest_settling_insertions(const element::Element& element, const Leaf_key& key,
                                                      Tessellation_cache& cache);

/// What Algorithm 3 inserts into a leaf that is not splittable (smoothing.cpp's rules, which decide by
/// this): rule 1 (one point settles it), else rule 3 (the fewest, two or three, that do together), else
/// rule 4 (all missing edge midpoints, or those and all face centres). These are tried in two rounds:
/// first with the candidates in the leaf's occupied mid-planes only (a mid-plane is the plane halfway
/// across one axis, positions with offset 1 along it; occupied when a point of the key lies in it),
/// then with all candidates (rule 3 of the second round is fewest_settling_insertions). Rule 2 -
/// refining across one axis whose children are then all splittable - comes between rules 1 and 3 of
/// each round and depends on the leaf's tree and its neighbours' points, which a key does not hold:
/// `rule_2` is asked when rule 1 of a round fails, with whether the refinement may put new corners into
/// a mid-plane that is not occupied (false in the first round), and when it says true the answer is
/// rule 2 with no points (no `rule_2`: never). Rule 0 with no points: no insertion settles the leaf,
/// and Algorithm 3 refines it (rules 5 and 6).
struct Leaf_insertion {
  int rule = 0;
  std::vector<Leaf_position> points;  // increasing
  bool opens_mid_planes = false;      // decided in the second round
};
Leaf_insertion settling_insertion(const element::Element& element, const Leaf_key& key, Tessellation_cache& cache,
                                  const std::function<bool(bool may_open_mid_planes)>& rule_2 = {});

struct Tessellation_counts {
  std::array<std::size_t, 4> cells_by_type{};  // indexed by Cell_type
  std::size_t leaves = 0;
  std::size_t leaves_not_well_shaped = 0;
  friend bool operator==(const Tessellation_counts&, const Tessellation_counts&) = default;
};

/// A mesh with the counts assemble_mesh reports for it (Smoothing_options::final_mesh).
struct Assembled_mesh {
  Mesh mesh;
  Tessellation_counts counts;
};

/// The final mesh: the forest's points (physical, exact, in point-number order) and every leaf's cells
/// (leaves in depth-first order), each with its leaf's region. \throws Internal_error when a point of
/// the table is in no leaf's point set or a leaf is not splittable (run make_leaves_splittable first).
/// The leaves are placed on `threads` threads (0: one per core); the mesh does not depend on their number.
Mesh assemble_mesh(const forest::Forest& forest, const Lattice_frame& frame, Tessellation_cache& cache,
                   std::vector<std::string> region_names, Tessellation_counts* counts = nullptr, unsigned threads = 1);

/// --tets-only (docs/tessellate.md, "Tetrahedra only"): every pyramid, prism and hexahedron of a mesh
/// cut into tetrahedra by a rule that depends only on the global vertex numbers, so that two cells
/// sharing a quadrilateral cut it alike: the pulling triangulation from the cell's smallest-numbered
/// vertex v (Dompierre et al. 1999, "How to subdivide pyramids, prisms and hexahedra into tetrahedra":
/// each quadrilateral face split by its diagonal through its smallest-numbered vertex), one tetrahedron
/// (v, triangle) per triangle of the faces that do not contain v, each face not containing v split
/// from its own smallest vertex. No Steiner point is ever needed: pulling triangulates every convex
/// cell (so the hexahedron configurations of Dompierre et al. that need one never arise under the
/// rule). Cells keep their order (each replaced by its tetrahedra in face order) and region; points
/// and region names are unchanged. A cospherical cell gives cospherical tetrahedra, so an admissible
/// mesh stays admissible with the same Voronoi diagram: the added face diagonals and inner edges have
/// Voronoi faces of zero area. \pre every cell is convex with planar faces (checked: Internal_error
/// when a tetrahedron comes out flat or inverted).
Mesh cut_into_tetrahedra(const Mesh& mesh);

}  // namespace metree::tessellate
