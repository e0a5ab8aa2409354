// A leaf's physical half-extents as coprime integers (Leaf_key::half_extents): in 128-bit integers where
// the leaf lies in one grid interval per axis, in rationals otherwise.
#include <optional>
#include <utility>

#include "metree/kernel/errors.hpp"
#include "metree/tessellate.hpp"

namespace metree::tessellate {
using element::Element;

namespace {

__extension__ using Wide = __int128;

[[noreturn]] void throw_wide_ratios(const Element& e) {
  throw Limit_error("tessellate: the edge-length ratios of leaf " + to_string(e) +
                    " need integers of more than 50 bits (the exact tessellation templates use doubles)");
}

// The ratios in rationals: any frame, any span.
std::array<std::int64_t, 3> rational_extent_ratios(const Element& e, const Lattice_frame& frame) {
  std::array<Rational, 3> half;
  for (int axis = 0; axis < 3; ++axis)
    half[static_cast<std::size_t>(axis)] =
        (frame.physical(axis, e.box.max[axis]) - frame.physical(axis, e.box.min[axis])) / 2;
  mpz_class common_denominator = 1;
  for (const auto& h : half) common_denominator = lcm(common_denominator, mpz_class(h.get_den()));
  std::array<mpz_class, 3> n;
  mpz_class g = 0;
  for (std::size_t a = 0; a < 3; ++a) {
    n[a] = half[a].get_num() * (common_denominator / half[a].get_den());
    g = gcd(g, n[a]);
  }
  std::array<std::int64_t, 3> ratios{};
  for (std::size_t a = 0; a < 3; ++a) {
    n[a] /= g;
    if (sgn(n[a]) <= 0 || mpz_sizeinbase(n[a].get_mpz_t(), 2) > 50) throw_wide_ratios(e);
    ratios[a] = n[a].get_si();
  }
  return ratios;
}

Wide gcd_wide(Wide a, Wide b) {
  while (b != 0) a = std::exchange(b, a % b);
  return a;
}

// The ratios in 128-bit integers when the leaf lies in one grid interval per axis with widths of 64-bit
// fractions w_a = p_a / q_a: the half-extents are w_a e_a / 2^(max_depth + 1), proportional to
// p_a e_a (Q / q_a) for Q = lcm(q), and coprime positive integers proportional to a vector are unique, so
// this equals the rational computation. Nothing when an intermediate would pass 2^126.
std::optional<std::array<std::int64_t, 3>> small_extent_ratios(const Element& e, const Lattice_frame& frame) {
  std::array<Lattice_frame::Width, 3> w;
  for (int axis = 0; axis < 3; ++axis) {
    const auto width = frame.interval_width(axis, e.box.min[axis], e.box.max[axis]);
    if (!width) return std::nullopt;
    w[static_cast<std::size_t>(axis)] = *width;
  }
  constexpr Wide limit = Wide{1} << 126;
  Wide q = 1;
  for (const auto& x : w) {
    q = q / gcd_wide(q, x.den) * x.den;
    if (q >= Wide{1} << 62) return std::nullopt;
  }
  std::array<Wide, 3> n{};
  Wide g = 0;
  for (std::size_t a = 0; a < 3; ++a) {
    const Wide scaled = static_cast<Wide>(w[a].num) * (q / w[a].den);  // < 2^63 * 2^62
    const Wide extent = e.box.max[static_cast<int>(a)] - e.box.min[static_cast<int>(a)];
    if (scaled >= limit / extent) return std::nullopt;
    n[a] = scaled * extent;
    g = gcd_wide(g, n[a]);
  }
  std::array<std::int64_t, 3> ratios{};
  for (std::size_t a = 0; a < 3; ++a) {
    n[a] /= g;
    if (n[a] <= 0 || n[a] > (Wide{1} << 50) - 1) throw_wide_ratios(e);
    ratios[a] = static_cast<std::int64_t>(n[a]);
  }
  return ratios;
}

}  // namespace

std::array<std::int64_t, 3> extent_ratios(const Element& e, const Lattice_frame& frame) {
  if (const auto small = small_extent_ratios(e, frame)) return *small;
  return rational_extent_ratios(e, frame);
}

std::array<std::int64_t, 3> reference::extent_ratios(const Element& e, const Lattice_frame& frame) {
  return rational_extent_ratios(e, frame);
}

}  // namespace metree::tessellate
