// The double-interval exp, log and asinh of kernel/elementary_enclosures.hpp against MPFR at 256 bits,
// rounded down and up (KER-ELEM-1 to KER-ELEM-3): every enclosure holds the true value, and is at most a
// few units in the last place wide, so that the filter it starts rarely falls back.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <mpfr.h>

#include <cmath>
#include <functional>
#include <limits>

#include "metree/kernel/elementary_enclosures.hpp"

namespace metree {
namespace {

using enclosures::Interval;
using Mpfr_function = std::function<int(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t)>;

class Mpfr {
 public:
  Mpfr() { mpfr_init2(value_, 256); }
  ~Mpfr() { mpfr_clear(value_); }
  Mpfr(const Mpfr&) = delete;
  Mpfr& operator=(const Mpfr&) = delete;
  mpfr_ptr get() { return value_; }

 private:
  mpfr_t value_;
};

/// Whether f(x) at 256 bits, rounded down and up, lies in e.
bool holds(const Interval& e, double x, const Mpfr_function& f) {
  Mpfr in, lo, hi;
  mpfr_set_d(in.get(), x, MPFR_RNDN);  // exact
  f(lo.get(), in.get(), MPFR_RNDD);
  f(hi.get(), in.get(), MPFR_RNDU);
  return mpfr_cmp_d(lo.get(), e.inf()) >= 0 && mpfr_cmp_d(hi.get(), e.sup()) <= 0;
}

/// At most `ulps` units in the last place of the larger end wide, or within `absolute` (values near 0).
bool tight(const Interval& e, double ulps, double absolute) {
  const double scale = std::max(std::fabs(e.inf()), std::fabs(e.sup()));
  const double ulp = std::nextafter(scale, std::numeric_limits<double>::infinity()) - scale;
  return e.sup() - e.inf() <= ulps * ulp || e.sup() - e.inf() <= absolute;
}

/// Doubles spread over many binades: a mantissa in [1, 2) times 2^exponent, either sign.
rc::Gen<double> spread_double(int min_exponent, int max_exponent) {
  return rc::gen::apply(
      [](std::uint32_t mantissa, int exponent, bool negative) {
        const double x = std::ldexp(1 + mantissa / 4294967296.0, exponent);
        return negative ? -x : x;
      },
      rc::gen::arbitrary<std::uint32_t>(), rc::gen::inRange(min_exponent, max_exponent + 1), rc::gen::arbitrary<bool>());
}

TEST(ElementaryEnclosures, Ln2LiesBetweenItsTwoDoubles) {
  Mpfr ln2;
  mpfr_const_log2(ln2.get(), MPFR_RNDN);
  EXPECT_GT(mpfr_cmp_d(ln2.get(), enclosures::ln_2_below), 0);
  EXPECT_LT(mpfr_cmp_d(ln2.get(), enclosures::ln_2_above), 0);
  EXPECT_EQ(std::nextafter(enclosures::ln_2_below, 1.0), enclosures::ln_2_above);
  Mpfr rest;
  mpfr_sub_d(rest.get(), ln2.get(), enclosures::ln_2_high, MPFR_RNDN);  // exact at 256 bits
  EXPECT_GT(mpfr_cmp_d(rest.get(), enclosures::ln_2_rest_below), 0);
  EXPECT_LT(mpfr_cmp_d(rest.get(), enclosures::ln_2_rest_above), 0);
  EXPECT_EQ(std::nextafter(enclosures::ln_2_rest_below, 1.0), enclosures::ln_2_rest_above);
  // 32 significant bits: k ln_2_high is exact for the k of exp's reduction (|k| <= 1076).
  EXPECT_EQ(std::fmod(std::ldexp(enclosures::ln_2_high, 32), 1.0), 0.0);
}

// KER-ELEM-1: exp over [-800, 709]: the true value inside, at most 16 ulps wide where the result is
// normal; beyond 709 or for a non-finite argument, nothing.
RC_GTEST_PROP(ElementaryEnclosures, ExpHoldsTheValueAndIsTight, ()) {
  const double x = *rc::gen::oneOf(spread_double(-40, 9), rc::gen::map(rc::gen::inRange(-800'000, 709'000),
                                                                        [](int i) { return i / 1000.0; }));
  const auto e = enclosures::exp_enclosure(Interval(x));
  if (x > 709) {
    RC_ASSERT(!e);
    return;
  }
  RC_ASSERT(e.has_value());
  RC_ASSERT(holds(*e, x, mpfr_exp));
  RC_ASSERT(e->inf() >= 0);
  if (x > -700) RC_ASSERT(tight(*e, 16, 0));
}

// KER-ELEM-2: log over (0, max double]: the value inside, within 16 ulps or 1e-16 (near x = 1).
RC_GTEST_PROP(ElementaryEnclosures, LogHoldsTheValueAndIsTight, ()) {
  const double x = std::fabs(*rc::gen::oneOf(spread_double(-1070, 1023), spread_double(-3, 3)));
  const auto e = enclosures::log_enclosure(Interval(x));
  RC_ASSERT(e.has_value());
  RC_ASSERT(holds(*e, x, mpfr_log));
  RC_ASSERT(tight(*e, 16, 1e-16));
}

// KER-ELEM-3: asinh over |x| <= 2^500, an odd function: the value inside, within 16 ulps or 1e-16.
RC_GTEST_PROP(ElementaryEnclosures, AsinhHoldsTheValueAndIsTight, ()) {
  const double x = *rc::gen::oneOf(spread_double(-60, 500), spread_double(-3, 3));
  const auto e = enclosures::asinh_enclosure(Interval(x));
  RC_ASSERT(e.has_value());
  RC_ASSERT(holds(*e, x, mpfr_asinh));
  RC_ASSERT(tight(*e, 16, 1e-16));
  const auto minus = enclosures::asinh_enclosure(Interval(-x));
  RC_ASSERT(minus->inf() == -e->sup() && minus->sup() == -e->inf());
}

TEST(ElementaryEnclosures, EdgesOfTheRange) {
  EXPECT_FALSE(enclosures::exp_enclosure(Interval(709.5)));
  EXPECT_FALSE(enclosures::exp_enclosure(Interval(std::numeric_limits<double>::infinity())));
  const auto underflow = enclosures::exp_enclosure(Interval(-1000));
  ASSERT_TRUE(underflow);
  EXPECT_EQ(underflow->inf(), 0);
  EXPECT_GT(underflow->sup(), 0);
  const auto one = enclosures::exp_enclosure(Interval(0));
  ASSERT_TRUE(one);
  EXPECT_TRUE(one->inf() <= 1 && 1 <= one->sup());
  EXPECT_FALSE(enclosures::log_enclosure(Interval(0)));
  EXPECT_FALSE(enclosures::log_enclosure(Interval(-1, 2)));
  EXPECT_FALSE(enclosures::asinh_enclosure(Interval(0x1p501)));
  const auto zero = enclosures::asinh_enclosure(Interval(0));
  ASSERT_TRUE(zero);
  EXPECT_EQ(zero->inf(), 0);
  EXPECT_EQ(zero->sup(), 0);
  // An interval's image spans its ends' values.
  const auto wide = enclosures::exp_enclosure(Interval(-1, 1));
  ASSERT_TRUE(wide);
  EXPECT_TRUE(wide->inf() <= std::exp(-1.0) * (1 + 1e-15) && wide->sup() >= std::exp(1.0) * (1 - 1e-15));
}

TEST(ElementaryEnclosures, RationalsAreEnclosedByTheirNeighbouringDoubles) {
  const Rational third(1, 3);
  const auto e = enclosures::enclosure(third);
  ASSERT_TRUE(e);
  EXPECT_TRUE(Rational(e->inf()) < third && third < Rational(e->sup()));
  const auto exact = enclosures::enclosure(Rational(5, 4));
  ASSERT_TRUE(exact);
  EXPECT_EQ(exact->inf(), 1.25);
  EXPECT_EQ(exact->sup(), 1.25);
  Rational huge = 1;
  mpq_mul_2exp(huge.get_mpq_t(), huge.get_mpq_t(), 2000);
  EXPECT_FALSE(enclosures::enclosure(huge));
}

}  // namespace
}  // namespace metree
