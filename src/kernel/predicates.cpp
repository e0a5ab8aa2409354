// Filtered exact predicates. Each predicate is one formula, written once as a template over the number
// type and evaluated first on intervals, then, when a sign is uncertain, on the point set's exact path:
// 256- or 512-bit integers on the lattice of the common denominator, or GMP rationals.
#include "metree/kernel/predicates.hpp"
#include "metree/kernel/integer_vectors.hpp"
#include "metree/kernel/parallel.hpp"

#include <CGAL/Interval_nt.h>
#include <CGAL/mpq_class.h>

#include <boost/multiprecision/cpp_int.hpp>

#include <cmath>
#include <tuple>
#include <type_traits>

namespace metree::predicates {

namespace {

using Interval = CGAL::Interval_nt<false>;  // requires upward rounding: every use sits under a guard
using Int256 = boost::multiprecision::int256_t;
using Int512 = boost::multiprecision::int512_t;
__extension__ typedef unsigned __int128 Unsigned_lattice_int;
using integer_vectors::cross;
using integer_vectors::det3;
using integer_vectors::dot;
using integer_vectors::minus;
using integer_vectors::Vec;


template <class NT>
Vec<NT> scaled(const NT& s, const Vec<NT>& v) {
  return {NT(s * v[0]), NT(s * v[1]), NT(s * v[2])};
}

template <class NT>
Vec<NT> plus(const Vec<NT>& a, const Vec<NT>& b) {
  return {NT(a[0] + b[0]), NT(a[1] + b[1]), NT(a[2] + b[2])};
}

// --- The formulas. Each returns the numbers whose signs decide; docs/kernel.md bounds their bits. -----

/// det(q - p, r - p, s - p): CGAL's orientationC3.
struct Orientation_formula {
  static constexpr int int128_bits = 40;  // below 2^(3b+6)
  template <class NT>
  std::array<NT, 1> operator()(const std::array<Vec<NT>, 4>& x) const {
    return {det3(minus(x[1], x[0]), minus(x[2], x[0]), minus(x[3], x[0]))};
  }
};

/// (b - a) x (c - a): all zero iff collinear.
struct Collinear_formula {
  static constexpr int int128_bits = 61;  // below 2^(2b+3)
  template <class NT>
  std::array<NT, 3> operator()(const std::array<Vec<NT>, 3>& x) const {
    return cross(minus(x[1], x[0]), minus(x[2], x[0]));
  }
};

/// One component of (b - a) x (c - a).
struct Projected_orientation_formula {
  std::size_t axis;
  static constexpr int int128_bits = 61;  // below 2^(2b+3)
  template <class NT>
  std::array<NT, 1> operator()(const std::array<Vec<NT>, 3>& x) const {
    const std::size_t u = (axis + 1) % 3, v = (axis + 2) % 3;
    return {NT((x[1][u] - x[0][u]) * (x[2][v] - x[0][v]) - (x[1][v] - x[0][v]) * (x[2][u] - x[0][u]))};
  }
};

/// The lifted 4 x 4 determinant of CGAL's side_of_oriented_sphereC3: rows p - t, r - t, q - t, s - t
/// (note the order) with the squared norms as the last column.
struct In_sphere_formula {
  static constexpr int int128_bits = 22;  // below 2^(5b+12)
  template <class NT>
  std::array<NT, 1> operator()(const std::array<Vec<NT>, 5>& x) const {
    const std::array<Vec<NT>, 4> rows{minus(x[0], x[4]), minus(x[2], x[4]), minus(x[1], x[4]), minus(x[3], x[4])};
    std::array<NT, 4> lifted;
    for (std::size_t i = 0; i < 4; ++i) lifted[i] = dot(rows[i], rows[i]);
    // Expansion along the lifted column: the minor of row i keeps the other rows in order.
    const NT m0 = det3(rows[1], rows[2], rows[3]);
    const NT m1 = det3(rows[0], rows[2], rows[3]);
    const NT m2 = det3(rows[0], rows[1], rows[3]);
    const NT m3 = det3(rows[0], rows[1], rows[2]);
    return {NT(lifted[1] * m1 - lifted[0] * m0 + lifted[3] * m3 - lifted[2] * m2)};
  }
};

/// With u = b - a, v = c - a, w = e - a, n = u x v and T = |u|^2 (v x n) + |v|^2 (n x u) (so that the
/// circumcentre of a, b, c is a + T / (2 |n|^2)): e is inside the diametral sphere iff
/// |w|^2 |n|^2 - w . T < 0.
struct Diametral_formula {
  static constexpr int int128_bits = 18;  // below 2^(6b+14)
  template <class NT>
  static Vec<NT> twice_centre_numerator(const Vec<NT>& u, const Vec<NT>& v, const Vec<NT>& n) {
    return plus(scaled(dot(u, u), cross(v, n)), scaled(dot(v, v), cross(n, u)));
  }
  template <class NT>
  std::array<NT, 1> operator()(const std::array<Vec<NT>, 4>& x) const {
    const Vec<NT> u = minus(x[1], x[0]), v = minus(x[2], x[0]), w = minus(x[3], x[0]);
    const Vec<NT> n = cross(u, v);
    return {NT(dot(w, w) * dot(n, n) - dot(w, twice_centre_numerator(u, v, n)))};
  }
};

/// The circumcentre of a, b, c, d is a + N / (2 D) with u, v, w their edges from a, D = det(u, v, w) and
/// N = |u|^2 (v x w) + |v|^2 (w x u) + |w|^2 (u x v). Then orientation(p, q, r, centre) has the sign of
/// det(q - p, r - p, 2 D (a - p) + N) times that of D.
struct Circumcentre_orientation_formula {
  static constexpr int int128_bits = 18;  // below 2^(6b+15)
  template <class NT>
  static Vec<NT> centre_numerator(const Vec<NT>& u, const Vec<NT>& v, const Vec<NT>& w) {
    return plus(plus(scaled(dot(u, u), cross(v, w)), scaled(dot(v, v), cross(w, u))), scaled(dot(w, w), cross(u, v)));
  }
  template <class NT>
  std::array<NT, 2> operator()(const std::array<Vec<NT>, 7>& x) const {
    const Vec<NT>&p = x[0], &q = x[1], &r = x[2], &a = x[3];
    const Vec<NT> u = minus(x[4], a), v = minus(x[5], a), w = minus(x[6], a);
    const NT d = det3(u, v, w);
    const Vec<NT> m = plus(scaled(NT(2 * d), minus(a, p)), centre_numerator(u, v, w));
    return {det3(minus(q, p), minus(r, p), m), d};
  }
};

// --- Signs of each number type -------------------------------------------------------------------------

std::optional<int> certain_sign(const Interval& x) {
  if (x.inf() > 0) return 1;
  if (x.sup() < 0) return -1;
  if (x.inf() == 0 && x.sup() == 0) return 0;
  return std::nullopt;
}

template <class Int>
int sign_of(const Int& x) {
  return x.sign();
}
int sign_of(Lattice_int x) { return (x > 0) - (x < 0); }
int sign_of(const Rational& x) { return sgn(x); }

/// Interval arithmetic wants upward rounding; this restores the caller's mode on every exit.
using Upward_rounding = CGAL::Protect_FPU_rounding<true>;

Interval to_interval_nt(const Box& box, std::size_t axis) { return Interval(box.lo[axis], box.hi[axis]); }

Vec<Interval> interval_point(const Box& box) {
  return {to_interval_nt(box, 0), to_interval_nt(box, 1), to_interval_nt(box, 2)};
}

Box box_around(const Vec<Interval>& centre, const Interval& radius) {
  Box box;
  for (std::size_t i = 0; i < 3; ++i) {
    box.lo[i] = (centre[i] - radius).inf();
    box.hi[i] = (centre[i] + radius).sup();
  }
  return box;
}

bool finite(const Box& box) {
  for (std::size_t i = 0; i < 3; ++i)
    if (!std::isfinite(box.lo[i]) || !std::isfinite(box.hi[i])) return false;
  return true;
}

std::optional<Box> finite_box(const Box& box) { return finite(box) ? std::optional<Box>(box) : std::nullopt; }

Lattice_int to_int128(const mpz_class& z) {
  const auto low = static_cast<Unsigned_lattice_int>(mpz_getlimbn(z.get_mpz_t(), 0));
  const auto high = static_cast<Unsigned_lattice_int>(mpz_size(z.get_mpz_t()) > 1 ? mpz_getlimbn(z.get_mpz_t(), 1) : 0);
  const auto magnitude = static_cast<Lattice_int>((high << 64) | low);
  return sgn(z) < 0 ? -magnitude : magnitude;
}

mpz_class to_mpz(Lattice_int x) {
  const bool negative = x < 0;
  auto magnitude = static_cast<Unsigned_lattice_int>(negative ? -x : x);
  const std::array<std::uint64_t, 2> limbs{static_cast<std::uint64_t>(magnitude), static_cast<std::uint64_t>(magnitude >> 64)};
  mpz_class z;
  mpz_import(z.get_mpz_t(), 2, -1, sizeof(std::uint64_t), 0, 0, limbs.data());
  return negative ? mpz_class(-z) : z;
}


}  // namespace

Point_set::Point_set(std::span<const Rational_point> points, unsigned threads) : points_(points) {
  enclosures_.resize(points.size());
  parallel::parallel_for(points.size(), threads, [&](std::size_t k) {
    for (std::size_t i = 0; i < 3; ++i) std::tie(enclosures_[k].lo[i], enclosures_[k].hi[i]) = CGAL::to_interval(points[k][i]);
  });
  const auto denominator = integer_vectors::common_denominator(points, 2 * lattice_512_bits);
  if (!denominator) {
    bits_ = -1;
    return;
  }
  denominator_ = *denominator;
  std::vector<std::array<Lattice_int, 3>> lattice;
  lattice.reserve(points.size());
  mpz_class scaled, factor = denominator_, factor_of = 1;
  for (const Rational_point& p : points) {
    std::array<Lattice_int, 3> x{};
    for (std::size_t i = 0; i < 3; ++i) {
      if (p[i].get_den() != factor_of) {
        factor_of = p[i].get_den();
        mpz_divexact(factor.get_mpz_t(), denominator_.get_mpz_t(), factor_of.get_mpz_t());
      }
      scaled = p[i].get_num() * factor;
      bits_ = std::max(bits_, static_cast<int>(mpz_sizeinbase(scaled.get_mpz_t(), 2)));
      if (bits_ > lattice_512_bits) return;  // the rational path
      x[i] = to_int128(scaled);
    }
    lattice.push_back(x);
  }
  lattice_ = std::move(lattice);
  path_ = bits_ <= lattice_256_bits ? Exact_path::lattice_256 : Exact_path::lattice_512;
}

namespace {

/// The exact signs of a formula's numbers at the points `indices` of `set`. Where every intermediate of
/// the formula fits 128 bits on the set's lattice (`Formula::int128_bits`, docs/kernel.md), the lattice
/// integers decide at once: that is cheaper than the interval filter, which fails on every coplanar or
/// cospherical tuple, the normal case in meshes of bricks. Otherwise the interval filter comes first, then
/// the set's exact path. Lattice coordinates are passed in as the integer type's values.
template <class Formula, std::size_t N>
auto exact_signs(const Formula& formula, const std::array<std::uint32_t, N>& indices, std::span<const Box> enclosures,
                 std::span<const std::array<Lattice_int, 3>> lattice, std::span<const Rational_point> points, Exact_path path,
                 int bits) {
  using Intervals = std::array<Vec<Interval>, N>;
  constexpr std::size_t count = std::tuple_size_v<decltype(formula(std::declval<Intervals>()))>;
  std::array<int, count> signs{};
  const auto evaluate = [&](auto number) {
    using NT = decltype(number);
    std::array<Vec<NT>, N> x;
    for (std::size_t k = 0; k < N; ++k)
      for (std::size_t i = 0; i < 3; ++i) {
        if constexpr (std::is_same_v<NT, Rational>) x[k][i] = points[indices[k]][i];
        else x[k][i] = NT(lattice[indices[k]][i]);
      }
    const auto values = formula(x);
    for (std::size_t k = 0; k < count; ++k) signs[k] = sign_of(values[k]);
  };
  if (path != Exact_path::rational && bits <= Formula::int128_bits) {
    evaluate(Lattice_int());
    return signs;
  }
  {
    const Upward_rounding guard;
    Intervals x;
    for (std::size_t k = 0; k < N; ++k) x[k] = interval_point(enclosures[indices[k]]);
    const auto values = formula(x);
    bool certain = true;
    for (std::size_t k = 0; k < count && certain; ++k) {
      const auto s = certain_sign(values[k]);
      if (s) signs[k] = *s;
      certain = s.has_value();
    }
    if (certain) return signs;
  }
  switch (path) {
    case Exact_path::lattice_256: evaluate(Int256()); break;
    case Exact_path::lattice_512: evaluate(Int512()); break;
    case Exact_path::rational: evaluate(Rational()); break;
  }
  return signs;
}

}  // namespace

CGAL::Comparison_result Point_set::compare(std::uint32_t a, std::uint32_t b, std::size_t axis) const {
  if (enclosures_[a].hi[axis] < enclosures_[b].lo[axis]) return CGAL::SMALLER;
  if (enclosures_[a].lo[axis] > enclosures_[b].hi[axis]) return CGAL::LARGER;
  if (path_ != Exact_path::rational) {
    const Lattice_int x = lattice_[a][axis], y = lattice_[b][axis];
    return x < y ? CGAL::SMALLER : (y < x ? CGAL::LARGER : CGAL::EQUAL);
  }
  const int c = cmp(points_[a][axis], points_[b][axis]);
  return c < 0 ? CGAL::SMALLER : (c > 0 ? CGAL::LARGER : CGAL::EQUAL);
}

bool Point_set::equal(std::uint32_t a, std::uint32_t b) const {
  for (std::size_t axis = 0; axis < 3; ++axis)
    if (compare(a, b, axis) != CGAL::EQUAL) return false;
  return true;
}

bool Point_set::collinear(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
  if (a == b || b == c || a == c) return true;
  const auto s = exact_signs(Collinear_formula{}, std::array<std::uint32_t, 3>{a, b, c}, enclosures_, lattice_, points_, path_, bits_);
  return s[0] == 0 && s[1] == 0 && s[2] == 0;
}

CGAL::Orientation Point_set::projected_orientation(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::size_t axis) const {
  if (a == b || b == c || a == c) return CGAL::COLLINEAR;
  return CGAL::Orientation(
      exact_signs(Projected_orientation_formula{axis}, std::array<std::uint32_t, 3>{a, b, c}, enclosures_, lattice_, points_, path_, bits_)[0]);
}

CGAL::Orientation Point_set::orientation(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
  // A repeated point makes the determinant zero; the filter cannot see that on inexact enclosures.
  if (a == b || a == c || a == d || b == c || b == d || c == d) return CGAL::COPLANAR;
  return CGAL::Orientation(
      exact_signs(Orientation_formula{}, std::array<std::uint32_t, 4>{a, b, c, d}, enclosures_, lattice_, points_, path_, bits_)[0]);
}

CGAL::Oriented_side Point_set::side_of_oriented_sphere(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d,
                                                       std::uint32_t e) const {
  if (e == a || e == b || e == c || e == d) return CGAL::ON_ORIENTED_BOUNDARY;
  return CGAL::Oriented_side(
      exact_signs(In_sphere_formula{}, std::array<std::uint32_t, 5>{a, b, c, d, e}, enclosures_, lattice_, points_, path_, bits_)[0]);
}

CGAL::Bounded_side Point_set::side_of_diametral_sphere(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t e) const {
  if (e == a || e == b || e == c) return CGAL::ON_BOUNDARY;
  return CGAL::Bounded_side(
      -exact_signs(Diametral_formula{}, std::array<std::uint32_t, 4>{a, b, c, e}, enclosures_, lattice_, points_, path_, bits_)[0]);
}

CGAL::Orientation Point_set::orientation_of_circumcentre(std::uint32_t p, std::uint32_t q, std::uint32_t r,
                                                         const std::array<std::uint32_t, 4>& t) const {
  const auto s = exact_signs(Circumcentre_orientation_formula{}, std::array<std::uint32_t, 7>{p, q, r, t[0], t[1], t[2], t[3]},
                             enclosures_, lattice_, points_, path_, bits_);
  return CGAL::Orientation(s[0] * s[1]);
}

Rational_point Point_set::circumcentre(const std::array<std::uint32_t, 4>& t) const {
  const auto centre = [&](auto number, auto coordinate) {
    using NT = decltype(number);
    std::array<Vec<NT>, 4> x;
    for (std::size_t k = 0; k < 4; ++k)
      for (std::size_t i = 0; i < 3; ++i) x[k][i] = coordinate(t[k], i);
    const Vec<NT> u = minus(x[1], x[0]), v = minus(x[2], x[0]), w = minus(x[3], x[0]);
    const NT twice_d = 2 * det3(u, v, w);
    const Vec<NT> n = Circumcentre_orientation_formula::centre_numerator(u, v, w);
    return std::pair(plus(scaled(twice_d, x[0]), n), twice_d);  // the centre is the first over the second
  };
  Rational_point result;
  if (path_ == Exact_path::rational) {
    const auto [numerator, twice_d] = centre(Rational(), [&](std::uint32_t p, std::size_t i) { return points_[p][i]; });
    for (std::size_t i = 0; i < 3; ++i) result[i] = numerator[i] / twice_d;
    return result;
  }
  const auto [numerator, twice_d] = centre(mpz_class(), [&](std::uint32_t p, std::size_t i) { return to_mpz(lattice_[p][i]); });
  for (std::size_t i = 0; i < 3; ++i) {
    result[i] = Rational(numerator[i], twice_d * denominator_);
    result[i].canonicalize();
  }
  return result;
}

namespace {

/// Interval enclosures of a tetrahedron's first vertex and of its circumcentre minus that vertex, or
/// nothing when the determinant's sign is uncertain. \pre upward rounding.
std::optional<std::pair<Vec<Interval>, Vec<Interval>>> circumcentre_offset(std::span<const Box> enclosures,
                                                                             const std::array<std::uint32_t, 4>& t) {
  const Vec<Interval> a = interval_point(enclosures[t[0]]);
  const Vec<Interval> u = minus(interval_point(enclosures[t[1]]), a), v = minus(interval_point(enclosures[t[2]]), a),
                      w = minus(interval_point(enclosures[t[3]]), a);
  const Interval twice_d = 2 * det3(u, v, w);
  if (!certain_sign(twice_d).value_or(0)) return std::nullopt;
  const Vec<Interval> n = Circumcentre_orientation_formula::centre_numerator(u, v, w);
  return std::pair(a, Vec<Interval>{n[0] / twice_d, n[1] / twice_d, n[2] / twice_d});
}

}  // namespace

std::optional<Box> Point_set::circumcentre_box(const std::array<std::uint32_t, 4>& t) const {
  const Upward_rounding guard;
  const auto found = circumcentre_offset(enclosures_, t);
  if (!found) return std::nullopt;
  return finite_box(box_around(plus(found->first, found->second), Interval(0)));
}

std::optional<Box> Point_set::circumsphere_box(const std::array<std::uint32_t, 4>& t) const {
  const Upward_rounding guard;
  const auto found = circumcentre_offset(enclosures_, t);
  if (!found) return std::nullopt;
  return finite_box(box_around(plus(found->first, found->second), CGAL::sqrt(dot(found->second, found->second))));
}

std::optional<Box> Point_set::diametral_sphere_box(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
  const Upward_rounding guard;
  const Vec<Interval> p = interval_point(enclosures_[a]);
  const Vec<Interval> u = minus(interval_point(enclosures_[b]), p), v = minus(interval_point(enclosures_[c]), p);
  const Vec<Interval> n = cross(u, v);
  const Interval twice_n2 = 2 * dot(n, n);
  if (!certain_sign(twice_n2).value_or(0)) return std::nullopt;
  const Vec<Interval> t = Diametral_formula::twice_centre_numerator(u, v, n);
  const Vec<Interval> offset{t[0] / twice_n2, t[1] / twice_n2, t[2] / twice_n2};
  return finite_box(box_around(plus(p, offset), CGAL::sqrt(dot(offset, offset))));
}

Circumcentre::Circumcentre(const Point_set& set, const std::array<std::uint32_t, 4>& t)
    : set_(&set), t_(t), box_(set.circumcentre_box(t)) {}

CGAL::Orientation Circumcentre::orientation(std::uint32_t p, std::uint32_t q, std::uint32_t r) const {
  if (box_) {
    const Upward_rounding guard;
    const Vec<Interval> a = interval_point(set_->enclosure(p));
    const Interval d = det3(minus(interval_point(set_->enclosure(q)), a), minus(interval_point(set_->enclosure(r)), a),
                            minus(interval_point(*box_), a));
    if (const auto s = certain_sign(d)) return CGAL::Orientation(*s);
  }
  return set_->orientation_of_circumcentre(p, q, r, t_);
}

// --- Exact volume sums ----------------------------------------------------------------------------------

struct Point_set::Volume_sum::State {
  Int512 lattice_sum = 0;  // |each term| < 2^(3b + 6) <= 2^252: no overflow for 2^64 terms
  Rational rational_sum = 0;
};

Point_set::Volume_sum::Volume_sum(const Point_set& set) : set_(&set), state_(std::make_unique<State>()) {}
Point_set::Volume_sum::~Volume_sum() = default;
Point_set::Volume_sum::Volume_sum(Volume_sum&&) noexcept = default;
Point_set::Volume_sum& Point_set::Volume_sum::operator=(Volume_sum&&) noexcept = default;

void Point_set::Volume_sum::add(std::uint32_t o, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  if (o == a || o == b || o == c || a == b || a == c || b == c) return;  // a repeated point: exactly zero
  const std::array<std::uint32_t, 4> t{o, a, b, c};
  if (set_->path_ == Exact_path::rational) {
    std::array<Vec<Rational>, 4> x;
    for (std::size_t k = 0; k < 4; ++k) x[k] = set_->points_[t[k]];
    state_->rational_sum += Orientation_formula{}(x)[0];
    return;
  }
  std::array<Vec<Int512>, 4> x;
  for (std::size_t k = 0; k < 4; ++k)
    for (std::size_t i = 0; i < 3; ++i) x[k][i] = Int512(set_->lattice_[t[k]][i]);
  state_->lattice_sum += Orientation_formula{}(x)[0];
}

void Point_set::Volume_sum::add(const Volume_sum& other) {
  state_->lattice_sum += other.state_->lattice_sum;
  state_->rational_sum += other.state_->rational_sum;
}

Rational Point_set::Volume_sum::value() const {
  if (set_->path_ == Exact_path::rational) return state_->rational_sum;
  const mpz_class sum(state_->lattice_sum.str());
  mpz_class cube = set_->denominator_ * set_->denominator_ * set_->denominator_;
  Rational result{sum, cube};
  result.canonicalize();
  return result;
}

}  // namespace metree::predicates

namespace metree::integer_vectors {

std::optional<mpz_class> common_denominator(std::span<const Rational_point> points, std::size_t max_bits) {
  mpz_class common = 1;
  for (const Rational_point& p : points)
    for (const Rational& x : p) {
      if (mpz_divisible_p(common.get_mpz_t(), x.get_den_mpz_t())) continue;
      mpz_lcm(common.get_mpz_t(), common.get_mpz_t(), x.get_den_mpz_t());
      if (mpz_sizeinbase(common.get_mpz_t(), 2) > max_bits) return std::nullopt;
    }
  return common;
}

}  // namespace metree::integer_vectors
