// Box-method data of meshes small enough to compute by hand (docs/voronoi.md, "Worked examples").
#include <gtest/gtest.h>

#include "metree/testing/meshes.hpp"
#include "metree/testing/box_data_oracles.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/voronoi.hpp"

using namespace metree::voronoi;

namespace metree {
namespace {

using testing::point;

// One brick a x b x c = 1 x 2 x 3. The Voronoi face of an x edge within the brick is a b/2 x c/2
// rectangle: lambda = (b c / 4) / a = 3/2; y edges a c / (4 b) = 3/8; z edges a b / (4 c) = 1/6. Every
// corner's box is the octant a b c / 8 = 3/4 = (3/2 * 1 + 3/8 * 4 + 1/6 * 9) / 6.
TEST(Voronoi, BrickEdgesAndCorners) {
  Mesh mesh;
  testing::add_box(mesh, point(0, 0, 0), point(1, 2, 3));
  const Box_data data = assemble_voronoi_surfaces(mesh);
  ASSERT_EQ(data.couplings.size(), 12u);
  for (const Edge_coupling& c : data.couplings) {
    const auto d = testing::edge_vector(mesh, c.i, c.j);
    const Rational expected = d[0] != 0 ? make_rational(3, 2) : d[1] != 0 ? make_rational(3, 8) : make_rational(1, 6);
    EXPECT_EQ(c.coupling, expected) << c.i << "-" << c.j;
  }
  ASSERT_EQ(data.volumes.size(), 8u);
  for (const Box_volume& v : data.volumes) EXPECT_EQ(v.volume, make_rational(3, 4));
  EXPECT_TRUE(data.degenerate_edges.empty());
}

// The unit cube cut into six (Kuhn) or five tetrahedra, two prisms or three pyramids: all eight corners
// lie on one sphere, so the Voronoi diagram is the brick's - every cube edge 1/4, every box 1/8 - and the
// cuts' edges (face and body diagonals) have degenerate faces: every piece of them cancels exactly.
TEST(Voronoi, CospherialCutsOfTheCubeGiveTheBrick) {
  const Box_data brick = assemble_voronoi_surfaces(testing::cube_as_hexahedron());
  for (const Edge_coupling& c : brick.couplings) EXPECT_EQ(c.coupling, make_rational(1, 4));
  for (const Box_volume& v : brick.volumes) EXPECT_EQ(v.volume, make_rational(1, 8));

  Mesh prisms;
  testing::add_cell(prisms, Cell_type::prism, {point(0, 0, 0), point(1, 0, 0), point(0, 1, 0), point(0, 0, 1), point(1, 0, 1), point(0, 1, 1)});
  testing::add_cell(prisms, Cell_type::prism, {point(1, 1, 0), point(0, 1, 0), point(1, 0, 0), point(1, 1, 1), point(0, 1, 1), point(1, 0, 1)});
  Mesh pyramids;  // apex (1,1,1) over the faces x = 0, y = 0, z = 0
  const Rational_point apex = point(1, 1, 1);
  testing::add_cell(pyramids, Cell_type::pyramid, {point(0, 0, 0), point(0, 1, 0), point(0, 1, 1), point(0, 0, 1), apex});
  testing::add_cell(pyramids, Cell_type::pyramid, {point(0, 0, 0), point(0, 0, 1), point(1, 0, 1), point(1, 0, 0), apex});
  testing::add_cell(pyramids, Cell_type::pyramid, {point(0, 0, 0), point(1, 0, 0), point(1, 1, 0), point(0, 1, 0), apex});

  for (const Mesh& cut : {testing::cube_as_six_tetrahedra(), testing::cube_as_five_tetrahedra(), prisms, pyramids}) {
    const Box_data data = assemble_voronoi_surfaces(cut);
    EXPECT_EQ(testing::by_position(cut, data), testing::by_position(testing::cube_as_hexahedron(), brick));
    for (const Degenerate_edge& d : data.degenerate_edges) {
      const auto e = testing::edge_vector(cut, d.i, d.j);
      EXPECT_GE((e[0] != 0) + (e[1] != 0) + (e[2] != 0), 2) << "a cube edge marked degenerate";
    }
    EXPECT_FALSE(data.degenerate_edges.empty());
  }
}

// 2 x 2 x 2 unit bricks: an edge has 1/4 from each brick that has it - 1/4 on the outer edges, 1/2 on the
// outer faces, 1 for the six edges at the centre point (1,1,1), whose box is the unit cube around it.
TEST(Voronoi, GridOfBricks) {
  Mesh mesh;
  for (long i = 0; i < 2; ++i)
    for (long j = 0; j < 2; ++j)
      for (long k = 0; k < 2; ++k) testing::add_box(mesh, point(i, j, k), point(i + 1, j + 1, k + 1));
  const Box_data data = assemble_voronoi_surfaces(mesh);
  EXPECT_EQ(data.couplings.size(), 54u);
  for (const Edge_coupling& c : data.couplings) {
    // The number of bricks at an edge: 1 per coordinate off the edge's axis that is the middle plane 1.
    const auto e = testing::edge_vector(mesh, c.i, c.j);
    int bricks = 1;
    for (std::size_t a = 0; a < 3; ++a)
      if (e[a] == 0 && mesh.points[c.i][a] == 1) bricks *= 2;
    EXPECT_EQ(c.coupling, make_rational(bricks, 4));
  }
  const std::uint32_t centre = testing::point_index(mesh, point(1, 1, 1));
  for (const Box_volume& v : data.volumes) {
    int bricks = 1;
    for (std::size_t a = 0; a < 3; ++a)
      if (mesh.points[v.point][a] == 1) bricks *= 2;
    EXPECT_EQ(v.volume, make_rational(bricks, 8));
    if (v.point == centre) {
      EXPECT_EQ(v.volume, 1);
    }
  }
}

// The brick pair of docs/formats.md: silicon [0,1]^3, oxide [1,2] x [0,1]^2. The four edges on the
// interface x = 1 have 1/4 in each region; the interface corners' boxes are 1/8 on each side.
TEST(Voronoi, InterfaceSplitsEdgesAndBoxes) {
  Mesh mesh;
  mesh.region_names = {"silicon", "oxide"};
  testing::add_box(mesh, point(0, 0, 0), point(1, 1, 1), 0);
  testing::add_box(mesh, point(1, 0, 0), point(2, 1, 1), 1);
  const Box_data data = assemble_voronoi_surfaces(mesh);
  EXPECT_EQ(data.couplings.size(), 24u);
  for (const Edge_coupling& c : data.couplings) EXPECT_EQ(c.coupling, make_rational(1, 4));
  EXPECT_EQ(data.volumes.size(), 16u);
  for (const Box_volume& v : data.volumes) {
    EXPECT_EQ(v.volume, make_rational(1, 8));
    const Rational& x = mesh.points[v.point][0];
    if (x != 1) {  // only the interface points have boxes in both regions
      EXPECT_EQ(v.region, x < 1 ? 0u : 1u);
    }
  }
}

// The corner tetrahedron (0,0,0) (1,0,0) (0,1,0) (0,0,1) alone: its circumcentre (1/2,1/2,1/2) lies
// outside it, behind the face x + y + z = 1. The legs 0-1, 0-2, 0-3 get two triangles (m, c_F, c_K) of
// area 1/8 each: 1/4. The hypotenuse 1-2 (m = c_F of the face z = 0) gets only the piece of the face
// x + y + z = 1, (1/2,1/2,0) (1/3,1/3,1/3) (1/2,1/2,1/2), of area sqrt(2)/24, counted negative because
// c_K lies beyond that face: lambda = -1/24. Boxes: V_0 = 3 (1/4) / 6 = 1/8, V_1 = (1/4 - 2 (1/24) 2) / 6
// = 1/72; 1/8 + 3/72 = 1/6, the tetrahedron's volume.
TEST(Voronoi, ObtuseTetrahedronHasNegativeCouplings) {
  Mesh mesh;
  testing::add_tetrahedron(mesh, point(0, 0, 0), point(1, 0, 0), point(0, 1, 0), point(0, 0, 1));
  const Box_data data = assemble_voronoi_surfaces(mesh);
  ASSERT_EQ(data.couplings.size(), 6u);
  const std::uint32_t origin = testing::point_index(mesh, point(0, 0, 0));
  for (const Edge_coupling& c : data.couplings)
    EXPECT_EQ(c.coupling, c.i == origin || c.j == origin ? make_rational(1, 4) : make_rational(-1, 24));
  for (const Box_volume& v : data.volumes) EXPECT_EQ(v.volume, v.point == origin ? make_rational(1, 8) : make_rational(1, 72));
}

TEST(Voronoi, RefusesCellsWithoutCircumcentre) {
  Mesh flat;
  testing::add_cell(flat, Cell_type::tetrahedron, {point(0, 0, 0), point(1, 0, 0), point(0, 1, 0), point(1, 1, 0)});
  EXPECT_THROW(assemble_voronoi_surfaces(flat), Input_error);
  Mesh skewed;  // a hexahedron whose corner (1,1,1) moved to (1,1,2): not on the sphere of the others
  auto corners = testing::box_corners(point(0, 0, 0), point(1, 1, 1));
  corners[6] = point(1, 1, 2);
  testing::add_cell(skewed, Cell_type::hexahedron, corners);
  EXPECT_THROW(assemble_voronoi_surfaces(skewed), Input_error);
  Mesh short_cell;
  short_cell.points = {point(0, 0, 0)};
  short_cell.cells.push_back({Cell_type::tetrahedron, {0, 0, 0}, 0});
  EXPECT_THROW(assemble_voronoi_surfaces(short_cell), Input_error);
}

}  // namespace
}  // namespace metree
