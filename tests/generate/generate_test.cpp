// metree generate (docs/generate.md): random valid devices from a seed and their three texts.
//   GEN-1  every generated device has the regions asked for, passes validate_device and fits;
//   GEN-2  the same options give byte-identical TOML, .poly and .geo; different seeds differ;
//   GEN-3  the TOML and the .poly read back through metree's readers give the same regions, exactly
//          the same volume each;
//   GEN-5  the .poly and the .geo write every face once: no two facets (Plane Surfaces) with the same
//          corners, and the regions' faces count the boundary facets once and the interfaces twice
//          (metree's .poly reader forgives a repeated facet, TetGen need not).
//   GEN-6  an --invalid device of each class fails validate_device with that class' code, also when its
//          TOML is read back (the fault survives the writer), and nothing else of the device changes.
// GEN-4 (Gmsh meshes the .geo, TetGen the .poly) is a ctest of its own (foreign_test.cmake).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "metree/generate.hpp"
#include "metree/geometry/device_reader.hpp"
#include "metree/geometry/fit.hpp"
#include "metree/geometry/poly_reader.hpp"
#include "metree/geometry/validation.hpp"

namespace metree::generate {

// RapidCheck prints a failing case's options as the command line that makes it (found by ADL, so
// outside the anonymous namespace).
void showValue(const Generate_options& options, std::ostream& out);
void showValue(const Generate_options& options, std::ostream& out) { out << command_line(options); }

namespace {

using geometry::Device;


/// Options of any seed, 1 to 10 regions and a non-empty subset of the features (a bit mask).
rc::Gen<Generate_options> arbitrary_options() {
  return rc::gen::apply(
      [](std::uint64_t seed, int regions, int mask) {
        Generate_options options{seed, regions, {}};
        for (std::size_t f = 0; f < all_features.size(); ++f)
          if (mask & (1 << f)) options.features.push_back(all_features[f]);
        return options;
      },
      rc::gen::arbitrary<std::uint64_t>(), rc::gen::inRange(1, 11), rc::gen::inRange(1, 16));
}

std::vector<Rational> volumes(const Device& device) {
  std::vector<Rational> v;
  for (const auto& region : device.regions) v.push_back(geometry::volume(geometry::boundary(region.shape)));
  return v;
}

bool has_shape(const Device& device, std::size_t index) {
  for (const auto& region : device.regions)
    if (region.shape.index() == index) return true;
  return false;
}

// GEN-1
RC_GTEST_PROP(Generate, DevicesAreValidAndFit, ()) {
  const Generate_options options = *arbitrary_options();
  const Device device = generate_device(options);
  RC_CLASSIFY(has_shape(device, 1), "extrusion");
  RC_CLASSIFY(has_shape(device, 2), "pyramid");
  RC_ASSERT(device.regions.size() == static_cast<std::size_t>(options.regions));
  for (std::size_t r = 0; r < device.regions.size(); ++r) RC_ASSERT(device.regions[r].name == "r" + std::to_string(r));
  const auto diagnostics = geometry::validate_device(device);
  for (const auto& d : diagnostics) RC_LOG() << geometry::to_string(d) << "\n";
  RC_ASSERT(diagnostics.empty());
  const geometry::Macro_grid grid = geometry::fit_device(device);
  // The macro-elements fill every region exactly.
  std::vector<Rational> filled(device.regions.size());
  for (const auto& m : grid.elements) filled[m.region] += geometry::physical_volume(m.element, grid.frame);
  RC_ASSERT(filled == volumes(device));
}

/// The region as TOML: equal texts, equal regions (the shapes have no operator==).
std::string region_text(const geometry::Region& region) {
  Device alone;
  alone.name = "d";
  alone.regions = {region};
  return write_device_toml(alone, "");
}

bool has_code(const std::vector<geometry::Diagnostic>& diagnostics, const std::string& code) {
  return std::any_of(diagnostics.begin(), diagnostics.end(), [&](const geometry::Diagnostic& d) { return d.code == code; });
}

// GEN-6
RC_GTEST_PROP(Generate, InvalidDevicesAreRefusedWithTheirClassCode, ()) {
  const Generate_options options = *arbitrary_options();
  const Invalid_class fault = *rc::gen::elementOf(all_invalid_classes);
  const Device valid = generate_device(options);
  const Device invalid = make_invalid(valid, fault, options.seed);
  RC_TAG(to_string(fault));
  const auto diagnostics = geometry::validate_device(invalid);
  for (const auto& d : diagnostics) RC_LOG() << geometry::to_string(d) << "\n";
  RC_ASSERT(has_code(diagnostics, expected_code(fault)));
  // One region changed (or one added for an overlap); the others are the valid device's.
  const std::size_t added = fault == Invalid_class::overlap ? 1 : 0;
  RC_ASSERT(invalid.regions.size() == valid.regions.size() + added);
  std::size_t changed = 0;
  for (std::size_t r = 0; r < valid.regions.size(); ++r) changed += region_text(invalid.regions[r]) != region_text(valid.regions[r]) ? 1 : 0;
  RC_ASSERT(changed == 1 - added);
  // Through the TOML and metree's reader: refused with the same code.
  try {
    geometry::read_device_toml(write_device_toml(invalid, "invalid"), "invalid.toml");
    RC_FAIL("the TOML of an invalid device was accepted");
  } catch (const geometry::Device_error& e) {
    RC_ASSERT(has_code(e.diagnostics(), expected_code(fault)));
  }
}

TEST(Generate, InvalidClassNamesRoundTrip) {
  for (const Invalid_class c : all_invalid_classes) EXPECT_EQ(parse_invalid_class(to_string(c)), c);
  EXPECT_THROW(parse_invalid_class("overlapping"), Input_error);
  EXPECT_EQ(expected_code(Invalid_class::open), "E0406");
}

// GEN-2
RC_GTEST_PROP(Generate, TheSameOptionsGiveTheSameText, ()) {
  const Generate_options options = *arbitrary_options();
  const Device a = generate_device(options), b = generate_device(options);
  RC_ASSERT(write_device_toml(a, "c") == write_device_toml(b, "c"));
  RC_ASSERT(write_device_poly(a, "c") == write_device_poly(b, "c"));
  RC_ASSERT(write_device_geo(a, "c") == write_device_geo(b, "c"));
}

TEST(Generate, DifferentSeedsGiveDifferentDevices) {
  std::set<std::string> texts;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    Device device = generate_device({seed, 4, all_features});
    device.name.clear();  // the name holds the seed
    texts.insert(write_device_toml(device, ""));
  }
  EXPECT_GE(texts.size(), 45u);
}

// The sequence is splitmix64's and nothing else on every platform: seed 5 always gives this device (the
// row along y, the pyramids pointing along +x, moved by (-3/4, 0, 5/4)).
TEST(Generate, SeedFiveIsPinned) {
  const char* const expected = R"(# pinned
name = "generated_5"

[[region]]
name = "r0"
material = "Silicon"
box = { min = [-1.75, 0, 1.25], max = [-0.75, 1, 3.25] }

[[region]]
name = "r1"
material = "Polysilicon"
box = { min = [-1.75, 1, 1.25], max = [-0.75, 1.5, 3.25] }

[[region]]
name = "r2"
material = "Nitride"
polyhedron = { vertices = [[-0.75, 1, 1.25], [-0.75, 1.5, 1.25], [-0.75, 1.5, 3.25], [-0.75, 1, 3.25], [0.25, 1.25, 2.25]], faces = [[0, 3, 2, 1], [0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]] }

[[region]]
name = "r3"
material = "Oxide"
polyhedron = { vertices = [[-0.75, 1.5, 1.25], [-0.75, 3.5, 1.25], [-0.75, 3.5, 3.25], [-0.75, 1.5, 3.25], [0.25, 2.5, 2.25]], faces = [[0, 3, 2, 1], [0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]] }
)";
  EXPECT_EQ(write_device_toml(generate_device({5, 4, all_features}), "pinned"), expected);
  EXPECT_EQ(command_line({5, 4, all_features}), "metree generate --seed 5 --regions 4 --features boxes,extrusions,slanted,pyramids");
}

// GEN-3
RC_GTEST_PROP(Generate, TomlAndPolyDescribeTheSameRegions, ()) {
  const Generate_options options = *arbitrary_options();
  const Device device = generate_device(options);
  const std::vector<Rational> expected = volumes(device);

  const Device from_toml = geometry::read_device_toml(write_device_toml(device, command_line(options)), "g.toml");
  RC_ASSERT(from_toml.regions.size() == device.regions.size());
  for (std::size_t r = 0; r < device.regions.size(); ++r) {
    RC_ASSERT(from_toml.regions[r].name == device.regions[r].name);
    RC_ASSERT(from_toml.regions[r].material == device.regions[r].material);
  }
  RC_ASSERT(volumes(from_toml) == expected);

  // Attribute r + 1 becomes region_{r + 1}; every region is convex, so one part per attribute.
  const Device from_poly = geometry::read_device_poly(write_device_poly(device, command_line(options)), "g.poly");
  RC_ASSERT(from_poly.regions.size() == device.regions.size());
  const std::vector<Rational> poly_volumes = volumes(from_poly);
  for (std::size_t r = 0; r < from_poly.regions.size(); ++r) {
    const std::string& name = from_poly.regions[r].name;
    RC_ASSERT(name.rfind("region_", 0) == 0u);
    const std::size_t attribute = std::stoul(name.substr(7));
    RC_ASSERT(attribute >= 1u && attribute <= expected.size());
    RC_ASSERT(poly_volumes[r] == expected[attribute - 1]);
  }
}

/// The facets of a .poly text: their sorted corners and their marker.
std::vector<std::pair<std::vector<int>, int>> poly_facets(const std::string& poly) {
  std::stringstream lines(poly);
  std::vector<std::vector<long>> records;
  for (std::string line; std::getline(lines, line);) {
    std::stringstream fields(line.substr(0, line.find('#')));
    std::vector<long> record;
    for (long x; fields >> x;) record.push_back(x);
    if (!record.empty()) records.push_back(record);
  }
  std::size_t at = static_cast<std::size_t>(records[0][0]) + 1;  // past the nodes (integer fields only here)
  const long count = records[at++][0];
  std::vector<std::pair<std::vector<int>, int>> facets;
  for (long f = 0; f < count; ++f, at += 2) {
    std::vector<int> corners(records[at + 1].begin() + 1, records[at + 1].end());
    std::sort(corners.begin(), corners.end());
    facets.emplace_back(corners, static_cast<int>(records[at][2]));
  }
  return facets;
}

// GEN-5
RC_GTEST_PROP(Generate, EveryFaceIsWrittenOnce, ()) {
  const Generate_options options = *arbitrary_options();
  const Device device = generate_device(options);
  std::size_t region_faces = 0;
  for (const auto& region : device.regions) region_faces += geometry::boundary(region.shape).faces.size();
  const auto facets = poly_facets(write_device_poly(device, "c"));
  std::set<std::vector<int>> distinct;
  std::size_t boundary = 0, interface = 0;
  for (const auto& [corners, marker] : facets) {
    distinct.insert(corners);
    RC_ASSERT(marker == 1 || marker == 2);
    ++(marker == 1 ? boundary : interface);
  }
  RC_ASSERT(distinct.size() == facets.size());
  RC_ASSERT(boundary + 2 * interface == region_faces);
  RC_CLASSIFY(interface > 0, "interfaces");

  const std::string geo = write_device_geo(device, "c");
  std::size_t surfaces = 0, loop_entries = 0;
  std::stringstream lines(geo);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("Plane Surface(", 0) == 0) ++surfaces;
    if (line.rfind("Surface Loop(", 0) == 0) loop_entries += static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
  }
  RC_ASSERT(surfaces == facets.size());
  RC_ASSERT(loop_entries == region_faces);
}

TEST(Generate, ExactDecimals) {
  EXPECT_EQ(exact_decimal(Rational(13, 4)), "3.25");
  EXPECT_EQ(exact_decimal(Rational(-1, 2)), "-0.5");
  EXPECT_EQ(exact_decimal(Rational(-3, 40)), "-0.075");
  EXPECT_EQ(exact_decimal(Rational(2)), "2");
  EXPECT_EQ(exact_decimal(Rational(0)), "0");
  EXPECT_THROW(exact_decimal(Rational(1, 3)), std::logic_error);
}

TEST(Generate, BadOptionsAreRefused) {
  EXPECT_THROW(generate_device({1, 0, all_features}), Input_error);
  EXPECT_THROW(generate_device({1, max_generated_regions + 1, all_features}), Input_error);
  EXPECT_THROW(generate_device({1, 3, {}}), Input_error);
  EXPECT_THROW(parse_feature("cones"), Input_error);
  EXPECT_EQ(parse_feature("slanted"), Feature::slanted);
}

// Every feature alone gives exactly its shapes: boxes only boxes, extrusions only triangles extruded
// along one axis, slanted only triangles and trapezoids extruded along one axis, pyramids boxes and
// polyhedra (five vertices each).
TEST(Generate, FeaturesGiveTheirShapes) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    for (const Feature f : all_features) {
      const Device device = generate_device({seed, 6, {f}});
      std::set<int> axes;
      for (const auto& region : device.regions) {
        const auto* e = std::get_if<geometry::Extrusion_shape>(&region.shape);
        if (e) axes.insert(e->axis);
        switch (f) {
          case Feature::boxes: EXPECT_TRUE(std::holds_alternative<geometry::Box_shape>(region.shape)); break;
          case Feature::extrusions: ASSERT_NE(e, nullptr); EXPECT_EQ(e->polygon.size(), 3u); break;
          case Feature::slanted: ASSERT_NE(e, nullptr); EXPECT_TRUE(e->polygon.size() == 3u || e->polygon.size() == 4u); break;
          case Feature::pyramids:
            if (const auto* p = std::get_if<geometry::Polyhedron_shape>(&region.shape)) EXPECT_EQ(p->vertices.size(), 5u);
            else EXPECT_TRUE(std::holds_alternative<geometry::Box_shape>(region.shape));
            break;
        }
      }
      EXPECT_LE(axes.size(), 1u) << "seed " << seed << " " << to_string(f);
    }
  }
}

// SHRINK-1: with a monotone predicate ("the device holds every region of S"), delta debugging ends at S
// itself: every subset of a generated device's regions is valid, and ddmin's result is 1-minimal.
RC_GTEST_PROP(Shrink, EndsAtTheRegionsThePredicateNeeds, ()) {
  Generate_options options;
  options.seed = *rc::gen::arbitrary<std::uint64_t>();
  options.regions = *rc::gen::inRange(2, 9);
  const geometry::Device device = generate_device(options);
  std::set<std::string> needed;
  const auto count = *rc::gen::inRange(1, 3);
  for (int i = 0; i < count; ++i) needed.insert(device.regions[*rc::gen::inRange<std::size_t>(0, device.regions.size())].name);
  auto holds_needed = [&](const geometry::Device& d) {
    std::size_t found = 0;
    for (const auto& r : d.regions) found += needed.count(r.name);
    return found == needed.size();
  };
  int tries = 0;
  const geometry::Device smallest = shrink_device(device, holds_needed, &tries);
  std::set<std::string> names;
  for (const auto& r : smallest.regions) names.insert(r.name);
  RC_ASSERT(names == needed);
  RC_ASSERT(tries > 0);
  RC_ASSERT(smallest.name == device.name);
}

}  // namespace
}  // namespace metree::generate
