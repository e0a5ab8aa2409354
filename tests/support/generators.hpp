#pragma once
// RapidCheck generators shared by the stage tests. They build valid values directly (no filtering),
// cover the extremes the brief asks for (aspect ratios far beyond 1:10^6, coordinates up to 2^50
// lattice units) and shrink towards small, canonical cases.
#include <rapidcheck.h>

#include <string>

#include "metree/element.hpp"
#include "metree/kernel.hpp"

namespace metree::testing {

inline rc::Gen<Element_type> element_type() {
  return rc::gen::element(Element_type::brick, Element_type::prism, Element_type::pyramid);
}

inline rc::Gen<Axis_set> nonempty_axis_set() {
  return rc::gen::map(rc::gen::inRange(1u, 8u), [](unsigned bits) { return Axis_set(bits); });
}

inline rc::Gen<Cube_symmetry> cube_symmetry() {
  return rc::gen::map(rc::gen::inRange(0, cube_symmetry_count), [](int i) { return Cube_symmetry::from_index(i); });
}

/// A lattice box whose extents are m * 2^k (m in 1..15, k in min_exponent..40), so that it can be
/// halved at least min_exponent times along every axis; its lower corner anywhere in +-2^50.
inline rc::Gen<Lattice_box> lattice_box(int min_exponent = 6) {
  const auto extent = rc::gen::apply(
      [](Lattice_coordinate m, int k) { return m << k; }, rc::gen::inRange<Lattice_coordinate>(1, 16),
      rc::gen::inRange(min_exponent, 41));
  // Magnitude and sign separately, so that counterexamples shrink towards the origin.
  const auto coordinate = rc::gen::apply([](Lattice_coordinate magnitude, bool negative) { return negative ? -magnitude : magnitude; },
                                         rc::gen::inRange<Lattice_coordinate>(0, Lattice_coordinate{1} << 50),
                                         rc::gen::arbitrary<bool>());
  return rc::gen::apply(
      [](Lattice_coordinate x, Lattice_coordinate y, Lattice_coordinate z, Lattice_coordinate ex,
         Lattice_coordinate ey, Lattice_coordinate ez) {
        return Lattice_box{Lattice_point{{x, y, z}}, Lattice_point{{x + ex, y + ey, z + ez}}};
      },
      coordinate, coordinate, coordinate, extent, extent, extent);
}

inline rc::Gen<Element> element(int min_exponent = 6) {
  return rc::gen::mapcat(element_type(), [min_exponent](Element_type type) {
    return rc::gen::apply(
        [type](int orientation, Lattice_box box) {
          return Element{type, static_cast<std::uint8_t>(orientation), box};
        },
        // Uniform over the orientations at every size, shrinking towards orientation 0.
        rc::gen::resize(100, rc::gen::inRange(0, orientation_count(type))), lattice_box(min_exponent));
  });
}

/// A positive rational between 10^-6 and 10^6 (numerator and denominator up to 10^6).
inline rc::Gen<Rational> positive_rational() {
  return rc::gen::apply([](long p, long q) { return make_rational(p, q); }, rc::gen::inRange(1L, 1000001L),
                        rc::gen::inRange(1L, 1000001L));
}

inline rc::Gen<Rational> rational() {
  return rc::gen::apply([](long p, long q) { return make_rational(p, q); }, rc::gen::inRange(-1000000L, 1000001L),
                        rc::gen::inRange(1L, 1000001L));
}

}  // namespace metree::testing

namespace rc {
template <>
struct Arbitrary<metree::Element> {
  static Gen<metree::Element> arbitrary() { return metree::testing::element(); }
};
}  // namespace rc

// Readable counterexamples.
namespace metree {
inline void showValue(const Element& e, std::ostream& os) { os << to_string(e); }
inline void showValue(Axis_set a, std::ostream& os) { os << a.to_string(); }
inline void showValue(Cube_symmetry s, std::ostream& os) { os << s.to_string(); }
inline void showValue(const Lattice_box& b, std::ostream& os) { os << to_string(b.min) << " - " << to_string(b.max); }
}  // namespace metree
