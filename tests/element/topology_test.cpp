// The numbering tables of docs/element.md, checked geometrically for every type and orientation:
// vertices are the orientation's box corners, faces are planar, convex and counter-clockwise seen from
// outside, every edge borders exactly two faces, and Euler's relation holds.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "metree/element.hpp"
#include "metree/kernel.hpp"
#include "metree/kernel/vector.hpp"

using namespace metree::element;

namespace metree {
namespace {

using Vec = Rational_point;

Vec sub(const Lattice_point& a, const Lattice_point& b) { return subtract(to_rational(a), to_rational(b)); }

// A box that is not a cube, so that a swapped axis in a table changes the geometry.
constexpr Lattice_box test_box{Lattice_point{{0, 0, 0}}, Lattice_point{{2, 4, 6}}};

struct Case {
  Element_type type;
  int orientation;
  friend void PrintTo(const Case& c, std::ostream* os) { *os << to_string(c.type) << " " << c.orientation; }
};

std::vector<Case> all_orientations() {
  std::vector<Case> cases;
  for (auto type : all_element_types)
    for (int o = 0; o < orientation_count(type); ++o) cases.push_back({type, o});
  return cases;
}

class Every_orientation : public ::testing::TestWithParam<Case> {
 protected:
  Element element() const { return Element{GetParam().type, static_cast<std::uint8_t>(GetParam().orientation), test_box}; }
};

TEST_P(Every_orientation, VerticesAreTheOrientationsCorners) {
  const Element e = element();
  const auto v = vertices(e);
  EXPECT_EQ(static_cast<int>(v.size()), topology(e.type).vertex_count);
  std::set<Lattice_point> distinct(v.begin(), v.end());
  EXPECT_EQ(distinct.size(), v.size());
  std::set<Lattice_point> corners;
  for (int c = 0; c < 8; ++c)
    if ((corner_mask(e) >> c) & 1) corners.insert(e.box.corner(c));
  EXPECT_EQ(distinct, corners);
}

TEST_P(Every_orientation, FacesArePlanarConvexAndOutward) {
  const Element e = element();
  const auto all = vertices(e);
  const auto& t = topology(e.type);
  for (int f = 0; f < t.face_count; ++f) {
    const auto face = face_vertices(e, f);
    ASSERT_GE(face.size(), 3u);
    const Vec normal = cross(sub(face[1], face[0]), sub(face[2], face[0]));
    for (std::size_t k = 0; k < face.size(); ++k) {
      const auto& a = face[k];
      const auto& b = face[(k + 1) % face.size()];
      const auto& c = face[(k + 2) % face.size()];
      EXPECT_EQ(dot(normal, sub(a, face[0])), 0) << "face " << f << " is not planar";
      EXPECT_GT(dot(cross(sub(b, a), sub(c, b)), normal), 0) << "face " << f << " is not a convex cycle";
    }
    // Outward: every vertex of the element lies on the inner side of the face's plane or on it,
    // and some strictly inside.
    bool some_inside = false;
    for (const auto& p : all) {
      const Rational side = dot(normal, sub(p, face[0]));
      EXPECT_LE(side, 0) << "face " << f << " of " << to_string(e) << " does not point outward";
      some_inside = some_inside || side < 0;
    }
    EXPECT_TRUE(some_inside);
  }
}

TEST_P(Every_orientation, EdgesBorderTwoFacesAndEulerHolds) {
  const Element e = element();
  const auto& t = topology(e.type);
  std::map<std::pair<int, int>, int> border_count;
  for (int f = 0; f < t.face_count; ++f) {
    const int n = t.face_size[static_cast<std::size_t>(f)];
    for (int k = 0; k < n; ++k) {
      int a = t.faces[static_cast<std::size_t>(f)][static_cast<std::size_t>(k)];
      int b = t.faces[static_cast<std::size_t>(f)][static_cast<std::size_t>((k + 1) % n)];
      ++border_count[{std::min(a, b), std::max(a, b)}];
    }
  }
  EXPECT_EQ(static_cast<int>(border_count.size()), t.edge_count);
  for (int k = 0; k < t.edge_count; ++k) {
    const auto& edge = t.edges[static_cast<std::size_t>(k)];
    const std::pair<int, int> key{std::min(edge[0], edge[1]), std::max(edge[0], edge[1])};
    EXPECT_EQ(border_count[key], 2) << "edge " << k;
  }
  EXPECT_EQ(t.vertex_count - t.edge_count + t.face_count, 2);
}

TEST_P(Every_orientation, HalfSpacesDescribeTheCornerHull) {
  const Element e = element();
  const auto p = polytope(e);
  std::vector<Rational_point> expected;
  for (const auto& v : vertices(e)) expected.push_back(to_rational(v));
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(p.vertices(), expected);
  EXPECT_EQ(p.volume(), volume(e));
}

INSTANTIATE_TEST_SUITE_P(Element, Every_orientation, ::testing::ValuesIn(all_orientations()),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           return std::string(to_string(param_info.param.type)) + "_" + std::to_string(param_info.param.orientation);
                         });

TEST(Element, VolumesByHand) {
  // Box 2 x 4 x 6 = 48: brick 48, prism 24, pyramid 16.
  EXPECT_EQ(volume(Element{Element_type::brick, 0, test_box}), 48);
  EXPECT_EQ(volume(Element{Element_type::prism, 3, test_box}), 24);
  EXPECT_EQ(volume(Element{Element_type::pyramid, 17, test_box}), 16);
}

TEST(Element, ContainmentByHand) {
  // Canonical prism v <= u in the box 0..2 x 0..4 x 0..6: in unit coordinates (u, v) = (x/2, y/4).
  const Element prism{Element_type::prism, 0, test_box};
  EXPECT_EQ(side_of(prism, {make_rational(3, 2), 1, 3}), -1);  // u = 3/4 > v = 1/4
  EXPECT_EQ(side_of(prism, {1, 2, 3}), 0);                 // u = v = 1/2: the diagonal face
  EXPECT_EQ(side_of(prism, {1, 3, 3}), 1);                 // v = 3/4 > u = 1/2
  // Canonical pyramid w <= min(u, v): the apex (2, 4, 6) and the base centre are on its boundary.
  const Element pyramid{Element_type::pyramid, 0, test_box};
  EXPECT_EQ(side_of(pyramid, {2, 4, 6}), 0);
  EXPECT_EQ(side_of(pyramid, {1, 2, 0}), 0);
  EXPECT_EQ(side_of(pyramid, {make_rational(3, 2), 3, 1}), -1);  // w = 1/6 < u = 3/4, v = 3/4
  EXPECT_EQ(side_of(pyramid, {make_rational(1, 2), 3, 3}), 1);   // w = 1/2 > u = 1/4
}

TEST(Element, ValidateRefusesBrokenElements) {
  EXPECT_THROW(validate(Element{Element_type::prism, 12, test_box}), Input_error);
  EXPECT_THROW(validate(Element{Element_type::pyramid, 24, test_box}), Input_error);
  EXPECT_THROW(validate(Element{Element_type::brick, 1, test_box}), Input_error);
  EXPECT_THROW(corner_mask(Element_type::prism, 12), Input_error);
  EXPECT_THROW(orientation_symmetry(Element_type::pyramid, 24), Input_error);
  EXPECT_THROW(corner_mask(static_cast<Element_type>(3), 0), Input_error);
  EXPECT_THROW(is_closed_split(Element{Element_type::prism, 40, test_box}, Axis_set::all()), Input_error);
  Lattice_box flat = test_box;
  flat.max[1] = 0;
  EXPECT_THROW(validate(Element{Element_type::brick, 0, flat}), Input_error);
}

TEST(Element, CornerSetsOfTheThreeTypesAreDisjointOrbits) {
  std::set<Corner_mask> seen;
  int total = 0;
  for (auto type : all_element_types)
    for (int o = 0; o < orientation_count(type); ++o) {
      seen.insert(corner_mask(type, o));
      ++total;
      const auto back = element_of_corners(corner_mask(type, o));
      ASSERT_TRUE(back.has_value());
      EXPECT_EQ(back->first, type);
      EXPECT_EQ(back->second, o);
      // The canonical symmetry maps orientation 0 to orientation o.
      EXPECT_EQ(orientation_symmetry(type, o).apply_to_corners(corner_mask(type, 0)), corner_mask(type, o));
    }
  EXPECT_EQ(total, 37);
  EXPECT_EQ(seen.size(), 37u);
  // The rectangular tetrahedron (one sixth of a cube) is not a macro-element (Fig. 4).
  EXPECT_FALSE(element_of_corners(0x0B | 0x80).has_value());  // corners 0, 1, 3, 7
}

}  // namespace
}  // namespace metree
