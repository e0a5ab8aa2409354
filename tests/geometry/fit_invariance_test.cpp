// Fitting is invariant under the 48 cube symmetries, under translation by a rational vector and under
// reordering of the regions: the same multiset of macro-elements (region, type, exact physical vertices).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>

#include "metree/geometry/fit.hpp"
#include "metree/testing/generators.hpp"

using namespace metree::element;
using namespace metree::geometry;

namespace metree {
namespace {

Region polyhedron_of(const std::string& name, const Region_shape& shape) {
  const Region_polyhedron p = boundary(shape);
  return Region{name, "Material", Polyhedron_shape{p.vertices, p.faces}, {}};
}

// A small random device: a substrate box, an oxide trapezoid extruded along a random axis on top of it,
// and sometimes a pyramidal tip on the substrate's bottom face.
Device random_device() {
  const long den = *rc::gen::inRange(1L, 4L);
  auto r = [&](long v) { return make_rational(v, den); };
  const int axis = *rc::gen::inRange(0, 3);
  const std::size_t a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
  const long s1 = *rc::gen::inRange(0L, 3L), s2 = *rc::gen::inRange(0L, 3L), top = *rc::gen::inRange(1L, 3L);
  const long h = *rc::gen::inRange(1L, 3L), width = s1 + s2 + top;
  Device d;
  d.regions.push_back(Region{"oxide", "Oxide",
                             Extrusion_shape{axis, 0, 1, {{r(0), r(0)}, {r(width), r(0)}, {r(width - s2), r(h)}, {r(s1), r(h)}}},
                             {}});
  Rational_point lo{0, 0, 0}, hi{1, 1, 1};
  lo[a] = r(0), hi[a] = r(width);
  lo[b] = r(-2), hi[b] = 0;
  d.regions.push_back(Region{"substrate", "Silicon", Box_shape{lo, hi}, {}});
  if (*rc::gen::arbitrary<bool>()) {
    // A square pyramid hanging below the substrate, apex at the centre of its base's square.
    Rational_point apex = lo;
    std::vector<Rational_point> v;
    const std::size_t c = static_cast<std::size_t>(axis);
    for (int k = 0; k < 4; ++k) {
      Rational_point p = lo;
      p[a] = (k == 1 || k == 2) ? r(2) : r(0);
      p[c] = (k >= 2) ? Rational(1) : Rational(0);
      v.push_back(p);
    }
    apex[a] = r(1), apex[c] = make_rational(1, 2), apex[b] = lo[b] - make_rational(1, 2);
    v.push_back(apex);
    Region tip{"tip", "Silicon", Polyhedron_shape{v, {{0, 1, 2, 3}, {0, 4, 1}, {1, 4, 2}, {2, 4, 3}, {3, 4, 0}}}, {}};
    // Orient it outward whatever the axes: a negative volume means the cycles run the other way.
    if (volume(boundary(tip.shape)) < 0)
      for (auto& f : std::get<Polyhedron_shape>(tip.shape).faces) std::reverse(f.begin(), f.end());
    d.regions.push_back(tip);
  }
  return d;
}

// The fit as a sorted list of (region name, type, sorted physical vertices).
using Fingerprint = std::vector<std::tuple<std::string, int, std::vector<Rational_point>>>;

Fingerprint fingerprint(const Device& d, const Macro_grid& g) {
  Fingerprint f;
  for (const auto& m : g.elements) {
    std::vector<Rational_point> v;
    for (const auto& p : vertices(m.element)) {
      const Point_3 x = g.frame.physical(p);
      v.push_back({x.x(), x.y(), x.z()});
    }
    std::sort(v.begin(), v.end());
    f.emplace_back(d.regions[m.region].name, static_cast<int>(m.element.type), std::move(v));
  }
  std::sort(f.begin(), f.end());
  return f;
}

template <typename Map>
Device mapped(const Device& d, Map&& map, bool reverses_orientation) {
  Device out;
  for (const auto& region : d.regions) {
    Region p = polyhedron_of(region.name, region.shape);
    auto& shape = std::get<Polyhedron_shape>(p.shape);
    for (auto& v : shape.vertices) v = map(v);
    if (reverses_orientation)
      for (auto& f : shape.faces) std::reverse(f.begin(), f.end());
    out.regions.push_back(p);
  }
  return out;
}

template <typename Map>
Fingerprint mapped(Fingerprint f, Map&& map) {
  for (auto& [name, type, v] : f) {
    for (auto& p : v) p = map(p);
    std::sort(v.begin(), v.end());
  }
  std::sort(f.begin(), f.end());
  return f;
}

// FIT-SYM: fitting commutes with the 48 cube symmetries x_i -> +-x_p(i).
RC_GTEST_PROP(Fit, CommutesWithCubeSymmetries, ()) {
  const Device d = random_device();
  const Cube_symmetry s = *testing::cube_symmetry();
  auto map = [&](const Rational_point& x) {
    Rational_point y;
    for (int i = 0; i < 3; ++i) {
      const Rational& v = x[static_cast<std::size_t>(s.source_axis(i))];
      y[static_cast<std::size_t>(i)] = s.flips(i) ? Rational(-v) : v;
    }
    return y;
  };
  const Device image = mapped(d, map, s.parity() < 0);
  RC_ASSERT(fingerprint(image, fit_device(image)) == mapped(fingerprint(d, fit_device(d)), map));
}

// FIT-TRANS: fitting commutes with translation by a rational vector.
RC_GTEST_PROP(Fit, CommutesWithRationalTranslation, ()) {
  const Device d = random_device();
  const Rational_point t{*testing::rational(), *testing::rational(), *testing::rational()};
  auto map = [&](const Rational_point& x) {
    return Rational_point{Rational(x[0] + t[0]), Rational(x[1] + t[1]), Rational(x[2] + t[2])};
  };
  const Device image = mapped(d, map, false);
  RC_ASSERT(fingerprint(image, fit_device(image)) == mapped(fingerprint(d, fit_device(d)), map));
}

// FIT-ORDER: the order of the regions does not matter.
RC_GTEST_PROP(Fit, IndependentOfRegionOrder, ()) {
  const Device d = random_device();
  Device shuffled = d;
  std::vector<std::size_t> permutation(d.regions.size());
  for (std::size_t i = 0; i < permutation.size(); ++i) permutation[i] = i;
  const int rotation = *rc::gen::inRange(0, static_cast<int>(permutation.size()));
  std::rotate(permutation.begin(), permutation.begin() + rotation, permutation.end());
  if (*rc::gen::arbitrary<bool>()) std::reverse(permutation.begin(), permutation.end());
  for (std::size_t i = 0; i < permutation.size(); ++i) shuffled.regions[i] = d.regions[permutation[i]];
  RC_ASSERT(fingerprint(shuffled, fit_device(shuffled)) == fingerprint(d, fit_device(d)));
}

}  // namespace
}  // namespace metree
