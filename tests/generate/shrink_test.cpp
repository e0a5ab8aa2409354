// Whole device files as TOML, the convex hull, and shrinking (docs/generate.md, "Shrinking"):
//   TOML-1   every device file of examples/ and tests/data/good/, written by write_device_file_toml and
//            read back, has the same device, refinement and doping (source locations aside);
//   HULL-1   detail::convex_hull of random lattice points against CGAL's convex_hull_3: a polyhedron
//            exactly when the points span a solid and all are vertices of CGAL's hull; then it
//            is a valid region of the same exact volume (valid but for E0413: metree fits only faces
//            whose normals have a zero component);
//   SHRINK-2 with a predicate that needs one region and some of its vertices, shrinking ends at that
//            region alone, with at least those vertices, and every device it offered was valid;
//   SHRINK-3 a coordinate is rounded on its own axis, not where the same value is another axis';
//   CONFORM-1 two boxes that share part of a face without sharing the face do not conform (metree shrink
//            then offers no .poly or .geo); meeting in the whole face or along an edge they do.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "metree/generate.hpp"
#include "metree/generate/polyhedra.hpp"
#include "metree/geometry/device_reader.hpp"
#include "metree/geometry/validation.hpp"
#include "metree/kernel/vector.hpp"

namespace metree::generate {
namespace {

namespace fs = std::filesystem;
using geometry::Device;

void forget_locations(Device_file& f) {
  f.device.location = {};
  for (auto& r : f.device.regions) r.location = {};
  for (auto& c : f.device.contacts) c.location = {};
  auto& r = f.refinement.refinement;
  for (auto& b : r.boxes) b.location = {};
  for (auto& i : r.interfaces) i.location = {};
  for (auto& x : r.fields) x.location = {};
  for (auto& p : f.refinement.doping) p.location = {};
}

Device_file read_file_text(const std::string& text, const std::string& name) {
  Device_file f;
  f.device = geometry::read_device_toml(text, name);
  f.refinement = geometry::read_refinement_toml(text, name, f.device);
  forget_locations(f);
  return f;
}

TEST(DeviceFileToml, EveryGoodDeviceFileReadsBackTheSame) {
  const fs::path source = fs::path(__FILE__).parent_path().parent_path().parent_path();
  int files = 0, with_doping = 0;
  for (const fs::path& directory : {source / "examples", source / "tests" / "data" / "good"})
    for (const auto& entry : fs::recursive_directory_iterator(directory)) {  // examples/paper/ too
      if (entry.path().extension() != ".toml") continue;
      SCOPED_TRACE(entry.path().string());
      const Device_file original = read_file_text(geometry::read_text_file(entry.path().string()), entry.path().string());
      const std::string text = write_device_file_toml(original, "written back");
      EXPECT_EQ(read_file_text(text, "written.toml"), original) << text;
      ++files;
      with_doping += !original.refinement.doping.empty();
    }
  EXPECT_GE(files, 10);
  EXPECT_GE(with_doping, 2);  // the test reaches the doping writer
}

TEST(DeviceFileToml, NumbersStayExact) {
  Device_file f;
  f.device.name = "numbers";
  geometry::Region r;
  r.name = "a";
  r.material = "Silicon";
  r.shape = geometry::Box_shape{{make_rational(1, 3), 0, Rational(mpz_class("100000000000000000000"))},
                                {1, make_rational(1, 100), Rational(mpz_class("100000000000000000001"))}};
  f.device.regions.push_back(r);
  const std::string text = write_device_toml(f.device, "c");
  EXPECT_NE(text.find("\"1/3\""), std::string::npos) << text;
  EXPECT_NE(text.find("1e20"), std::string::npos) << text;
  EXPECT_NE(text.find("\"100000000000000000001\""), std::string::npos) << text;
  EXPECT_EQ(read_file_text(text, "n.toml").device, read_file_text(write_device_toml(read_file_text(text, "n.toml").device, "d"), "m.toml").device);
  EXPECT_EQ(std::get<geometry::Box_shape>(read_file_text(text, "n.toml").device.regions[0].shape).min[0], make_rational(1, 3));
}

using Cgal_polyhedron = CGAL::Polyhedron_3<Kernel>;

Rational signed_volume_times_6(const std::vector<Rational_point>& vertices, const std::vector<std::vector<int>>& faces) {
  Rational total = 0;
  for (const auto& face : faces)
    for (std::size_t i = 1; i + 1 < face.size(); ++i)
      total += determinant(vertices[static_cast<std::size_t>(face[0])], vertices[static_cast<std::size_t>(face[i])],
                           vertices[static_cast<std::size_t>(face[i + 1])]);
  return total;
}

RC_GTEST_PROP(ConvexHull, MatchesCgalsHull, ()) {
  const auto count = *rc::gen::inRange<std::size_t>(4, 11);
  const auto cells = *rc::gen::unique<std::vector<int>>(count, rc::gen::inRange(0, 125));  // of a 5 x 5 x 5 grid
  std::vector<Rational_point> points;
  for (const int c : cells) points.push_back({c / 25, c / 5 % 5, c % 5});
  std::vector<Point_3> cgal_points;
  for (const auto& p : points) cgal_points.push_back(to_point_3(p));
  Cgal_polyhedron cgal;
  const bool solid = !CGAL::coplanar(cgal_points[0], cgal_points[1], cgal_points[2], cgal_points[3]) || [&] {
    for (std::size_t i = 3; i < cgal_points.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        for (std::size_t k = 0; k < j; ++k)
          for (std::size_t l = 0; l < k; ++l)
            if (!CGAL::coplanar(cgal_points[i], cgal_points[j], cgal_points[k], cgal_points[l])) return true;
    return false;
  }();
  const auto hull = detail::convex_hull(points);
  if (!solid) {
    RC_ASSERT(!hull);
    return;
  }
  CGAL::convex_hull_3(cgal_points.begin(), cgal_points.end(), cgal);
  std::vector<Rational_point> cgal_vertices;
  std::map<Cgal_polyhedron::Vertex_const_handle, int> number;
  for (auto v = cgal.vertices_begin(); v != cgal.vertices_end(); ++v)
    number[v] = static_cast<int>(cgal_vertices.size()), cgal_vertices.push_back(to_rational_point(v->point()));
  std::vector<std::vector<int>> cgal_faces;
  for (auto f = cgal.facets_begin(); f != cgal.facets_end(); ++f) {
    std::vector<int> face;
    auto h = f->facet_begin();
    do face.push_back(number[h->vertex()]); while (++h != f->facet_begin());
    cgal_faces.push_back(face);
  }
  RC_CLASSIFY(hull.has_value(), "a polyhedron");
  RC_ASSERT(hull.has_value() == (cgal_vertices.size() == points.size()));
  if (!hull) return;
  RC_ASSERT(signed_volume_times_6(hull->vertices, hull->faces) == signed_volume_times_6(cgal_vertices, cgal_faces));
  Device device;
  device.name = "hull";
  device.regions.push_back({"h", "Silicon", *hull, {}});
  const auto diagnostics = geometry::validate_device(device);
  for (const auto& d : diagnostics) RC_LOG() << geometry::to_string(d) << "\n";
  for (const auto& p : hull->vertices) RC_LOG() << to_exact_string(p) << " ";
  // A face whose normal has three non-zero components is a valid face that metree cannot fit (E0413).
  RC_ASSERT(std::all_of(diagnostics.begin(), diagnostics.end(), [](const geometry::Diagnostic& d) { return d.code == "E0413"; }));
}

// SHRINK-2: the predicate holds while the device has region `needed` with at least `corners` vertices.
RC_GTEST_PROP(Shrink, KeepsTheRegionAndTheVerticesThePredicateNeeds, ()) {
  Generate_options options;
  options.seed = *rc::gen::arbitrary<std::uint64_t>();
  options.regions = *rc::gen::inRange(2, 7);
  const Device device = generate_device(options);
  const auto& chosen = device.regions[*rc::gen::inRange<std::size_t>(0, device.regions.size())];
  const std::string needed = chosen.name;
  const std::size_t corners = geometry::boundary(chosen.shape).vertices.size() - *rc::gen::inRange<std::size_t>(0, 3);
  bool offered_invalid = false;
  auto holds = [&](const Device_file& f) {
    offered_invalid = offered_invalid || !geometry::validate_device(f.device).empty();
    for (const auto& r : f.device.regions)
      if (r.name == needed) return geometry::boundary(r.shape).vertices.size() >= corners;
    return false;
  };
  Shrink_counts counts;
  const Device_file smallest = shrink_device_file(Device_file{device, {}}, holds, &counts);
  RC_ASSERT(!offered_invalid);
  RC_ASSERT(smallest.device.regions.size() == 1u);
  RC_ASSERT(smallest.device.regions[0].name == needed);
  RC_ASSERT(geometry::boundary(smallest.device.regions[0].shape).vertices.size() >= corners);
  RC_ASSERT(counts.regions_removed == static_cast<int>(device.regions.size()) - 1);
  RC_ASSERT(geometry::validate_device(smallest.device).empty());
}

geometry::Region box_region(const std::string& name, Rational_point min, Rational_point max) {
  return {name, "Silicon", geometry::Box_shape{std::move(min), std::move(max)}, {}};
}

// SHRINK-3: a coordinate is rounded on its own axis only. 3/2 is the box's end along x and along y; the
// predicate needs y's, so x's alone is rounded (to 2, halves away from zero).
TEST(Shrink, RoundsACoordinateOnItsOwnAxis) {
  const Device device{"round", {box_region("a", {0, 0, 0}, {make_rational(3, 2), make_rational(3, 2), 1})}, {}, {}};
  auto needs_y = [](const Device_file& f) { return std::get<geometry::Box_shape>(f.device.regions[0].shape).max[1] == make_rational(3, 2); };
  Shrink_counts counts;
  const Device_file smallest = shrink_device_file(Device_file{device, {}}, needs_y, &counts);
  EXPECT_EQ(std::get<geometry::Box_shape>(smallest.device.regions[0].shape).max, (Rational_point{2, make_rational(3, 2), 1}));
  EXPECT_EQ(counts.coordinates_rounded, 1);
}

TEST(Conformity, FacesThatShareAPieceOfAPlaneMustBeTheSameFace) {
  Device whole{"whole", {box_region("a", {0, 0, 0}, {1, 1, 1}), box_region("b", {1, 0, 0}, {2, 1, 1})}, {}, {}};
  EXPECT_NO_THROW(detail::require_conforming_faces(whole));
  Device part{"part", {box_region("a", {0, 0, 0}, {1, 1, 1}), box_region("b", {1, 0, 0}, {2, 2, 1})}, {}, {}};
  EXPECT_THROW(detail::require_conforming_faces(part), std::logic_error);
  Device touching_at_an_edge{"edge", {box_region("a", {0, 0, 0}, {1, 1, 1}), box_region("b", {1, 1, 0}, {2, 2, 1})}, {}, {}};
  EXPECT_NO_THROW(detail::require_conforming_faces(touching_at_an_edge));
}

}  // namespace
}  // namespace metree::generate
