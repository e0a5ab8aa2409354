// Convex polytopes by half-spaces: vertex enumeration and exact volume on shapes computed by hand.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "metree/kernel.hpp"
#include "metree/testing/generators.hpp"
#include "metree/testing/meshes.hpp"

namespace metree {
namespace {

using testing::point;

TEST(Polytope, UnitCube) {
  const auto cube = Convex_polytope::box(point(0, 0, 0), point(1, 1, 1));
  EXPECT_EQ(cube.vertices().size(), 8u);
  EXPECT_EQ(cube.volume(), 1);
  EXPECT_EQ(cube.side_of({make_rational(1, 2), make_rational(1, 2), make_rational(1, 2)}), -1);
  EXPECT_EQ(cube.side_of(point(1, 0, 0)), 0);
  EXPECT_EQ(cube.side_of({make_rational(1, 2), make_rational(1, 2), make_rational(3, 2)}), 1);
}

TEST(Polytope, CornerSimplexHasVolumeOneSixth) {
  const auto cube = Convex_polytope::box(point(0, 0, 0), point(1, 1, 1));
  const auto simplex = cube.intersection(Convex_polytope({{{1, 1, 1}, 1}}));  // x + y + z <= 1
  EXPECT_EQ(simplex.vertices(), (std::vector<Rational_point>{point(0, 0, 0), point(0, 0, 1), point(0, 1, 0), point(1, 0, 0)}));
  EXPECT_EQ(simplex.volume(), make_rational(1, 6));
}

TEST(Polytope, OctahedronAndFlatAndEmpty) {
  // |x| + |y| + |z| <= 1: volume 4/3, six vertices.
  std::vector<Half_space> h;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1}) h.push_back({{sx, sy, sz}, 1});
  const Convex_polytope octahedron(h);
  EXPECT_EQ(octahedron.vertices().size(), 6u);
  EXPECT_EQ(octahedron.volume(), make_rational(4, 3));

  const auto cube = Convex_polytope::box(point(0, 0, 0), point(1, 1, 1));
  EXPECT_EQ(cube.intersection(Convex_polytope::box(point(1, 0, 0), point(2, 1, 1))).volume(), 0);  // a shared face
  EXPECT_TRUE(cube.intersection(Convex_polytope::box(point(2, 0, 0), point(3, 1, 1))).vertices().empty());
}

TEST(Polytope, AffineDimension) {
  EXPECT_EQ(affine_dimension({}), -1);
  EXPECT_EQ(affine_dimension({point(1, 1, 1), point(1, 1, 1)}), 0);
  EXPECT_EQ(affine_dimension({point(0, 0, 0), point(1, 1, 1), point(2, 2, 2)}), 1);
  EXPECT_EQ(affine_dimension({point(0, 0, 0), point(1, 0, 0), point(0, 1, 0), point(1, 1, 0)}), 2);
  EXPECT_EQ(affine_dimension({point(0, 0, 0), point(1, 0, 0), point(0, 1, 0), point(0, 0, 1)}), 3);
}

// KER-POLY-1: a random rational box has the product of its extents as volume, and cutting it by
// a plane through its centre parallel to a face halves it.
RC_GTEST_PROP(Kernel, BoxVolumeIsProductOfExtents, ()) {
  Rational_point lo, hi;
  for (std::size_t k = 0; k < 3; ++k) {
    lo[k] = *testing::rational();
    hi[k] = lo[k] + *testing::positive_rational();
  }
  const auto box = Convex_polytope::box(lo, hi);
  const Rational v = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  RC_ASSERT(box.volume() == v);
  const std::size_t axis = *rc::gen::inRange<std::size_t>(0, 3);
  std::array<Rational, 3> n{0, 0, 0};
  n[axis] = 1;
  const auto half = box.intersection(Convex_polytope({{n, Rational((lo[axis] + hi[axis]) / 2)}}));
  RC_ASSERT(half.volume() * 2 == v);
}

}  // namespace
}  // namespace metree
