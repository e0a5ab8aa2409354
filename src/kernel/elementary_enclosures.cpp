// exp, log and asinh over intervals of doubles (elementary_enclosures.hpp gives the method and bounds).
#include "metree/kernel/elementary_enclosures.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace metree::enclosures {
namespace {

using Upward_rounding = CGAL::Protect_FPU_rounding<true>;

constexpr int exp_degree = 14;       // Taylor polynomial of exp(r), |r| <= max_reduced
constexpr double max_reduced = 0.36;  // ln 2 / 2 = 0.3466, with room for the reduction's rounding
constexpr int atanh_terms = 12;       // z, z^3, ..., z^23
constexpr double max_z = 0.1716;      // (sqrt 2 - 1) / (sqrt 2 + 1) = 0.17157...
constexpr double tiny = std::numeric_limits<double>::denorm_min();

const Interval& ln_2() {
  static const Interval value(ln_2_below, ln_2_above);
  return value;
}
// ln 2 = ln_2_high + (ln 2 - ln_2_high), split as in fdlibm: ln_2_high has 32 significant bits, so k
// ln_2_high is exact for |k| < 2^21, and the rest is enclosed by the two doubles around it.
const Interval& ln_2_rest() {
  static const Interval value(ln_2_rest_below, ln_2_rest_above);
  return value;
}

// 1 / i! for i = 0 .. exp_degree, and 1 / (2 i + 1) for i < atanh_terms, as intervals (computed once,
// under upward rounding: the division's lower end is rounded down through CGAL's negation trick).
struct Coefficients {
  std::array<Interval, exp_degree + 1> inverse_factorial;
  std::array<Interval, atanh_terms> inverse_odd;
  double remainder_factorial = 1;  // (exp_degree + 1)!, exact in doubles
};
const Coefficients& coefficients() {
  static const Coefficients c = [] {
    const Upward_rounding upward;
    Coefficients k;
    double factorial = 1;  // exact up to 18!
    for (int i = 0; i <= exp_degree; ++i) {
      if (i > 0) factorial *= i;
      k.inverse_factorial[static_cast<std::size_t>(i)] = Interval(1) / Interval(factorial);
    }
    k.remainder_factorial = factorial * (exp_degree + 1);
    for (int i = 0; i < atanh_terms; ++i) k.inverse_odd[static_cast<std::size_t>(i)] = Interval(1) / Interval(2 * i + 1);
    return k;
  }();
  return c;
}

double magnitude(const Interval& x) { return std::max(std::fabs(x.inf()), std::fabs(x.sup())); }

// exp(a) for one double a <= 709, under upward rounding.
std::optional<Interval> exp_at(double a) {
  if (a < -745.2) return Interval(0, tiny);  // exp(-745.2) < 2^-1074
  const double k = std::round(a / ln_2_below);  // any integer near a / ln 2 will do (round ignores the rounding mode)
  const Interval r = (Interval(a) - Interval(k * ln_2_high)) - Interval(k) * ln_2_rest();
  const double rho = magnitude(r);
  if (rho > max_reduced) return std::nullopt;  // cannot happen for |a| <= 746; kept as a guard
  const Coefficients& c = coefficients();
  Interval p = c.inverse_factorial[exp_degree];
  for (int i = exp_degree - 1; i >= 0; --i) p = p * r + c.inverse_factorial[static_cast<std::size_t>(i)];
  // Lagrange: |remainder| <= rho^15 / 15! e^rho, and e^0.36 < 2 (rounded upwards throughout).
  double bound = 2 / c.remainder_factorial;
  for (int i = 0; i <= exp_degree; ++i) bound *= rho;
  const Interval e = p + Interval(-bound, bound);
  const int scale = static_cast<int>(k);
  // e lies in [0.69, 1.43]: both ends stay normal, and ldexp exact, down to 2^-1021.
  if (scale >= -1021) return Interval(std::ldexp(e.inf(), scale), std::ldexp(e.sup(), scale));
  return Interval(0, std::ldexp(e.sup(), scale) + tiny);  // subnormal: ldexp may round, by at most tiny
}

// 2 atanh(z) = log((1 + z) / (1 - z)) for |z| <= max_z, under upward rounding.
std::optional<Interval> twice_atanh(const Interval& z) {
  const double zeta = magnitude(z);
  if (zeta > max_z) return std::nullopt;  // cannot happen for the callers' arguments; kept as a guard
  const Interval z2 = CGAL::square(z);
  const Coefficients& c = coefficients();
  Interval s = c.inverse_odd[atanh_terms - 1];
  for (int i = atanh_terms - 2; i >= 0; --i) s = s * z2 + c.inverse_odd[static_cast<std::size_t>(i)];
  // The tail: 2 sum_{i >= n} |z|^(2i+1) / (2i+1) <= 2 |z|^(2n+1) / (2n+1) / (1 - z^2), and
  // 1 / (1 - z^2) < 1.1 for |z| <= 0.1716.
  double bound = 2.2 / (2 * atanh_terms + 1);
  for (int i = 0; i < 2 * atanh_terms + 1; ++i) bound *= zeta;
  return 2 * z * s + Interval(-bound, bound);
}

// log(x) for one finite double x > 0, under upward rounding.
std::optional<Interval> log_at(double x) {
  int exponent = 0;
  double m = std::frexp(x, &exponent);  // x = m 2^exponent, m in [1/2, 1)
  if (m < 0.70710678118654752) {
    m *= 2;
    --exponent;
  }
  const Interval mi(m);  // m - 1 is exact: Sterbenz
  const auto log_m = twice_atanh((mi - 1) / (mi + 1));
  if (!log_m) return std::nullopt;
  return Interval(exponent) * ln_2() + *log_m;
}

// asinh(v) for one finite double v with |v| <= 2^500, under upward rounding.
std::optional<Interval> asinh_at(double v) {
  if (v == 0) return Interval(0);
  if (v < 0) {
    const auto a = asinh_at(-v);
    if (!a) return std::nullopt;
    return -*a;
  }
  const Interval x(v), root = CGAL::sqrt(CGAL::square(x) + 1);
  if (v < 0.35) {
    // log(1 + u) with u = v + sqrt(v^2 + 1) - 1 = v + v^2 / (1 + sqrt(v^2 + 1)) <= 0.41, as
    // 2 atanh(u / (2 + u)): no cancellation, so the enclosure stays tight relative to v.
    const Interval u = x + CGAL::square(x) / (1 + root);
    return twice_atanh(u / (2 + u));
  }
  const Interval w = x + root;
  const auto lo = log_at(w.inf()), hi = log_at(w.sup());
  if (!lo || !hi) return std::nullopt;
  return Interval(lo->inf(), hi->sup());
}

bool finite(const Interval& x) { return std::isfinite(x.inf()) && std::isfinite(x.sup()); }

}  // namespace

std::optional<Interval> enclosure(const Rational& q) {
  const double d = q.get_d();
  if (!std::isfinite(d) || std::fabs(d) >= std::numeric_limits<double>::max()) return std::nullopt;
  if (q == d) return Interval(d);
  constexpr double inf = std::numeric_limits<double>::infinity();
  return Interval(std::nextafter(d, -inf), std::nextafter(d, inf));
}

std::optional<Interval> exp_enclosure(const Interval& x) {
  if (!finite(x) || x.sup() > 709) return std::nullopt;
  const Upward_rounding upward;
  const auto lo = exp_at(x.inf()), hi = exp_at(x.sup());
  if (!lo || !hi) return std::nullopt;
  return Interval(lo->inf(), hi->sup());
}

std::optional<Interval> log_enclosure(const Interval& x) {
  if (!(x.inf() > 0) || !std::isfinite(x.sup())) return std::nullopt;
  const Upward_rounding upward;
  const auto lo = log_at(x.inf()), hi = log_at(x.sup());
  if (!lo || !hi) return std::nullopt;
  return Interval(lo->inf(), hi->sup());
}

std::optional<Interval> asinh_enclosure(const Interval& x) {
  if (!finite(x) || magnitude(x) > 0x1p500) return std::nullopt;
  const Upward_rounding upward;
  const auto lo = asinh_at(x.inf()), hi = asinh_at(x.sup());
  if (!lo || !hi) return std::nullopt;
  return Interval(lo->inf(), hi->sup());
}

}  // namespace metree::enclosures
