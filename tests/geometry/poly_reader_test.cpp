// The TetGen .poly reader: exact numbers, the bundled example against its TOML twin, region attributes,
// volume holes, the catalogue of bad .poly files (tests/data/bad/*.poly), and property GEO-POLY-1: a
// random device written as a PLC reads back to regions with exactly the same macro-elements.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "metree/geometry/device_reader.hpp"
#include "metree/geometry/fit.hpp"
#include "metree/geometry/poly_reader.hpp"
#include "metree/testing/files.hpp"
#include "metree/testing/generators.hpp"
#include "metree/testing/macro_grid_oracles.hpp"

using namespace metree::element;
using namespace metree::geometry;

namespace metree {
namespace {

namespace fs = std::filesystem;

const fs::path source_dir = fs::path(__FILE__).parent_path().parent_path().parent_path();

using testing::read_text;

// The fit as a sorted list of (region index, type, sorted physical vertices).
using Fit_by_region_index = std::vector<std::tuple<std::uint32_t, int, std::vector<Rational_point>>>;

Fit_by_region_index fingerprint(const Macro_grid& g) {
  Fit_by_region_index f;
  for (const auto& m : g.elements) {
    std::vector<Rational_point> v;
    for (const auto& p : vertices(m.element)) v.push_back(testing::physical_point(g.frame, p));
    std::sort(v.begin(), v.end());
    f.emplace_back(m.region, static_cast<int>(m.element.type), std::move(v));
  }
  std::sort(f.begin(), f.end());
  return f;
}

// A unit cube [0,1]^3 with region point `seed` and the given trailing lists.
std::string cube(const std::string& tail) {
  return "8 3 0 0\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0 0 1\n6 1 0 1\n7 1 1 1\n8 0 1 1\n"
         "6 0\n1\n4 1 2 3 4\n1\n4 5 6 7 8\n1\n4 1 2 6 5\n1\n4 2 3 7 6\n1\n4 3 4 8 7\n1\n4 4 1 5 8\n" + tail;
}

TEST(Poly, ExampleFitsLikeItsTomlTwin) {
  const Device poly = read_device_file((source_dir / "examples" / "pyramid.poly").string());
  const Device toml = read_device_file((source_dir / "examples" / "pyramid.toml").string());
  ASSERT_EQ(poly.regions.size(), 2u);
  EXPECT_EQ(poly.name, "pyramid");
  EXPECT_EQ(poly.regions[0].name, "region_1");
  EXPECT_EQ(poly.regions[0].material, "region_1");
  EXPECT_EQ(poly.regions[1].name, "region_2");
  for (std::size_t r = 0; r < 2; ++r)
    EXPECT_EQ(volume(boundary(poly.regions[r].shape)), volume(boundary(toml.regions[r].shape))) << r;
  EXPECT_EQ(fingerprint(fit_device(poly)), fingerprint(fit_device(toml)));
}

TEST(Poly, CoordinatesAreExact) {
  // 0.01 is exactly 1/100, 1e-2 too; a fraction p/q is read as well (TetGen itself would not).
  const std::string text =
      "8 3 0 0\n0 0 0 0\n1 0.01 0 0\n2 0.01 1e-2 0\n3 0 0.01 0\n4 0 0 1/3\n5 0.01 0 1/3\n6 0.01 0.01 1/3\n7 0 0.01 1/3\n"
      "6 0\n1\n4 0 1 2 3\n1\n4 4 5 6 7\n1\n4 0 1 5 4\n1\n4 1 2 6 5\n1\n4 2 3 7 6\n1\n4 3 0 4 7\n0\n";
  const Device d = read_device_poly(text, "tiny.poly");
  ASSERT_EQ(d.regions.size(), 1u);
  EXPECT_EQ(d.regions[0].name, "region_0");  // no region list: the enclosed part gets attribute 0
  EXPECT_EQ(volume(boundary(d.regions[0].shape)), make_rational(1, 30000));
}

TEST(Poly, AttributesNameRegionsAndHolesRemoveParts) {
  // Two cubes stacked along z: the lower with attribute 7, the upper removed by a volume hole.
  const std::string nodes =
      "12 3 0 0\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0 0 1\n6 1 0 1\n7 1 1 1\n8 0 1 1\n9 0 0 2\n10 1 0 2\n11 1 1 2\n12 0 1 2\n";
  const std::string facets =
      "11 1\n1 0 1\n4 1 2 3 4\n1\n4 5 6 7 8\n1\n4 9 10 11 12\n"
      "1\n4 1 2 6 5\n1\n4 2 3 7 6\n1\n4 3 4 8 7\n1\n4 4 1 5 8\n"
      "1\n4 5 6 10 9\n1\n4 6 7 11 10\n1\n4 7 8 12 11\n1\n4 8 5 9 12\n";
  const Device d = read_device_poly(nodes + facets + "1\n1 0.5 0.5 1.5\n1\n1 0.5 0.5 0.5 7 0.1\n", "two.poly");
  ASSERT_EQ(d.regions.size(), 1u);
  EXPECT_EQ(d.regions[0].name, "region_7");
  EXPECT_EQ(volume(boundary(d.regions[0].shape)), 1);
  // Without the hole, the upper cube has no region point: refused (E0712).
  try {
    read_device_poly(nodes + facets + "0\n1\n1 0.5 0.5 0.5 7\n", "two.poly");
    FAIL() << "accepted";
  } catch (const Device_error& e) {
    EXPECT_EQ(e.diagnostics().at(0).code, "E0712") << e.what();
  }
  // Two parts with the same attribute: region_7 and region_7.2.
  const Device twice = read_device_poly(nodes + facets + "0\n2\n1 0.5 0.5 0.5 7\n2 0.5 0.5 1.5 7\n", "two.poly");
  ASSERT_EQ(twice.regions.size(), 2u);
  EXPECT_EQ(twice.regions[1].name, "region_7.2");
  EXPECT_EQ(twice.regions[1].material, "region_7");
}

TEST(Poly, FacetHoleOpensTheCube) {
  // The top facet with a square hole in it: the cube is open, so its region point is not enclosed.
  const std::string text =
      "12 3 0 0\n1 0 0 0\n2 3 0 0\n3 3 3 0\n4 0 3 0\n5 0 0 3\n6 3 0 3\n7 3 3 3\n8 0 3 3\n9 1 1 3\n10 2 1 3\n11 2 2 3\n12 1 2 3\n"
      "6 0\n1\n4 1 2 3 4\n2 1\n4 5 6 7 8\n4 9 10 11 12\n1 1.5 1.5 7\n1\n4 1 2 6 5\n1\n4 2 3 7 6\n1\n4 3 4 8 7\n1\n4 4 1 5 8\n"
      "0\n1\n1 0.5 0.5 0.5 1\n";
  try {
    read_device_poly(text, "open.poly");
    FAIL() << "accepted";
  } catch (const Device_error& e) {
    EXPECT_EQ(e.diagnostics().at(0).code, "E0708") << e.what();
  }
  // Without the facet hole the inner square only subdivides the top facet: a closed cube of volume 27.
  std::string closed = text;
  closed.replace(closed.find("2 1\n4 5"), 3, "2 0");
  closed.erase(closed.find("1 1.5 1.5 7\n"), 12);
  const Device d = read_device_poly(closed, "closed.poly");
  EXPECT_EQ(volume(boundary(d.regions.at(0).shape)), 27);
}

TEST(Poly, CommentsAndContinuedCornerLists) {
  const std::string text = "# a cube\n" + cube("0 # no holes\n\n1\n1 0.5 0.5 0.5 3   # the region\n");
  std::string wrapped = text;
  wrapped.replace(wrapped.find("4 5 6 7 8"), 9, "4 5 6\n 7 8 # continued");
  EXPECT_EQ(read_device_poly(wrapped, "c.poly").regions.at(0).name, "region_3");
}

// The catalogue: every tests/data/bad/*.poly starts with '# expect: E07xx substring' (or another code
// of validation) and is refused with it; at least two files per code.
TEST(PolyCatalogue, EveryBadFileIsRefusedWithItsExpectedCodeAndMessage) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(source_dir / "tests" / "data" / "bad"))
    if (entry.path().extension() == ".poly") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  std::map<std::string, int> files_per_code;
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const std::string text = read_text(path);
    const std::string prefix = "# expect: ";
    ASSERT_EQ(text.rfind(prefix, 0), 0u) << "the first line must be '# expect: E07xx <substring>'";
    const std::string line = text.substr(prefix.size(), text.find('\n') - prefix.size());
    const std::string code = line.substr(0, line.find(' '));
    const std::string substring = line.find(' ') == std::string::npos ? "" : line.substr(line.find(' ') + 1);
    ASSERT_FALSE(substring.empty());
    ++files_per_code[code];
    try {
      read_device_file(path.string());
      ADD_FAILURE() << "accepted";
    } catch (const Device_error& e) {
      const auto& ds = e.diagnostics();
      EXPECT_TRUE(std::any_of(ds.begin(), ds.end(), [&](const Diagnostic& d) {
        return d.code == code && d.message.find(substring) != std::string::npos && d.location.line > 0 && d.location.file == path.string();
      })) << "expected " << code << " containing '" << substring << "', got:\n"
          << e.what();
    }
  }
  for (int c = 1; c <= 14; ++c) {
    const std::string code = c < 10 ? "E070" + std::to_string(c) : "E07" + std::to_string(c);
    EXPECT_GE(files_per_code[code], 2) << "code " << code << " has fewer than two files";
  }
}

// ---- GEO-POLY-1 -----------------------------------------------------------------------------------

// The device's region boundaries as a PLC: one facet per region face (a face shared by two regions is
// written twice, which the reader accepts), a region point inside each region (an atom of its first
// macro-element) and a volume hole in every atom of the grid's box that no region fills, so that empty
// pockets enclosed by regions are removed.
std::optional<std::string> write_poly(const Device& d, const Macro_grid& g) {
  std::map<Rational_point, int> index;
  std::vector<Rational_point> nodes;
  std::string facets;
  std::size_t facet_count = 0;
  for (const auto& r : d.regions) {
    const auto p = boundary(r.shape);
    for (const auto& f : p.faces) {
      facets += "1\n" + std::to_string(f.size());
      for (int i : f) {
        const auto& v = p.vertices[static_cast<std::size_t>(i)];
        const auto [it, added] = index.emplace(v, static_cast<int>(nodes.size()));
        if (added) nodes.push_back(v);
        facets += " " + std::to_string(it->second);
      }
      facets += "\n";
      ++facet_count;
    }
  }
  auto point = [](const Rational_point& p) { return to_exact_string(p[0]) + " " + to_exact_string(p[1]) + " " + to_exact_string(p[2]); };
  auto atom_point = [&](const Lattice_box& box, int atom) {
    const Rational_point lo = testing::physical_point(g.frame, box.min), hi = testing::physical_point(g.frame, box.max);
    Rational_point x;
    for (std::size_t k = 0; k < 3; ++k) x[k] = lo[k] + atom_interior_point(atom)[k] * (hi[k] - lo[k]);
    return x;
  };
  std::map<Lattice_box, Atom_mask> filled;
  std::vector<std::string> seeds(d.regions.size());
  for (const auto& m : g.elements) {
    const Atom_mask atoms = atom_mask(m.element.type, m.element.orientation);
    filled[m.element.box] |= atoms;
    if (seeds[m.region].empty()) {
      int atom = 0;
      while (!((atoms >> atom) & 1u)) ++atom;
      seeds[m.region] = point(atom_point(m.element.box, atom));
    }
  }
  std::vector<std::string> holes;
  const auto& X = g.frame;
  for (std::int64_t i = 0; i + 1 < static_cast<std::int64_t>(X.lines(0).size()); ++i)
    for (std::int64_t j = 0; j + 1 < static_cast<std::int64_t>(X.lines(1).size()); ++j)
      for (std::int64_t k = 0; k + 1 < static_cast<std::int64_t>(X.lines(2).size()); ++k) {
        const Lattice_box box{X.corner(i, j, k), X.corner(i + 1, j + 1, k + 1)};
        const Atom_mask atoms = filled.count(box) ? filled[box] : 0;
        for (int a = 0; a < atom_count(); ++a)
          if (!((atoms >> a) & 1u)) holes.push_back(point(atom_point(box, a)));
      }
  if (holes.size() > max_poly_points) return std::nullopt;
  std::string text = "# written by GEO-POLY-1\n" + std::to_string(nodes.size()) + " 3 0 0\n";
  for (std::size_t i = 0; i < nodes.size(); ++i) text += std::to_string(i) + " " + point(nodes[i]) + "\n";
  text += std::to_string(facet_count) + " 0\n" + facets + std::to_string(holes.size()) + "\n";
  for (std::size_t h = 0; h < holes.size(); ++h) text += std::to_string(h) + " " + holes[h] + "\n";
  text += std::to_string(d.regions.size()) + "\n";
  for (std::size_t r = 0; r < d.regions.size(); ++r) text += std::to_string(r) + " " + seeds[r] + " " + std::to_string(r + 1) + "\n";
  return text;
}

RC_GTEST_PROP(Poly, RandomDeviceWrittenAsPlcFitsTheSame, ()) {
  const Device d = *testing::fittable_device();
  Fit_options options;
  options.grid.max_lines_per_axis = 64;
  Macro_grid g{Lattice_frame({{{0, 1}, {0, 1}, {0, 1}}}, 1), {}, 0};
  try {
    g = fit_device(d, options);
  } catch (const Limit_error&) {
    RC_DISCARD("grid closure reached the line limit (Figure 12)");
  }
  const auto text = write_poly(d, g);
  if (!text) RC_DISCARD("too many empty atoms for the hole list");
  Poly_options poly_options;
  poly_options.grid = options.grid;
  Device read;
  try {
    read = read_device_poly(*text, "random.poly", poly_options);
  } catch (const Device_error& e) {
    RC_FAIL(std::string("the PLC of a valid device is refused:\n") + e.what() + "\n--- the PLC:\n" + *text);
  }
  RC_ASSERT(read.regions.size() == d.regions.size());
  for (std::size_t r = 0; r < d.regions.size(); ++r) {
    RC_ASSERT(read.regions[r].name == "region_" + std::to_string(r + 1));
    RC_ASSERT(volume(boundary(read.regions[r].shape)) == volume(boundary(d.regions[r].shape)));
  }
  RC_ASSERT(fingerprint(fit_device(read, options)) == fingerprint(g));
}

}  // namespace
}  // namespace metree
