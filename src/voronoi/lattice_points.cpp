#include "lattice_points.hpp"

#include <algorithm>
#include <cstddef>

#include "metree/kernel/integer_vectors.hpp"

namespace metree::voronoi::detail {
namespace {

/// Past this the lattice is hopeless (some coordinate would need more bits than any path takes), and
/// computing it could cost more than the reference.
constexpr std::size_t max_denominator_bits = 256;

}  // namespace

std::optional<Lattice_points> lattice_points(std::span<const Rational_point> points, int max_bits) {
  const auto denominator = integer_vectors::common_denominator(points, max_denominator_bits);
  if (!denominator) return std::nullopt;
  Lattice_points result;
  result.denominator = *denominator;
  result.coordinates.reserve(points.size());
  mpz_class scaled, factor;
  for (const Rational_point& p : points) {
    Lattice_vector x{};
    for (std::size_t i = 0; i < 3; ++i) {
      mpz_divexact(factor.get_mpz_t(), result.denominator.get_mpz_t(), p[i].get_den_mpz_t());
      mpz_mul(scaled.get_mpz_t(), p[i].get_num_mpz_t(), factor.get_mpz_t());
      const int bits = sgn(scaled) == 0 ? 0 : static_cast<int>(mpz_sizeinbase(scaled.get_mpz_t(), 2));
      if (bits > max_bits) return std::nullopt;
      result.bits = std::max(result.bits, bits);
      x[i] = scaled.get_si();
    }
    result.coordinates.push_back(x);
  }
  return result;
}

}  // namespace metree::voronoi::detail
