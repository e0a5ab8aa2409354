#pragma once
// Axis sets and the 48 symmetries of the cube (signed permutations of the coordinate axes).
//
// A symmetry s acts on unit-cube coordinates t as  s(t)_i = t_{p(i)}  or  1 - t_{p(i)}  (when axis i
// is flipped): global axis i takes its value from local axis p(i). It acts the same way on the
// eight corners of any axis-aligned box (corner bit i = upper end along axis i), on axis sets and,
// as a signed permutation  x_i -> +-x_{p(i)},  on the integer lattice.
#include <array>
#include <cstdint>
#include <string>

#include "metree/kernel/lattice.hpp"

namespace metree::element {

/// A set of coordinate axes, bit i for axis i (0 = x or u, 1 = y or v, 2 = z or w).
class Axis_set {
 public:
  constexpr Axis_set() = default;
  constexpr explicit Axis_set(unsigned bits) : bits_(static_cast<std::uint8_t>(bits & 7u)) {}
  static constexpr Axis_set all() { return Axis_set(7); }
  static constexpr Axis_set of(int axis) { return Axis_set(1u << axis); }

  constexpr unsigned bits() const { return bits_; }
  constexpr bool contains(int axis) const { return (bits_ >> axis) & 1u; }
  constexpr bool is_empty() const { return bits_ == 0; }
  constexpr bool includes(Axis_set other) const { return (bits_ & other.bits_) == other.bits_; }
  constexpr int size() const { return (bits_ & 1) + ((bits_ >> 1) & 1) + ((bits_ >> 2) & 1); }
  constexpr Axis_set operator|(Axis_set o) const { return Axis_set(bits_ | o.bits_); }
  constexpr friend bool operator==(Axis_set, Axis_set) = default;

  /// "{x,z}" with `names` "xyz", "{u,v}" with "uvw".
  std::string to_string(const char* names = "xyz") const;

 private:
  std::uint8_t bits_ = 0;
};

/// A bit set of the eight corners of a box (corner c has bit i set iff it is at the upper end along i).
using Corner_mask = std::uint8_t;

inline constexpr int cube_symmetry_count = 48;

class Cube_symmetry {
 public:
  /// The six permutations of (0, 1, 2) in lexicographic order.
  static constexpr std::array<std::array<std::uint8_t, 3>, 6> permutations{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};

  constexpr Cube_symmetry() = default;
  /// index = 8 * (permutation number) + (flip bits); 0 is the identity.
  static constexpr Cube_symmetry from_index(int index) { return Cube_symmetry(static_cast<std::uint8_t>(index)); }
  static constexpr Cube_symmetry from(std::array<std::uint8_t, 3> permutation, unsigned flips) {
    for (int p = 0; p < 6; ++p)
      if (permutations[static_cast<std::size_t>(p)] == permutation)
        return from_index(8 * p + static_cast<int>(flips & 7u));
    return {};  // not reached for a permutation of (0, 1, 2)
  }

  constexpr int index() const { return index_; }
  /// p(i): the local axis that global axis i takes its value from.
  constexpr int source_axis(int i) const { return permutations[index_ / 8u][static_cast<std::size_t>(i)]; }
  constexpr bool flips(int i) const { return (index_ >> i) & 1u; }
  /// +1 for rotations, -1 for reflections.
  constexpr int parity() const {
    constexpr int permutation_sign[6] = {1, -1, -1, 1, 1, -1};
    const int flip_count = flips(0) + flips(1) + flips(2);
    return permutation_sign[index_ / 8u] * (flip_count % 2 == 0 ? 1 : -1);
  }

  /// (this o inner)(t) = this(inner(t)).
  constexpr Cube_symmetry compose(Cube_symmetry inner) const {
    std::array<std::uint8_t, 3> p{};
    unsigned f = 0;
    for (int i = 0; i < 3; ++i) {
      p[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(inner.source_axis(source_axis(i)));
      if (flips(i) != inner.flips(source_axis(i))) f |= 1u << i;
    }
    return from(p, f);
  }
  constexpr Cube_symmetry inverse() const {
    std::array<std::uint8_t, 3> p{};
    unsigned f = 0;
    for (int i = 0; i < 3; ++i) {
      p[static_cast<std::size_t>(source_axis(i))] = static_cast<std::uint8_t>(i);
      if (flips(i)) f |= 1u << source_axis(i);
    }
    return from(p, f);
  }

  constexpr int apply_to_corner(int corner) const {
    int image = 0;
    for (int i = 0; i < 3; ++i)
      if ((((corner >> source_axis(i)) & 1) != 0) != flips(i)) image |= 1 << i;
    return image;
  }
  constexpr Corner_mask apply_to_corners(Corner_mask mask) const {
    unsigned image = 0;
    for (int c = 0; c < 8; ++c)
      if ((mask >> c) & 1u) image |= 1u << apply_to_corner(c);
    return static_cast<Corner_mask>(image);
  }
  /// Local axes to global axes: { i : p(i) in local }.
  constexpr Axis_set push_axes(Axis_set local) const {
    unsigned bits = 0;
    for (int i = 0; i < 3; ++i)
      if (local.contains(source_axis(i))) bits |= 1u << i;
    return Axis_set(bits);
  }
  /// Global axes to local axes: { p(i) : i in global }.
  constexpr Axis_set pull_axes(Axis_set global) const { return inverse().push_axes(global); }

  /// The signed permutation of the lattice: x_i -> x_{p(i)}, negated where axis i is flipped.
  Lattice_point apply_to_lattice(const Lattice_point& x) const;

  /// E.g. "(x,y,z) <- (u,1-w,v)".
  std::string to_string() const;

  constexpr friend bool operator==(Cube_symmetry, Cube_symmetry) = default;

 private:
  constexpr explicit Cube_symmetry(std::uint8_t index) : index_(index) {}
  std::uint8_t index_ = 0;
};

}  // namespace metree::element
