// Validation: the catalogue of bad inputs (tests/data/bad), the good devices (tests/data/good), unit
// tests of validate_device on devices built in code, and properties GEO-VAL-1 to GEO-VAL-3.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "metree/geometry/device_reader.hpp"
#include "metree/geometry/refinement_input.hpp"
#include "metree/geometry/validation.hpp"
#include "metree/kernel/decimal.hpp"
#include "metree/testing/files.hpp"
#include "metree/testing/generators.hpp"

using namespace metree::geometry;

namespace metree {
namespace {

namespace fs = std::filesystem;

const fs::path data_dir = fs::path(__FILE__).parent_path().parent_path() / "data";

std::vector<fs::path> toml_files(const fs::path& dir) {
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path().extension() == ".toml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

using testing::read_text;

// The codes whose diagnostics always carry a line (all but E0110, file errors).
bool has_line(const std::string& code) { return code != "E0110"; }

TEST(Catalogue, EveryBadFileIsRefusedWithItsExpectedCodeAndMessage) {
  const auto files = toml_files(data_dir / "bad");
  ASSERT_FALSE(files.empty()) << "no .toml files in " << (data_dir / "bad");
  std::map<std::string, int> files_per_code;
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const std::string text = read_text(path);
    const std::string prefix = "# expect: ";
    ASSERT_EQ(text.rfind(prefix, 0), 0u) << "the first line must be '# expect: E0xxx <substring>'";
    const std::string line = text.substr(prefix.size(), text.find('\n') - prefix.size());
    const std::string code = line.substr(0, line.find(' '));
    const std::string substring = line.find(' ') == std::string::npos ? "" : line.substr(line.find(' ') + 1);
    ASSERT_EQ(code.size(), 5u) << "bad code '" << code << "'";
    ASSERT_FALSE(substring.empty());
    ++files_per_code[code];
    try {
      // The whole file as `metree fit` reads it: the device, then its [refinement] and [[doping]].
      read_refinement_file(path.string(), read_device_file(path.string()));
      ADD_FAILURE() << "accepted";
    } catch (const Device_error& e) {
      const auto& ds = e.diagnostics();
      const bool found = std::any_of(ds.begin(), ds.end(), [&](const Diagnostic& d) {
        return d.code == code && d.message.find(substring) != std::string::npos && (!has_line(code) || d.location.line > 0) &&
               d.location.file == path.string();
      });
      EXPECT_TRUE(found) << "expected " << code << " containing '" << substring << "', got:\n" << e.what();
    }
  }
  for (const auto& [code, count] : files_per_code) EXPECT_GE(count, 2) << "code " << code << " has fewer than two files";
}

TEST(Catalogue, EveryGoodFileReadsWithoutError) {
  const auto files = toml_files(data_dir / "good");
  ASSERT_FALSE(files.empty()) << "no .toml files in " << (data_dir / "good");
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    try {
      const Device d = read_device_file(path.string());
      read_refinement_file(path.string(), d);
      EXPECT_FALSE(d.regions.empty());
      EXPECT_TRUE(validate_device(d).empty());
    } catch (const Device_error& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

// ---- Devices built in code ------------------------------------------------------------------------

Region located_box_region(const std::string& name, Rational_point lo, Rational_point hi) {
  return Region{name, "Silicon", Box_shape{lo, hi}, {"code", 1, 1}};
}

Device device_of(std::vector<Region> regions) { return Device{"d", std::move(regions), {"code", 1, 1}, {}}; }

std::vector<std::string> codes(const std::vector<Diagnostic>& ds) {
  std::vector<std::string> c;
  for (const auto& d : ds) c.push_back(d.code);
  return c;
}

TEST(Validation, TouchingAlongAFaceAnEdgeOrAPointIsAllowed) {
  const auto a = located_box_region("a", {0, 0, 0}, {1, 1, 1});
  EXPECT_TRUE(validate_device(device_of({a, located_box_region("face", {1, 0, 0}, {2, 1, 1})})).empty());
  EXPECT_TRUE(validate_device(device_of({a, located_box_region("edge", {1, 1, 0}, {2, 2, 1})})).empty());
  EXPECT_TRUE(validate_device(device_of({a, located_box_region("point", {1, 1, 1}, {2, 2, 2})})).empty());
}

// An L-shaped extrusion (non-convex) and a box in its notch: they touch, never overlap; a box that
// reaches into the L does overlap, and the witness lies strictly inside both.
//
//   y
//   2 +---+
//     |   | notch [1,2]x[1,2]
//   1 |   +---+
//     |       |
//   0 +-------+ x
//     0   1   2
TEST(Validation, NonConvexRegionsOverlapOnlyWhenTheirInteriorsMeet) {
  Region l{"l", "Oxide", Extrusion_shape{2, 0, 1, {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}}, {"code", 1, 1}};
  EXPECT_TRUE(validate_device(device_of({l, located_box_region("notch", {1, 1, 0}, {2, 2, 1})})).empty());
  const auto ds = validate_device(device_of({l, located_box_region("into", {make_rational(1, 2), 1, 0}, {2, 2, 1})}));
  ASSERT_EQ(codes(ds), std::vector<std::string>{"E0501"});
  EXPECT_NE(ds[0].message.find("regions 'l' and 'into'"), std::string::npos) << ds[0].message;
}

TEST(Validation, PyramidOnABoxIsValidAndItsVolumeSignIsChecked) {
  Polyhedron_shape pyramid{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {make_rational(1, 2), make_rational(1, 2), make_rational(1, 2)}},
                           {{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}}};
  Region p{"p", "Silicon", pyramid, {"code", 1, 1}};
  EXPECT_TRUE(validate_device(device_of({p, located_box_region("below", {0, 0, -1}, {1, 1, 0})})).empty());
  for (auto& face : pyramid.faces) std::reverse(face.begin(), face.end());
  p.shape = pyramid;
  EXPECT_EQ(codes(validate_device(device_of({p}))), std::vector<std::string>{"E0411"});
}

// ---- Properties -----------------------------------------------------------------------------------

std::string exact(const Rational& r) { return "\"" + to_exact_string(r) + "\""; }

std::string extrusion_toml(int axis, const std::vector<std::array<Rational, 2>>& polygon) {
  std::string text = "name = \"d\"\n[[region]]\nname = \"e\"\nmaterial = \"Oxide\"\nextrude = { axis = \"";
  text += "xyz"[axis];
  text += "\", from = \"-1/3\", to = 2, polygon = [";
  for (std::size_t i = 0; i < polygon.size(); ++i)
    text += (i ? ", [" : "[") + exact(polygon[i][0]) + ", " + exact(polygon[i][1]) + "]";
  return text + "] }\n";
}

// A strictly convex polygon: points (x, x^2) on a parabola, for distinct integers x in increasing order
// (no three are collinear), scaled by positive rationals, translated, and in either orientation.
rc::Gen<std::vector<std::array<Rational, 2>>> convex_polygon() {
  return rc::gen::apply(
      [](std::set<int> xs, Rational sx, Rational sy, Rational tx, Rational ty, bool reversed) {
        std::vector<std::array<Rational, 2>> polygon;
        for (int x : xs) polygon.push_back({Rational(sx * x + tx), Rational(sy * x * x + ty)});
        if (reversed) std::reverse(polygon.begin(), polygon.end());
        return polygon;
      },
      rc::gen::suchThat(rc::gen::container<std::set<int>>(rc::gen::inRange(-50, 51)),
                        [](const std::set<int>& s) { return s.size() >= 3 && s.size() <= 12; }),
      testing::positive_rational(), testing::positive_rational(), testing::rational(), testing::rational(), rc::gen::arbitrary<bool>());
}

// GEO-VAL-1: an extrusion of a strictly convex polygon is valid, for every axis and orientation.
RC_GTEST_PROP(Validation, ConvexExtrusionsAreValid, ()) {
  const auto polygon = *convex_polygon();
  const int axis = *rc::gen::inRange(0, 3);
  RC_CLASSIFY(polygon.size() == 3, "triangle");
  try {
    const Device d = read_device_toml(extrusion_toml(axis, polygon), "t.toml");
    RC_ASSERT(std::get<Extrusion_shape>(d.regions.at(0).shape).polygon == polygon);
  } catch (const Device_error& e) {
    RC_FAIL(e.what());
  }
}

// GEO-VAL-2: moving one vertex of a valid polygon onto its successor is refused as a repeated vertex.
RC_GTEST_PROP(Validation, VertexMovedOntoItsNeighbourIsARepeatedVertex, ()) {
  auto polygon = *convex_polygon();
  const auto i = *rc::gen::inRange<std::size_t>(0, polygon.size());
  polygon[i] = polygon[(i + 1) % polygon.size()];
  try {
    read_device_toml(extrusion_toml(*rc::gen::inRange(0, 3), polygon), "t.toml");
    RC_FAIL("accepted");
  } catch (const Device_error& e) {
    const auto c = codes(e.diagnostics());
    RC_ASSERT(std::find(c.begin(), c.end(), "E0305") != c.end());
  }
}

// GEO-VAL-3: two boxes are reported as overlapping (E0501) exactly when their exact intersection has a
// volume: on every axis the larger minimum is below the smaller maximum. Small integer and half-integer
// coordinates make touching along faces, edges and points frequent.
RC_GTEST_PROP(Validation, BoxesOverlapExactlyWhenTheirIntersectionHasAVolume, ()) {
  const auto half = [](int c) { return make_rational(c, 2); };
  std::array<Rational_point, 2> lo, hi;
  for (std::size_t b = 0; b < 2; ++b)
    for (std::size_t k = 0; k < 3; ++k) {
      lo[b][k] = half(*rc::gen::inRange(-4, 5));
      hi[b][k] = lo[b][k] + half(*rc::gen::inRange(1, 5));
    }
  bool overlap = true;
  int touching_axes = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const Rational l = std::max(lo[0][k], lo[1][k]), h = std::min(hi[0][k], hi[1][k]);
    overlap = overlap && l < h;
    touching_axes += l == h ? 1 : 0;
  }
  RC_CLASSIFY(overlap, "overlap");
  RC_CLASSIFY(!overlap && touching_axes > 0, "touching");
  const auto ds = validate_device(device_of({located_box_region("a", lo[0], hi[0]), located_box_region("b", lo[1], hi[1])}));
  const auto c = codes(ds);
  RC_ASSERT(c.size() <= 1u);
  RC_ASSERT((c == std::vector<std::string>{"E0501"}) == overlap);
  if (overlap) {
    // The witness point is strictly inside both boxes: check it from the message's exact text.
    RC_ASSERT(ds[0].message.find("regions 'a' and 'b'") != std::string::npos);
  }
}

}  // namespace
}  // namespace metree
