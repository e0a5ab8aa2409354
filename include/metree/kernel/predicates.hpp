#pragma once
// Exact geometric predicates on one set of points, at the speed of doubles where the answer is clear.
//
// Each predicate first evaluates its determinant in interval arithmetic on enclosures of the exact
// coordinates (CGAL's Interval_nt). When the sign of the interval is certain it is the exact sign. When
// it is not (the point is on or very near the sphere or plane, which in meshes of bricks is the normal
// case), it evaluates the same determinant exactly on the points' own representation: scaled to their
// common denominator, the coordinates are integers X with |X| < 2^b, and for b <= 40 every predicate
// below fits a 256-bit integer, for b <= 82 a 512-bit one (the bounds are derived in
// docs/kernel.md). A point set whose coordinates need more bits takes CGAL's rational predicates
// (the reference, Simple_cartesian<mpq_class>), never a wrong answer.
//
// Every predicate answers exactly what the named CGAL predicate answers on the rational points;
// tests/kernel/predicates_test.cpp compares them on random and adversarial inputs.
#include <CGAL/enum.h>
#include <gmpxx.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "metree/kernel/number.hpp"

namespace metree::predicates {

/// Lattice coordinates: |X| < 2^82 on the lattice paths (gcc and clang both have the 128-bit type).
__extension__ typedef __int128 Lattice_int;

/// How a point set decides what its interval filter cannot.
enum class Exact_path { lattice_256, lattice_512, rational };

/// A closed axis-aligned box of doubles; used as an enclosure: the exact value lies inside.
struct Box {
  std::array<double, 3> lo;
  std::array<double, 3> hi;
};

class Point_set {
 public:
  /// The largest b (every scaled coordinate |X| < 2^b) for which each exact path is safe.
  static constexpr int lattice_256_bits = 40;
  static constexpr int lattice_512_bits = 82;

  /// Keeps a view of `points`: they must outlive the set and not change.
  /// The enclosures of the points are computed on `threads` threads (0: one per core).
  explicit Point_set(std::span<const Rational_point> points, unsigned threads = 1);

  std::size_t size() const { return enclosures_.size(); }
  Exact_path exact_path() const { return path_; }
  /// b for the points' lattice (0 for an empty set); larger than lattice_512_bits on the rational path,
  /// or -1 when the common denominator itself was too large to try.
  int lattice_bits() const { return bits_; }
  std::span<const Rational_point> points() const { return points_; }
  /// A box of doubles holding point i exactly.
  const Box& enclosure(std::uint32_t i) const { return enclosures_[i]; }

  /// CGAL::compare of coordinate `axis` of points a and b.
  CGAL::Comparison_result compare(std::uint32_t a, std::uint32_t b, std::size_t axis) const;
  /// Whether a and b have the same coordinates.
  bool equal(std::uint32_t a, std::uint32_t b) const;
  /// CGAL::collinear(a, b, c).
  bool collinear(std::uint32_t a, std::uint32_t b, std::uint32_t c) const;
  /// The sign of ((b - a) x (c - a))[axis]: the orientation of a, b, c seen along `axis`, in the plane of
  /// the axes (axis + 1) % 3 and (axis + 2) % 3.
  CGAL::Orientation projected_orientation(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::size_t axis) const;
  /// CGAL::orientation(a, b, c, d): positive when d lies on the positive side of the plane through a, b,
  /// c (a, b, c counter-clockwise seen from there).
  CGAL::Orientation orientation(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const;
  /// CGAL::side_of_oriented_sphere(a, b, c, d, e): for positively oriented a, b, c, d, the positive side is
  /// the inside. \pre a, b, c, d not coplanar.
  CGAL::Oriented_side side_of_oriented_sphere(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d,
                                              std::uint32_t e) const;
  /// CGAL::side_of_bounded_sphere(a, b, c, e): e against the sphere through a, b, c centred in their plane
  /// (their diametral sphere). \pre a, b, c not collinear.
  CGAL::Bounded_side side_of_diametral_sphere(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t e) const;
  /// CGAL::orientation(p, q, r, CGAL::circumcenter(t[0], t[1], t[2], t[3])): the side of the plane through
  /// p, q, r on which the tetrahedron t's circumcentre lies. \pre t not coplanar.
  CGAL::Orientation orientation_of_circumcentre(std::uint32_t p, std::uint32_t q, std::uint32_t r,
                                                const std::array<std::uint32_t, 4>& t) const;

  /// CGAL::circumcenter(t[0], t[1], t[2], t[3]), exactly (GMP integers on the lattice, one division per
  /// coordinate). \pre t not coplanar.
  Rational_point circumcentre(const std::array<std::uint32_t, 4>& t) const;

  /// A box holding the sphere through tetrahedron t (centre and radius enclosed), or nothing when the
  /// filter cannot bound it (t nearly flat). \pre t not coplanar.
  std::optional<Box> circumsphere_box(const std::array<std::uint32_t, 4>& t) const;
  /// A box holding tetrahedron t's circumcentre, or nothing when the filter cannot bound it.
  std::optional<Box> circumcentre_box(const std::array<std::uint32_t, 4>& t) const;
  /// A box holding the diametral sphere of triangle a, b, c, or nothing (nearly collinear).
  std::optional<Box> diametral_sphere_box(std::uint32_t a, std::uint32_t b, std::uint32_t c) const;

  /// Six times the signed volume of tetrahedra, summed exactly: integers on the lattice paths.
  class Volume_sum {
   public:
    explicit Volume_sum(const Point_set& set);
    ~Volume_sum();
    Volume_sum(Volume_sum&&) noexcept;
    Volume_sum& operator=(Volume_sum&&) noexcept;
    /// Adds six times the signed volume of (o, a, b, c), that is det(a - o, b - o, c - o).
    void add(std::uint32_t o, std::uint32_t a, std::uint32_t b, std::uint32_t c);
    void add(const Volume_sum& other);
    /// The exact sum so far (of six times the volumes).
    Rational value() const;

   private:
    struct State;
    const Point_set* set_;
    std::unique_ptr<State> state_;
  };

 private:
  friend class Volume_sum;
  std::span<const Rational_point> points_;
  std::vector<Box> enclosures_;
  std::vector<std::array<Lattice_int, 3>> lattice_;  ///< X = x * denominator_, on the lattice paths
  mpz_class denominator_ = 1;
  Exact_path path_ = Exact_path::rational;
  int bits_ = 0;
};

/// The circumcentre of one tetrahedron of a point set, for many side tests: its enclosure is computed
/// once, and each test falls back on Point_set::orientation_of_circumcentre where it is not enough.
class Circumcentre {
 public:
  /// \pre t not coplanar; `set` outlives this.
  Circumcentre(const Point_set& set, const std::array<std::uint32_t, 4>& t);
  /// Point_set::orientation_of_circumcentre(p, q, r, t).
  CGAL::Orientation orientation(std::uint32_t p, std::uint32_t q, std::uint32_t r) const;
  /// Point_set::circumcentre_box(t).
  const std::optional<Box>& box() const { return box_; }

 private:
  const Point_set* set_;
  std::array<std::uint32_t, 4> t_;
  std::optional<Box> box_;
};

}  // namespace metree::predicates
