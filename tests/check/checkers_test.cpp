// The checkers on hand-made meshes whose verdicts can be worked out on paper (tests/check/meshes.hpp).
#include <gtest/gtest.h>

#include <algorithm>

#include "metree/testing/meshes.hpp"
#include "metree/check.hpp"
#include "metree/kernel/errors.hpp"


namespace metree::check {
namespace {

using testing::point;

template <class Report, class Problem>
std::size_t count(const Report& report, Problem problem) {
  return static_cast<std::size_t>(std::count_if(report.violations.begin(), report.violations.end(),
                                                [&](const auto& v) { return v.problem == problem; }));
}

void expect_admissible(const Mesh& mesh, const Rational& volume) {
  Conformity_options options;
  options.domain_volume = volume;
  const Check_report report = check_mesh(mesh, options);
  for (const auto& v : report.conformity.violations) ADD_FAILURE() << describe(mesh, v);
  for (const auto& v : report.delaunay.violations) ADD_FAILURE() << describe(mesh, v);
  for (const auto& v : report.theorem_4.violations) ADD_FAILURE() << describe(mesh, v);
  for (const auto& v : report.voronoi.violations) ADD_FAILURE() << describe(mesh, v);
  EXPECT_TRUE(report.admissible());
}

TEST(Checkers, CubeAsOneHexahedronIsAdmissible) {
  const Mesh mesh = testing::cube_as_hexahedron();
  expect_admissible(mesh, 1);
  EXPECT_EQ(theorem_4_violations(mesh).boundary_faces, 6u);
  const auto sphere = circumsphere(mesh, 0);
  ASSERT_TRUE(sphere);
  EXPECT_EQ(sphere->centre, (Rational_point{make_rational(1, 2), make_rational(1, 2), make_rational(1, 2)}));
  EXPECT_EQ(sphere->squared_radius, make_rational(3, 4));
  const auto face = diametral_sphere(mesh, Face_ref{0, 0});
  ASSERT_TRUE(face);
  EXPECT_EQ(face->squared_radius, make_rational(1, 2));
}

TEST(Checkers, CubeAsSixKuhnTetrahedraIsAdmissibleWithAllPointsOnTheSphere) {
  const Mesh mesh = testing::cube_as_six_tetrahedra();
  ASSERT_EQ(mesh.points.size(), 8u);
  expect_admissible(mesh, 1);
  EXPECT_EQ(theorem_4_violations(mesh).boundary_faces, 12u);
}

TEST(Checkers, CubeAsFiveTetrahedraIsAdmissible) { expect_admissible(testing::cube_as_five_tetrahedra(), 1); }

TEST(Checkers, CubeAsTwoPrismsIsAdmissible) {
  const Mesh mesh = testing::cube_as_two_prisms();
  expect_admissible(mesh, 1);
  EXPECT_EQ(signed_volume(mesh, 0), make_rational(1, 2));
}

TEST(Checkers, CubeAsThreePyramidsIsAdmissible) {
  const Mesh mesh = testing::cube_as_three_pyramids();
  expect_admissible(mesh, 1);
  EXPECT_EQ(signed_volume(mesh, 2), make_rational(1, 3));
}

TEST(Checkers, NonDelaunayPairIsFoundAndItsFlipIsDelaunay) {
  const Mesh mesh = testing::non_delaunay_pair();
  const Delaunay_report report = delaunay_violations(mesh);
  ASSERT_EQ(report.violations.size(), 2u);  // each apex inside the other's sphere
  const Delaunay_violation& first = report.violations[0];
  EXPECT_EQ(first.problem, Delaunay_problem::point_inside);
  EXPECT_EQ(first.cell, 0u);
  EXPECT_EQ(mesh.points[*first.point], point(1, 1, -1));
  // Upper sphere: centre (2,2,-5/2), r^2 = 57/4; (1,1,-1) at d^2 = 17/4: (57/4 - 17/4) / (57/4) = 40/57.
  EXPECT_EQ(first.relative_size, make_rational(40, 57));
  EXPECT_TRUE(is_conforming(mesh));

  EXPECT_TRUE(is_delaunay(testing::flipped_pair()));
  EXPECT_TRUE(is_conforming(testing::flipped_pair()));
}

TEST(Checkers, HangingNodeIsNotConforming) {
  const Mesh mesh = testing::hanging_node_mesh();
  Conformity_options options;
  options.domain_volume = 16;
  const Conformity_report report = conformity_violations(mesh, options);
  // The points of the big face x = 2 that are not its corners: 4 edge midpoints and the centre.
  EXPECT_EQ(count(report, Conformity_problem::hanging_point), 5u);
  // The big face against each of the four small ones.
  EXPECT_EQ(count(report, Conformity_problem::partly_covered_face), 4u);
  EXPECT_EQ(report.total_volume, 16);
  EXPECT_EQ(count(report, Conformity_problem::domain_volume_mismatch), 0u);
  const auto hanging = std::find_if(report.violations.begin(), report.violations.end(),
                                    [](const auto& v) { return v.problem == Conformity_problem::hanging_point; });
  ASSERT_NE(hanging, report.violations.end());
  EXPECT_EQ(hanging->cells, std::vector<std::uint32_t>{0});
  EXPECT_NE(describe(mesh, *hanging).find("hanging point"), std::string::npos);
  EXPECT_EQ(describe(mesh, *hanging).find("no cell uses"), std::string::npos);  // the small cubes use it
  EXPECT_FALSE(is_delaunay(mesh));  // (2,1,1) is inside the big cube's sphere as well
}

// A point that no cell uses, inside a cell (Gmsh 4.11 left such a node in a mesh, docs/generate.md): a
// hanging point of that cell, named as unused.
TEST(Checkers, UnusedPointInsideACellIsNamedAsUnused) {
  Mesh mesh = testing::cube_as_six_tetrahedra();
  const auto orphan = static_cast<std::uint32_t>(mesh.points.size());
  mesh.points.push_back({make_rational(1, 2), make_rational(1, 4), make_rational(1, 8)});
  const Conformity_report report = conformity_violations(mesh, {});
  ASSERT_EQ(count(report, Conformity_problem::hanging_point), 1u);
  const auto hanging = std::find_if(report.violations.begin(), report.violations.end(),
                                    [](const auto& v) { return v.problem == Conformity_problem::hanging_point; });
  EXPECT_EQ(hanging->point, orphan);
  EXPECT_NE(describe(mesh, *hanging).find(", which no cell uses"), std::string::npos) << describe(mesh, *hanging);
}

TEST(Checkers, QuadrilateralAgainstTwoTrianglesIsPartlyCovered) {
  // A unit cube (hexahedron) next to the cube [1,2]x[0,1]x[0,1] as Kuhn tetrahedra: the square x = 1
  // meets two triangles, no point hangs, and only the overlap test can see it.
  Mesh mesh;
  testing::add_box(mesh, point(0, 0, 0), point(1, 1, 1));
  const Mesh kuhn = testing::cube_as_six_tetrahedra();
  for (const Cell& cell : kuhn.cells) {
    std::vector<Rational_point> corners;
    for (std::uint32_t v : cell.vertices) corners.push_back({kuhn.points[v][0] + 1, kuhn.points[v][1], kuhn.points[v][2]});
    testing::add_cell(mesh, Cell_type::tetrahedron, corners);
  }
  const Conformity_report report = conformity_violations(mesh);
  EXPECT_EQ(count(report, Conformity_problem::hanging_point), 0u);
  EXPECT_EQ(count(report, Conformity_problem::partly_covered_face), 2u);
  EXPECT_TRUE(is_delaunay(mesh));  // all points lie on or outside every sphere: Delaunay does not see it
}

TEST(Checkers, ObtuseBoundaryFaceViolatesTheorem4AndItsVoronoiVertexIsOutside) {
  const Mesh mesh = testing::obtuse_boundary_tetrahedron();
  EXPECT_TRUE(is_delaunay(mesh));
  EXPECT_TRUE(is_conforming(mesh));
  const Theorem_4_report report = theorem_4_violations(mesh);
  EXPECT_EQ(report.boundary_faces, 4u);
  // Two faces are obtuse: (0,0,0) (4,0,0) (2,1,0) at (2,1,0), holding (2,0,1), and (0,0,0) (4,0,0) (2,0,1)
  // at (2,0,1), holding (2,1,0), by symmetry.
  ASSERT_EQ(count(report, Theorem_4_problem::point_inside), 2u);
  const Theorem_4_violation& v = report.violations[0];
  EXPECT_EQ(v.kind, Face_kind::boundary);
  const std::vector<std::uint32_t> face = face_vertices(mesh, v.face);
  const bool on_z0 = std::all_of(face.begin(), face.end(), [&](std::uint32_t p) { return mesh.points[p][2] == 0; });
  EXPECT_EQ(mesh.points[*v.point], on_z0 ? point(2, 0, 1) : point(2, 1, 0));
  EXPECT_EQ(v.relative_size, make_rational(12, 25));  // (25/4 - 13/4) / (25/4)
  // The circumcentre (2,-3/2,-3/2) lies beyond both faces.
  const Voronoi_report voronoi = voronoi_vertices_outside(mesh);
  ASSERT_EQ(voronoi.violations.size(), 1u);
  EXPECT_EQ(voronoi.violations[0].vertex, (Rational_point{Rational(2), make_rational(-3, 2), make_rational(-3, 2)}));
  EXPECT_FALSE(voronoi.violations[0].found_in_cell);
  EXPECT_NE(describe(mesh, voronoi.violations[0]).find("outside the mesh"), std::string::npos);
}

TEST(Checkers, ObtuseInterfaceFaceIsFoundAndNotAsABoundaryFace) {
  // The same obtuse triangle, now between two regions: a tetrahedron above and one below.
  Mesh mesh;
  mesh.region_names = {"oxide", "silicon"};
  testing::add_tetrahedron(mesh, point(0, 0, 0), point(4, 0, 0), point(2, 1, 0), point(2, 0, 1), 0);
  testing::add_tetrahedron(mesh, point(0, 0, 0), point(4, 0, 0), point(2, 1, 0), point(2, 0, -1), 1);
  const Theorem_4_report report = theorem_4_violations(mesh);
  EXPECT_EQ(report.interface_faces, 1u);
  EXPECT_EQ(report.boundary_faces, 6u);
  const auto interface = std::count_if(report.violations.begin(), report.violations.end(), [](const auto& v) {
    return v.kind == Face_kind::interface && v.problem == Theorem_4_problem::point_inside;
  });
  EXPECT_EQ(interface, 2);  // both apexes
  const Voronoi_report voronoi = voronoi_vertices_outside(mesh);
  ASSERT_FALSE(voronoi.violations.empty());
  // In one region the face is interior and Theorem 4 does not ask about it.
  mesh.cells[1].region = 0;
  EXPECT_EQ(theorem_4_violations(mesh).interface_faces, 0u);
  // ... unless the file declares it with a marker (a TetGen .face row): then it is an interface again;
  // a declared face with marker 0 is only listed.
  const std::uint32_t a = testing::point_index(mesh, point(0, 0, 0)), b = testing::point_index(mesh, point(4, 0, 0)),
                      c = testing::point_index(mesh, point(2, 1, 0));
  mesh.surfaces = {Surface_face{{c, a, b}, 0}};
  EXPECT_EQ(theorem_4_violations(mesh).interface_faces, 0u);
  mesh.surfaces[0].marker = 5;
  const Theorem_4_report declared = theorem_4_violations(mesh);
  EXPECT_EQ(declared.interface_faces, 1u);
  EXPECT_EQ(declared.violations.size(), report.violations.size());
  EXPECT_TRUE(conformity_violations(mesh).ok());
}

TEST(Checkers, DeclaredFaceThatNoCellHasIsNotConforming) {
  Mesh mesh = testing::cube_as_hexahedron();
  mesh.surfaces = {Surface_face{{0, 1, 2, 3}, 1}, Surface_face{{0, 1, 2}, 1}};  // the bottom face; half of it
  const Conformity_report report = conformity_violations(mesh);
  ASSERT_EQ(report.violations.size(), 1u);
  EXPECT_EQ(report.violations[0].problem, Conformity_problem::missing_declared_face);
  EXPECT_EQ(report.violations[0].declared_face, 1u);
  EXPECT_NE(describe(mesh, report.violations[0]).find("declared face 1 {0 1 2} is no face of any cell"), std::string::npos)
      << describe(mesh, report.violations[0]);
  mesh.surfaces[1].vertices = {0, 1, 99};
  EXPECT_THROW(validate_mesh(mesh), Input_error);
}

TEST(Checkers, VoronoiVertexInAnotherRegion) {
  // The acute triangle (0,0,0) (6,0,0) (3,6,0), circumcentre (3,9/4,0); the flat upper tetrahedron with
  // apex (3,2,1) has its circumcentre (3,9/4,-13/2) straight below, inside the deep lower tetrahedron
  // with apex (3,9/4,-100), which belongs to the other region.
  Mesh mesh;
  mesh.region_names = {"oxide", "silicon"};
  const Rational_point a = point(0, 0, 0), b = point(6, 0, 0), c = point(3, 6, 0);
  testing::add_tetrahedron(mesh, a, b, c, point(3, 2, 1), 0);
  testing::add_tetrahedron(mesh, a, b, c, {Rational(3), make_rational(9, 4), Rational(-100)}, 1);
  const Voronoi_report voronoi = voronoi_vertices_outside(mesh);
  ASSERT_EQ(voronoi.violations.size(), 1u);
  EXPECT_EQ(voronoi.violations[0].cell, 0u);
  EXPECT_EQ(voronoi.violations[0].vertex, (Rational_point{Rational(3), make_rational(9, 4), make_rational(-13, 2)}));
  EXPECT_EQ(voronoi.violations[0].found_in_cell, 1u);
  EXPECT_NE(describe(mesh, voronoi.violations[0]).find("outside its region"), std::string::npos);
  const Theorem_4_report report = theorem_4_violations(mesh);
  EXPECT_EQ(std::count_if(report.violations.begin(), report.violations.end(),
                          [](const auto& v) { return v.kind == Face_kind::interface; }),
            1);
  // One region: the vertex is in the region, and the face is no interface.
  mesh.cells[1].region = 0;
  EXPECT_TRUE(voronoi_vertices_outside(mesh).ok());
}

TEST(Checkers, WronglyOrientedCellIsInverted) {
  Mesh mesh = testing::cube_as_hexahedron();
  std::rotate(mesh.cells[0].vertices.begin(), mesh.cells[0].vertices.begin() + 4, mesh.cells[0].vertices.end());
  const Conformity_report report = conformity_violations(mesh);
  ASSERT_EQ(report.violations.size(), 1u);
  EXPECT_EQ(report.violations[0].problem, Conformity_problem::inverted_cell);
  EXPECT_EQ(report.violations[0].actual, -1);

  Mesh tets = testing::cube_as_six_tetrahedra();
  std::swap(tets.cells[3].vertices[0], tets.cells[3].vertices[1]);
  const Conformity_report flipped = conformity_violations(tets);
  EXPECT_EQ(count(flipped, Conformity_problem::inverted_cell), 1u);
  // Its neighbours now run through the shared faces in the same direction.
  EXPECT_GE(count(flipped, Conformity_problem::face_orientation_mismatch), 1u);
}

TEST(Checkers, FlatNonPlanarAndNonConvexCells) {
  Mesh flat;
  testing::add_cell(flat, Cell_type::tetrahedron, {point(0, 0, 0), point(1, 0, 0), point(0, 1, 0), point(1, 1, 0)});
  EXPECT_EQ(count(conformity_violations(flat), Conformity_problem::flat_cell), 1u);
  EXPECT_EQ(count(delaunay_violations(flat), Delaunay_problem::flat_cell), 1u);

  Mesh bent = testing::cube_as_hexahedron();
  bent.points[bent.cells[0].vertices[6]] = {Rational(1), Rational(1), make_rational(3, 2)};
  EXPECT_EQ(count(conformity_violations(bent), Conformity_problem::non_planar_face), 1u);
  EXPECT_EQ(count(delaunay_violations(bent), Delaunay_problem::not_cospherical), 1u);

  Mesh dart;  // a pyramid over a non-convex quadrilateral base: reflex corner (1/2,1/2,0)
  dart.points = {point(0, 0, 0), point(2, 0, 0), {make_rational(1, 2), make_rational(1, 2), Rational(0)}, point(0, 2, 0),
                 point(0, 0, 1)};
  dart.cells = {Cell{Cell_type::pyramid, {0, 1, 2, 3, 4}, 0}};
  const Conformity_report report = conformity_violations(dart);
  ASSERT_EQ(report.violations.size(), 1u);
  EXPECT_EQ(report.violations[0].problem, Conformity_problem::non_convex_cell);
  EXPECT_GT(report.violations[0].actual, 0);
}

TEST(Checkers, FacesSharedWronglyAndDuplicatePoints) {
  Mesh mesh;
  const Rational_point a = point(0, 0, 0), b = point(1, 0, 0), c = point(0, 1, 0);
  testing::add_tetrahedron(mesh, a, b, c, point(0, 0, 1));
  testing::add_tetrahedron(mesh, a, b, c, point(1, 1, 1));
  EXPECT_EQ(count(conformity_violations(mesh), Conformity_problem::face_orientation_mismatch), 1u);
  testing::add_tetrahedron(mesh, a, b, c, point(0, 0, -1));
  EXPECT_EQ(count(conformity_violations(mesh), Conformity_problem::face_shared_by_many), 1u);

  Mesh twice = testing::cube_as_hexahedron();
  twice.points.push_back(twice.points[3]);
  const Conformity_report report = conformity_violations(twice);
  ASSERT_EQ(count(report, Conformity_problem::duplicate_point), 1u);
  EXPECT_EQ(report.violations[0].point, 8u);
  EXPECT_EQ(report.violations[0].other_point, 3u);
}

TEST(Checkers, VolumesPerRegionAndDomain) {
  Mesh mesh = testing::cube_as_six_tetrahedra();
  mesh.region_names = {"a", "b"};
  mesh.cells[0].region = 1;
  Conformity_options options;
  options.domain_volume = 1;
  options.region_volumes = {{0, make_rational(5, 6)}, {1, make_rational(1, 6)}};
  EXPECT_TRUE(is_conforming(mesh, options));
  options.region_volumes[1] = make_rational(1, 5);
  const Conformity_report wrong = conformity_violations(mesh, options);
  ASSERT_EQ(wrong.violations.size(), 1u);
  EXPECT_EQ(wrong.violations[0].problem, Conformity_problem::region_volume_mismatch);
  EXPECT_EQ(wrong.violations[0].region, 1u);

  mesh.cells.pop_back();  // a missing cell: still locally conforming, the volume sum sees it
  options.region_volumes.clear();
  const Conformity_report missing = conformity_violations(mesh, options);
  ASSERT_EQ(missing.violations.size(), 1u);
  EXPECT_EQ(missing.violations[0].problem, Conformity_problem::domain_volume_mismatch);
  EXPECT_EQ(missing.violations[0].actual, make_rational(5, 6));
}

TEST(Checkers, InvalidInputIsAnInputError) {
  Mesh mesh = testing::cube_as_hexahedron();
  mesh.cells[0].vertices[2] = 8;
  EXPECT_THROW(delaunay_violations(mesh), Input_error);
  mesh = testing::cube_as_hexahedron();
  mesh.cells[0].vertices.pop_back();
  EXPECT_THROW(conformity_violations(mesh), Input_error);
  mesh = testing::cube_as_hexahedron();
  mesh.region_names = {"only"};
  mesh.cells[0].region = 1;
  EXPECT_THROW(theorem_4_violations(mesh), Input_error);
  mesh = testing::cube_as_hexahedron();
  mesh.cells[0].type = static_cast<Cell_type>(9);
  EXPECT_THROW(voronoi_vertices_outside(mesh), Input_error);
  try {
    mesh = testing::cube_as_hexahedron();
    mesh.cells[0].vertices[2] = 8;
    check_mesh(mesh);
    FAIL();
  } catch (const Input_error& error) {
    EXPECT_NE(std::string(error.what()).find("cell 0: vertex index 8 out of range"), std::string::npos) << error.what();
  }
  EXPECT_THROW(diametral_sphere(testing::cube_as_hexahedron(), Face_ref{0, 6}), Input_error);
  EXPECT_THROW(circumsphere(testing::cube_as_hexahedron(), 1), Input_error);
}

TEST(Checkers, EmptyMeshHasNoViolations) {
  EXPECT_TRUE(check_mesh(Mesh{}).admissible());
}

// --- Theorem 4 on a point set --------------------------------------------------------------------------

std::vector<Rational_point> corners_of(const Rational_point& lo, const Rational_point& hi) {
  return testing::box_corners(lo, hi);
}

TEST(HullTheorem4, BrickPasses) {
  EXPECT_FALSE(violates_theorem_4(corners_of(point(0, 0, 0), point(1, 1, 1))));
  EXPECT_FALSE(violates_theorem_4(corners_of(point(0, 0, 0), point(1000000, 1, 3))));
}

std::vector<Rational_point> brick_with(const Rational_point& hi, const Rational_point& extra) {
  std::vector<Rational_point> points = corners_of(point(0, 0, 0), hi);
  points.push_back(extra);
  return points;
}

TEST(HullTheorem4, FaceCentreOfABrickAgainstTheorem6) {
  // The centre (1,1,0) of the 2 x 2 face of a 2 x 2 x c brick. The opposite face's diametral sphere has
  // centre (1,1,c) and radius^2 2, so it holds the face centre exactly when c^2 < 2: Theorem 6's bound
  // 2c <= sqrt(a^2 + b^2), which is therefore sharp here.
  EXPECT_TRUE(violates_theorem_4(brick_with(point(2, 2, 1), point(1, 1, 0))));
  EXPECT_TRUE(violates_theorem_4(brick_with({Rational(2), Rational(2), make_rational(141, 100)}, point(1, 1, 0))));
  EXPECT_FALSE(violates_theorem_4(brick_with({Rational(2), Rational(2), make_rational(142, 100)}, point(1, 1, 0))));
  EXPECT_FALSE(violates_theorem_4(brick_with(point(2, 2, 2), point(1, 1, 0))));
}

TEST(HullTheorem4, EdgeMidpointOfABrickAgainstTheorem6) {
  // The midpoint (2,0,0) of the edge of length a = 4 of a 4 x b x c brick: harmless when 2b > a and 2c > a.
  EXPECT_TRUE(violates_theorem_4(brick_with(point(4, 1, 1), point(2, 0, 0))));
  EXPECT_FALSE(violates_theorem_4(brick_with(point(4, 3, 3), point(2, 0, 0))));
}

TEST(HullTheorem4, ObtuseTetrahedronFailsWithTheRightPoint) {
  const std::vector<Rational_point> points{point(0, 0, 0), point(4, 0, 0), point(2, 1, 0), point(2, 0, 1)};
  const std::vector<Hull_violation> violations = hull_theorem_4_violations(points);
  ASSERT_EQ(violations.size(), 2u);  // the two obtuse faces, as in the mesh test above
  EXPECT_EQ(violations[0].polygon, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(violations[0].point, 3u);
  EXPECT_EQ(violations[0].relative_size, make_rational(12, 25));
  EXPECT_EQ(violations[1].polygon, (std::vector<std::uint32_t>{0, 1, 3}));
  EXPECT_EQ(violations[1].point, 2u);
  EXPECT_NE(describe(points, violations[0]).find("hull polygon {0 1 2}"), std::string::npos);
}

TEST(HullTheorem4, FlatOrTooFewPointsAreAnInputError) {
  EXPECT_THROW(hull_theorem_4_violations(std::vector<Rational_point>{point(0, 0, 0), point(1, 0, 0), point(0, 1, 0)}),
               Input_error);
  EXPECT_THROW(hull_theorem_4_violations(std::vector<Rational_point>{point(0, 0, 0), point(1, 0, 0), point(0, 1, 0),
                                                                     point(1, 1, 0), point(2, 3, 0)}),
               Input_error);
}

}  // namespace
}  // namespace metree::check
