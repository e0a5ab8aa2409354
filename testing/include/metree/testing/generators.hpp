#pragma once
// RapidCheck generators shared by the stage tests. They build valid values directly (no filtering),
// cover the extremes the brief asks for (aspect ratios far beyond 1:10^6, coordinates up to 2^50
// lattice units) and shrink towards small, canonical cases.
#include <rapidcheck.h>

#include <string>

#include "metree/element.hpp"
#include "metree/geometry/device.hpp"
#include "metree/kernel.hpp"

namespace metree::testing {
using namespace metree::element;
using namespace metree::geometry;


/// A value in [lo, hi), uniform at every size, shrinking towards lo. For categorical choices (a shape,
/// an orientation, a symmetry, an axis set): rc::gen::inRange scales its range with the size, so below
/// size 100 its last value never appears - the three-pyramid forests and the axis set {x,y,z} were
/// never generated that way.
template <class T>
rc::Gen<T> uniform_in_range(T lo, T hi) {
  return rc::gen::resize(100, rc::gen::inRange(lo, hi));
}

inline rc::Gen<Element_type> element_type() {
  return rc::gen::element(Element_type::brick, Element_type::prism, Element_type::pyramid);
}

inline rc::Gen<Axis_set> nonempty_axis_set() {
  return rc::gen::map(uniform_in_range(1u, 8u), [](unsigned bits) { return Axis_set(bits); });
}

inline rc::Gen<Cube_symmetry> cube_symmetry() {
  return rc::gen::map(uniform_in_range(0, cube_symmetry_count), [](int i) { return Cube_symmetry::from_index(i); });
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
        uniform_in_range(0, orientation_count(type)), lattice_box(min_exponent));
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


// ---- Devices (geometry stage) ----------------------------------------------------------------------
// Valid devices built directly: regions touch but never overlap, every face contains an axis direction.
// Coordinates are small rationals p/q (q <= 4) so that the tensor grids stay small; they shrink towards
// integers and fewer regions.

/// A rational p/q with 0 < p <= max_numerator and q in 1..4.
inline rc::Gen<Rational> small_positive_rational(long max_numerator = 6) {
  return rc::gen::apply([](long p, long q) { return make_rational(p, q); }, rc::gen::inRange(1L, max_numerator + 1),
                        rc::gen::inRange(1L, 5L));
}

/// Strictly increasing cut coordinates: a random start and count - 1 positive steps.
inline rc::Gen<std::vector<Rational>> increasing_rationals(int count) {
  return rc::gen::exec([count] {
    std::vector<Rational> cuts{make_rational(*rc::gen::inRange(-4L, 5L), *rc::gen::inRange(1L, 5L))};
    for (int i = 1; i < count; ++i) cuts.push_back(Rational(cuts.back() + *small_positive_rational(4)));
    return cuts;
  });
}

/// Random boxes on random rational coordinates: a block of 1-3 x 1-3 x 1-3 cells between random cut
/// planes; each cell is a box region of its own or left empty (at least one region).
inline rc::Gen<Device> box_device() {
  return rc::gen::exec([] {
    std::array<std::vector<Rational>, 3> cuts;
    for (auto& c : cuts) c = *increasing_rationals(*rc::gen::inRange(2, 5));
    Device d;
    d.name = "boxes";
    for (std::size_t i = 0; i + 1 < cuts[0].size(); ++i)
      for (std::size_t j = 0; j + 1 < cuts[1].size(); ++j)
        for (std::size_t k = 0; k + 1 < cuts[2].size(); ++k) {
          const bool empty = (i + j + k) > 0 && *rc::gen::weightedElement<bool>({{1, true}, {3, false}});
          if (empty) continue;
          d.regions.push_back(Region{"b" + std::to_string(d.regions.size()), "Silicon",
                                     Box_shape{{cuts[0][i], cuts[1][j], cuts[2][k]}, {cuts[0][i + 1], cuts[1][j + 1], cuts[2][k + 1]}},
                                     {}});
        }
    return d;
  });
}

/// A substrate box with an oxide trapezoid extruded along a random axis on top of it (two independently
/// slanted sides), and optionally a box that abuts the extrusion's end face (it adds grid planes across
/// the extrusion axis) and a box that fills the gap beside one slanted side (two regions meet on a
/// slanted face).
inline rc::Gen<Device> slanted_extrusion_device() {
  return rc::gen::exec([] {
    const long den = *rc::gen::inRange(1L, 4L);
    auto r = [den](long v) { return make_rational(v, den); };
    const int axis = *rc::gen::inRange(0, 3);
    const std::size_t c = static_cast<std::size_t>(axis);
    const std::size_t a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;  // the polygon's plane: (a, b), b is "up"
    const long s1 = *rc::gen::inRange(0L, 3L), s2 = *rc::gen::inRange(0L, 3L), top = *rc::gen::inRange(1L, 3L);
    const long h = *rc::gen::inRange(1L, 3L), width = s1 + s2 + top, length = *rc::gen::inRange(1L, 3L);
    Device d;
    d.name = "extrusion";
    d.regions.push_back(Region{"oxide", "Oxide",
                               Extrusion_shape{axis, 0, r(length), {{r(0), r(0)}, {r(width), r(0)}, {r(width - s2), r(h)}, {r(s1), r(h)}}},
                               {}});
    Rational_point lo{0, 0, 0}, hi{0, 0, 0};
    lo[a] = r(0), hi[a] = r(width), lo[b] = r(-2), hi[b] = 0, lo[c] = 0, hi[c] = r(length);
    d.regions.push_back(Region{"substrate", "Silicon", Box_shape{lo, hi}, {}});
    if (*rc::gen::arbitrary<bool>()) {
      // Abutting the end face c = length: a box over part of the polygon's bounding rectangle.
      Rational_point blo{0, 0, 0}, bhi{0, 0, 0};
      blo[a] = r(*rc::gen::inRange(0L, width)), bhi[a] = r(width), blo[b] = 0, bhi[b] = r(*rc::gen::inRange(1L, h + 1));
      blo[c] = r(length), bhi[c] = r(length + 1);
      d.regions.push_back(Region{"end", "Oxide", Box_shape{blo, bhi}, {}});
    }
    if (s2 > 0 && *rc::gen::arbitrary<bool>()) {
      // Filling the wedge beside the second slanted side: the polygon (width, 0) (width, h) (width - s2, h).
      d.regions.push_back(Region{"wedge", "Nitride",
                                 Extrusion_shape{axis, 0, r(length), {{r(width), r(0)}, {r(width), r(h)}, {r(width - s2), r(h)}}},
                                 {}});
    }
    return d;
  });
}

/// A substrate box with a pyramidal tip on its top face: a rectangular base and an apex at a random
/// rational point over the base's interior, so that two families of slanted faces (normals (0, *, *) and
/// (*, 0, *)) meet along the four lateral edges; optionally a low box beside the tip whose top plane cuts
/// the slanted faces (the grid closure then has crossings to insert, and may reach its limit).
inline rc::Gen<Device> pyramid_device() {
  return rc::gen::exec([] {
    const long den = *rc::gen::inRange(1L, 4L);
    auto r = [den](long v) { return make_rational(v, den); };
    const long x0 = *rc::gen::inRange(0L, 3L), wx = *rc::gen::inRange(2L, 5L), y0 = *rc::gen::inRange(0L, 3L),
               wy = *rc::gen::inRange(2L, 5L);
    const long ax = x0 + *rc::gen::inRange(1L, wx), ay = y0 + *rc::gen::inRange(1L, wy), h = *rc::gen::inRange(1L, 4L);
    const long margin = *rc::gen::inRange(0L, 3L);
    Device d;
    d.name = "pyramid";
    d.regions.push_back(Region{"substrate", "Silicon",
                               Box_shape{{r(x0 - margin), r(y0), r(-2)}, {r(x0 + wx + margin), r(y0 + wy), 0}}, {}});
    const Rational_point p0{r(x0), r(y0), 0}, p1{r(x0 + wx), r(y0), 0}, p2{r(x0 + wx), r(y0 + wy), 0}, p3{r(x0), r(y0 + wy), 0};
    const Rational_point apex{r(ax), r(ay), r(h)};
    d.regions.push_back(Region{"tip", "Silicon",
                               Polyhedron_shape{{p0, p1, p2, p3, apex}, {{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}}}, {}});
    if (margin > 0 && *rc::gen::arbitrary<bool>()) {
      // A low oxide box on the substrate beside the tip, x in [x0 + wx, x0 + wx + margin].
      d.regions.push_back(Region{"oxide", "Oxide",
                                 Box_shape{{r(x0 + wx), r(y0), 0}, {r(x0 + wx + margin), r(y0 + wy), make_rational(*rc::gen::inRange(1L, 2 * h), 2 * den)}},
                                 {}});
    }
    return d;
  });
}

/// Any of the three device families above.
inline rc::Gen<Device> fittable_device() { return rc::gen::oneOf(box_device(), slanted_extrusion_device(), pyramid_device()); }

}  // namespace metree::testing

namespace rc {
template <>
struct Arbitrary<metree::element::Element> {
  static Gen<metree::element::Element> arbitrary() { return metree::testing::element(); }
};
}  // namespace rc

// Readable counterexamples: RapidCheck finds showValue by argument-dependent lookup, so each lives in
// its type's namespace.
namespace metree::element {
inline void showValue(const Element& e, std::ostream& os) { os << to_string(e); }
inline void showValue(Axis_set a, std::ostream& os) { os << a.to_string(); }
inline void showValue(Cube_symmetry s, std::ostream& os) { os << s.to_string(); }
inline void showValue(const Lattice_box& b, std::ostream& os) { os << metree::to_string(b.min) << " - " << metree::to_string(b.max); }
}  // namespace metree::element

namespace metree::geometry {
inline void showValue(const Device& d, std::ostream& os) {
  auto q = [](const Rational& r) { return to_exact_string(r); };
  os << "device '" << d.name << "':";
  for (const auto& r : d.regions) {
    os << "\n  " << r.name << ": ";
    if (const auto* b = std::get_if<Box_shape>(&r.shape)) {
      os << "box " << to_exact_string(b->min) << " - " << to_exact_string(b->max);
    } else if (const auto* e = std::get_if<Extrusion_shape>(&r.shape)) {
      os << "extrude axis " << e->axis << " from " << q(e->from) << " to " << q(e->to) << " polygon";
      for (const auto& p : e->polygon) os << " " << to_exact_string(p);
    } else {
      const auto& p = std::get<Polyhedron_shape>(r.shape);
      os << "polyhedron";
      for (const auto& v : p.vertices) os << " " << to_exact_string(v);
    }
  }
}
}  // namespace metree::geometry
