// Properties of the whole pipeline after refinement: Algorithm 3 and the assembled mesh, judged by the
// independent exact checkers over the whole mesh (not leaf by leaf).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include "metree/testing/generators.hpp"
#include "metree/testing/pipeline_cases.hpp"
#include "metree/check.hpp"

using namespace metree::element;
using namespace metree::geometry;
using namespace metree::forest;

namespace metree {
namespace {

using namespace metree::testing;

/// The properties below that run the pipeline more than once per case take fewer refinement steps:
/// TESS-4 keeps the generator's full depth, the others trade depth for time (docs/tessellate.md).
constexpr int shallow_steps = 5;

void check_report(const Meshed_case& r) {
  if (r.limit_reached) {
    RC_TAG("Algorithm 3 reached its limit");
    return;
  }
  const check::Check_report report = check::check_mesh(r.mesh, r.volumes);
  for (const auto& v : report.conformity.violations) RC_FAIL(check::describe(r.mesh, v));
  for (const auto& v : report.delaunay.violations) RC_FAIL(check::describe(r.mesh, v));
  for (const auto& v : report.theorem_4.violations) RC_FAIL(check::describe(r.mesh, v));
  for (const auto& v : report.voronoi.violations) RC_FAIL(check::describe(r.mesh, v));
}

void check_admissible(const Pipeline_case& c) {
  RC_TAG(c.shape.shape);
  check_report(mesh_case(c));
}

// TESS-4 (Definitions 3, 4, Theorem 8): after Algorithm 3, on one brick, prism or pyramid (any
// orientation), 2 x 2 x 1 bricks, two prisms or three pyramids, with random refinements and edge ratios:
// a conforming mesh - positive volumes that sum to each region's exact volume and to the domain's, no
// face shared by three cells, no hanging point, no face region covered by different polygons from its two
// sides (the face-to-face rule and the crossing edges of docs/tessellate.md) - in which every cell's
// circumsphere is empty of all mesh points (global Delaunay), every boundary and interface face passes
// the diametral-sphere test against all mesh points, and no Voronoi vertex lies outside its region.
RC_GTEST_PROP(Tessellation, TheMeshIsConformingDelaunayWithNoVoronoiVertexOutside, ()) { check_admissible(*pipeline_case()); }

// TESS-9: fitted devices with slanted sides (the cut patterns' prisms, and bricks cut along their
// neighbours' diagonals so that the macro-grid is face to face, docs/geometry.md), refined at random:
// where Algorithm 3 settles within the small limits of tests/support/pipeline.hpp (40 loops, 20,000
// points), the mesh is admissible as in TESS-4. With the cuts switched off, 21 of 300 cases ran into
// those limits; with them, few do (docs/tessellate.md, "What is not proved yet"), so reaching the limit
// is tagged, as in TESS-4, not failed.
RC_GTEST_PROP(Tessellation, FittedSlantedDevicesMeshAdmissibly, ()) {
  const Device device = *slanted_extrusion_device();
  Fit_options options;
  options.grid.max_lines_per_axis = 16;
  options.max_macro_elements = 40;
  std::optional<Macro_grid> grid;
  try {
    grid = fit_device(device, options);
  } catch (const Limit_error&) {
    RC_DISCARD("the fit reached its small limits");
  }
  RC_TAG(grid->elements.size() < 10 ? "under 10 macro-elements" : "10 to 40");
  std::vector<Forest::Root> roots;
  for (const auto& m : grid->elements) roots.push_back({m.element, m.region});
  Forest forest(roots);
  apply_steps(forest, *random_steps(shallow_steps), 3);
  std::vector<std::string> names;
  for (const auto& region : device.regions) names.push_back(region.name);
  check_report(mesh_forest_case(std::move(forest), grid->frame, names));
}

// TESS-9 found it: the oxide prism under the slant from (3, 1) to (4, 1/2) (in y, z) has a slanted
// boundary face whose diametral sphere, and a circumsphere, bulge through the empty half of the prism's
// cell onto the point (1, 4, 3/4) of the end box's face x = 1 - no neighbour of the prism. Algorithm 3
// refines such a leaf once every leaf is settled on its own points (src/tessellate/encroachment.hpp).
TEST(Tessellation, ALeafWhoseSphereReachesAcrossTheOutsideIsRefined) {
  Device device;
  device.name = "extrusion";
  device.regions.push_back(Region{"oxide", "Oxide", Extrusion_shape{0, 0, 1, {{0, 0}, {5, 0}, {3, 1}, {1, 1}}}, {}});
  device.regions.push_back(Region{"substrate", "Silicon", Box_shape{{0, 0, -2}, {1, 5, 0}}, {}});
  device.regions.push_back(Region{"end", "Oxide", Box_shape{{1, 4, 0}, {2, 5, 1}}, {}});
  Fit_options options;
  options.grid.max_lines_per_axis = 16;
  options.max_macro_elements = 40;
  const Macro_grid grid = fit_device(device, options);
  std::vector<Forest::Root> roots;
  for (const auto& m : grid.elements) roots.push_back({m.element, m.region});
  Forest forest(roots);
  apply_steps(forest, {{0, 3}, {37, 4}}, 3);
  const Meshed_case r = mesh_forest_case(std::move(forest), grid.frame, {"oxide", "substrate", "end"});
  ASSERT_FALSE(r.limit_reached);
  EXPECT_GT(r.smoothing.boundary_refinements, 0u);
  const check::Check_report report = check::check_mesh(r.mesh, r.volumes);
  EXPECT_TRUE(report.delaunay.ok() && report.theorem_4.ok() && report.voronoi.ok() && report.conformity.ok());
}

// TESS-5: every leaf is splittable after Algorithm 3 (assemble_mesh throws otherwise), and the counts
// add up: the points added are the points of the mesh beyond those before smoothing.
RC_GTEST_PROP(Tessellation, SmoothingCountsAddUp, ()) {
  const Pipeline_case c = *pipeline_case(shallow_steps);
  const Meshed_case r = mesh_case(c);
  RC_PRE(!r.limit_reached);
  RC_ASSERT(r.smoothing.points_before + r.smoothing.points_added == r.mesh.points.size());
  RC_ASSERT(r.smoothing.points_inserted <= r.smoothing.points_added);
}

// TESS-6: a rational translation of the device translates the mesh and changes nothing else; the same
// input gives the same mesh, on one thread as on three (Algorithm 3's per-leaf work and the assembly,
// whose chunks of leaves are concatenated in leaf order).
RC_GTEST_PROP(Tessellation, TranslationInvariantAndDeterministic, ()) {
  const Pipeline_case c = *pipeline_case(shallow_steps);
  const Rational shift = make_rational(*rc::gen::inRange(-50, 50), *rc::gen::inRange(1, 9));
  // A case that reaches Algorithm 3's limits is the slowest kind (up to 20,000 points): discard it
  // before the second and third runs (one CI run spent 474 s here when all three came first).
  Case_limits one_thread, three_threads;
  one_thread.threads = 1;
  three_threads.threads = 3;
  const Meshed_case a = mesh_case(c, 0, three_threads);
  RC_PRE(!a.limit_reached);
  const Meshed_case b = mesh_case(c, shift), again = mesh_case(c, 0, one_thread);
  RC_ASSERT(b.limit_reached == a.limit_reached);
  RC_ASSERT(a.mesh == again.mesh);
  RC_ASSERT(a.mesh.cells == b.mesh.cells);
  RC_ASSERT(a.mesh.points.size() == b.mesh.points.size());
  for (std::size_t i = 0; i < a.mesh.points.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) RC_ASSERT(a.mesh.points[i][k] + shift == b.mesh.points[i][k]);
}

// The mesh of `c` and the mesh of its image under the cube symmetry `s`: the roots, the refinements
// and the grid spacings all mapped by s, with a map from the first mesh's points to the second's.
struct Mirrored_meshes {
  Meshed_case original, image;
  std::function<Rational_point(const Rational_point&)> map;
};

Mirrored_meshes mirrored_meshes(const Pipeline_case& c, Cube_symmetry s, const Case_limits& limits = {}) {
  const Lattice_frame frame = spacing_frame(c.spacing, 0);
  Forest forest(c.shape.roots);
  const std::vector<Applied_request> requests = apply_steps(forest, c.steps, 3);

  // s maps the lattice box [0, n * side] of the roots to [-n * side, 0] along a flipped axis: shift it back.
  std::array<Lattice_coordinate, 3> cells{};
  for (const auto& root : c.shape.roots)
    for (int a = 0; a < 3; ++a) cells[a] = std::max(cells[a], root.element.box.max[a] / forest_cube_side);
  const auto image_of = [&](const Element& e) {
    Element t = transformed(e, s);
    for (int i = 0; i < 3; ++i)
      if (s.flips(i)) {
        t.box.min[i] += cells[s.source_axis(i)] * forest_cube_side;
        t.box.max[i] += cells[s.source_axis(i)] * forest_cube_side;
      }
    return t;
  };
  std::vector<Forest::Root> roots;
  for (const auto& root : c.shape.roots) roots.push_back({image_of(root.element), root.region});
  Forest image(roots);
  for (const Applied_request& request : requests) {
    const Element target = image_of(request.element);
    const auto leaves = image.leaves();
    const auto leaf = std::find_if(leaves.begin(), leaves.end(), [&](Node_index n) { return image.node(n).element == target; });
    RC_ASSERT(leaf != leaves.end());
    image.refine(*leaf, s.push_axes(request.axes));
  }

  // New axis i has the lines of old axis p(i), in reverse order of the used cells where it is flipped.
  std::array<std::vector<Rational>, 3> lines;
  std::array<Rational, 3> length;
  for (int i = 0; i < 3; ++i) {
    const int p = s.source_axis(i);
    std::vector<Rational> old_lines{frame.physical(p, 0), frame.physical(p, forest_cube_side), frame.physical(p, 2 * forest_cube_side)};
    length[i] = old_lines[static_cast<std::size_t>(cells[p])];
    lines[i] = old_lines;
    if (s.flips(i))
      for (std::size_t k = 0; k <= static_cast<std::size_t>(cells[p]); ++k) lines[i][k] = length[i] - old_lines[static_cast<std::size_t>(cells[p]) - k];
  }
  const Lattice_frame image_frame(lines, 20);

  Mirrored_meshes m{mesh_forest_case(std::move(forest), frame, {"r0", "r1"}, limits),
                    mesh_forest_case(std::move(image), image_frame, {"r0", "r1"}, limits), {}};
  m.map = [s, length](const Rational_point& x) {
    Rational_point y;
    for (int i = 0; i < 3; ++i) {
      const Rational& v = x[static_cast<std::size_t>(s.source_axis(i))];
      y[static_cast<std::size_t>(i)] = s.flips(i) ? length[static_cast<std::size_t>(i)] - v : v;
    }
    return y;
  };
  return m;
}

// A cell's circumcentre (exact): its vertices are cospherical, any four of them not coplanar fix it.
Rational_point circumcentre(const Mesh& mesh, const Cell& cell) {
  const auto point = [&](std::size_t k) {
    const auto& x = mesh.points[cell.vertices[k]];
    return Point_3(x[0], x[1], x[2]);
  };
  const std::size_t n = cell.vertices.size();
  for (std::size_t a = 1; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t d = b + 1; d < n; ++d)
        if (CGAL::orientation(point(0), point(a), point(b), point(d)) != CGAL::COPLANAR) {
          const Point_3 c = CGAL::circumcenter(point(0), point(a), point(b), point(d));
          return {c.x(), c.y(), c.z()};
        }
  RC_FAIL("a flat cell");
}

// The mesh up to the cutting of cospherical cells, which follows the point numbers and so is not
// symmetric: for every circumcentre and region, the set of the points of the cells around it.
std::set<std::pair<std::pair<Rational_point, std::uint32_t>, std::set<Rational_point>>> cospherical_groups(
    const Mesh& mesh, const std::function<Rational_point(const Rational_point&)>& map) {
  std::map<std::pair<Rational_point, std::uint32_t>, std::set<Rational_point>> groups;
  for (const Cell& cell : mesh.cells) {
    auto& group = groups[{map(circumcentre(mesh, cell)), cell.region}];
    for (const std::uint32_t v : cell.vertices) group.insert(map(mesh.points[v]));
  }
  return {groups.begin(), groups.end()};
}

// Invariance under the 48 cube symmetries: the image of a configuration (roots, refinements and grid
// spacings mapped by the symmetry) gets the image mesh - the same points (Algorithm 3 names only
// symmetric sets of points, docs/tessellate.md) and the same Delaunay cells. Only the cuts of
// cospherical cells may differ: they follow the point numbering. Algorithm 3 runs twice per case, so
// the cases stop at 5,000 points: one CI run spent 284 s here with the limit at 20,000, on the few cases
// that reach it; in 300 cases of one seed the same cases settled under either limit (docs/tessellate.md).
RC_GTEST_PROP(Tessellation, InvariantUnderTheCubeSymmetries, ()) {
  const Pipeline_case c = *pipeline_case(shallow_steps);
  const Cube_symmetry s = *cube_symmetry();
  RC_TAG(c.shape.shape);
  const Mirrored_meshes m = mirrored_meshes(c, s, Case_limits{40, 5'000});
  RC_TAG(m.original.limit_reached ? "limit reached" : m.original.mesh.points.size() < 1'000 ? "under 1,000 points" : "1,000 points or more");
  RC_ASSERT(m.original.limit_reached == m.image.limit_reached);
  RC_PRE(!m.original.limit_reached);
  std::set<Rational_point> mapped, image;
  for (const auto& x : m.original.mesh.points) mapped.insert(m.map(x));
  for (const auto& x : m.image.mesh.points) image.insert(x);
  RC_ASSERT(mapped == image);
  const auto identity = [](const Rational_point& x) { return x; };
  RC_ASSERT(cospherical_groups(m.original.mesh, m.map) == cospherical_groups(m.image.mesh, identity));
  RC_ASSERT(m.original.smoothing.loops == m.image.smoothing.loops);
}

// The case TESS-7 found (two prisms filling a cube, three refinements, y and z swapped): a cube leaf
// was splittable in one orientation only (TESS-11), and Algorithm 3 went different ways from pass 6.
TEST(Tessellation, TwoPrismsAndTheirImageWithYAndZSwappedMeshAlike) {
  Pipeline_case c;
  c.shape.shape = "two prisms";
  const Lattice_box box{{{0, 0, 0}}, {{forest_cube_side, forest_cube_side, forest_cube_side}}};
  c.shape.roots = {{Element{Element_type::prism, 5, box}, 0}, {Element{Element_type::prism, 6, box}, 1}};
  c.steps = {{3, 6}, {0, 6}, {10, 4}};
  c.spacing = {{{8, 1}, {8, 1}, {4, 1}}};
  const Mirrored_meshes m = mirrored_meshes(c, Cube_symmetry::from({0, 2, 1}, 0));
  ASSERT_FALSE(m.original.limit_reached);
  ASSERT_FALSE(m.image.limit_reached);
  std::set<Rational_point> mapped, image;
  for (const auto& x : m.original.mesh.points) mapped.insert(m.map(x));
  for (const auto& x : m.image.mesh.points) image.insert(x);
  EXPECT_EQ(mapped.size(), image.size());
  EXPECT_TRUE(mapped == image);
  EXPECT_EQ(m.original.smoothing.loops, m.image.smoothing.loops);
}

}  // namespace
}  // namespace metree
