// The checker's own box-method data (check::reference_box_data), against values computed by hand, and
// the comparison that `metree check --edges --volumes` reports. The same data from the voronoi stage are
// compared on random meshes in tests/voronoi (VOR-9).
#include <gtest/gtest.h>

#include "metree/testing/meshes.hpp"
#include "metree/check.hpp"

namespace metree::check {
namespace {

using testing::point;

// A 1 x 2 x 3 brick: the Voronoi face of an edge along x is the quarter (b/2)(c/2) of the brick's
// cross-section, so lambda = bc / 4a: 3/2 along x, ac / 4b = 3/8 along y, ab / 4c = 1/6 along z; every
// corner's box is the octant abc / 8 = 3/4.
TEST(ReferenceBoxData, BrickEdgesAndCorners) {
  Mesh mesh;
  testing::add_box(mesh, point(0, 0, 0), point(1, 2, 3));
  const Reference_box_data reference = reference_box_data(mesh);
  EXPECT_TRUE(reference.cells_without_circumsphere.empty());
  EXPECT_EQ(reference.data.couplings.size(), 12u);
  EXPECT_TRUE(reference.data.degenerate_edges.empty());
  for (const Edge_coupling& c : reference.data.couplings) {
    const Rational_point& a = mesh.points[c.i];
    const Rational_point& b = mesh.points[c.j];
    if (a[0] != b[0]) EXPECT_EQ(c.coupling, make_rational(3, 2));
    else if (a[1] != b[1]) EXPECT_EQ(c.coupling, make_rational(3, 8));
    else EXPECT_EQ(c.coupling, make_rational(1, 6));
  }
  ASSERT_EQ(reference.data.volumes.size(), 8u);
  for (const Box_volume& v : reference.data.volumes) EXPECT_EQ(v.volume, make_rational(3, 4));
}

// The corner tetrahedron (0,0,0) (1,0,0) (0,1,0) (0,0,1): its circumcentre (1/2,1/2,1/2) lies outside,
// beyond the face x + y + z = 1 (the hand computation is in tests/voronoi/voronoi_test.cpp): the legs
// get 1/4, the hypotenuses -1/24; the corner's box 1/8, the others 1/72.
TEST(ReferenceBoxData, ObtuseTetrahedronHasSignedPieces) {
  Mesh mesh;
  testing::add_tetrahedron(mesh, point(0, 0, 0), point(1, 0, 0), point(0, 1, 0), point(0, 0, 1));
  const Box_data data = reference_box_data(mesh).data;
  const std::uint32_t origin = testing::point_index(mesh, point(0, 0, 0));
  ASSERT_EQ(data.couplings.size(), 6u);
  for (const Edge_coupling& c : data.couplings)
    EXPECT_EQ(c.coupling, c.i == origin || c.j == origin ? make_rational(1, 4) : make_rational(-1, 24));
  for (const Box_volume& v : data.volumes) EXPECT_EQ(v.volume, v.point == origin ? make_rational(1, 8) : make_rational(1, 72));
}

// Kuhn's six tetrahedra of the unit cube have the cube's sphere: their data are the hexahedron's, the
// face and space diagonals degenerate (zero coupling, listed apart), each region kept apart.
TEST(ReferenceBoxData, KuhnTetrahedraGiveTheCubesData) {
  const Mesh kuhn = testing::cube_as_six_tetrahedra();
  const Reference_box_data reference = reference_box_data(kuhn);
  EXPECT_EQ(reference.data.couplings.size(), 12u);
  EXPECT_EQ(reference.data.degenerate_edges.size(), 7u);  // six face diagonals and the space diagonal
  for (const Edge_coupling& c : reference.data.couplings) EXPECT_EQ(c.coupling, make_rational(1, 4));
  for (const Box_volume& v : reference.data.volumes) EXPECT_EQ(v.volume, make_rational(1, 8));
}

TEST(ReferenceBoxData, CellsWithoutASphereAreListed) {
  Mesh mesh;
  testing::add_box(mesh, point(0, 0, 0), point(1, 1, 1));
  testing::add_box(mesh, point(1, 0, 0), point(2, 1, 1));
  mesh.points[mesh.cells[1].vertices[6]][2] = 2;  // (2,1,1) moved to (2,1,2): off the sphere
  EXPECT_EQ(reference_box_data(mesh).cells_without_circumsphere, std::vector<std::uint32_t>{1});
}

TEST(ReferenceBoxData, DifferencesNameTheEntryAndItsRelativeSize) {
  Mesh mesh;
  testing::add_box(mesh, point(0, 0, 0), point(1, 2, 3));
  const Box_data reference = reference_box_data(mesh).data;
  std::vector<Edge_coupling> couplings = reference.couplings;
  std::vector<Box_volume> volumes = reference.volumes;
  EXPECT_TRUE(box_data_differences(reference, couplings, volumes, true, true).empty());

  couplings[0].coupling *= make_rational(11, 10);  // 10 % too large
  const Edge_coupling missing = couplings.back();
  couplings.pop_back();                            // a missing row reads as 0
  volumes[3].volume = -volumes[3].volume;          // twice its size off
  const std::vector<Box_data_difference> d = box_data_differences(reference, couplings, volumes, true, true);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].kind, Box_data_difference::Kind::coupling);
  EXPECT_EQ(std::pair(d[0].i, d[0].j), std::pair(couplings[0].i, couplings[0].j));
  EXPECT_EQ(d[0].relative_size, make_rational(1, 10));
  EXPECT_EQ(std::pair(d[1].i, d[1].j), std::pair(missing.i, missing.j));
  EXPECT_EQ(d[1].supplied, 0);
  EXPECT_EQ(d[1].relative_size, 1);
  EXPECT_EQ(d[2].kind, Box_data_difference::Kind::volume);
  EXPECT_EQ(d[2].i, volumes[3].point);
  EXPECT_EQ(d[2].relative_size, 2);
  // Only the kinds asked for: volumes alone.
  EXPECT_EQ(box_data_differences(reference, {}, volumes, false, true).size(), 1u);
}

}  // namespace
}  // namespace metree::check
