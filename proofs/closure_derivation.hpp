#pragma once
// The first-principles half of proofs/closure: the 48 cube symmetries, the three macro-element types as
// half-space sets in the unit cube, their orbits, and the pieces of a split at the cube's midplanes.
//
// Nothing here uses metree's element code (types, orientations, symmetry, split table): only the exact
// half-space polytope of the kernel (vertices, volume), which is the independent reference. The other
// half, closure.cpp, states the claims and compares the library's split table against this derivation.
#include <array>
#include <string>
#include <vector>

#include "metree/kernel/polytope.hpp"

namespace closure {


using metree::Convex_polytope;
using metree::Half_space;
using metree::Rational;
using metree::Rational_point;

/// A vertex set: sorted lexicographically and without repetition (as Convex_polytope::vertices gives it).
using Vertex_set = std::vector<Rational_point>;

enum class Kind : int { brick = 0, prism = 1, pyramid = 2 };
inline constexpr std::array<Kind, 3> all_kinds{Kind::brick, Kind::prism, Kind::pyramid};
const char* name(Kind kind);
inline std::size_t slot(Kind kind) { return static_cast<std::size_t>(kind); }

/// A symmetry of the unit cube: t -> x with x_i = t_{p(i)}, or 1 - t_{p(i)} where flip_i.
struct Symmetry {
  std::array<int, 3> p{0, 1, 2};
  std::array<bool, 3> flip{false, false, false};

  Rational_point apply(const Rational_point& t) const;
  /// The image of a point set, sorted and without repetition.
  Vertex_set apply(const Vertex_set& points) const;
  /// The image {x : n.s^-1(x) <= c} of the half-space {t : n.t <= c}.
  Half_space apply(const Half_space& h) const;
  /// Local axes (of t) to global axes (of x): { i : p(i) in local }.
  unsigned push_axes(unsigned local) const;
  /// Global axes to local axes: { p(i) : i in global }.
  unsigned pull_axes(unsigned global) const;
  /// E.g. "(x,y,z) <- (u,1-w,v)".
  std::string to_string() const;
};

/// All 48 signed permutations: permutations in lexicographic order, then flip bits 0..7; 0 is the identity.
std::vector<Symmetry> cube_symmetries();

/// One orientation of a type: a distinct image of the type's defining half-space set.
struct Shape {
  Kind kind = Kind::brick;
  int index = 0;     ///< position in the orbit of its kind, in order of first appearance
  int symmetry = 0;  ///< the first symmetry that maps the canonical shape (index 0) onto this one
  std::vector<Half_space> cuts;  ///< the half-spaces besides the cube's six (images of the canonical cuts)
  Convex_polytope polytope;      ///< the images of the cube's six half-spaces and of the canonical cuts
  Vertex_set vertices;
  Rational volume;
};

struct Catalogue {
  std::vector<Symmetry> symmetries;
  /// orbits[kind][k]: orientation k of the kind; orbits[kind][0] is the defining half-space set itself.
  std::array<std::vector<Shape>, 3> orbits;
  /// images[kind][s]: the vertex set of the transformed half-space set of the kind under symmetry s.
  std::array<std::vector<Vertex_set>, 3> images;

  const std::vector<Shape>& orbit(Kind k) const { return orbits[slot(k)]; }
  const Shape& canonical(Kind k) const { return orbit(k).front(); }
  /// All shapes: 1 brick, then the prisms, then the pyramids.
  std::vector<const Shape*> all() const;
};

/// Brick = cube; prism = cube with v <= u; pyramid = cube with w <= u and w <= v; and their orbits.
Catalogue build_catalogue();

struct Box {
  Rational_point lo, hi;
  friend bool operator==(const Box&, const Box&) = default;
};
Box unit_box();
Box bounding_box(const Vertex_set& points);
/// The per-axis affine image t -> lo + t (hi - lo) of unit-cube points in `box`, sorted.
Vertex_set map_into(const Vertex_set& unit_points, const Box& box);

/// One piece of a split: the parent shape intersected with one sub-box.
struct Piece {
  unsigned octant = 0;  ///< bit i: upper half along global axis i (bits of split axes only)
  Box sub_box;
  Convex_polytope polytope;
  Vertex_set vertices;
  Rational volume;
  Box bounds;                    ///< the bounding box of the vertices
  const Shape* shape = nullptr;  ///< the shape it is in its own bounding box; nullptr: no macro-element
};

struct Split {
  const Shape* parent = nullptr;
  unsigned axes = 0;
  std::vector<Piece> pieces;            ///< the pieces of positive volume, by octant
  std::vector<unsigned> empty_octants;  ///< sub-boxes whose intersection has zero volume
  bool closed = false;                  ///< every piece is a macro-element
};

/// The shape whose image in the bounding box of `vertices` has exactly these vertices, if any.
const Shape* classify(const Catalogue& catalogue, const Vertex_set& vertices);
/// Cuts the unit cube at the midplanes of `axes` (global bits, non-empty) and intersects `parent`.
Split derive_split(const Catalogue& catalogue, const Shape& parent, unsigned axes);

/// The candidate points of a refinement of `shape`: its vertices, the midpoints of its edges, the
/// centres of its quadrilateral faces and the centre of the cube. Edges and faces are derived from the
/// half-spaces: a face is the vertex set on a bounding plane spanning a plane, an edge a vertex pair
/// lying on two distinct faces.
struct Skeleton {
  std::vector<Vertex_set> faces;
  std::vector<std::array<Rational_point, 2>> edges;
  Vertex_set refinement_points;
};
Skeleton skeleton(const Shape& shape);

std::string to_string(const Rational& r);
std::string to_string(const Rational_point& p);
std::string to_string(const Vertex_set& points);
std::string to_string(const Box& box);
/// "{x,z}" (names "xyz") or "{u,w}" (names "uvw").
std::string axes_string(unsigned axes, const char* names = "xyz");
/// "v <= u", "u + v <= 1", "u + v >= 1": a half-space as an inequality.
std::string inequality(const Half_space& h, const char* names = "xyz");
/// "[y <= x]", "[z <= x, z <= y]", "[cube]": a shape by its half-spaces besides the cube's.
std::string formula(const Shape& shape, const char* names = "xyz");
/// "prism #3 [x + y <= 1] with vertices {...}".
std::string describe(const Shape& shape);
/// "(+,-,.)": upper / lower half along a split axis, '.' along an axis not split.
std::string octant_string(unsigned octant, unsigned axes);

}  // namespace closure
