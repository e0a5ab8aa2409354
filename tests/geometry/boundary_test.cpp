// The boundary polyhedra of boxes and extrusions: planar faces, counter-clockwise seen from outside,
// for every extrusion axis and either polygon orientation.
#include <gtest/gtest.h>

#include <algorithm>

#include "metree/geometry/device.hpp"
#include "metree/kernel/vector.hpp"

using namespace metree::geometry;

namespace metree {
namespace {

using Vec = Rational_point;

Vec newell_normal(const Region_polyhedron& p, const std::vector<int>& face) {
  std::vector<Rational_point> polygon;
  for (const int i : face) polygon.push_back(p.vertices[static_cast<std::size_t>(i)]);
  return polygon_normal(polygon);
}

void expect_outward(const Region_polyhedron& p) {
  for (const auto& face : p.faces) {
    const Vec n = newell_normal(p, face);
    ASSERT_FALSE(n[0] == 0 && n[1] == 0 && n[2] == 0);
    const auto& origin = p.vertices[static_cast<std::size_t>(face[0])];
    bool some_inside = false;
    for (const auto& v : p.vertices) {
      const Rational side = dot(n, subtract(v, origin));
      EXPECT_LE(side, 0) << "a face does not point outward";
      some_inside = some_inside || side < 0;
    }
    for (int i : face) EXPECT_EQ(dot(n, subtract(p.vertices[static_cast<std::size_t>(i)], origin)), 0) << "non-planar face";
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
