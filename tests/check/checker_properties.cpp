// Properties of the checkers (RapidCheck, shrinking): exact Delaunay triangulations and tensor grids of
// bricks pass every checker, and one local change - a flip, a moved vertex, a missing cell - is found.
// Theorem 4 is cross-checked three ways on random point sets: on the hull of the point set, on the
// boundary faces of its Delaunay mesh, and through the Voronoi vertices (circumcentres) outside the hull.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>

#include "metree/testing/check_generators.hpp"
#include "metree/check.hpp"


namespace metree::check {
namespace {

using testing::cgal;

std::string all_violations(const Mesh& mesh, const Check_report& report) {
  std::string text;
  for (const auto& v : report.conformity.violations) text += describe(mesh, v) + "\n";
  for (const auto& v : report.delaunay.violations) text += describe(mesh, v) + "\n";
  for (const auto& v : report.theorem_4.violations) text += describe(mesh, v) + "\n";
  for (const auto& v : report.voronoi.violations) text += describe(mesh, v) + "\n";
  return text;
}

rc::Gen<std::vector<Rational_point>> point_sets() {
  // Tiny integer boxes (many cospherical and coplanar subsets) and wider rational ones.
  return rc::gen::oneOf(testing::spanning_point_set(4, 14, 1, 1), testing::spanning_point_set(5, 20, 3, 1),
                        testing::spanning_point_set(5, 24, 1000, 7));
}

RC_GTEST_PROP(CheckerProperties, ExactDelaunayTriangulationIsDelaunayAndConforming, ()) {
  const std::vector<Rational_point> points = *point_sets();
  const Mesh mesh = testing::delaunay_mesh(points);
  const Delaunay_report delaunay = delaunay_violations(mesh);
  const Conformity_report conformity = conformity_violations(mesh);
  RC_ASSERT(delaunay.ok());
  RC_ASSERT(conformity.ok());
  RC_ASSERT(conformity.total_volume > 0);
}

RC_GTEST_PROP(CheckerProperties, Theorem4OnTheHullAgreesWithTheMeshAndItsVoronoiVertices, ()) {
  // In 3-D only one direction of Theorem 4 holds (ERRATUM-THM4-3D in docs/theorems.md): a failing hull
  // facet puts a Voronoi vertex outside, but a vertex can also escape through a facet of another cell
  // while every facet passes. On element point sets both directions held at every sample
  // (THM4-3D-ELEMENTS), so there the property asks for equality.
  const bool element = *rc::gen::weightedElement<bool>({{1, false}, {2, true}});
  const std::vector<Rational_point> points = element ? *testing::brick_leaf_point_set() : *point_sets();
  const Mesh mesh = testing::delaunay_mesh(points);
  const bool hull_fails = violates_theorem_4(points);
  const bool faces_fail = !theorem_4_violations(mesh).ok();
  const bool vertex_outside = !voronoi_vertices_outside(mesh).ok();
  RC_TAG(hull_fails ? "a facet fails" : vertex_outside ? "every facet passes, a Voronoi vertex outside" : "all inside");
  RC_ASSERT(hull_fails == faces_fail);
  if (hull_fails) RC_ASSERT(vertex_outside);
  if (element) RC_ASSERT(hull_fails == vertex_outside);
}

TEST(CheckerProperties, Theorem4FacetTestMissesAVoronoiVertexThatLeavesThroughAnotherCell) {
  // A bipyramid over the triangle (1, 2, 3) with apexes 0 and 4 in Delaunay order: the circumcentre
  // (1, 0, 0) of cell (1, 2, 3, 4) lies beyond hull facet (0, 1, 3) of the other cell, yet the diametral
  // sphere of every hull facet is point-free. Found by the property above on a CI run.
  const std::vector<Rational_point> points{{2, 2, -3}, {-1, 2, -1}, {0, 2, 2}, {2, -2, 2}, {-1, 1, 2}};
  const Mesh mesh = testing::delaunay_mesh(points);
  ASSERT_EQ(mesh.cells.size(), 2u);
  EXPECT_FALSE(violates_theorem_4(points));
  EXPECT_TRUE(theorem_4_violations(mesh).ok());
  const Voronoi_report outside = voronoi_vertices_outside(mesh);
  ASSERT_EQ(outside.violations.size(), 1u);
  EXPECT_EQ(outside.violations[0].vertex, (Rational_point{1, 0, 0}));
}

/// The two cells of a 2-3 flip: two tetrahedra sharing a triangle that the segment between their apexes
/// crosses in its interior, and whose five points are not cospherical.
struct Flip {
  std::uint32_t first, second;
  std::array<std::uint32_t, 3> triangle;
  std::uint32_t apex_first, apex_second;
};

std::vector<Flip> flippable_pairs(const Mesh& mesh) {
  std::vector<Flip> flips;
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c)
    for (std::uint32_t d = c + 1; d < mesh.cells.size(); ++d) {
      std::vector<std::uint32_t> a = mesh.cells[c].vertices, b = mesh.cells[d].vertices, shared;
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(shared));
      if (shared.size() != 3) continue;
      const auto apex = [&](const std::vector<std::uint32_t>& v) {
        return *std::find_if(v.begin(), v.end(), [&](std::uint32_t x) { return !std::binary_search(shared.begin(), shared.end(), x); });
      };
      const std::uint32_t p = apex(a), q = apex(b);
      const auto at = [&](std::uint32_t i) { return cgal(mesh.points[i]); };
      const CGAL::Orientation o0 = CGAL::orientation(at(p), at(q), at(shared[0]), at(shared[1]));
      const CGAL::Orientation o1 = CGAL::orientation(at(p), at(q), at(shared[1]), at(shared[2]));
      const CGAL::Orientation o2 = CGAL::orientation(at(p), at(q), at(shared[2]), at(shared[0]));
      if (o0 == CGAL::COPLANAR || o0 != o1 || o1 != o2) continue;
      if (CGAL::side_of_bounded_sphere(at(shared[0]), at(shared[1]), at(shared[2]), at(p), at(q)) == CGAL::ON_BOUNDARY) continue;
      flips.push_back(Flip{c, d, {shared[0], shared[1], shared[2]}, p, q});
    }
  return flips;
}

RC_GTEST_PROP(CheckerProperties, FlippingOnePairOfTetrahedraIsFoundByDelaunayOnly, ()) {
  const std::vector<Rational_point> points = *point_sets();
  Mesh mesh = testing::delaunay_mesh(points);
  const std::vector<Flip> flips = flippable_pairs(mesh);
  RC_PRE(!flips.empty());
  const Flip flip = *rc::gen::elementOf(flips);
  Mesh flipped;
  flipped.points = mesh.points;
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c)
    if (c != flip.first && c != flip.second) flipped.cells.push_back(mesh.cells[c]);
  const std::size_t first_new = flipped.cells.size();
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t u = flip.triangle[static_cast<std::size_t>(k)], v = flip.triangle[static_cast<std::size_t>((k + 1) % 3)];
    std::vector<std::uint32_t> tet{u, v, flip.apex_first, flip.apex_second};
    if (CGAL::orientation(cgal(mesh.points[tet[0]]), cgal(mesh.points[tet[1]]), cgal(mesh.points[tet[2]]), cgal(mesh.points[tet[3]])) ==
        CGAL::NEGATIVE)
      std::swap(tet[0], tet[1]);
    flipped.cells.push_back(Cell{Cell_type::tetrahedron, tet, 0});
  }
  Conformity_options options;
  options.domain_volume = conformity_violations(mesh).total_volume;  // a flip keeps the volume
  RC_ASSERT(is_conforming(flipped, options));
  const Delaunay_report report = delaunay_violations(flipped);
  RC_ASSERT(!report.ok());
  // A Delaunay triangulation is locally Delaunay everywhere else: every violation is at a new cell or
  // involves one of the flip's five points.
  for (const Delaunay_violation& v : report.violations) {
    const bool new_cell = v.cell >= first_new;
    const bool flip_point = v.point && (*v.point == flip.apex_first || *v.point == flip.apex_second ||
                                        std::find(flip.triangle.begin(), flip.triangle.end(), *v.point) != flip.triangle.end());
    RC_ASSERT(new_cell || flip_point);
  }
}

rc::Gen<Mesh> region_brick_mesh(int min_cells, int max_cells) {
  return rc::gen::exec([=] {
    const auto lines = *testing::grid_lines(min_cells, max_cells);
    const std::size_t bricks = (lines[0].size() - 1) * (lines[1].size() - 1) * (lines[2].size() - 1);
    const auto regions = *rc::gen::container<std::vector<std::uint32_t>>(bricks, rc::gen::inRange(0u, 3u));
    Mesh mesh = testing::brick_mesh(lines, regions);
    mesh.region_names = {"silicon", "oxide", "nitride"};
    return mesh;
  });
}

/// The expected volumes from the bricks' extents, independently of the checkers' divergence formula.
Conformity_options brick_volumes(const Mesh& bricks) {
  Conformity_options options;
  options.domain_volume = 0;
  for (const Cell& cell : bricks.cells) {
    const Rational_point& lo = bricks.points[cell.vertices[0]];
    const Rational_point& hi = bricks.points[cell.vertices[6]];
    const Rational volume = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
    *options.domain_volume += volume;
    options.region_volumes[cell.region] += volume;
  }
  return options;
}

RC_GTEST_PROP(CheckerProperties, TensorGridsOfBricksAndTheirKuhnTetrahedraAreAdmissible, ()) {
  const Mesh bricks = *region_brick_mesh(1, 3);
  const Conformity_options volumes = brick_volumes(bricks);
  const Check_report report = check_mesh(bricks, volumes);
  RC_ASSERT(report.admissible());
  const Mesh tets = testing::kuhn_mesh(bricks);
  const Check_report tet_report = check_mesh(tets, volumes);
  if (!tet_report.admissible()) RC_FAIL(all_violations(tets, tet_report));
}

RC_GTEST_PROP(CheckerProperties, MovingOneInteriorGridVertexBreaksDelaunay, ()) {
  const auto lines = *testing::grid_lines(2, 3);
  Mesh mesh = testing::brick_mesh(lines);
  // An interior grid vertex, moved along one axis by less than half of its neighbouring spacings.
  const auto pick = [&](std::size_t axis) { return lines[axis][*rc::gen::inRange<std::size_t>(1, lines[axis].size() - 1)]; };
  const Rational_point moved{pick(0), pick(1), pick(2)};
  const auto axis = *rc::gen::inRange<std::size_t>(0, 3);
  const auto found = std::find(mesh.points.begin(), mesh.points.end(), moved);
  RC_ASSERT(found != mesh.points.end());
  const auto index = static_cast<std::uint32_t>(found - mesh.points.begin());
  Rational step = make_rational(*rc::gen::inRange(1L, 100L), 1000);
  if (*rc::gen::arbitrary<bool>()) step = -step;
  mesh.points[index][axis] += step;
  const Delaunay_report report = delaunay_violations(mesh);
  RC_ASSERT(!report.ok());
  for (const Delaunay_violation& v : report.violations) {
    const auto& vertices = mesh.cells[v.cell].vertices;
    RC_ASSERT(std::find(vertices.begin(), vertices.end(), index) != vertices.end() || v.point == index);
  }
  RC_ASSERT(!is_conforming(mesh));  // the faces around the vertex are no longer planar
}

RC_GTEST_PROP(CheckerProperties, RemovingOneCellBreaksTheVolumeSum, ()) {
  const Mesh bricks = *region_brick_mesh(1, 3);
  const Conformity_options volumes = brick_volumes(bricks);
  Mesh mesh = *rc::gen::arbitrary<bool>() ? bricks : testing::kuhn_mesh(bricks);
  const auto removed = *rc::gen::inRange<std::size_t>(0, mesh.cells.size());
  const std::uint32_t region = mesh.cells[removed].region;
  mesh.cells.erase(mesh.cells.begin() + static_cast<std::ptrdiff_t>(removed));
  const Conformity_report report = conformity_violations(mesh, volumes);
  const auto has = [&](Conformity_problem problem) {
    return std::any_of(report.violations.begin(), report.violations.end(),
                       [&](const Conformity_violation& v) { return v.problem == problem && (!v.region || *v.region == region); });
  };
  RC_ASSERT(has(Conformity_problem::domain_volume_mismatch));
  RC_ASSERT(has(Conformity_problem::region_volume_mismatch));
}

}  // namespace
}  // namespace metree::check
