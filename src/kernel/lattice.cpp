#include "metree/kernel/lattice.hpp"

#include "metree/kernel/errors.hpp"

namespace metree {

std::string to_string(const Lattice_point& p) {
  // Appended piece by piece: gcc 12 at -O3 reports a false -Wrestrict for "(" + std::to_string(...).
  std::string s = "(";
  for (int axis = 0; axis < 3; ++axis) {
    if (axis > 0) s += ", ";
    s += std::to_string(p[axis]);
  }
  s += ")";
  return s;
}

Lattice_coordinate checked_add(Lattice_coordinate a, Lattice_coordinate b, const char* what) {
  Lattice_coordinate r = 0;
  if (__builtin_add_overflow(a, b, &r))
    throw Limit_error(std::string("lattice coordinate overflow in ") + what + ": " + std::to_string(a) + " + " +
                      std::to_string(b) + " does not fit 64 bits (lower the maximum depth or the number of grid lines)");
  return r;
}

Lattice_coordinate checked_mul(Lattice_coordinate a, Lattice_coordinate b, const char* what) {
  Lattice_coordinate r = 0;
  if (__builtin_mul_overflow(a, b, &r))
    throw Limit_error(std::string("lattice coordinate overflow in ") + what + ": " + std::to_string(a) + " * " +
                      std::to_string(b) + " does not fit 64 bits (lower the maximum depth or the number of grid lines)");
  return r;
}

Lattice_point midpoint(const Lattice_point& a, const Lattice_point& b) {
  Lattice_point m;
  for (int axis = 0; axis < 3; ++axis) {
    if ((a[axis] & 1) != (b[axis] & 1))
      throw Limit_error("maximum depth reached: the midpoint of " + to_string(a) + " and " + to_string(b) +
                        " is not on the lattice; an edge would be split more often than the maximum depth "
                        "allows (raise --max-depth)");
    // Same parity r: (a - r) / 2 + (b - r) / 2 + r is exact and cannot overflow, unlike (a + b) / 2.
    const Lattice_coordinate r = a[axis] & 1;
    m[axis] = (a[axis] - r) / 2 + (b[axis] - r) / 2 + r;
  }
  return m;
}

Lattice_frame::Lattice_frame(std::array<std::vector<Rational>, 3> lines, int max_depth)
    : lines_(std::move(lines)), max_depth_(max_depth) {
  if (max_depth < 0 || max_depth > max_supported_depth)
    throw Limit_error("maximum depth " + std::to_string(max_depth) + " is outside the supported range 0.." +
                      std::to_string(max_supported_depth));
  static constexpr const char* axis_names[] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    const auto& l = lines_[static_cast<std::size_t>(axis)];
    if (l.size() < 2)
      throw Input_error(std::string("tensor grid along ") + axis_names[axis] + " needs at least two lines, has " +
                        std::to_string(l.size()));
    for (std::size_t i = 1; i < l.size(); ++i)
      if (!(l[i - 1] < l[i]))
        throw Input_error(std::string("tensor grid lines along ") + axis_names[axis] + " are not strictly increasing at line " +
                          std::to_string(i) + ": " + to_exact_string(l[i - 1]) + " then " + to_exact_string(l[i]));
    // Every lattice coordinate of the grid, the last line included, must fit 64 bits.
    checked_mul(static_cast<Lattice_coordinate>(l.size() - 1), Lattice_coordinate{1} << max_depth, "tensor grid");
    auto& widths = widths_[static_cast<std::size_t>(axis)];
    for (std::size_t i = 1; i < l.size(); ++i) {
      const Rational w = l[i] - l[i - 1];  // canonical: reduced, positive denominator
      if (w.get_num().fits_slong_p() && w.get_den().fits_slong_p())
        widths.push_back(Width{w.get_num().get_si(), w.get_den().get_si()});
      else
        widths.emplace_back();
    }
  }
}

std::optional<Lattice_frame::Width> Lattice_frame::interval_width(int axis, Lattice_coordinate lo, Lattice_coordinate hi) const {
  const auto& widths = widths_[static_cast<std::size_t>(axis)];
  const Lattice_coordinate unit = Lattice_coordinate{1} << max_depth_;
  if (lo < 0 || hi <= lo) return std::nullopt;
  const Lattice_coordinate interval = lo / unit;
  // hi may be the interval's upper line, which belongs to the next interval's index.
  if ((hi - 1) / unit != interval || static_cast<std::size_t>(interval) >= widths.size()) return std::nullopt;
  return widths[static_cast<std::size_t>(interval)];
}

Lattice_coordinate Lattice_frame::coordinate(int axis, std::int64_t index, std::int64_t offset) const {
  const auto cells = static_cast<std::int64_t>(lines(axis).size()) - 1;
  const Lattice_coordinate unit = Lattice_coordinate{1} << max_depth_;
  if (index < 0 || index > cells || offset < 0 || offset >= unit || (index == cells && offset != 0))
    throw Input_error("grid position (line " + std::to_string(index) + ", offset " + std::to_string(offset) +
                      ") is outside the tensor grid along axis " + std::to_string(axis));
  return checked_add(checked_mul(index, unit, "grid line"), offset, "grid offset");
}

Lattice_point Lattice_frame::corner(std::int64_t i, std::int64_t j, std::int64_t k) const {
  return Lattice_point{{coordinate(0, i), coordinate(1, j), coordinate(2, k)}};
}

Rational Lattice_frame::physical(int axis, Lattice_coordinate c) const {
  const auto& l = lines(axis);
  const Lattice_coordinate unit = Lattice_coordinate{1} << max_depth_;
  const auto cells = static_cast<Lattice_coordinate>(l.size()) - 1;
  if (c < 0 || c > cells * unit)
    throw Input_error("lattice coordinate " + std::to_string(c) + " lies outside the tensor grid along axis " +
                      std::to_string(axis));
  const Lattice_coordinate index = c / unit;  // c >= 0: truncation is the floor
  const Lattice_coordinate offset = c % unit;
  const auto i = static_cast<std::size_t>(index);
  if (offset == 0) return l[i];
  return Rational(l[i] + (l[i + 1] - l[i]) * make_rational(offset, unit));
}

Point_3 Lattice_frame::physical(const Lattice_point& p) const {
  return Point_3(physical(0, p[0]), physical(1, p[1]), physical(2, p[2]));
}

}  // namespace metree
