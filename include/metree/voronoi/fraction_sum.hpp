#pragma once
// An exact sum of fractions for the fast Assemble_Voronoi_Surfaces (docs/voronoi.md, "The fast path"):
// kept unreduced while it is summed and brought to lowest terms once, when it is read. It is held in
// 128-bit integers while they hold it, which on a pipeline's lattice is nearly always, and in GMP
// integers from the first operation that would overflow them. Either way the value is exact, so a sum
// read as a Rational does not depend on which representation, or which order of terms, produced it.
#include <gmpxx.h>

#include <memory>

#include "metree/kernel/number.hpp"

namespace metree::voronoi {

class Fraction_sum {
 public:
  __extension__ using Int = __int128;
  __extension__ using Unsigned = unsigned __int128;

  Fraction_sum() = default;
  Fraction_sum(Fraction_sum&&) noexcept = default;
  Fraction_sum& operator=(Fraction_sum&&) noexcept = default;

  /// Adds numerator / denominator. \pre denominator > 0
  void add(Int numerator, Int denominator);
  /// \pre denominator > 0
  void add(const mpz_class& numerator, const mpz_class& denominator);
  void add(const Fraction_sum& other);
  /// Adds factor times `other`.
  void add_multiple(const Fraction_sum& other, Unsigned factor);

  bool is_zero() const;
  /// Brings the sum to lowest terms (its value unchanged): later products stay small.
  void reduce();
  /// The sum divided by `divisor`, in lowest terms. \pre divisor > 0
  Rational quotient(const mpz_class& divisor) const;
  /// Whether the sum is held in GMP integers (for tests).
  bool is_wide() const { return wide_ != nullptr; }

 private:
  struct Wide {
    mpz_class numerator, denominator = 0;  // denominator 0: nothing added
  };
  Wide& widen();
  /// Adds in 128 bits; false, and the sum unchanged, when that would overflow.
  bool add_in_int(Int numerator, Int denominator);
  void add_wide(const mpz_class& numerator, const mpz_class& denominator);

  Int numerator_ = 0, denominator_ = 0;  // denominator 0: nothing added (or held in wide_)
  std::unique_ptr<Wide> wide_;
};

}  // namespace metree::voronoi
