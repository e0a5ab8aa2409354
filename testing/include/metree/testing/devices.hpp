#pragma once
// Devices written in code for the geometry tests: a region of each shape in one call, and q(p, d) for
// the exact rational p/d.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "metree/geometry/device.hpp"

namespace metree::testing {

inline Rational q(long p, long d = 1) { return make_rational(p, d); }

inline geometry::Region box_region(std::string name, Rational_point lo, Rational_point hi) {
  return geometry::Region{std::move(name), "Silicon", geometry::Box_shape{std::move(lo), std::move(hi)}, {}};
}

inline geometry::Region extrusion_region(std::string name, int axis, Rational from, Rational to,
                                         std::vector<Rational_point_2> polygon) {
  return geometry::Region{std::move(name), "Oxide",
                          geometry::Extrusion_shape{axis, std::move(from), std::move(to), std::move(polygon)}, {}};
}

inline geometry::Region polyhedron_region(std::string name, std::vector<Rational_point> vertices, std::vector<std::vector<int>> faces) {
  return geometry::Region{std::move(name), "Silicon", geometry::Polyhedron_shape{std::move(vertices), std::move(faces)}, {}};
}

}  // namespace metree::testing
