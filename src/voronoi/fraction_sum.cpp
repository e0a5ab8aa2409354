// Fraction_sum (metree/voronoi/fraction_sum.hpp): each operation in 128-bit integers with every
// product and sum checked for overflow; the first that overflows moves the sum to GMP integers.
#include "metree/voronoi/fraction_sum.hpp"

#include <array>
#include <bit>
#include <cstdint>
#include <optional>
#include <utility>

namespace metree::voronoi {
namespace {

using Int = Fraction_sum::Int;
using Unsigned = Fraction_sum::Unsigned;

constexpr std::size_t int_bits = 126;  // an mpz of at most this many bits fits Int, with room for the sign

/// Below this many bits the wide denominator is left unreduced (reducing every sum took a tenth of the
/// stage); past it the sum is reduced on the way, so that the products stay small.
constexpr std::size_t reduce_bits = 512;

Unsigned magnitude(Int x) { return x < 0 ? Unsigned(0) - Unsigned(x) : Unsigned(x); }

int trailing_zeros(Unsigned x) {
  const auto low = static_cast<std::uint64_t>(x);
  return low != 0 ? std::countr_zero(low) : 64 + std::countr_zero(static_cast<std::uint64_t>(x >> 64));
}

/// Binary (Stein's) gcd: no 128-bit division. gcd(0, b) = b.
Unsigned gcd(Unsigned a, Unsigned b) {
  if (a == 0) return b;
  if (b == 0) return a;
  const int shift = trailing_zeros(a | b);
  a >>= trailing_zeros(a);
  do {
    b >>= trailing_zeros(b);
    if (a > b) std::swap(a, b);
    b -= a;
  } while (b != 0);
  return a << shift;
}

void assign(mpz_t out, Unsigned x) {
  const std::array<std::uint64_t, 2> limbs{static_cast<std::uint64_t>(x), static_cast<std::uint64_t>(x >> 64)};
  mpz_import(out, 2, -1, sizeof(std::uint64_t), 0, 0, limbs.data());
}

void assign(mpz_t out, Int x) {
  assign(out, magnitude(x));
  if (x < 0) mpz_neg(out, out);
}

mpz_class to_mpz(Int x) {
  mpz_class z;
  assign(z.get_mpz_t(), x);
  return z;
}

/// x as an Int, or nothing when it has more than int_bits bits.
std::optional<Int> to_int(const mpz_class& x) {
  if (mpz_sizeinbase(x.get_mpz_t(), 2) > int_bits) return std::nullopt;
  std::array<std::uint64_t, 2> limbs{};
  mpz_export(limbs.data(), nullptr, -1, sizeof(std::uint64_t), 0, 0, x.get_mpz_t());
  const Int m = static_cast<Int>((Unsigned(limbs[1]) << 64) | limbs[0]);
  return sgn(x) < 0 ? -m : m;
}

/// numerator / denominator + n / d (not reduced), or nothing when it overflows.
/// \pre denominator > 0, d > 0
std::optional<std::pair<Int, Int>> sum_in_int(Int numerator, Int denominator, Int n, Int d) {
  Int sum = 0;
  if (denominator == d) {
    if (__builtin_add_overflow(numerator, n, &sum)) return std::nullopt;
    return std::pair{sum, d};
  }
  // Over the least common multiple: pieces of a few shapes share most of their factors.
  const auto g = static_cast<Int>(gcd(Unsigned(denominator), Unsigned(d)));
  Int common = 0, left = 0, right = 0;
  if (__builtin_mul_overflow(denominator, d / g, &common) || __builtin_mul_overflow(numerator, d / g, &left) ||
      __builtin_mul_overflow(n, denominator / g, &right) || __builtin_add_overflow(left, right, &sum))
    return std::nullopt;
  return std::pair{sum, common};
}

}  // namespace

Fraction_sum::Wide& Fraction_sum::widen() {
  if (!wide_) {
    wide_ = std::make_unique<Wide>();
    if (denominator_ != 0) wide_->numerator = to_mpz(numerator_), wide_->denominator = to_mpz(denominator_);
    numerator_ = 0, denominator_ = 0;
  }
  return *wide_;
}

bool Fraction_sum::add_in_int(Int numerator, Int denominator) {
  if (denominator_ == 0) {
    numerator_ = numerator, denominator_ = denominator;
    return true;
  }
  const auto sum = sum_in_int(numerator_, denominator_, numerator, denominator);
  if (sum) std::tie(numerator_, denominator_) = *sum;
  return sum.has_value();
}

void Fraction_sum::add_wide(const mpz_class& numerator, const mpz_class& denominator) {
  Wide& w = widen();
  if (sgn(w.denominator) == 0) {
    w.numerator = numerator, w.denominator = denominator;
  } else if (w.denominator == denominator) {
    w.numerator += numerator;
  } else {
    w.numerator *= denominator;
    w.numerator += numerator * w.denominator;
    w.denominator *= denominator;
    if (mpz_sizeinbase(w.denominator.get_mpz_t(), 2) > reduce_bits) reduce();
  }
}

void Fraction_sum::add(Int numerator, Int denominator) {
  if (!wide_ && add_in_int(numerator, denominator)) return;
  add_wide(to_mpz(numerator), to_mpz(denominator));
}

void Fraction_sum::add(const mpz_class& numerator, const mpz_class& denominator) {
  if (!wide_) {
    const auto n = to_int(numerator), d = to_int(denominator);
    if (n && d && add_in_int(*n, *d)) return;
  }
  add_wide(numerator, denominator);
}

void Fraction_sum::add(const Fraction_sum& other) {
  if (other.wide_) {
    if (sgn(other.wide_->denominator) != 0) add(other.wide_->numerator, other.wide_->denominator);
  } else if (other.denominator_ != 0) {
    add(other.numerator_, other.denominator_);
  }
}

void Fraction_sum::add_multiple(const Fraction_sum& other, Unsigned factor) {
  if (other.wide_) {
    if (sgn(other.wide_->denominator) == 0) return;
    mpz_class product;
    assign(product.get_mpz_t(), factor);
    add(product * other.wide_->numerator, other.wide_->denominator);
    return;
  }
  if (other.denominator_ == 0) return;
  Int product = 0;
  if (static_cast<Int>(factor) >= 0 && !__builtin_mul_overflow(other.numerator_, static_cast<Int>(factor), &product)) {
    add(product, other.denominator_);
    return;
  }
  mpz_class wide_factor;
  assign(wide_factor.get_mpz_t(), factor);
  add(wide_factor * to_mpz(other.numerator_), to_mpz(other.denominator_));
}

bool Fraction_sum::is_zero() const { return wide_ ? sgn(wide_->numerator) == 0 : numerator_ == 0; }

void Fraction_sum::reduce() {
  if (!wide_) {
    const Unsigned g = gcd(magnitude(numerator_), Unsigned(denominator_));
    if (g > 1) numerator_ /= static_cast<Int>(g), denominator_ /= static_cast<Int>(g);
    return;
  }
  Wide& w = *wide_;
  if (sgn(w.denominator) == 0) return;
  mpz_class g;
  mpz_gcd(g.get_mpz_t(), w.numerator.get_mpz_t(), w.denominator.get_mpz_t());
  mpz_divexact(w.numerator.get_mpz_t(), w.numerator.get_mpz_t(), g.get_mpz_t());
  mpz_divexact(w.denominator.get_mpz_t(), w.denominator.get_mpz_t(), g.get_mpz_t());
  // Back to 128 bits when the reduced sum fits them.
  const auto n = to_int(w.numerator), d = to_int(w.denominator);
  if (n && d) {
    wide_.reset();
    numerator_ = *n, denominator_ = *d;
  }
}

Rational Fraction_sum::quotient(const mpz_class& divisor) const {
  if (is_zero()) return 0;
  if (!wide_) {
    if (const auto small_divisor = to_int(divisor)) {
      // n / (d D) with gcd(n, d) = 1 after the first division and gcd(n, D) = 1 after the second.
      const Unsigned g = gcd(magnitude(numerator_), Unsigned(denominator_));
      Int n = numerator_ / static_cast<Int>(g), d = denominator_ / static_cast<Int>(g);
      const Unsigned h = gcd(magnitude(n), Unsigned(*small_divisor));
      n /= static_cast<Int>(h);
      Int denominator = 0;
      if (!__builtin_mul_overflow(d, *small_divisor / static_cast<Int>(h), &denominator)) {
        Rational r;
        assign(r.get_num_mpz_t(), n);
        assign(r.get_den_mpz_t(), denominator);
        return r;
      }
    }
  }
  Rational r = wide_ ? Rational(wide_->numerator, wide_->denominator * divisor)
                     : Rational(to_mpz(numerator_), to_mpz(denominator_) * divisor);
  r.canonicalize();
  return r;
}

}  // namespace metree::voronoi
