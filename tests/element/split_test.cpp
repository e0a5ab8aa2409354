// Splits worked out by hand on the canonical orientations (Figs. 5-7 of the paper), and the refusals.
//
// The canonical prism (v <= u, extruded along w) in the box [0,4]^3, split across {x, y}:
//
//     y                      children, seen from above (w is the extrusion axis):
//     4 +--------+ (4,4)       (0,0)-(2,2)  prism v <= u   (the lower-left triangle)
//       |      / |             (2,0)-(4,2)  brick          (the square under the hypotenuse)
//       |    /   |             (2,2)-(4,4)  prism v <= u   (the upper-right triangle)
//       |  /     |
//       |/_______|
//     0          4 x
#include <gtest/gtest.h>

#include <algorithm>

#include "metree/element.hpp"
#include "metree/kernel.hpp"

using namespace metree::element;

namespace metree {
namespace {

Lattice_box box(Lattice_coordinate x0, Lattice_coordinate y0, Lattice_coordinate z0, Lattice_coordinate x1,
                Lattice_coordinate y1, Lattice_coordinate z1) {
  return Lattice_box{Lattice_point{{x0, y0, z0}}, Lattice_point{{x1, y1, z1}}};
}

Element make(Element_type type, Corner_mask corners, const Lattice_box& b) {
  const auto o = orientation_of(type, corners);
  EXPECT_TRUE(o.has_value());
  return Element{type, static_cast<std::uint8_t>(o.value_or(0)), b};
}

std::vector<Element> sorted(const Children& c) {
  std::vector<Element> v(c.begin(), c.end());
  std::sort(v.begin(), v.end());
  return v;
}

constexpr Axis_set X = Axis_set::of(0), Y = Axis_set::of(1), Z = Axis_set::of(2);
// Corners (c = x + 2y + 4z) of the canonical shapes.
constexpr Corner_mask prism_y_below_x = 0b1011'1011;     // 0,1,3,4,5,7
constexpr Corner_mask pyramid_z_below_xy = 0b1000'1111;  // 0,1,2,3,7

TEST(Split, BrickIntoHalvesQuartersOctants) {
  const Element brick{Element_type::brick, 0, box(0, 0, 0, 4, 2, 8)};
  EXPECT_EQ(sorted(split(brick, Z)),
            (std::vector<Element>{{Element_type::brick, 0, box(0, 0, 0, 4, 2, 4)}, {Element_type::brick, 0, box(0, 0, 4, 4, 2, 8)}}));
  EXPECT_EQ(split(brick, X | Y).size(), 4u);
  EXPECT_EQ(split(brick, X | Y | Z).size(), 8u);
}

TEST(Split, PrismAcrossItsTriangleAxes) {
  const Element prism = make(Element_type::prism, prism_y_below_x, box(0, 0, 0, 4, 4, 4));
  const std::vector<Element> expected{make(Element_type::prism, prism_y_below_x, box(0, 0, 0, 2, 2, 4)),
                                      make(Element_type::prism, prism_y_below_x, box(2, 2, 0, 4, 4, 4)),
                                      Element{Element_type::brick, 0, box(2, 0, 0, 4, 2, 4)}};
  auto want = expected;
  std::sort(want.begin(), want.end());
  EXPECT_EQ(sorted(split(prism, X | Y)), want);
}

TEST(Split, PrismAlongItsExtrusionAxis) {
  const Element prism = make(Element_type::prism, prism_y_below_x, box(0, 0, 0, 4, 4, 4));
  auto want = std::vector<Element>{make(Element_type::prism, prism_y_below_x, box(0, 0, 0, 4, 4, 2)),
                                   make(Element_type::prism, prism_y_below_x, box(0, 0, 2, 4, 4, 4))};
  std::sort(want.begin(), want.end());
  EXPECT_EQ(sorted(split(prism, Z)), want);
  EXPECT_EQ(split(prism, X | Y | Z).size(), 6u);
}

TEST(Split, PyramidIntoFive) {
  // w <= min(u, v) in [0,4]^3: pyramids at the origin octant and under the apex, a brick below the
  // apex, the prism z <= y in the +x octant and the prism z <= x in the +y octant (Fig. 7).
  const Element pyramid = make(Element_type::pyramid, pyramid_z_below_xy, box(0, 0, 0, 4, 4, 4));
  auto want = std::vector<Element>{make(Element_type::pyramid, pyramid_z_below_xy, box(0, 0, 0, 2, 2, 2)),
                                   make(Element_type::pyramid, pyramid_z_below_xy, box(2, 2, 2, 4, 4, 4)),
                                   Element{Element_type::brick, 0, box(2, 2, 0, 4, 4, 2)},
                                   make(Element_type::prism, 0b1100'1111, box(2, 0, 0, 4, 2, 2)),   // z <= y
                                   make(Element_type::prism, 0b1010'1111, box(0, 2, 0, 2, 4, 2))};  // z <= x
  std::sort(want.begin(), want.end());
  EXPECT_EQ(sorted(split(pyramid, X | Y | Z)), want);
}

TEST(Split, RefusesUnclosedSetsAndSuggestsTheClosedSuperset) {
  const Element prism = make(Element_type::prism, prism_y_below_x, box(0, 0, 0, 4, 4, 4));
  try {
    split(prism, X);
    FAIL() << "a prism split across one triangle axis was accepted";
  } catch (const Unclosed_split_error& e) {
    EXPECT_EQ(e.suggestion(), X | Y);
    EXPECT_NE(std::string(e.what()).find("{x,y}"), std::string::npos) << e.what();
  }
  EXPECT_EQ(smallest_closed_superset(prism, Y | Z), X | Y | Z);
  EXPECT_FALSE(is_closed_split(prism, X | Z));
  EXPECT_TRUE(is_closed_split(prism, Z));

  const Element pyramid = make(Element_type::pyramid, pyramid_z_below_xy, box(0, 0, 0, 4, 4, 4));
  for (unsigned bits = 1; bits < 7; ++bits) {
    EXPECT_THROW(split(pyramid, Axis_set(bits)), Unclosed_split_error);
    EXPECT_EQ(smallest_closed_superset(pyramid, Axis_set(bits)), Axis_set::all());
  }
  EXPECT_THROW(split(pyramid, Axis_set()), std::invalid_argument);
}

TEST(Split, RotatedPrismSplitsAlongItsOwnExtrusionAxis) {
  // The prism z <= y extruded along x: its "w" is the global x axis.
  const Element prism = make(Element_type::prism, 0b1100'1111, box(0, 0, 0, 4, 4, 4));
  EXPECT_TRUE(is_closed_split(prism, X));
  EXPECT_TRUE(is_closed_split(prism, Y | Z));
  EXPECT_FALSE(is_closed_split(prism, Z));
  EXPECT_EQ(smallest_closed_superset(prism, Z), Y | Z);
}

TEST(Split, OddExtentMeansMaximumDepthReached) {
  const Element brick{Element_type::brick, 0, box(0, 0, 0, 3, 2, 2)};
  EXPECT_THROW(split(brick, X), Limit_error);
  EXPECT_NO_THROW(split(brick, Y));
}

}  // namespace
}  // namespace metree
