#pragma once
// Refinement test cases: a Forest_case (forest_generators.hpp) placed on a tensor grid with random
// rational lines, so that its elements have physical, anisotropic sizes, with a Device that names its
// regions, and an independent evaluation of what the criteria of docs/refinement.md ask for.
#include <rapidcheck.h>

#include <cmath>
#include <optional>

#include "metree/testing/forest_generators.hpp"
#include "metree/forest.hpp"

namespace metree::testing {
using namespace metree::element;
using namespace metree::geometry;
using namespace metree::forest;


struct Refinement_case {
  Forest_case forest_case;
  Device device;
  Macro_grid grid;
};

/// Three lines per axis (the cases span at most two cubes): 0, then two random positive steps in
/// [1/8, 4] with denominators up to 8.
inline rc::Gen<std::array<std::vector<Rational>, 3>> grid_lines() {
  const auto step = rc::gen::apply([](int p, int q) { return make_rational(p, q); }, rc::gen::inRange(1, 33),
                                   rc::gen::inRange(1, 9));
  return rc::gen::apply(
      [](std::array<Rational, 6> s) {
        std::array<std::vector<Rational>, 3> lines;
        for (std::size_t k = 0; k < 3; ++k) lines[k] = {Rational(0), s[2 * k], s[2 * k] + s[2 * k + 1]};
        return lines;
      },
      rc::gen::apply([](Rational a, Rational b, Rational c, Rational d, Rational e, Rational f) {
        return std::array<Rational, 6>{a, b, c, d, e, f};
      }, step, step, step, step, step, step));
}

inline Refinement_case make_refinement_case(Forest_case c, std::array<std::vector<Rational>, 3> lines) {
  std::vector<Macro_element> elements;
  for (const auto& root : c.roots) elements.push_back({root.element, root.region});
  Device device;
  device.name = "case";
  std::uint32_t regions = 0;
  for (const auto& root : c.roots) regions = std::max(regions, root.region + 1);
  for (std::uint32_t i = 0; i < regions; ++i)
    device.regions.push_back(Region{"r" + std::to_string(i), "Silicon", Box_shape{}, {}});
  // forest_cube_side = 2^20: lattice resolution 20.
  return Refinement_case{std::move(c), std::move(device), Macro_grid{Lattice_frame(std::move(lines), 20), std::move(elements), 0}};
}

inline rc::Gen<Refinement_case> refinement_case() {
  return rc::gen::apply(make_refinement_case, forest_case(), grid_lines());
}

inline Forest forest_of(const Refinement_case& c) { return Forest(c.forest_case.roots); }

/// A length in [1/16, 2] with a small denominator.
inline rc::Gen<Rational> small_length() {
  return rc::gen::apply([](int p, int q) { return make_rational(p, q); }, rc::gen::inRange(1, 17), rc::gen::inRange(8, 17));
}

/// A size limit in [1/2, 4]: with grid steps of at most 4 a leaf is split at most 3 times per axis.
inline rc::Gen<Rational> limit_length() {
  return rc::gen::map(rc::gen::inRange(4, 33), [](int p) { return make_rational(p, 8); });
}

inline rc::Gen<Axis_lengths> optional_lengths(rc::Gen<Rational> length = limit_length()) {
  return rc::gen::apply(
      [](const rc::Maybe<Rational>& a, const rc::Maybe<Rational>& b, const rc::Maybe<Rational>& c) {
        const auto optional = [](const rc::Maybe<Rational>& m) { return m ? std::optional<Rational>(*m) : std::nullopt; };
        return Axis_lengths{optional(a), optional(b), optional(c)};
      },
      rc::gen::maybe(length), rc::gen::maybe(length), rc::gen::maybe(length));
}

/// The physical box of a node, computed from the frame's lines directly (not with Refinement_criteria).
struct Physical_box {
  Rational_point min, max;
  Rational extent(std::size_t k) const { return max[k] - min[k]; }
};

inline Physical_box physical_box(const Lattice_frame& frame, const Element& e) {
  Physical_box b;
  for (int k = 0; k < 3; ++k) {
    b.min[static_cast<std::size_t>(k)] = frame.physical(k, e.box.min[k]);
    b.max[static_cast<std::size_t>(k)] = frame.physical(k, e.box.max[k]);
  }
  return b;
}

}  // namespace metree::testing
