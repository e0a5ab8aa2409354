#pragma once
// Integer lattice coordinates of mesh points (Section 4.1.2 of the paper).
//
// Every tensor-grid line of an axis has an integer index i; a point at offset r (0 <= r < 2^D) in the
// cell after line i has the lattice coordinate i * 2^D + r, where D is the maximum tree depth. Edge
// midpoints are integer averages as long as no edge is split more than D times, so points are hashed
// and compared exactly as integer triples. Every arithmetic step is overflow-checked.
#include <array>
#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "metree/kernel/number.hpp"

namespace metree {

using Lattice_coordinate = std::int64_t;

struct Lattice_point {
  std::array<Lattice_coordinate, 3> c{};

  Lattice_coordinate operator[](int axis) const { return c[static_cast<std::size_t>(axis)]; }
  Lattice_coordinate& operator[](int axis) { return c[static_cast<std::size_t>(axis)]; }
  friend auto operator<=>(const Lattice_point&, const Lattice_point&) = default;
  // Coordinate by coordinate: the defaulted equality compares the arrays with a call to memcmp (gcc 12),
  // 3 % of a run of `metree mesh` in hash tables and sorted tables of points.
  friend bool operator==(const Lattice_point& a, const Lattice_point& b) {
    return a.c[0] == b.c[0] && a.c[1] == b.c[1] && a.c[2] == b.c[2];
  }
};

std::string to_string(const Lattice_point& p);

/// The default maximal tree depth D: the paper's N_max = 20 "will fit most cases".
inline constexpr int default_max_depth = 20;
/// The largest D supported: leaves room for 2^14 grid lines per axis on either side of 0.
inline constexpr int max_supported_depth = 48;

/// Checked arithmetic: throws Limit_error naming `what` when the result does not fit 64 bits.
Lattice_coordinate checked_add(Lattice_coordinate a, Lattice_coordinate b, const char* what);
Lattice_coordinate checked_mul(Lattice_coordinate a, Lattice_coordinate b, const char* what);

/// The midpoint of two lattice points.
/// \throws Limit_error when a coordinate sum is odd: the edge has been split more often than the
///         lattice resolution allows (raise the maximum depth).
Lattice_point midpoint(const Lattice_point& a, const Lattice_point& b);

/// The tensor grid with its lattice resolution: maps lattice coordinates to exact physical ones.
class Lattice_frame {
 public:
  /// \param lines strictly increasing tensor-grid lines per axis, at least two per axis.
  /// \param max_depth D, in [0, max_supported_depth].
  /// \throws Input_error for lines that are too few or not strictly increasing, Limit_error for a
  ///         depth out of range or more lines than the lattice can index.
  Lattice_frame(std::array<std::vector<Rational>, 3> lines, int max_depth);

  int max_depth() const { return max_depth_; }
  const std::vector<Rational>& lines(int axis) const { return lines_[static_cast<std::size_t>(axis)]; }

  /// The lattice coordinate of grid line `index` plus `offset` / 2^D of the following cell.
  Lattice_coordinate coordinate(int axis, std::int64_t index, std::int64_t offset = 0) const;
  Lattice_point corner(std::int64_t i, std::int64_t j, std::int64_t k) const;

  /// The exact physical coordinate X[i] + (X[i+1] - X[i]) * r / 2^D.
  /// \throws Input_error when `c` lies outside the grid.
  Rational physical(int axis, Lattice_coordinate c) const;
  /// The physical width of the grid interval that holds the lattice span [lo, hi] along an axis, as a
  /// reduced fraction num / den of 64-bit integers; nothing when the span crosses a grid line or the
  /// fraction needs wider integers. A leaf lies in one interval, so its extents scale by this width
  /// alone: the tessellation's extent ratios need no rational arithmetic then.
  struct Width {
    std::int64_t num = 0, den = 1;
  };
  std::optional<Width> interval_width(int axis, Lattice_coordinate lo, Lattice_coordinate hi) const;
  Point_3 physical(const Lattice_point& p) const;

 private:
  std::array<std::vector<Rational>, 3> lines_;
  std::array<std::vector<std::optional<Width>>, 3> widths_;
  int max_depth_;
};

}  // namespace metree
