#pragma once
// Mesh points as integers: every coordinate scaled by the least common multiple of the coordinates'
// denominators. On a mesh made by the pipeline these are the lattice of the tensor grid's spacings
// (20 to 30 bits); the fast path works on them and divides by the denominator once per result.
#include <gmpxx.h>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "metree/kernel/number.hpp"

namespace metree::voronoi::detail {

using Coordinate = std::int64_t;
using Lattice_vector = std::array<Coordinate, 3>;

struct Lattice_points {
  std::vector<Lattice_vector> coordinates;  ///< X = x * denominator, point by point
  mpz_class denominator = 1;
  int bits = 0;  ///< every |X| < 2^bits
};

/// The points scaled to integers, or nothing when some scaled coordinate has more than `max_bits` bits.
/// \pre max_bits <= 62
std::optional<Lattice_points> lattice_points(std::span<const Rational_point> points, int max_bits);

}  // namespace metree::voronoi::detail
