#pragma once
// The one place that names the number type and the kernel used wherever geometry is decided.
//
// Every orientation, in-sphere, coplanarity and containment decision in metree is taken on
// `Rational` values through `Kernel`. Both are exact: GMP rationals (mpq_class), which CGAL also
// selects as `CGAL::Exact_rational` when gmpxx is available, and CGAL's Cartesian kernel over them,
// whose predicates are then evaluated without rounding. Doubles appear only in output and reports.
#ifndef CGAL_USE_GMPXX
#define CGAL_USE_GMPXX 1
#endif
#include <CGAL/Exact_rational.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/mpq_class.h>

#include <gmpxx.h>

#include <array>
#include <string>
#include <type_traits>

namespace metree {

using Rational = mpq_class;
static_assert(std::is_same_v<Rational, CGAL::Exact_rational>,
              "CGAL must pick GMP rationals as its exact rational type");

using Kernel = CGAL::Simple_cartesian<Rational>;
using Point_3 = Kernel::Point_3;
using Vector_3 = Kernel::Vector_3;
using Plane_3 = Kernel::Plane_3;

/// A point (or vector) of space with exact rational coordinates: plain data, ordered lexicographically.
using Rational_point = std::array<Rational, 3>;
/// A point (or vector) of the plane with exact rational coordinates.
using Rational_point_2 = std::array<Rational, 2>;

/// numerator / denominator in lowest terms (GMP requires canonical rationals for arithmetic).
/// \pre denominator != 0
inline Rational make_rational(long numerator, long denominator) {
  Rational r{mpz_class(numerator), mpz_class(denominator)};
  r.canonicalize();
  return r;
}

/// The exact text of a rational: "p" for integers, "p/q" in lowest terms otherwise.
std::string to_exact_string(const Rational& value);

}  // namespace metree
