// Fraction_sum against plain GMP rationals: whatever the terms - small, near the 128-bit bound, past it -
// and in whatever mix of its operations, the quotient it reads is the rational sum's.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "metree/voronoi/fraction_sum.hpp"

namespace metree {
namespace {

using voronoi::Fraction_sum;
using Int = Fraction_sum::Int;
using Unsigned = Fraction_sum::Unsigned;

/// A magnitude of about `bits` bits: 2^bits - 1, 2^bits or 2^bits + small, so that sums and products
/// land on both sides of the 128-bit bound.
mpz_class term_magnitude_of_bits(int bits) {
  const mpz_class power = mpz_class(1) << bits;
  mpz_class m = power + *rc::gen::inRange(-3, 4);
  if (*rc::gen::arbitrary<bool>()) m += mpz_class(*rc::gen::inRange(0, 1 << 20)) << (bits / 2);
  return m;
}

/// How one case draws its terms: numerators of about `bits` bits (the sums of a few such overflow an
/// Int when bits is near 126), of one sign or either, and one denominator for all terms (which takes
/// the plain addition of numerators) or any.
struct Term_style {
  int bits = 0;
  int negative_percent = 50;
  std::optional<int> denominator;
};

Term_style random_term_style() {
  Term_style style{*rc::gen::element(8, 40, 63, 64, 100, 123, 124, 125, 126, 127, 160), *rc::gen::element(0, 50, 100), {}};
  if (*rc::gen::arbitrary<bool>()) style.denominator = *rc::gen::element(1, 3, 1024);
  return style;
}

mpz_class random_numerator(const Term_style& style) {
  mpz_class m = term_magnitude_of_bits(*rc::gen::inRange(std::max(1, style.bits - 3), style.bits + 2));
  if (m <= 0) m = 1;
  return *rc::gen::inRange(0, 100) < style.negative_percent ? mpz_class(-m) : m;
}

/// Positive: the style's, else of 1 to 140 bits.
mpz_class random_denominator(const Term_style& style) {
  if (style.denominator) return *style.denominator;
  mpz_class m = term_magnitude_of_bits(*rc::gen::weightedOneOf<int>({{3, rc::gen::inRange(1, 30)}, {1, rc::gen::inRange(30, 140)}}));
  return m <= 0 ? mpz_class(1) : m;
}

Int int_of(const mpz_class& x) {
  mpz_class m = abs(x);
  const Int low = static_cast<Int>(mpz_get_ui(mpz_class(m & ((mpz_class(1) << 64) - 1)).get_mpz_t()));
  const Int high = static_cast<Int>(mpz_get_ui(mpz_class(m >> 64).get_mpz_t()));
  const Int v = (high << 64) | low;
  return sgn(x) < 0 ? -v : v;
}

bool fits_in_int(const mpz_class& x) { return mpz_sizeinbase(x.get_mpz_t(), 2) <= 126; }

/// One sum built by random operations, beside the same sum in rationals.
struct Sums {
  Fraction_sum sum;
  Rational exact = 0;
  bool was_wide = false;
};

void random_operation(std::vector<Sums>& sums, std::size_t target, const Term_style& style) {
  Sums& s = sums[target];
  const int kind = *rc::gen::inRange(0, 6);
  if ((kind == 3 || kind == 5) && target > 0) {  // add another sum, or a multiple of it
    const Sums& other = sums[*rc::gen::inRange<std::size_t>(0, target)];
    RC_CLASSIFY(!other.sum.is_wide(), "a multiple of a 128-bit sum");
    if (*rc::gen::arbitrary<bool>()) {
      s.sum.add(other.sum);
      s.exact += other.exact;
    } else {
      // Near 2^64, 2^127 (from which on a factor does not fit an Int) and 2^128 (the largest factors).
      const int bits = *rc::gen::element(2, 64, 127, 128);
      const mpz_class factor = ((mpz_class(1) << bits) + *rc::gen::inRange(-3, 4)) % (mpz_class(1) << 128);
      Unsigned f = static_cast<Unsigned>(int_of(factor >> 1)) << 1 | static_cast<Unsigned>(mpz_tstbit(factor.get_mpz_t(), 0));
      s.sum.add_multiple(other.sum, f);
      s.exact += other.exact * factor;
    }
  } else if (kind == 4) {
    s.sum.reduce();
  } else {
    const mpz_class numerator = random_numerator(style), denominator = random_denominator(style);
    if (kind == 0 && fits_in_int(numerator) && fits_in_int(denominator)) s.sum.add(int_of(numerator), int_of(denominator));
    else s.sum.add(numerator, denominator);
    Rational term(numerator, denominator);
    term.canonicalize();
    s.exact += term;
  }
  s.was_wide = s.was_wide || s.sum.is_wide();
}

// VOR-FAST-5: Fraction_sum's quotient is the exact sum's, in 128 bits, past them, and across the
// change from one to the other.
RC_GTEST_PROP(FractionSum, QuotientIsTheExactSumsQuotient, ()) {
  std::vector<Sums> sums(*rc::gen::inRange<std::size_t>(2, 4));
  const int operations = *rc::gen::inRange(1, 20);
  const Term_style style = random_term_style();
  for (int k = 0; k < operations; ++k) random_operation(sums, *rc::gen::inRange<std::size_t>(0, sums.size()), style);
  const mpz_class divisor = random_denominator(random_term_style());
  for (const Sums& s : sums) {
    RC_CLASSIFY(s.was_wide, "became wide");
    RC_ASSERT(s.sum.is_zero() == (s.exact == 0));
    const Rational expected = s.exact / divisor;
    RC_ASSERT(s.sum.quotient(divisor) == expected);
  }
}

TEST(FractionSum, SmallSumsStayInOneHundredTwentyEightBits) {
  Fraction_sum sum;
  Rational exact = 0;
  for (int k = 1; k <= 40; ++k) {
    sum.add(Int(k), Int(1) << (k % 7));
    exact += Rational(k, 1 << (k % 7));
  }
  EXPECT_FALSE(sum.is_wide());
  EXPECT_EQ(sum.quotient(3), exact / 3);
}

TEST(FractionSum, AnOverflowingSumBecomesWideAndAReducedOneNarrowAgain) {
  Fraction_sum sum;
  for (int k = 0; k < 4; ++k) sum.add(Int(1) << 125, Int(3));  // the fourth makes 2^127 / 3: past an Int
  EXPECT_TRUE(sum.is_wide());
  EXPECT_EQ(sum.quotient(1), Rational(mpz_class(1) << 127, 3));
  sum.add(-(Int(1) << 125), Int(1));  // 2^127 / 3 - 2^125 = 2^125 / 3, which fits again
  sum.reduce();
  EXPECT_FALSE(sum.is_wide());
  EXPECT_EQ(sum.quotient(mpz_class(1) << 125), Rational(1, 3));
}

TEST(FractionSum, MultiplesByFactorsPastAnIntAreExact) {
  Fraction_sum third;
  third.add(Int(-1), Int(3));
  for (const Unsigned factor : {Unsigned(1) << 127, ~Unsigned(0)}) {
    Fraction_sum multiple;
    multiple.add_multiple(third, factor);
    mpz_class f;
    mpz_import(f.get_mpz_t(), 1, -1, sizeof(Unsigned), 0, 0, &factor);
    Rational expected(-f, 3);
    expected.canonicalize();
    EXPECT_EQ(multiple.quotient(1), expected);
  }
}

}  // namespace
}  // namespace metree
