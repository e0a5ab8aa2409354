// The filtered predicates of kernel/predicates.hpp against the reference: CGAL's predicates on
// Simple_cartesian<mpq_class>, on point sets chosen to defeat the filter (cospherical and coplanar lattice
// points, points one ulp off a sphere, coordinates at the bit bounds of each exact path, huge and tiny
// exponents) and on random rationals (KER-PRED-1 to KER-PRED-4).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <CGAL/Sphere_3.h>

#include <cmath>

#include "metree/kernel.hpp"
#include "metree/kernel/predicates.hpp"

namespace metree {
namespace {

using predicates::Exact_path;
using predicates::Point_set;

Rational power_of_two(int exponent) {
  Rational r = 1;
  if (exponent >= 0) mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(exponent));
  else mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(-exponent));
  return r;
}

/// The families of point sets; each is small, so that random index tuples often repeat configurations.
enum class Family { small_lattice, decimals, ulp_off_sphere, bit_bound, bound_extremes, extreme_exponents, random_rationals };

Rational coordinate(Family family, int bits) {
  switch (family) {
    case Family::small_lattice: return Rational(*rc::gen::inRange(-2, 3));
    case Family::decimals: return make_rational(*rc::gen::inRange(-3, 4), 10);
    case Family::ulp_off_sphere: {
      // The corners of a cube of side 1/10, some moved to the neighbouring double: cospherical up to 1 ulp.
      const Rational x = make_rational(*rc::gen::inRange(0, 2), 10);
      if (*rc::gen::inRange(0, 4) != 0) return x;
      const double d = x.get_d();
      return Rational(std::nextafter(d, *rc::gen::element(-1.0, 1.0)));
    }
    case Family::bit_bound: {
      // The small lattice scaled and moved so that the largest coordinate has exactly `bits` bits: the
      // same coplanar and cospherical configurations, with integers of every bit pattern near the bound.
      // Above 64 bits the step has random low bits too, so that no truncation of the integers keeps the
      // configurations.
      const Rational step = power_of_two(bits - 3) + (bits > 70 ? Rational(mpz_class("6764664837495617895")) : Rational(3));
      const Rational offset = power_of_two(bits - 1) - power_of_two(bits - 2) + 5;
      return offset + step * *rc::gen::inRange(-2, 3);
    }
    case Family::bound_extremes: {
      // Integers of at most `bits` bits as far apart as they can be: differences near 2^(bits + 1), the
      // worst case each formula's 128-bit bound allows for.
      const Rational largest = power_of_two(bits) - 1, half = power_of_two(bits - 1);
      return *rc::gen::element(Rational(-largest), Rational(-half), Rational(0), half, largest);
    }
    case Family::extreme_exponents: return Rational(*rc::gen::inRange(-2, 3)) * power_of_two(*rc::gen::element(-300, 0, 300));
    case Family::random_rationals: return make_rational(*rc::gen::inRange(-50, 51), *rc::gen::inRange(1, 12));
  }
  return 0;
}

std::vector<Rational_point> point_family(Family family) {
  // Each side of every bound: 18 and 22 (128 bits for the degree 6 and degree 5 formulas), 40 (128 bits for
  // orientation, 256 for all), 61 (128 bits for the degree 2 ones), 82 (512 bits).
  const int bits = *rc::gen::element(17, 18, 19, 20, 22, 23, 24, 39, 40, 41, 42, 60, 61, 62, 63, 81, 82, 83, 84);
  const auto count = *rc::gen::inRange<std::size_t>(5, 12);
  std::vector<Rational_point> points;
  for (std::size_t i = 0; i < count; ++i) points.push_back({coordinate(family, bits), coordinate(family, bits), coordinate(family, bits)});
  return points;
}

Family any_family() {
  return *rc::gen::element(Family::small_lattice, Family::decimals, Family::ulp_off_sphere, Family::bit_bound,
                           Family::bound_extremes, Family::extreme_exponents, Family::random_rationals);
}

std::array<std::uint32_t, 7> any_indices(std::size_t size) {
  std::array<std::uint32_t, 7> t{};
  for (auto& i : t) i = *rc::gen::inRange<std::uint32_t>(0, static_cast<std::uint32_t>(size));
  return t;
}

bool box_holds(const predicates::Box& box, const Rational_point& p) {
  for (std::size_t i = 0; i < 3; ++i)
    if (p[i] < Rational(box.lo[i]) || p[i] > Rational(box.hi[i])) return false;
  return true;
}

/// Whether the ball (centre, r^2) lies in the box: centre inside and each face at least r away.
bool box_holds_ball(const predicates::Box& box, const Rational_point& centre, const Rational& r2) {
  if (!box_holds(box, centre)) return false;
  for (std::size_t i = 0; i < 3; ++i) {
    const Rational below = centre[i] - Rational(box.lo[i]), above = Rational(box.hi[i]) - centre[i];
    if (below * below < r2 || above * above < r2) return false;
  }
  return true;
}

void expect_predicates_agree(const std::vector<Rational_point>& points) {
  const Point_set set(points);
  std::vector<Point_3> p;
  for (const Rational_point& q : points) p.push_back(to_point_3(q));
  for (int round = 0; round < 40; ++round) {
    const auto [a, b, c, d, e, f, g] = any_indices(points.size());
    const auto axis = static_cast<std::size_t>(round % 3);
    RC_ASSERT(set.compare(a, b, axis) == CGAL::compare(points[a][axis], points[b][axis]));
    RC_ASSERT(set.equal(a, b) == (p[a] == p[b]));
    RC_ASSERT(set.collinear(a, b, c) == CGAL::collinear(p[a], p[b], p[c]));
    RC_ASSERT(set.orientation(a, b, c, d) == CGAL::orientation(p[a], p[b], p[c], p[d]));
    const Vector_3 normal = CGAL::cross_product(p[b] - p[a], p[c] - p[a]);
    RC_ASSERT(set.projected_orientation(a, b, c, axis) == CGAL::sign(normal[static_cast<int>(axis)]));
    if (!CGAL::collinear(p[a], p[b], p[c])) {
      RC_ASSERT(set.side_of_diametral_sphere(a, b, c, d) == CGAL::side_of_bounded_sphere(p[a], p[b], p[c], p[d]));
      const auto box = set.diametral_sphere_box(a, b, c);
      const Point_3 centre = CGAL::circumcenter(p[a], p[b], p[c]);
      if (box) RC_ASSERT(box_holds_ball(*box, to_rational_point(centre), CGAL::squared_distance(centre, p[a])));
    }
    if (CGAL::orientation(p[a], p[b], p[c], p[d]) != CGAL::COPLANAR) {
      RC_ASSERT(set.side_of_oriented_sphere(a, b, c, d, e) == CGAL::side_of_oriented_sphere(p[a], p[b], p[c], p[d], p[e]));
      const Point_3 centre = CGAL::circumcenter(p[a], p[b], p[c], p[d]);
      RC_ASSERT(set.circumcentre({a, b, c, d}) == to_rational_point(centre));
      RC_ASSERT(set.orientation_of_circumcentre(e, f, g, {a, b, c, d}) == CGAL::orientation(p[e], p[f], p[g], centre));
      RC_ASSERT(predicates::Circumcentre(set, {a, b, c, d}).orientation(e, f, g) == CGAL::orientation(p[e], p[f], p[g], centre));
      if (const auto box = set.circumcentre_box({a, b, c, d})) RC_ASSERT(box_holds(*box, to_rational_point(centre)));
      if (const auto box = set.circumsphere_box({a, b, c, d}))
        RC_ASSERT(box_holds_ball(*box, to_rational_point(centre), CGAL::squared_distance(centre, p[a])));
    }
  }
}

// KER-PRED-1: every predicate answers as CGAL's exact rational predicate, on every family.
RC_GTEST_PROP(Predicates, AgreeWithTheRationalReference, ()) { expect_predicates_agree(point_family(any_family())); }

// KER-PRED-2: the same with the filter defeated as often as possible: many points on one sphere and plane.
RC_GTEST_PROP(Predicates, AgreeOnCosphericalLatticePoints, ()) {
  expect_predicates_agree(point_family(*rc::gen::element(Family::small_lattice, Family::decimals, Family::ulp_off_sphere)));
}

// KER-PRED-5: at and just above each formula's bound for 128-bit integers (Formula::int128_bits), on
// the corners of the cube [-M, M]^3 with M = 2^b - 1, its centre and other points as far apart: their
// differences make determinants near the largest the bound allows, so a bound set too high overflows.
RC_GTEST_PROP(Predicates, AgreeAtTheBoundsOfTheFixedWidthPaths, ()) {
  for (const int bits : {18, 19, 20, 21, 22, 23, 24, 25, 40, 41, 42, 61, 62, 63, 64}) {
    const Rational m = power_of_two(bits) - 1;
    std::vector<Rational_point> points;
    for (int i = 0; i < 8; ++i) points.push_back({i & 1 ? m : Rational(-m), i & 2 ? m : Rational(-m), i & 4 ? m : Rational(-m)});
    points.push_back({0, 0, 0});  // the corners' centre: as far inside their sphere as a point can be
    const auto extra = *rc::gen::inRange(0, 5);
    for (int i = 0; i < extra; ++i)
      points.push_back({coordinate(Family::bound_extremes, bits), coordinate(Family::bound_extremes, bits),
                        coordinate(Family::bound_extremes, bits)});
    expect_predicates_agree(points);
  }
}

// KER-PRED-3: exact volume sums.
RC_GTEST_PROP(Predicates, VolumeSumsAreExact, ()) {
  const std::vector<Rational_point> points = point_family(any_family());
  const Point_set set(points);
  Point_set::Volume_sum sum(set), half(set);
  Rational expected = 0;
  for (int k = 0; k < 10; ++k) {
    const auto [o, a, b, c, e, f, g] = any_indices(points.size());
    (k % 2 ? sum : half).add(o, a, b, c);
    expected += determinant(subtract(points[a], points[o]), subtract(points[b], points[o]), subtract(points[c], points[o]));
  }
  sum.add(half);
  RC_ASSERT(sum.value() == expected);
}

// KER-PRED-4: the bit bounds choose the path the header says.
TEST(Predicates, TheBitBoundChoosesThePath) {
  const auto path_of = [](Rational x) {
    const std::vector<Rational_point> points{{0, 0, 0}, {x, 1, 0}};
    const Point_set set(points);
    return std::pair(set.exact_path(), set.lattice_bits());
  };
  EXPECT_EQ(path_of(power_of_two(40) - 1), std::pair(Exact_path::lattice_256, 40));
  EXPECT_EQ(path_of(power_of_two(40)), std::pair(Exact_path::lattice_512, 41));
  EXPECT_EQ(path_of(power_of_two(82) - 1), std::pair(Exact_path::lattice_512, 82));
  EXPECT_EQ(path_of(-power_of_two(82)), std::pair(Exact_path::rational, 83));
  // 1/10 and 1: the lattice of tenths, X = 10 needs 4 bits.
  EXPECT_EQ(path_of(make_rational(1, 10)), std::pair(Exact_path::lattice_256, 4));
  // A denominator of 2^200 is too large to try.
  EXPECT_EQ(path_of(power_of_two(-200)), std::pair(Exact_path::rational, -1));
}

TEST(Predicates, CosphericalCubeCornersAreOnTheSphereAndTheCentreOnTheDiagonal) {
  std::vector<Rational_point> cube;
  for (int i = 0; i < 8; ++i) cube.push_back({make_rational(i & 1, 10), make_rational((i >> 1) & 1, 10), make_rational((i >> 2) & 1, 10)});
  const Point_set set(cube);
  EXPECT_EQ(set.exact_path(), Exact_path::lattice_256);
  EXPECT_EQ(set.orientation(0, 1, 2, 4), CGAL::POSITIVE);
  for (std::uint32_t e : {3u, 5u, 6u, 7u}) EXPECT_EQ(set.side_of_oriented_sphere(0, 1, 2, 4, e), CGAL::ON_ORIENTED_BOUNDARY);
  // Kuhn's tetrahedron 0, 1, 3, 7: its circumcentre (1/20, 1/20, 1/20) is on the diagonal 0-7, so in the
  // plane of the face 0, 1, 7 and strictly on one side of the face 1, 3, 7.
  EXPECT_EQ(set.orientation_of_circumcentre(0, 1, 7, {0, 1, 3, 7}), CGAL::COPLANAR);
  EXPECT_EQ(set.orientation_of_circumcentre(0, 7, 3, {0, 1, 3, 7}), CGAL::COPLANAR);
  EXPECT_NE(set.orientation_of_circumcentre(1, 3, 7, {0, 1, 3, 7}), CGAL::COPLANAR);
  EXPECT_EQ(set.side_of_diametral_sphere(0, 1, 2, 3), CGAL::ON_BOUNDARY);
  EXPECT_EQ(set.side_of_diametral_sphere(0, 1, 2, 4), CGAL::ON_UNBOUNDED_SIDE);
  EXPECT_EQ(set.side_of_diametral_sphere(0, 3, 5, 1), CGAL::ON_BOUNDED_SIDE);
}

}  // namespace
}  // namespace metree
