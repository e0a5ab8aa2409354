// Fit_Device_Geometry: hand-worked macro-grids, the refusal of a corner tetrahedron (Figure 4), and
// the property that the macro-elements tile every region exactly.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <map>

#include "metree/geometry/fit.hpp"
#include "metree/testing/devices.hpp"
#include "metree/testing/generators.hpp"

using namespace metree::element;
using namespace metree::geometry;

namespace metree {
namespace {

using testing::box_region;
using testing::extrusion_region;
using testing::polyhedron_region;
using testing::q;

std::map<Element_type, int> count_types(const Macro_grid& g) {
  std::map<Element_type, int> c;
  for (const auto& m : g.elements) ++c[m.element.type];
  return c;
}

// The volume of each region's macro-elements equals the region's exact volume.
void expect_tiles(const Device& d, const Macro_grid& g) {
  std::vector<Rational> sum(d.regions.size(), 0);
  for (const auto& m : g.elements) sum[m.region] += physical_volume(m.element, g.frame);
  for (std::size_t r = 0; r < d.regions.size(); ++r)
    EXPECT_EQ(sum[r], volume(boundary(d.regions[r].shape))) << "region " << d.regions[r].name;
}

TEST(Fit, OneBoxIsOneBrick) {
  Device d;
  d.regions = {box_region("substrate", {0, 0, -1}, {2, 1, 0})};
  const auto g = fit_device(d);
  ASSERT_EQ(g.elements.size(), 1u);
  EXPECT_EQ(g.elements[0].element.type, Element_type::brick);
  EXPECT_EQ(physical_volume(g.elements[0].element, g.frame), 2);
}

TEST(Fit, PitWithApexAtItsCentreIsFourPyramids) {
  // The polyhedron of the device-file example: a square base and the apex (1/2, 1/2, 1/2). The grid
  // planes x = 1/2 and y = 1/2 cut it into four rectangular pyramids, each with its apex over a corner.
  Device d;
  d.regions = {polyhedron_region("pit", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {q(1, 2), q(1, 2), q(1, 2)}},
                                 {{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}})};
  const auto g = fit_device(d);
  EXPECT_EQ(count_types(g), (std::map<Element_type, int>{{Element_type::pyramid, 4}}));
  expect_tiles(d, g);
}

TEST(Fit, BirdsBeakBesideASubstrate) {
  // Substrate [0,2]x[0,1]x[-1,0]; oxide (x, z) = (0,0) (0.5,0) (0.6,0.1) (0,0.1) over y in [0,1]. The grid
  // lines x = 0, 0.5, 0.6, 2 and z = -1, 0, 0.1 make three substrate cells and, above, a brick
  // [0,0.5]x[0,0.1] and the prism under the slanted face in [0.5,0.6]x[0,0.1]; the cell [0.6,2] above
  // z = 0 is outside every region.
  Device d;
  d.regions = {box_region("substrate", {0, 0, -1}, {2, 1, 0}),
               extrusion_region("oxide", 1, 0, 1, {{0, 0}, {q(1, 2), 0}, {q(3, 5), q(1, 10)}, {0, q(1, 10)}})};
  const auto g = fit_device(d);
  EXPECT_EQ(count_types(g), (std::map<Element_type, int>{{Element_type::brick, 4}, {Element_type::prism, 1}}));
  expect_tiles(d, g);
}

TEST(Fit, CornerTetrahedronIsRefused) {
  // The Kuhn simplex 0 <= z <= y <= x <= 1: all its faces contain an axis direction, but it is a
  // rectangular tetrahedron, not a union of macro-elements (Figure 4).
  Device d;
  d.regions = {polyhedron_region("tetra", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}},
                                 {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}})};
  ASSERT_GT(volume(boundary(d.regions[0].shape)), 0);
  try {
    fit_device(d);
    FAIL() << "a corner tetrahedron was fitted";
  } catch (const Device_error& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].code, "E0601");
    EXPECT_NE(e.diagnostics()[0].message.find("region 'tetra'"), std::string::npos);
  }
}

TEST(Fit, PointInPolyhedronIsExact) {
  const auto cube = boundary(Box_shape{{0, 0, 0}, {1, 1, 1}});
  EXPECT_EQ(side_of(cube, {q(1, 2), q(1, 2), q(1, 2)}), -1);
  EXPECT_EQ(side_of(cube, {1, q(1, 2), q(1, 3)}), 0);
  EXPECT_EQ(side_of(cube, {q(3, 2), q(1, 2), q(1, 2)}), 1);
  // A ray from here along the first directions tried passes close to edges: still exact.
  EXPECT_EQ(side_of(cube, {q(999, 1000), q(1, 1000), q(999, 1000)}), -1);
  EXPECT_EQ(volume(cube), 1);
}

// FIT-TILE: random devices of a substrate box and an oxide extrusion with slanted sides are fitted
// with macro-elements whose exact volumes add up to each region's volume, and the fit is
// deterministic.
RC_GTEST_PROP(Fit, MacroElementsTileEveryRegion, ()) {
  const int axis = *rc::gen::inRange(0, 3);
  const long den = *rc::gen::inRange(1L, 4L);
  auto r = [&](long v) { return make_rational(v, den); };
  // Oxide on top of the substrate: a trapezoid whose two sides have independent slopes (s1 and s2
  // across, h up; s = 0 is a vertical side).
  const long s1 = *rc::gen::inRange(0L, 4L), s2 = *rc::gen::inRange(0L, 4L), top = *rc::gen::inRange(1L, 3L);
  const long h = *rc::gen::inRange(1L, 4L), width = s1 + s2 + top;
  Device d;
  std::vector<std::array<Rational, 2>> polygon{{r(0), r(0)}, {r(width), r(0)}, {r(width - s2), r(h)}, {r(s1), r(h)}};
  d.regions.push_back(extrusion_region("oxide", axis, 0, 1, polygon));
  // The substrate below it: the extrusion's polygon plane is spanned by axes a < b; below means b < 0.
  Rational_point lo{0, 0, 0}, hi{1, 1, 1};
  const std::size_t a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
  lo[a] = r(0), hi[a] = r(width + *rc::gen::inRange(0L, 3L));
  lo[b] = r(-*rc::gen::inRange(1L, 3L)), hi[b] = 0;
  d.regions.push_back(box_region("substrate", lo, hi));
  Fit_options options;
  options.grid.max_lines_per_axis = 64;
  Macro_grid g = [&] {
    try {
      return fit_device(d, options);
    } catch (const Limit_error&) {
      return Macro_grid{Lattice_frame({{{0, 1}, {0, 1}, {0, 1}}}, 1), {}, 0};
    }
  }();
  if (g.elements.empty()) {
    RC_TAG("grid closure reached the line limit (Figure 12)");
    return;
  }
  RC_TAG(g.elements.size() < 10 ? "under 10 macro-elements" : g.elements.size() < 50 ? "10 to 49" : "50 or more");
  std::vector<Rational> sum(2, 0);
  for (const auto& m : g.elements) sum[m.region] += physical_volume(m.element, g.frame);
  RC_ASSERT(sum[0] == volume(boundary(d.regions[0].shape)));
  RC_ASSERT(sum[1] == volume(boundary(d.regions[1].shape)));
  RC_ASSERT(fit_device(d, options).elements == g.elements);
}

}  // namespace
}  // namespace metree
