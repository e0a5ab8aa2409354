#pragma once
// The checkers: exact verdicts on any mesh - metree's, TetGen's, Gmsh's - against the paper's
// definitions (docs/check.md). They depend only on the exact kernel and plain mesh data
// (metree/kernel/mesh.hpp), never on the algorithms that make meshes, so that a bug in the mesher cannot
// hide itself by being shared with its judge.
//
// Every decision is an exact predicate: orientation, coplanarity, side of a sphere, filtered on doubles
// and exact on the points' own lattice or rationals (metree/kernel/predicates.hpp). The simple all-rational
// checkers stay beside them as the reference they are tested against (metree/check/reference.hpp). A report lists each violation with the cells, faces and points involved;
// `describe` turns one into a sentence for `metree check`. Points on a sphere never count as inside:
// cospherical vertex sets (bricks, prisms) are the normal case, not a degeneracy.
//
// Every function validates the mesh first (`validate_mesh`) and throws Input_error on a vertex index
// out of range, a wrong vertex count or an unknown region (metree::validate_mesh, kernel/mesh.hpp).
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "metree/kernel/box_data.hpp"
#include "metree/kernel/mesh.hpp"
#include "metree/kernel/number.hpp"

namespace metree::check {

/// A sphere by its exact centre and squared radius (both rational; the radius itself need not be).
struct Sphere {
  Rational_point centre;
  Rational squared_radius;
  friend bool operator==(const Sphere&, const Sphere&) = default;
};

// --- Delaunay (Definition 3, Definition 4 (i)) -------------------------------------------------------

enum class Delaunay_problem {
  flat_cell,        ///< the cell's vertices span no tetrahedron: it has no circumsphere
  not_cospherical,  ///< `point` is a vertex of the cell off the sphere through its first four spanning vertices
  point_inside,     ///< mesh point `point` lies strictly inside the cell's circumsphere
};

struct Delaunay_violation {
  Delaunay_problem problem;
  std::uint32_t cell;
  std::optional<std::uint32_t> point;
  /// |d^2 - r^2| / r^2 for the point's squared distance d^2 to the centre (0 for flat_cell): exact, so that
  /// `metree check --tolerance` can tell decimal round-off from real violations.
  Rational relative_size;
  friend bool operator==(const Delaunay_violation&, const Delaunay_violation&) = default;
};

struct Delaunay_report {
  std::vector<Delaunay_violation> violations;
  bool ok() const { return violations.empty(); }
  friend bool operator==(const Delaunay_report&, const Delaunay_report&) = default;
};

/// The sphere through the cell's vertices, or nothing when they are flat or not cospherical.
std::optional<Sphere> circumsphere(const Mesh& mesh, std::uint32_t cell);

/// Every cell's vertices on one sphere, and no point of the mesh (all of Mesh::points) strictly inside it.
Delaunay_report delaunay_violations(const Mesh& mesh, unsigned threads = 1);
bool is_delaunay(const Mesh& mesh);

// --- Theorem 4 on the boundary and interface faces (Definition 4 (ii), Theorem 8) ---------------------

enum class Theorem_4_problem {
  flat_face,      ///< a triangle with collinear vertices: no diametral sphere
  not_concyclic,  ///< a quadrilateral whose vertices are not on one circle (`point` is the fourth)
  point_inside,   ///< mesh point `point` lies strictly inside the face's diametral sphere
};

struct Theorem_4_violation {
  Theorem_4_problem problem;
  Face_kind kind;
  Face_ref face;
  std::optional<Face_ref> other_side;  ///< the neighbour across an interface face
  std::optional<std::uint32_t> point;
  Rational relative_size;  ///< as in Delaunay_violation
  friend bool operator==(const Theorem_4_violation&, const Theorem_4_violation&) = default;
};

struct Theorem_4_report {
  std::vector<Theorem_4_violation> violations;
  std::size_t boundary_faces = 0;
  std::size_t interface_faces = 0;
  bool ok() const { return violations.empty(); }
  friend bool operator==(const Theorem_4_report&, const Theorem_4_report&) = default;
};

/// The diametral sphere of a face: centred at the circumcentre of its vertices in their plane, through
/// them (the smallest sphere through them). Nothing when the face is flat or not concyclic.
std::optional<Sphere> diametral_sphere(const Mesh& mesh, Face_ref face);

/// The faces of exactly one cell (boundary) and those shared by two cells of different regions, or
/// declared with a non-zero marker in Mesh::surfaces (interface), whose diametral sphere holds a mesh
/// point strictly inside.
Theorem_4_report theorem_4_violations(const Mesh& mesh, unsigned threads = 1);

/// Theorem 4 for one point set S spanning 3-D space: the Delaunay polygons of S on each facet of its
/// convex hull (for every facet, the maximal cocircular groups of S's points on it whose circle holds no
/// such point inside) whose diametral sphere holds a point of S strictly inside. By Theorem 4 S then has a
/// Voronoi vertex strictly outside its hull. O(n^4) on purpose: meant for a leaf's few dozen points.
struct Hull_violation {
  std::vector<std::uint32_t> polygon;  ///< indices into the point set, sorted
  std::uint32_t point;                 ///< the point strictly inside the polygon's diametral sphere
  Rational relative_size;
};
/// Throws Input_error when the points are fewer than four or coplanar.
std::vector<Hull_violation> hull_theorem_4_violations(std::span<const Rational_point> points);
bool violates_theorem_4(std::span<const Rational_point> points);

// --- Conformity and volumes --------------------------------------------------------------------------

enum class Conformity_problem {
  duplicate_point,         ///< `point` has the same coordinates as `other_point`
  inverted_cell,           ///< negative signed volume: the cell's vertex order is not positive (Gmsh order)
  flat_cell,               ///< zero volume, or a repeated vertex
  non_planar_face,         ///< a quadrilateral face whose vertices are not coplanar
  non_convex_cell,         ///< positive volume, but a vertex lies on or outside a face's plane, or a face is not convex
  face_shared_by_many,     ///< one vertex set is a face of three or more cells (`cells`)
  face_orientation_mismatch,  ///< two cells share a face but do not run through it in opposite directions
  hanging_point,           ///< mesh point `point` lies in the closed cell without being one of its vertices
  partly_covered_face,     ///< two faces that are each a face of one cell overlap in a plane (a quadrilateral against two triangles, two different diagonals, ...)
  missing_declared_face,   ///< Mesh::surfaces[declared_face] (a TetGen .face row) is no face of any cell
  region_volume_mismatch,  ///< the cells of `region` do not sum to the expected volume
  domain_volume_mismatch,  ///< all cells do not sum to the expected domain volume
};

struct Conformity_violation {
  Conformity_problem problem;
  std::vector<std::uint32_t> cells;
  std::vector<Face_ref> faces;
  std::optional<std::uint32_t> point;
  std::optional<std::uint32_t> other_point;
  std::optional<std::uint32_t> region;
  std::optional<std::uint32_t> declared_face;  ///< an index into Mesh::surfaces
  Rational expected;  ///< volume mismatches only
  Rational actual;
  friend bool operator==(const Conformity_violation&, const Conformity_violation&) = default;
};

struct Conformity_options {
  std::optional<Rational> domain_volume;         ///< the exact volume all cells must sum to
  std::map<std::uint32_t, Rational> region_volumes;  ///< region -> the exact volume its cells must sum to
};

struct Conformity_report {
  std::vector<Conformity_violation> violations;
  std::map<std::uint32_t, Rational> region_volumes;  ///< exact sums of the signed cell volumes per region
  Rational total_volume;
  bool ok() const { return violations.empty(); }
  friend bool operator==(const Conformity_report&, const Conformity_report&) = default;
};

/// The exact signed volume of a cell with planar faces (the divergence theorem over its outward faces);
/// positive for a positively oriented cell.
Rational signed_volume(const Mesh& mesh, std::uint32_t cell);

Conformity_report conformity_violations(const Mesh& mesh, const Conformity_options& options = {}, unsigned threads = 1);
bool is_conforming(const Mesh& mesh, const Conformity_options& options = {});

// --- Voronoi vertices outside their region (Definition 4 (ii)) ----------------------------------------

/// The Voronoi vertex of a cell is the centre of its circumsphere. It is outside when it lies in no closed
/// cell of the cell's region: then the box method's control volumes of that region are wrong.
struct Voronoi_violation {
  std::uint32_t cell;
  Rational_point vertex;
  std::optional<std::uint32_t> found_in_cell;  ///< a cell of another region holding the vertex; none: outside the mesh
  friend bool operator==(const Voronoi_violation&, const Voronoi_violation&) = default;
};

struct Voronoi_report {
  std::vector<Voronoi_violation> violations;
  std::size_t cells_without_circumsphere = 0;  ///< not judged here (delaunay_violations reports them)
  bool ok() const { return violations.empty(); }
  friend bool operator==(const Voronoi_report&, const Voronoi_report&) = default;
};

Voronoi_report voronoi_vertices_outside(const Mesh& mesh, unsigned threads = 1);

// --- Box-method data (Section 4.5), to judge supplied edges.csv / volumes.csv -----------------------

/// The box-method data the checker derives itself, cell by cell from each cell's circumsphere: box
/// volumes per point and region, couplings per edge and region (signed pieces, as the box method
/// integrates them). Cells without a circumsphere contribute nothing and are listed; with any of them
/// the data are not those of the mesh.
struct Reference_box_data {
  Box_data data;
  std::vector<std::uint32_t> cells_without_circumsphere;
};
Reference_box_data reference_box_data(const Mesh& mesh);

/// One entry where supplied box data differ from the reference: a coupling of edge (i, j) or the box
/// volume of point i (then j == i), in `region`. A row missing from the supplied data counts as 0.
struct Box_data_difference {
  enum class Kind { coupling, volume } kind;
  std::uint32_t region;
  std::uint32_t i, j;
  Rational supplied, reference;
  Rational relative_size;  ///< |supplied - reference| / |reference|, or 1 when the reference is 0
};

/// Every differing entry, couplings first (by i, j, region), then volumes (by point, region). Only the
/// kinds asked for are compared (a user may supply only one of the two files).
std::vector<Box_data_difference> box_data_differences(const Box_data& reference, std::span<const Edge_coupling> couplings,
                                                      std::span<const Box_volume> volumes, bool compare_couplings,
                                                      bool compare_volumes);

// --- All together -------------------------------------------------------------------------------------

struct Check_report {
  Conformity_report conformity;
  Delaunay_report delaunay;
  Theorem_4_report theorem_4;
  Voronoi_report voronoi;
  /// Admissible for the box method: conforming, Delaunay, Theorem 4 on every boundary and interface face.
  bool admissible() const { return conformity.ok() && delaunay.ok() && theorem_4.ok() && voronoi.ok(); }
  friend bool operator==(const Check_report&, const Check_report&) = default;
};

/// `threads`: how many threads the checkers use (0: one per core); the report does not depend on it.
Check_report check_mesh(const Mesh& mesh, const Conformity_options& options = {}, unsigned threads = 1);

// --- Sentences for reports ----------------------------------------------------------------------------

std::string to_string(Delaunay_problem problem);
std::string to_string(Theorem_4_problem problem);
std::string to_string(Conformity_problem problem);
std::string describe(const Mesh& mesh, const Delaunay_violation& violation);
std::string describe(const Mesh& mesh, const Theorem_4_violation& violation);
std::string describe(const Mesh& mesh, const Conformity_violation& violation);
std::string describe(const Mesh& mesh, const Voronoi_violation& violation);
std::string describe(std::span<const Rational_point> points, const Hull_violation& violation);

}  // namespace metree::check
