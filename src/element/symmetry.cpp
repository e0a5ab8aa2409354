#include "metree/element/symmetry.hpp"

namespace metree::element {

std::string Axis_set::to_string(const char* names) const {
  std::string s = "{";
  for (int axis = 0; axis < 3; ++axis)
    if (contains(axis)) {
      if (s.size() > 1) s += ",";
      s += names[axis];
    }
  return s + "}";
}

Lattice_point Cube_symmetry::apply_to_lattice(const Lattice_point& x) const {
  Lattice_point image;
  for (int i = 0; i < 3; ++i) {
    const Lattice_coordinate v = x[source_axis(i)];
    // -INT64_MIN does not exist: refuse it rather than wrap around.
    image[i] = flips(i) ? checked_mul(v, -1, "cube symmetry") : v;
  }
  return image;
}

std::string Cube_symmetry::to_string() const {
  static constexpr const char* local = "uvw";
  std::string s = "(x,y,z) <- (";
  for (int i = 0; i < 3; ++i) {
    if (i > 0) s += ",";
    if (flips(i)) s += "1-";
    s += local[source_axis(i)];
  }
  return s + ")";
}

}  // namespace metree::element
