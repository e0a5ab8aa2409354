#pragma once
// What the kernel's exact predicates and the fast box data share for points on a lattice: the common
// denominator that makes rational points integers, and 3-vector arithmetic over any number type (the
// fixed-width integers, intervals and rationals each formula is evaluated on).
#include <gmpxx.h>

#include <array>
#include <cstddef>
#include <optional>
#include <span>

#include "metree/kernel/number.hpp"

namespace metree::integer_vectors {

/// The least common multiple of the coordinates' denominators, or nothing when it has more than
/// `max_bits` bits (no fixed-width path could use it).
std::optional<mpz_class> common_denominator(std::span<const Rational_point> points, std::size_t max_bits);

template <class NT>
using Vec = std::array<NT, 3>;

template <class NT>
Vec<NT> minus(const Vec<NT>& a, const Vec<NT>& b) {
  return {NT(a[0] - b[0]), NT(a[1] - b[1]), NT(a[2] - b[2])};
}

template <class NT>
NT dot(const Vec<NT>& a, const Vec<NT>& b) {
  return NT(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

template <class NT>
Vec<NT> cross(const Vec<NT>& a, const Vec<NT>& b) {
  return {NT(a[1] * b[2] - a[2] * b[1]), NT(a[2] * b[0] - a[0] * b[2]), NT(a[0] * b[1] - a[1] * b[0])};
}

template <class NT>
NT det3(const Vec<NT>& a, const Vec<NT>& b, const Vec<NT>& c) {
  return dot(a, cross(b, c));
}

}  // namespace metree::integer_vectors
