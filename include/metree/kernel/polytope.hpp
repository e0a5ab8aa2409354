#pragma once
// Bounded convex polytopes given by half-spaces, with exact vertex enumeration and volume.
//
// Slow and obvious on purpose: vertices are the points where three bounding planes meet and every
// half-space holds. This is the reference that element tables, clipping of Voronoi cells and the
// proofs in proofs/ are checked against, so it must not share code with what it checks.
#include <vector>

#include "metree/kernel/number.hpp"
#include "metree/kernel/vector.hpp"

namespace metree {

/// The closed half-space { x : normal . x <= offset }.
struct Half_space {
  std::array<Rational, 3> normal;
  Rational offset;
};

class Convex_polytope {
 public:
  Convex_polytope() = default;
  explicit Convex_polytope(std::vector<Half_space> half_spaces) : half_spaces_(std::move(half_spaces)) {}

  /// The axis-aligned box [lo, hi] (lo <= hi per axis).
  static Convex_polytope box(const Rational_point& lo, const Rational_point& hi);

  const std::vector<Half_space>& half_spaces() const { return half_spaces_; }
  /// The intersection with another polytope: the union of both half-space lists.
  Convex_polytope intersection(const Convex_polytope& other) const;

  /// The vertices, sorted lexicographically and without repetition. The polytope must be bounded
  /// (every caller clips with a box); an empty polytope has none.
  std::vector<Rational_point> vertices() const;

  /// The exact volume (zero for an empty or flat polytope).
  Rational volume() const;

  /// -1 strictly inside, 0 on the boundary, +1 outside.
  int side_of(const Rational_point& p) const;

 private:
  std::vector<Half_space> half_spaces_;
};

/// The affine dimension of a point set: -1 for none, 0 to 3 otherwise.
int affine_dimension(const std::vector<Rational_point>& points);

}  // namespace metree
