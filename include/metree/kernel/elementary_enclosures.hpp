#pragma once
// Certified enclosures of exp, log and asinh in double interval arithmetic: the first, cheap stage of
// a filter whose exact fallback is MPFR (forest/doping.hpp). Only IEEE operations rounded outwards are
// used (CGAL's Interval_nt: +, -, *, /, sqrt; frexp and ldexp, which are exact here), never libm's exp
// or log, so an enclosure is the same on every machine and holds the true value by construction:
//   exp(a) = 2^k exp(r) with r = a - k ln 2, |r| <= 0.35 (k ln 2 in two parts, as fdlibm does), and
//           Taylor's polynomial of degree 14 plus the bound |r|^15 / 15! e^|r| on its remainder;
//   log(x) = e ln 2 + 2 atanh(z) with x = m 2^e, m in [1/sqrt 2, sqrt 2), z = (m - 1) / (m + 1),
//           |z| <= 0.172, and the series of atanh to z^23 plus the bound on its tail;
//   asinh(v) = log(v + sqrt(v^2 + 1)) for v >= 0.35, 2 atanh(u / (2 + u)) with u = v + v^2 / (1 +
//           sqrt(v^2 + 1)) below (no cancellation near 0), and -asinh(-v).
// ln 2 itself is the interval between two adjacent doubles (tests check it against MPFR). Each
// function is monotone, so an interval's image is bounded by its ends' enclosures. A result is a few
// units in the last place wide; nothing when the doubles cannot bound it (an argument beyond the range
// below), and the caller then evaluates with MPFR.
#include <optional>

#include <CGAL/Interval_nt.h>

#include "metree/kernel/number.hpp"

namespace metree::enclosures {

/// Intervals of doubles. Every function below sets upward rounding itself and restores the caller's.
using Interval = CGAL::Interval_nt<false>;

/// The two adjacent doubles around ln 2.
inline constexpr double ln_2_below = 0x1.62e42fefa39efp-1, ln_2_above = 0x1.62e42fefa39f0p-1;
/// fdlibm's split for the reduction of exp: ln_2_high (32 significant bits) and the two adjacent
/// doubles around ln 2 - ln_2_high.
inline constexpr double ln_2_high = 0x1.62e42feep-1;
inline constexpr double ln_2_rest_below = 0x1.a39ef35793c76p-33, ln_2_rest_above = 0x1.a39ef35793c77p-33;

/// The doubles next to q on both sides (mpq's get_d truncates); nothing when |q| is beyond the doubles.
std::optional<Interval> enclosure(const Rational& q);
/// exp over x; nothing when x reaches above 709 or is not finite. Below -745.2 the lower end is 0.
std::optional<Interval> exp_enclosure(const Interval& x);
/// log over x; nothing unless 0 < x.inf() and x.sup() is finite.
std::optional<Interval> log_enclosure(const Interval& x);
/// asinh over x; nothing when |x| reaches beyond 2^500 or is not finite.
std::optional<Interval> asinh_enclosure(const Interval& x);

}  // namespace metree::enclosures
