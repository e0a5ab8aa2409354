// The boundary polyhedra of boxes and extrusions: planar faces, counter-clockwise seen from outside,
// for every extrusion axis and either polygon orientation.
#include <gtest/gtest.h>

#include <algorithm>

#include "metree/geometry/device.hpp"

namespace metree {
namespace {

using Vec = std::array<Rational, 3>;
Vec sub(const Rational_point& a, const Rational_point& b) {
  return {Rational(a[0] - b[0]), Rational(a[1] - b[1]), Rational(a[2] - b[2])};
}
Vec cross(const Vec& a, const Vec& b) {
  return {Rational(a[1] * b[2] - a[2] * b[1]), Rational(a[2] * b[0] - a[0] * b[2]), Rational(a[0] * b[1] - a[1] * b[0])};
}
Rational dot(const Vec& a, const Vec& b) { return Rational(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]); }

// Newell's normal of a planar polygon: its direction follows the cycle's orientation.
Vec newell_normal(const Region_polyhedron& p, const std::vector<int>& face) {
  Vec n{0, 0, 0};
  for (std::size_t i = 0; i < face.size(); ++i) {
    const auto& u = p.vertices[static_cast<std::size_t>(face[i])];
    const auto& v = p.vertices[static_cast<std::size_t>(face[(i + 1) % face.size()])];
    const Vec c = cross(Vec{u[0], u[1], u[2]}, Vec{v[0], v[1], v[2]});
    for (std::size_t k = 0; k < 3; ++k) n[k] += c[k];
  }
  return n;
}

void expect_outward(const Region_polyhedron& p) {
  for (const auto& face : p.faces) {
    const Vec n = newell_normal(p, face);
    ASSERT_FALSE(n[0] == 0 && n[1] == 0 && n[2] == 0);
    const auto& origin = p.vertices[static_cast<std::size_t>(face[0])];
    bool some_inside = false;
    for (const auto& v : p.vertices) {
      const Rational side = dot(n, sub(v, origin));
      EXPECT_LE(side, 0) << "a face does not point outward";
      some_inside = some_inside || side < 0;
    }
    for (int i : face) EXPECT_EQ(dot(n, sub(p.vertices[static_cast<std::size_t>(i)], origin)), 0) << "non-planar face";
    EXPECT_TRUE(some_inside);
  }
}

TEST(Boundary, BoxFacesPointOutward) {
  const auto p = boundary(Box_shape{{0, 0, -1}, {2, 1, 0}});
  EXPECT_EQ(p.vertices.size(), 8u);
  EXPECT_EQ(p.faces.size(), 6u);
  expect_outward(p);
}

TEST(Boundary, ExtrusionFacesPointOutwardForEveryAxisAndOrientation) {
  // The bird's beak of the device-file example, (x, z) for axis y, and its reverse.
  std::vector<std::array<Rational, 2>> polygon{{0, 0}, {make_rational(1, 2), 0}, {make_rational(3, 5), make_rational(1, 10)}, {0, make_rational(1, 10)}};
  for (int axis = 0; axis < 3; ++axis)
    for (bool reversed : {false, true}) {
      auto q = polygon;
      if (reversed) std::reverse(q.begin(), q.end());
      const auto p = boundary(Extrusion_shape{axis, 0, 1, q});
      EXPECT_EQ(p.vertices.size(), 8u);
      EXPECT_EQ(p.faces.size(), 6u);
      SCOPED_TRACE("axis " + std::to_string(axis) + (reversed ? " reversed" : ""));
      expect_outward(p);
    }
}

}  // namespace
}  // namespace metree
