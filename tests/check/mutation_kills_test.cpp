// Tests added for the mutants of src/check/ that the other check tests let survive (scripts/mutate.py,
// docs/testing.md "Mutation score of the checker"). Each pins one behaviour that a mutant changed
// without any test noticing; the expected values are worked out on paper in the comments.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "metree/check.hpp"
#include "metree/check/findings.hpp"
#include "metree/check/reference.hpp"
#include "metree/testing/meshes.hpp"

namespace metree::check {
namespace {

using testing::add_cell;
using testing::add_tetrahedron;
using testing::point;

template <class Report, class Problem>
std::vector<typename decltype(Report::violations)::value_type> of_problem(const Report& report, Problem problem) {
  std::vector<typename decltype(Report::violations)::value_type> found;
  std::copy_if(report.violations.begin(), report.violations.end(), std::back_inserter(found),
               [&](const auto& v) { return v.problem == problem; });
  return found;
}

// --- Partly covered faces on a slanted plane -------------------------------------------------------------

/// A point of the plane x + y + z = 3 + 10 * level in the coordinates (s, t) of the basis
/// (1,-1,0), (0,1,-1) from the origin (1,1,1 + 10 * level).
Rational_point on_slanted_plane(long s, long t, long level) { return point(1 + s, 1 - s + t, 1 - t + 10 * level); }

/// Two tetrahedra on opposite sides of the plane x + y + z = 3 + 10 * level whose faces in the plane are
/// the two triangles of a star of David, (0,0) (6,0) (3,6) and (0,4) (6,4) (3,-2) in plane coordinates: the
/// triangles overlap, and no corner of one lies in the other (at t = 4 the first spans s in [2, 4]; at
/// t = 0 the second does too), so the only violation is one partly covered face. The apexes sit over the
/// common centroid (3, 2), one unit of the normal (1,1,1) above and below.
void add_star_of_david(Mesh& mesh, long level) {
  const Rational_point centroid = on_slanted_plane(3, 2, level);
  const Rational_point above{centroid[0] + 1, centroid[1] + 1, centroid[2] + 1};
  const Rational_point below{centroid[0] - 1, centroid[1] - 1, centroid[2] - 1};
  add_tetrahedron(mesh, on_slanted_plane(0, 0, level), on_slanted_plane(6, 0, level), on_slanted_plane(3, 6, level), above);
  add_tetrahedron(mesh, on_slanted_plane(0, 4, level), on_slanted_plane(6, 4, level), on_slanted_plane(3, -2, level), below);
}

// covered_faces.cpp groups faces by their exact plane n . x = d; a wrong sign in d (n1 * a1 or n2 * a2)
// gives two faces of one slanted plane different keys, and their overlap goes unseen. Axis-parallel
// planes (every other test mesh) have n1 = n2 = 0 and cannot tell.
TEST(MutationKills, PartlyCoveredFacesOnASlantedPlaneAreFound) {
  Mesh mesh;
  add_star_of_david(mesh, 0);
  const Conformity_report report = conformity_violations(mesh);
  ASSERT_EQ(report.violations.size(), 1u);
  const Conformity_violation& v = report.violations[0];
  EXPECT_EQ(v.problem, Conformity_problem::partly_covered_face);
  std::vector<std::uint32_t> cells = v.cells;
  std::sort(cells.begin(), cells.end());
  EXPECT_EQ(cells, (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(report, reference::conformity_violations(mesh));
}

// The fast sweep must order the planes as the reference does (ascending exact plane keys), so that its
// violations come in the reference's order (docs/check.md). The pair on x + y + z = 13 is added first;
// its key (1, 1, 1, 13) sorts after (1, 1, 1, 3), so its violation comes second.
TEST(MutationKills, PartlyCoveredFacesComeInTheOrderOfTheirPlanes) {
  Mesh mesh;
  add_star_of_david(mesh, 1);  // cells 0 and 1, plane x + y + z = 13
  add_star_of_david(mesh, 0);  // cells 2 and 3, plane x + y + z = 3
  const Conformity_report report = conformity_violations(mesh);
  ASSERT_EQ(report.violations.size(), 2u);
  const auto lowest_cell = [](const Conformity_violation& v) { return *std::min_element(v.cells.begin(), v.cells.end()); };
  EXPECT_EQ(lowest_cell(report.violations[0]), 2u);
  EXPECT_EQ(lowest_cell(report.violations[1]), 0u);
  EXPECT_EQ(report, reference::conformity_violations(mesh));
}

/// The unit cube as one hexahedron next to the unit cube one step along `axis`, as Kuhn's six
/// tetrahedra: the square where they meet is one quadrilateral on one side and two triangles (split by a
/// diagonal of the Kuhn cube) on the other. Both triangles overlap the square: two partly covered faces.
Mesh square_against_two_triangles(std::size_t axis) {
  Mesh mesh;
  testing::add_box(mesh, point(0, 0, 0), point(1, 1, 1));
  const Mesh kuhn = testing::cube_as_six_tetrahedra();
  for (const Cell& cell : kuhn.cells) {
    std::vector<Rational_point> corners;
    for (std::uint32_t v : cell.vertices) {
      Rational_point p = kuhn.points[v];
      p[axis] += 1;
      corners.push_back(p);
    }
    add_cell(mesh, Cell_type::tetrahedron, corners);
  }
  return mesh;
}

// The reference's sweep (reference/conformity.cpp) on the square x = 1, y = 1 and z = 1 (the projection
// drops axis 0, 1 and 2 in turn): two partly covered faces each, as the fast checker finds them. The
// property tests compare the two on damaged meshes, which never have partly covered faces.
TEST(MutationKills, ReferenceFindsPartlyCoveredFacesOnEveryAxisPlane) {
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const Mesh mesh = square_against_two_triangles(axis);
    const Conformity_report reference_report = reference::conformity_violations(mesh);
    EXPECT_EQ(of_problem(reference_report, Conformity_problem::partly_covered_face).size(), 2u) << "axis " << axis;
    EXPECT_EQ(reference_report, conformity_violations(mesh)) << "axis " << axis;
  }
  // The big face x = 2 of testing::hanging_node_mesh against each of the four small ones.
  const Mesh hanging = testing::hanging_node_mesh();
  const Conformity_report reference_report = reference::conformity_violations(hanging);
  EXPECT_EQ(of_problem(reference_report, Conformity_problem::partly_covered_face).size(), 4u);
  EXPECT_EQ(reference_report, conformity_violations(hanging));
}

// --- Face groups -------------------------------------------------------------------------------------------

// A tetrahedron (a, a, b, c) has two faces on {a, b, c}: local face 2 (0 3 2) and local face 3 (1 2 3).
// With a proper tetrahedron on a, b, c the group has three faces: the face of three cells lists them by
// cell, then by local face (exact.cpp's sort of the face entries).
TEST(MutationKills, FacesOfOneVertexSetAreListedByCellThenLocalFace) {
  Mesh mesh;
  mesh.points = {point(0, 0, 0), point(1, 0, 0), point(0, 1, 0)};
  mesh.cells.push_back(Cell{Cell_type::tetrahedron, {0, 0, 1, 2}, 0});
  add_tetrahedron(mesh, point(0, 0, 0), point(1, 0, 0), point(0, 1, 0), point(0, 0, 1));
  const auto shared = of_problem(conformity_violations(mesh), Conformity_problem::face_shared_by_many);
  ASSERT_EQ(shared.size(), 1u);
  ASSERT_EQ(shared[0].faces.size(), 3u);
  EXPECT_EQ(shared[0].faces[0], (Face_ref{0, 2}));
  EXPECT_EQ(shared[0].faces[1], (Face_ref{0, 3}));
  EXPECT_EQ(shared[0].faces[2].cell, 1u);
  EXPECT_EQ(shared[0].cells, (std::vector<std::uint32_t>{0, 0, 1}));
}

// --- Theorem 4: a quadrilateral off its circle -----------------------------------------------------------

// A pyramid over the trapezoid (0,0,0) (2,0,0) (2,2,0) (0,1,0) with apex (1,1,1). Its base face runs
// 0 3 2 1: the circle through (0,0), (0,1), (2,2) has centre (3/2, 1/2) and r^2 = 5/2; the fourth vertex
// (2,0) is at d^2 = 1/2, so the relative size is |d^2 - r^2| / r^2 = 2 / (5/2) = 4/5 (not r^2's 4 relative
// to d^2).
TEST(MutationKills, NonConcyclicQuadrilateralHasTheRelativeSizeOfItsFourthVertex) {
  Mesh mesh;
  add_cell(mesh, Cell_type::pyramid, {point(0, 0, 0), point(2, 0, 0), point(2, 2, 0), point(0, 1, 0), point(1, 1, 1)});
  const auto off_circle = of_problem(theorem_4_violations(mesh), Theorem_4_problem::not_concyclic);
  ASSERT_EQ(off_circle.size(), 1u);
  EXPECT_EQ(off_circle[0].face, (Face_ref{0, 0}));
  EXPECT_EQ(off_circle[0].point, 1u);
  EXPECT_EQ(off_circle[0].relative_size, make_rational(4, 5));
  EXPECT_EQ(off_circle, of_problem(reference::theorem_4_violations(mesh), Theorem_4_problem::not_concyclic));
}

// --- Declared faces ---------------------------------------------------------------------------------------

// testing::flipped_pair: three tetrahedra of one region around the edge (1,1,1)-(1,1,-1), each with two
// faces inside and two on the boundary: 6 boundary faces. The inner face (4,0,0) (1,1,1) (1,1,-1),
// declared with marker 0, is no interface (a TetGen .face row without a marker); with a marker it is one.
TEST(MutationKills, DeclaredFaceIsAnInterfaceOnlyWithANonZeroMarker) {
  for (const std::int64_t marker : {std::int64_t{0}, std::int64_t{7}}) {
    Mesh mesh = testing::flipped_pair();
    mesh.surfaces.push_back(Surface_face{{testing::point_index(mesh, point(4, 0, 0)), testing::point_index(mesh, point(1, 1, 1)),
                                          testing::point_index(mesh, point(1, 1, -1))},
                                         marker});
    ASSERT_EQ(mesh.points.size(), 5u);
    const std::size_t interfaces = marker == 0 ? 0 : 1;
    const Theorem_4_report fast = theorem_4_violations(mesh);
    const Theorem_4_report reference_report = reference::theorem_4_violations(mesh);
    EXPECT_EQ(fast.boundary_faces, 6u);
    EXPECT_EQ(fast.interface_faces, interfaces) << "marker " << marker;
    EXPECT_EQ(reference_report.boundary_faces, 6u);
    EXPECT_EQ(reference_report.interface_faces, interfaces) << "marker " << marker;
  }
}

// --- Sentences (report.cpp) ---------------------------------------------------------------------------------

// Only the problems of a cell's shape (inverted, flat, non-convex, non-planar) carry its signed volume;
// a hanging point's sentence does not.
TEST(MutationKills, OnlyCellShapeProblemsNameTheSignedVolume) {
  const Mesh hanging = testing::hanging_node_mesh();
  const auto hanging_points = of_problem(conformity_violations(hanging), Conformity_problem::hanging_point);
  ASSERT_FALSE(hanging_points.empty());
  EXPECT_EQ(describe(hanging, hanging_points[0]).find("signed volume"), std::string::npos) << describe(hanging, hanging_points[0]);

  Mesh inverted;
  add_cell(inverted, Cell_type::tetrahedron, {point(0, 0, 0), point(0, 1, 0), point(1, 0, 0), point(0, 0, 1)});
  const auto cells = of_problem(conformity_violations(inverted), Conformity_problem::inverted_cell);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_NE(describe(inverted, cells[0]).find("signed volume -1/6"), std::string::npos) << describe(inverted, cells[0]);
}

// --- Findings (findings.cpp) --------------------------------------------------------------------------------

bool starts_with(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

std::vector<Finding> findings_of_kind(const Findings& findings, const std::string& prefix) {
  std::vector<Finding> found;
  std::copy_if(findings.items.begin(), findings.items.end(), std::back_inserter(found),
               [&](const Finding& f) { return starts_with(f.kind, prefix); });
  return found;
}

// The pair of testing::non_delaunay_pair: each apex inside the other tetrahedron's sphere, both at
// relative size 40/57 (checkers_test.cpp works out the upper one; the lower is its mirror image in z = 0).
// A sphere test is round-off when its relative size is at most the tolerance.
TEST(MutationKills, SphereViolationIsRoundOffExactlyUpToTheTolerance) {
  const Mesh mesh = testing::non_delaunay_pair();
  const Check_report report = check_mesh(mesh);
  const auto round_off_with = [&](std::optional<Rational> tolerance) {
    const std::vector<Finding> delaunay = findings_of_kind(classify_findings(mesh, report, tolerance), "delaunay:");
    EXPECT_EQ(delaunay.size(), 2u);
    std::vector<bool> flags;
    for (const Finding& f : delaunay) {
      EXPECT_EQ(f.relative_size, make_rational(40, 57));
      flags.push_back(f.round_off);
    }
    return flags;
  };
  EXPECT_EQ(round_off_with(std::nullopt), (std::vector<bool>{false, false}));
  EXPECT_EQ(round_off_with(make_rational(1, 2)), (std::vector<bool>{false, false}));
  EXPECT_EQ(round_off_with(make_rational(40, 57)), (std::vector<bool>{true, true}));
  EXPECT_EQ(round_off_with(Rational(1)), (std::vector<bool>{true, true}));
}

// The corners (0,0,0) (0,1,0) (1,0,0) (0,0,1) run negatively: an inverted cell, in region 1. Its
// finding belongs to the region of its cell.
TEST(MutationKills, CellViolationBelongsToTheRegionOfItsCell) {
  Mesh mesh;
  add_cell(mesh, Cell_type::tetrahedron, {point(0, 0, 0), point(0, 1, 0), point(1, 0, 0), point(0, 0, 1)}, 1);
  const std::vector<Finding> conformity = findings_of_kind(classify_findings(mesh, check_mesh(mesh), std::nullopt), "conformity:");
  ASSERT_FALSE(conformity.empty());
  for (const Finding& f : conformity) EXPECT_EQ(f.region, std::optional<std::uint32_t>(1)) << f.kind;
}

/// The unit cube as one hexahedron, whose circumcentre is its centre: each corner's box is the octant
/// cube of side 1/2 at that corner, of volume 1/8.
std::vector<Box_volume> cube_box_volumes() {
  std::vector<Box_volume> volumes;
  for (std::uint32_t p = 0; p < 8; ++p) volumes.push_back(Box_volume{p, 0, make_rational(1, 8)});
  return volumes;
}

// Corner 0's box given as 1/4: the boxes sum to 9/8 against the cube's 1, a DeltaVolume of 1/8 in
// region 0, relative to the volume 1.
TEST(MutationKills, BoxVolumesOfRegionZeroMustSumToItsVolume) {
  const Mesh mesh = testing::cube_as_hexahedron();
  Supplied_box_data supplied;
  supplied.volumes = cube_box_volumes();
  (*supplied.volumes)[0].volume = make_rational(1, 4);
  const Findings findings = classify_findings(mesh, check_mesh(mesh), std::nullopt, supplied);
  ASSERT_EQ(findings.regions.size(), 1u);
  EXPECT_EQ(findings.regions[0].box_volume, make_rational(9, 8));
  const std::vector<Finding> sums = findings_of_kind(findings, "box data: box volumes differ from the cells' volume");
  ASSERT_EQ(sums.size(), 1u);
  EXPECT_EQ(sums[0].region, std::optional<std::uint32_t>(0));
  EXPECT_EQ(sums[0].relative_size, make_rational(1, 8));
}

// Corner 0 at 3/16 (|3/16 - 1/8| / (1/8) = 1/2) and corner 1 at 1/4 (relative size 1): the Delaunay
// cube is compared with its own box data, corner 1's difference first, and it is the region's largest.
TEST(MutationKills, SuppliedBoxVolumesAreComparedLargestDifferenceFirst) {
  const Mesh mesh = testing::cube_as_hexahedron();
  Supplied_box_data supplied;
  supplied.volumes = cube_box_volumes();
  (*supplied.volumes)[0].volume = make_rational(3, 16);
  (*supplied.volumes)[1].volume = make_rational(1, 4);
  const Findings findings = classify_findings(mesh, check_mesh(mesh), std::nullopt, supplied);
  EXPECT_TRUE(findings.box_data_compared);
  EXPECT_EQ(findings.cells_without_circumsphere, 0u);
  const std::vector<Finding> differences = findings_of_kind(findings, "box data: box volume differs from the mesh's own");
  ASSERT_EQ(differences.size(), 2u);
  EXPECT_EQ(differences[0].relative_size, Rational(1));
  EXPECT_TRUE(starts_with(differences[0].text, "point 1:")) << differences[0].text;
  EXPECT_EQ(differences[1].relative_size, make_rational(1, 2));
  EXPECT_TRUE(starts_with(differences[1].text, "point 0:")) << differences[1].text;
  ASSERT_EQ(findings.regions.size(), 1u);
  EXPECT_EQ(findings.regions[0].largest_volume_difference, Rational(1));
  EXPECT_FALSE(findings.regions[0].largest_coupling_difference);  // no couplings supplied, none compared
}

// Corners 0 and 1 both at 1/4, relative size 1 each: equal differences keep their order by point (the
// sort by size is stable).
TEST(MutationKills, EqualBoxVolumeDifferencesKeepTheirOrderByPoint) {
  const Mesh mesh = testing::cube_as_hexahedron();
  Supplied_box_data supplied;
  supplied.volumes = cube_box_volumes();
  (*supplied.volumes)[0].volume = make_rational(1, 4);
  (*supplied.volumes)[1].volume = make_rational(1, 4);
  const std::vector<Finding> differences =
      findings_of_kind(classify_findings(mesh, check_mesh(mesh), std::nullopt, supplied), "box data: box volume differs from the mesh's own");
  ASSERT_EQ(differences.size(), 2u);
  EXPECT_TRUE(starts_with(differences[0].text, "point 0:")) << differences[0].text;
  EXPECT_TRUE(starts_with(differences[1].text, "point 1:")) << differences[1].text;
}

// Box volumes supplied without couplings (volumes.csv alone) are judged: corner 0's -1/8 is a negative
// box volume.
TEST(MutationKills, BoxVolumesSuppliedAloneAreJudged) {
  const Mesh mesh = testing::cube_as_hexahedron();
  Supplied_box_data supplied;
  supplied.volumes = cube_box_volumes();
  (*supplied.volumes)[0].volume = make_rational(-1, 8);
  const Findings findings = classify_findings(mesh, check_mesh(mesh), std::nullopt, supplied);
  const std::vector<Finding> negative = findings_of_kind(findings, "box data: negative box volume");
  ASSERT_EQ(negative.size(), 1u);
  EXPECT_TRUE(starts_with(negative[0].text, "point 0:")) << negative[0].text;
  EXPECT_TRUE(findings.box_data_compared);
}

}  // namespace
}  // namespace metree::check
