// Unit tests of the refinement input, the doping profiles, the sample field and the refinement rules
// (docs/refinement.md), on hand-worked cases.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "metree/geometry/device_reader.hpp"
#include "refinement_support.hpp"

using namespace metree::element;
using namespace metree::geometry;
using namespace metree::forest;

namespace metree::testing {
namespace {

const char* const two_regions = R"(name = "d"
[[region]]
name = "si"
material = "Silicon"
box = { min = [0, 0, -1], max = [2, 1, 0] }
[[region]]
name = "ox"
material = "Oxide"
box = { min = [0, 0, 0], max = [2, 1, 0.01] }
)";

Refinement_and_doping read(const std::string& extra) {
  const std::string text = std::string(two_regions) + extra;
  const Device device = read_device_toml(text, "d.toml");
  return read_refinement_toml(text, "d.toml", device);
}

// The codes of the diagnostics a refinement section is refused with, in order.
std::vector<std::string> codes(const std::string& extra) {
  try {
    read(extra);
  } catch (const Device_error& e) {
    std::vector<std::string> result;
    for (const auto& d : e.diagnostics()) result.push_back(d.code);
    return result;
  }
  return {};
}

TEST(RefinementInput, ReadsEveryKeyExactly) {
  const auto r = read(R"(
[refinement]
max_size = [0.5, 1, "1/3"]
min_size = 0.01
max_depth = 12
max_points = 1000000
max_asinh_difference = 1.5
intrinsic_density = 1.45e10
[[refinement.box]]
min = [0, 0, -0.1]
max = [2, 1, 0]
region = "si"
max_size = [0.1, 1, 0.02]
[[refinement.interface]]
regions = ["si", "ox"]
distance = 0.05
max_size = 0.005
[[refinement.field]]
file = "error.csv"
max_difference = 0.25
[[doping]]
name = "well"
type = "acceptor"
profile = "constant"
concentration = 1e17
regions = ["si"]
[[doping]]
name = "source"
type = "donor"
profile = "gaussian"
concentration = 1e20
axis = "z"
position = 0
depth = 0.1
value = 1e17
window = { min = [0, 0, -1], max = [0.5, 1, 0] }
lateral_std_dev = 0.02
[[doping]]
type = "donor"
profile = "erfc"
concentration = 1e19
length = 0.03
)");
  const auto& in = r.refinement;
  EXPECT_EQ(*in.limits.max_size[0], make_rational(1, 2));
  EXPECT_EQ(*in.limits.max_size[2], make_rational(1, 3));
  EXPECT_EQ(*in.limits.min_size[1], make_rational(1, 100));
  EXPECT_EQ(in.max_depth, 12);
  EXPECT_EQ(in.max_points, 1000000u);
  EXPECT_EQ(*in.max_asinh_difference, make_rational(3, 2));
  EXPECT_EQ(in.intrinsic_density, Rational(14'500'000'000));
  ASSERT_EQ(in.boxes.size(), 1u);
  EXPECT_EQ(*in.boxes[0].region, "si");
  EXPECT_EQ((*in.boxes[0].min)[2], make_rational(-1, 10));
  EXPECT_EQ(*in.boxes[0].limits.max_size[2], make_rational(1, 50));
  EXPECT_FALSE(in.boxes[0].limits.min_size[0].has_value());
  ASSERT_EQ(in.interfaces.size(), 1u);
  EXPECT_EQ(in.interfaces[0].distance, make_rational(1, 20));
  ASSERT_EQ(in.fields.size(), 1u);
  EXPECT_EQ(in.fields[0].csv_path, "error.csv");
  ASSERT_EQ(r.doping.size(), 3u);
  EXPECT_EQ(r.doping[0].type, Dopant_type::acceptor);
  EXPECT_EQ(r.doping[0].regions, std::vector<std::string>{"si"});
  EXPECT_EQ(r.doping[1].shape, Profile_shape::gaussian);
  EXPECT_EQ(*r.doping[1].value, Rational(mpz_class("100000000000000000")));
  EXPECT_EQ(r.doping[1].lateral_std_dev, make_rational(1, 50));
  EXPECT_EQ(*r.doping[2].length, make_rational(3, 100));
}

TEST(RefinementInput, RefusesEachClassWithItsCode) {
  EXPECT_EQ(codes("[refinement]\nmax_size = -1\n"), std::vector<std::string>{"E0801"});
  EXPECT_EQ(codes("[refinement]\nmax_size = [1, 0, 1]\n"), std::vector<std::string>{"E0801"});
  EXPECT_EQ(codes("[refinement]\nmax_size = 0.1\nmin_size = 0.2\n"), (std::vector<std::string>{"E0802", "E0802", "E0802"}));
  EXPECT_EQ(codes("[[refinement.box]]\nmin = [1, 0, 0]\nmax = [0, 1, 1]\nmax_size = 1\n"), std::vector<std::string>{"E0803"});
  EXPECT_EQ(codes("[[refinement.box]]\nregion = \"metal\"\nmax_size = 1\n"), std::vector<std::string>{"E0804"});
  EXPECT_EQ(codes("[refinement]\nmax_depth = 47\n"), std::vector<std::string>{"E0805"});
  EXPECT_EQ(codes("[[refinement.interface]]\nregions = [\"si\", \"si\"]\ndistance = 0\nmax_size = 1\n"),
            std::vector<std::string>{"E0806"});
  EXPECT_EQ(codes("[[refinement.field]]\nfile = \"\"\nmax_difference = 1\n"), std::vector<std::string>{"E0807"});
  EXPECT_EQ(codes("[refinement]\ncoarsen = 1\n"), std::vector<std::string>{"E0102"});
  EXPECT_EQ(codes("[[doping]]\ntype = \"hole\"\nprofile = \"constant\"\nconcentration = 1\n"), std::vector<std::string>{"E0901"});
  EXPECT_EQ(codes("[[doping]]\ntype = \"donor\"\nprofile = \"gaussian\"\nconcentration = 1e18\nstd_dev = 1\ndepth = 1\nvalue = 1\n"),
            std::vector<std::string>{"E0903"});
  EXPECT_EQ(codes("[[doping]]\ntype = \"donor\"\nprofile = \"gaussian\"\nconcentration = 1e18\ndepth = 1\nvalue = 1e18\n"),
            std::vector<std::string>{"E0904"});
  EXPECT_EQ(codes("[[doping]]\ntype = \"donor\"\nprofile = \"erfc\"\nconcentration = 1e18\n"), std::vector<std::string>{"E0903"});
  EXPECT_EQ(codes("[[doping]]\ntype = \"donor\"\nprofile = \"constant\"\n"), std::vector<std::string>{"E0103"});
}

TEST(RefinementInput, ReportsLineOfTheOffendingValue) {
  try {
    read("[refinement]\nmax_size = -1\n");
    FAIL() << "not refused";
  } catch (const Device_error& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].location.line, 11);
    EXPECT_NE(std::string(e.what()).find("d.toml:11:"), std::string::npos) << e.what();
  }
}

// ---- Doping profiles -------------------------------------------------------------------------------

Doping_profile constant(Rational c, Dopant_type type = Dopant_type::donor) {
  Doping_profile p;
  p.shape = Profile_shape::constant;
  p.type = type;
  p.concentration = std::move(c);
  return p;
}

bool contains(const Enclosure& e, long double value) {
  const long double slack = 1e-14L * std::fabs(value) + 1e-300L;
  return e.lo <= value + slack && value - slack <= e.hi;
}

TEST(Doping, ConstantProfilesAddAsDonorsMinusAcceptors) {
  const Doping_field field({constant(Rational(1000)), constant(Rational(300), Dopant_type::acceptor)}, Rational(1), {"a"});
  const Rational_point x{0, 0, 0};
  EXPECT_EQ(field.net_doping(x, 0), 700.0);
  const Enclosure e = field.net_doping_enclosure(x, 0);
  EXPECT_EQ(e.lo, 700.0);
  EXPECT_EQ(e.hi, 700.0);
  EXPECT_TRUE(contains(field.asinh_enclosure(x, 0), std::asinh(350.0L)));
}

TEST(Doping, GaussianByDepthReachesTheValueAtTheDepth) {
  Doping_profile p;
  p.shape = Profile_shape::gaussian;
  p.concentration = Rational(mpz_class("100000000000000000000"));  // 1e20
  p.position = make_rational(-1, 10);
  p.depth = make_rational(1, 5);
  p.value = Rational(mpz_class("10000000000000000"));  // 1e16
  const Doping_field field({p}, Rational(1), {"a"});
  EXPECT_TRUE(contains(field.net_doping_enclosure({0, 0, make_rational(1, 10)}, 0), 1e16L));
  EXPECT_TRUE(contains(field.net_doping_enclosure({0, 0, make_rational(-3, 10)}, 0), 1e16L));  // symmetric
  EXPECT_TRUE(contains(field.net_doping_enclosure({5, 7, make_rational(-1, 10)}, 0), 1e20L));  // the peak
}

TEST(Doping, ErfcAndLateralDecayOutsideTheWindow) {
  Doping_profile p;
  p.shape = Profile_shape::erfc;
  p.concentration = Rational(1000);
  p.axis = 0;
  p.length = make_rational(1, 2);
  p.window_min = Rational_point{0, 0, 0};
  p.window_max = Rational_point{1, 1, 1};
  p.lateral_std_dev = make_rational(1, 4);
  const Doping_field field({p}, Rational(1), {"a"});
  // Along the profile's own axis the window does not cut: erfc(3 / (1/2)) at x = 3.
  EXPECT_TRUE(contains(field.net_doping_enclosure({3, make_rational(1, 2), make_rational(1, 2)}, 0), 1000 * std::erfc(6.0L)));
  // Laterally, 1/2 beyond the window in y: exp(-(1/2)^2 / (2 (1/4)^2)) = exp(-2).
  EXPECT_TRUE(contains(field.net_doping_enclosure({0, make_rational(3, 2), make_rational(1, 2)}, 0), 1000 * std::exp(-2.0L)));
  p.lateral_std_dev = 0;  // abrupt
  const Doping_field abrupt({p}, Rational(1), {"a"});
  EXPECT_EQ(abrupt.net_doping({0, make_rational(3, 2), make_rational(1, 2)}, 0), 0.0);
}

TEST(Doping, ProfilesApplyOnlyInTheirRegions) {
  Doping_profile p = constant(Rational(5));
  p.regions = {"si"};
  const Doping_field field({p}, Rational(1), {"si", "ox", "si2"});
  EXPECT_NE(field.doping_class(0), 0u);
  EXPECT_EQ(field.doping_class(1), 0u);
  EXPECT_EQ(field.doping_class(2), 0u);
  EXPECT_EQ(field.net_doping({0, 0, 0}, 0), 5.0);
  EXPECT_EQ(field.net_doping({0, 0, 0}, 1), 0.0);
  p.regions = {"metal"};
  EXPECT_THROW(Doping_field({p}, Rational(1), {"si"}), Input_error);
}

TEST(Doping, DifferenceIsDecidedOnBothSidesOfTheLimit) {
  Doping_profile p;
  p.shape = Profile_shape::gaussian;
  p.concentration = Rational(mpz_class("1000000000000000000"));
  p.std_dev = make_rational(1, 10);
  const Doping_field field({p}, Rational(10'000'000'000), {"a"});
  const Rational_point a{0, 0, 0}, b{0, 0, make_rational(1, 10)}, c{1, 0, 0};
  const auto ea = field.asinh_enclosure(a, 0), eb = field.asinh_enclosure(b, 0), ec = field.asinh_enclosure(c, 0);
  const long double d = std::asinh(5e7L) - std::asinh(5e7L * std::exp(-0.5L));  // about 0.5
  std::size_t ties = 0;
  EXPECT_TRUE(field.asinh_difference_exceeds(a, b, 0, ea, eb, make_rational(49, 100), &ties));
  EXPECT_FALSE(field.asinh_difference_exceeds(a, b, 0, ea, eb, make_rational(51, 100), &ties));
  EXPECT_FALSE(field.asinh_difference_exceeds(a, c, 0, ea, ec, make_rational(1, 1000000), &ties));  // no variation in x
  EXPECT_EQ(ties, 0u);
  EXPECT_NEAR(static_cast<double>(d), 0.5, 1e-3);
}

// ---- Sample field ----------------------------------------------------------------------------------

TEST(SampleField, ReadsCsvExactlyAndRefusesBadLines) {
  const auto f = Sample_field::from_csv("x,y,z,value\n0,0,0,1\n# comment\n\n0.5, 0, 0, 1/3\n", "e.csv");
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f.samples()[1].value, make_rational(1, 3));
  EXPECT_EQ(f.nearest({make_rational(3, 10), 0, 0}).row, 1u);
  EXPECT_EQ(f.nearest({make_rational(1, 4), 0, 0}).row, 0u);  // equally near: the earlier row
  try {
    Sample_field::from_csv("0,0,0,1\n1,2,3\n1,x,3,4\n", "e.csv");
    FAIL();
  } catch (const Device_error& e) {
    ASSERT_EQ(e.diagnostics().size(), 2u);
    EXPECT_EQ(e.diagnostics()[0].code, "E0808");
    EXPECT_EQ(e.diagnostics()[0].location.line, 2);
    EXPECT_EQ(e.diagnostics()[1].location.line, 3);
  }
  EXPECT_THROW(Sample_field::from_csv("x,y,z,value\n", "e.csv"), Device_error);
}

// SAMPLE-NEAREST: the k-d tree finds the sample a brute-force scan finds (nearest, earliest row).
RC_GTEST_PROP(SampleField, NearestAgreesWithBruteForce, ()) {
  const auto coordinate = rc::gen::map(rc::gen::inRange(-4, 5), [](int i) { return make_rational(i, 2); });
  const auto point = rc::gen::apply([](Rational a, Rational b, Rational c) { return Rational_point{a, b, c}; }, coordinate,
                                    coordinate, coordinate);
  const auto points = *rc::gen::nonEmpty(rc::gen::container<std::vector<Rational_point>>(point));
  std::vector<Sample_field::Sample> samples;
  for (std::size_t i = 0; i < points.size(); ++i) samples.push_back({points[i], Rational(static_cast<long>(i)), i});
  const Sample_field field(samples);
  const Rational_point q = *point;
  std::size_t best = 0;
  Rational best_d = -1;
  for (std::size_t i = 0; i < points.size(); ++i) {
    Rational d = 0;
    for (std::size_t k = 0; k < 3; ++k) d += (points[i][k] - q[k]) * (points[i][k] - q[k]);
    if (best_d < 0 || d < best_d) best = i, best_d = d;
  }
  RC_ASSERT(field.nearest(q).row == best);
}

// ---- Refinement rules ------------------------------------------------------------------------------

Refinement_case unit_case(Element_type type, int orientation, std::vector<Rational> x = {0, 1}, std::vector<Rational> y = {0, 1},
                          std::vector<Rational> z = {0, 1}) {
  Forest_case c;
  c.roots.push_back({Element{type, static_cast<std::uint8_t>(orientation), cube_at(0, 0, 0)}, 0});
  return make_refinement_case(c, {std::move(x), std::move(y), std::move(z)});
}

TEST(Refinement, PrismAskedForOneTriangleAxisSplitsAcrossBoth) {
  const auto c = unit_case(Element_type::prism, 0);  // triangle in (x, y), extruded along z
  Refinement_input input;
  input.limits.max_size = {make_rational(1, 2), std::nullopt, std::nullopt};
  const Refinement_criteria criteria(c.device, c.grid, input, Doping_field(), {});
  Forest forest = forest_of(c);
  const auto s = refine_forest(forest, criteria);
  EXPECT_EQ(forest.node(0).split_axes, Axis_set(3));  // {x, y}
  EXPECT_EQ(s.splits, 1u);
  EXPECT_EQ(forest.counts().leaves, 3u);
}

TEST(Refinement, MinSizeStopsAPyramidThatCannotSplitAcrossAllAxes) {
  const auto c = unit_case(Element_type::pyramid, 0, {0, 1}, {0, 1}, {0, make_rational(1, 10)});
  Refinement_input input;
  input.limits.max_size = {make_rational(1, 2), std::nullopt, std::nullopt};
  input.limits.min_size = {std::nullopt, std::nullopt, make_rational(1, 10)};
  const Refinement_criteria criteria(c.device, c.grid, input, Doping_field(), {});
  Forest forest = forest_of(c);
  const auto s = refine_forest(forest, criteria);
  EXPECT_EQ(s.splits, 0u);
  EXPECT_EQ(s.blocked_by_min_size, 1u);
}

TEST(Refinement, IsotropicSplitsAcrossAllAxes) {
  const auto c = unit_case(Element_type::brick, 0, {0, 4}, {0, 1}, {0, 1});
  Refinement_input input;
  input.limits.max_size = {Rational(1), std::nullopt, std::nullopt};
  const Refinement_criteria criteria(c.device, c.grid, input, Doping_field(), {});
  Forest anisotropic = forest_of(c), isotropic = forest_of(c);
  refine_forest(anisotropic, criteria);
  refine_forest(isotropic, criteria, {true, 20, 1'000'000, {}});
  EXPECT_EQ(anisotropic.counts().leaves, 4u);
  EXPECT_EQ(isotropic.counts().leaves, 64u);
}

/// Limits that only a [[refinement.box]] over the unit cube asks for: the size forecast reads the global
/// limits alone, so these reach the refinement loop's own limits.
Refinement_input box_limits(Axis_lengths max_size) {
  Refinement_input input;
  geometry::Refinement_box box;
  box.min = Rational_point{0, 0, 0};
  box.max = Rational_point{1, 1, 1};
  box.limits.max_size = std::move(max_size);
  input.boxes.push_back(std::move(box));
  return input;
}

TEST(Refinement, LimitsAreErrorsThatNameTheLimit) {
  const auto c = unit_case(Element_type::brick, 0);
  const Refinement_criteria criteria(c.device, c.grid, box_limits({make_rational(1, 1024), std::nullopt, std::nullopt}), Doping_field(), {});
  Forest forest = forest_of(c);
  try {
    refine_forest(forest, criteria, {false, 5, 1'000'000, {}});
    FAIL();
  } catch (const Limit_error& e) {
    EXPECT_NE(std::string(e.what()).find("max_depth 5 reached"), std::string::npos) << e.what();
  }
  const Refinement_criteria finer(c.device, c.grid, box_limits({make_rational(1, 8), make_rational(1, 8), make_rational(1, 8)}),
                                  Doping_field(), {});
  Forest other = forest_of(c);
  try {
    refine_forest(other, finer, {false, 20, 100, {}});
    FAIL();
  } catch (const Limit_error& e) {
    EXPECT_NE(std::string(e.what()).find("max_points 100 reached"), std::string::npos) << e.what();
  }
}

// The size forecast: the global max_size's limits refused before the first split, exactly at the bound.
TEST(Refinement, SizeForecastRefusesBeforeTheFirstSplit) {
  const auto c = unit_case(Element_type::brick, 0);
  Refinement_input input;
  input.limits.max_size = {make_rational(1, 1024), std::nullopt, std::nullopt};  // 10 halvings along x
  const Refinement_criteria criteria(c.device, c.grid, input, Doping_field(), {});
  Forest forest = forest_of(c);
  try {
    refine_forest(forest, criteria, {false, 9, 1'000'000, {}});
    FAIL();
  } catch (const Limit_error& e) {
    EXPECT_NE(std::string(e.what()).find("max_depth 9 is too small for max_size 1/1024 along x"), std::string::npos) << e.what();
  }
  EXPECT_EQ(forest.counts().leaves, 1u);  // refused before any split
  Forest deep_enough = forest_of(c);
  refine_forest(deep_enough, criteria, {false, 10, 1'000'000, {}});
  EXPECT_EQ(deep_enough.counts().leaves, 1024u);
}

TEST(Refinement, SizeForecastCountsTheCornersOfTheUniformLevel) {
  const auto c = unit_case(Element_type::brick, 0);
  Refinement_input input;
  input.limits.max_size = {make_rational(1, 8), std::nullopt, std::nullopt};  // 8 x 1 x 1 bricks: 9 * 2 * 2 corners
  const Refinement_criteria criteria(c.device, c.grid, input, Doping_field(), {});
  Forest exact = forest_of(c);
  refine_forest(exact, criteria, {false, 20, 36, {}});
  EXPECT_EQ(exact.point_count(), 36u);
  Forest one_short = forest_of(c);
  try {
    refine_forest(one_short, criteria, {false, 20, 35, {}});
    FAIL();
  } catch (const Limit_error& e) {
    EXPECT_NE(std::string(e.what()).find("max_points 35 is too small for max_size"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at least 36 points"), std::string::npos) << e.what();
  }
  EXPECT_EQ(one_short.counts().leaves, 1u);
}

TEST(Refinement, SizeForecastStopsWhereMinSizeStops) {
  const auto c = unit_case(Element_type::brick, 0);
  Refinement_input input;
  input.limits.max_size = {make_rational(1, 1024), std::nullopt, std::nullopt};
  input.limits.min_size = {make_rational(1, 8), std::nullopt, std::nullopt};  // halves of 1/8 at the least: 3 halvings
  const Refinement_criteria criteria(c.device, c.grid, input, Doping_field(), {});
  Forest forest = forest_of(c);
  refine_forest(forest, criteria, {false, 3, 1'000'000, {}});
  EXPECT_EQ(forest.counts().leaves, 8u);
}

TEST(Refinement, InterfaceRefinesAcrossItsNormalNearIt) {
  Forest_case fc;
  fc.roots.push_back({Element{Element_type::brick, 0, cube_at(0, 0, 0)}, 0});
  fc.roots.push_back({Element{Element_type::brick, 0, cube_at(1, 0, 0)}, 1});
  const auto c = make_refinement_case(fc, {std::vector<Rational>{0, 1, 2}, std::vector<Rational>{0, 1}, std::vector<Rational>{0, 1}});
  Refinement_input input;
  input.interfaces.push_back({{}, {"r0", "r1"}, make_rational(1, 8), make_rational(1, 8)});
  const Refinement_criteria criteria(c.device, c.grid, input, Doping_field(), {});
  ASSERT_EQ(criteria.interface_faces()[0].size(), 1u);
  EXPECT_TRUE(criteria.interface_faces()[0][0].is_its_bounding_box);  // the unit square at x = 1
  Forest forest = forest_of(c);
  refine_forest(forest, criteria);
  for (const Node_index n : forest.leaves()) {
    const auto& node = forest.node(n);
    EXPECT_EQ(node.level[1], 0) << "split across y";
    EXPECT_EQ(node.level[2], 0) << "split across z";
    const auto b = physical_box(c.grid.frame, node.element);
    const bool near = b.max[0] >= make_rational(7, 8) && b.min[0] <= make_rational(9, 8);
    if (near) {
      EXPECT_LE(b.extent(0), make_rational(1, 8)) << to_string(node.element);
    }
  }
  // 1 -> 1/2 -> 1/4 -> 1/8 on both sides: the leaves at x in [1/2, 1] and [1, 3/2] are split on.
  EXPECT_EQ(forest.counts().leaves, 8u);
}

TEST(Refinement, FieldAndCustomIndicatorRefineWhereTheyAsk) {
  const auto c = unit_case(Element_type::brick, 0);
  Refinement_input input;
  input.fields.push_back({{}, "field.csv", make_rational(1, 2)});
  input.limits.min_size = {make_rational(1, 8), make_rational(1, 8), make_rational(1, 8)};
  // The field jumps from 0 to 1 across y = 1/2 + 1/100.
  const auto field = Sample_field::from_csv("0,0,0,0\n0,0.51,0,1\n0,1,0,1\n", "field.csv");
  Refinement_criteria criteria(c.device, c.grid, input, Doping_field(), {field});
  Forest forest = forest_of(c);
  refine_forest(forest, criteria);
  for (const Node_index n : forest.leaves()) {
    EXPECT_EQ(forest.node(n).level[0], 0);
    EXPECT_EQ(forest.node(n).level[2], 0);
  }
  EXPECT_GT(forest.counts().leaves, 2u);

  Refinement_input none;
  Refinement_criteria custom(c.device, c.grid, none, Doping_field(), {});
  custom.add_indicator([](const Leaf_view& leaf) { return leaf.extent[2] > make_rational(1, 4) ? Axis_set::of(2) : Axis_set(); });
  Forest other = forest_of(c);
  const auto s = refine_forest(other, custom);
  EXPECT_EQ(other.counts().leaves, 4u);
  EXPECT_EQ(s.by_custom, 3u);
}

}  // namespace
}  // namespace metree::testing

namespace metree::testing {
namespace {

// FIT-NESTED faces (docs/geometry.md): a brick of region r0 whose square face at x = 1 meets the
// triangle of a prism of region r1 on one half (and a prism of r2 on the other) has its interface with
// r1 on that triangle only.
TEST(Refinement, InterfaceOfNestedFacesIsTheHalf) {
  const auto lower = orientation_of(Element_type::prism, 0xCF);  // w <= v: triangle in (y, z), along x
  const auto upper = orientation_of(Element_type::prism, 0xF3);  // w >= v
  ASSERT_TRUE(lower && upper);
  Forest_case fc;
  fc.roots.push_back({Element{Element_type::brick, 0, cube_at(0, 0, 0)}, 0});
  fc.roots.push_back({Element{Element_type::prism, static_cast<std::uint8_t>(*lower), cube_at(1, 0, 0)}, 1});
  fc.roots.push_back({Element{Element_type::prism, static_cast<std::uint8_t>(*upper), cube_at(1, 0, 0)}, 2});
  const auto c = make_refinement_case(fc, {std::vector<Rational>{0, 1, 2}, std::vector<Rational>{0, 1}, std::vector<Rational>{0, 1}});
  Refinement_input input;
  input.interfaces.push_back({{}, {"r0", "r1"}, Rational(0), make_rational(1, 2)});
  const Refinement_criteria criteria(c.device, c.grid, input, Doping_field(), {});
  ASSERT_EQ(criteria.interface_faces()[0].size(), 1u);
  const auto& face = criteria.interface_faces()[0][0];
  EXPECT_EQ(face.vertices.size(), 3u);
  EXPECT_EQ(face.normal_axes, Axis_set::of(0));
  EXPECT_FALSE(face.is_its_bounding_box);  // a triangle: the separating axis test decides
  for (const auto& v : face.vertices) EXPECT_EQ(v[0], Rational(1));
}

}  // namespace
}  // namespace metree::testing
