// The tensor-product grid and its closure (Section 4.2.1): hand-worked grids, the Figure 12 loop
// ending at the limit with the faces named, and a property that checks closure cell by cell,
// independently of the crossing insertion: a slanted face meets every grid cell it passes through
// only along one of the cell's diagonal planes (through four of its corners).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "metree/geometry/tensor_grid.hpp"
#include "metree/testing/devices.hpp"
#include "metree/testing/generators.hpp"

using namespace metree::geometry;

namespace metree {
namespace {

using testing::box_region;
using testing::extrusion_region;
using testing::q;

std::vector<Rational> values(std::initializer_list<Rational> v) { return v; }

TEST(Tensor_grid, BoxesGiveTheirCoordinates) {
  Device d;
  d.regions = {box_region("a", {0, 0, -1}, {2, 1, 0}), box_region("b", {0, 0, 0}, {q(1, 2), 1, q(1, 100)})};
  const auto grid = close_tensor_grid(boundary_faces(d));
  EXPECT_EQ(grid.lines[0], values({0, q(1, 2), 2}));
  EXPECT_EQ(grid.lines[1], values({0, 1}));
  EXPECT_EQ(grid.lines[2], values({-1, 0, q(1, 100)}));
  EXPECT_EQ(grid.passes, 1);
}

TEST(Tensor_grid, BirdsBeakOfTheDeviceFileExampleIsClosedAlready) {
  // Field oxide (x, z) = (0,0) (0.5,0) (0.6,0.1) (0,0.1) over y in [0,1]: its slanted face x = z + 0.5
  // meets the grid lines x = 0.5, 0.6 and z = 0, 0.1 at its own corners only.
  Device d;
  d.regions = {box_region("substrate", {0, 0, -1}, {2, 1, 0}),
               extrusion_region("oxide", 1, 0, 1, {{0, 0}, {q(1, 2), 0}, {q(3, 5), q(1, 10)}, {0, q(1, 10)}})};
  const auto faces = boundary_faces(d);
  const auto grid = close_tensor_grid(faces);
  EXPECT_EQ(grid.lines[0], values({0, q(1, 2), q(3, 5), 2}));
  EXPECT_EQ(grid.lines[2], values({-1, 0, q(1, 10)}));
  EXPECT_TRUE(is_closed(grid, faces));
}

TEST(Tensor_grid, CrossingsBecomeGridPlanes) {
  // The slanted face z = (2 - x) / 2 of a triangle over y in [0,1], and a box with a vertex at x = 1:
  // the grid plane x = 1 crosses the face at z = 1/2, which becomes a grid plane (Fig. 11).
  Device d;
  d.regions = {extrusion_region("wedge", 1, 0, 1, {{0, 0}, {2, 0}, {0, 1}}), box_region("block", {1, 0, -1}, {2, 1, 0})};
  const auto faces = boundary_faces(d);
  const auto grid = close_tensor_grid(faces);
  EXPECT_EQ(grid.lines[0], values({0, 1, 2}));
  EXPECT_EQ(grid.lines[2], values({-1, 0, q(1, 2), 1}));
  EXPECT_EQ(grid.passes, 2);
  EXPECT_TRUE(is_closed(grid, faces));
  Tensor_grid open = grid;
  open.lines[2] = values({-1, 0, 1});
  EXPECT_FALSE(is_closed(open, faces));
}

TEST(Tensor_grid, FigureTwelveLoopEndsAtTheLimitNamingTheFaces) {
  // Faces z = x and z = 2x feed each other ever smaller coordinates x = 2^-k: never closed.
  Device d;
  d.regions = {extrusion_region("slope_one", 1, 0, 1, {{0, 0}, {1, 0}, {1, 1}}),
               extrusion_region("slope_two", 1, 2, 3, {{0, 0}, {1, 0}, {1, 2}})};
  try {
    close_tensor_grid(boundary_faces(d), Tensor_grid_options{40, 100000});  // the line limit first
    FAIL() << "the Figure 12 loop terminated";
  } catch (const Limit_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("more than 40 lines"), std::string::npos) << m;
    EXPECT_NE(m.find("region 'slope_one'"), std::string::npos) << m;
    EXPECT_NE(m.find("region 'slope_two'"), std::string::npos) << m;
    EXPECT_NE(m.find("--max-grid-lines"), std::string::npos) << m;
  }
}

TEST(Tensor_grid, FigureTwelveLoopEndsAtThePassLimitWithTheDefaults) {
  // With the default limits the pass limit comes first: 64 passes add about 64 lines, far from 2048.
  Device d;
  d.regions = {extrusion_region("slope_one", 1, 0, 1, {{0, 0}, {1, 0}, {1, 1}}),
               extrusion_region("slope_two", 1, 2, 3, {{0, 0}, {1, 0}, {1, 2}})};
  try {
    close_tensor_grid(boundary_faces(d));
    FAIL() << "the Figure 12 loop terminated";
  } catch (const Limit_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("is still growing after 64 passes"), std::string::npos) << m;
    EXPECT_NE(m.find("region 'slope_one'"), std::string::npos) << m;
    EXPECT_NE(m.find("region 'slope_two'"), std::string::npos) << m;
    EXPECT_NE(m.find("--max-grid-passes"), std::string::npos) << m;
  }
  // A closure that settles in two passes is not refused by a limit of two.
  Device settles;
  settles.regions = {extrusion_region("wedge", 1, 0, 1, {{0, 0}, {2, 0}, {2, 1}})};
  Tensor_grid_options two;
  two.max_passes = 2;
  EXPECT_LE(close_tensor_grid(boundary_faces(settles), two).passes, 2);
}

TEST(Tensor_grid, RefusesFacesThatNoMacroElementCanFit) {
  // The plane x + y + z = 1 has three non-zero normal components.
  const std::vector<Grid_face> faces{{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, "region 'corner' face 0"}};
  EXPECT_THROW(close_tensor_grid(faces), Input_error);
}

// TG-CLOSED: for random devices of boxes and extrusions with slanted edges, the closed grid meets the
// postcondition cell by cell: wherever a slanted face passes through a cell's interior, its plane
// contains exactly four corners of that cell (a diagonal plane of the cell).
RC_GTEST_PROP(Tensor_grid, SlantedFacesCrossCellsAlongDiagonalPlanes, ()) {
  Device d;
  const int axis = *rc::gen::inRange(0, 3);
  // A trapezoid with slanted sides: corners on a small rational lattice, sides of slope +-s.
  const long base = *rc::gen::inRange(1L, 5L), top = *rc::gen::inRange(1L, 5L), height = *rc::gen::inRange(1L, 4L);
  const long denominator = *rc::gen::inRange(1L, 4L);
  const long shift = *rc::gen::inRange(0L, 3L);
  auto r = [&](long v) { return make_rational(v, denominator); };
  d.regions.push_back(extrusion_region(
      "trapezoid", axis, 0, 1,
      {{r(0), r(0)}, {r(base + top + shift), r(0)}, {r(top + shift), r(height)}, {r(shift), r(height)}}));
  d.regions.push_back(box_region("box", {r(0), r(0), r(-1)}, {r(*rc::gen::inRange(1L, 6L)), 1, r(0)}));
  // Sometimes a wedge of another slope beside it: the two may feed each other planes (Figure 12).
  if (*rc::gen::arbitrary<bool>()) {
    const long run = *rc::gen::inRange(1L, 5L), rise = *rc::gen::inRange(1L, 5L);
    d.regions.push_back(extrusion_region("wedge", axis, 2, 3, {{r(0), r(0)}, {r(run), r(0)}, {r(run), r(rise)}}));
  }
  const auto faces = boundary_faces(d);
  Tensor_grid grid;
  try {
    grid = close_tensor_grid(faces, Tensor_grid_options{64});
  } catch (const Limit_error& e) {
    RC_TAG("cascade stopped at the limit");
    RC_ASSERT(std::string(e.what()).find("slanted faces keep creating new grid planes") != std::string::npos);
    return;
  }
  RC_TAG("closed");
  RC_ASSERT(is_closed(grid, faces));
  for (const auto& face : faces) {
    // The face's plane n . x = c; skip axis-aligned faces.
    const auto& p0 = face.polygon[0];
    std::array<Rational, 3> n{0, 0, 0};
    for (std::size_t i = 0; i < face.polygon.size(); ++i) {
      const auto& p = face.polygon[i];
      const auto& s = face.polygon[(i + 1) % face.polygon.size()];
      n[0] += (p[1] - s[1]) * (p[2] + s[2]);
      n[1] += (p[2] - s[2]) * (p[0] + s[0]);
      n[2] += (p[0] - s[0]) * (p[1] + s[1]);
    }
    if ((n[0] == 0) + (n[1] == 0) + (n[2] == 0) != 1) continue;
    const Rational c = n[0] * p0[0] + n[1] * p0[1] + n[2] * p0[2];
    Rational face_lo[3], face_hi[3];
    for (std::size_t k = 0; k < 3; ++k) {
      face_lo[k] = face_hi[k] = p0[k];
      for (const auto& p : face.polygon) face_lo[k] = std::min(face_lo[k], p[k]), face_hi[k] = std::max(face_hi[k], p[k]);
    }
    for (std::size_t i = 0; i + 1 < grid.lines[0].size(); ++i)
      for (std::size_t j = 0; j + 1 < grid.lines[1].size(); ++j)
        for (std::size_t k = 0; k + 1 < grid.lines[2].size(); ++k) {
          const std::array<std::size_t, 3> index{i, j, k};
          bool overlaps = true;  // the cell's box meets the face's bounding box in its interior
          for (std::size_t a = 0; a < 3; ++a)
            overlaps = overlaps && grid.lines[a][index[a]] < face_hi[a] && face_lo[a] < grid.lines[a][index[a] + 1];
          if (!overlaps) continue;
          int negative = 0, positive = 0, on = 0;
          for (int corner = 0; corner < 8; ++corner) {
            Rational value = -c;
            for (std::size_t a = 0; a < 3; ++a) value += n[a] * grid.lines[a][index[a] + ((corner >> a) & 1)];
            (value < 0 ? negative : value > 0 ? positive : on) += 1;
          }
          if (negative > 0 && positive > 0) RC_ASSERT(on == 4);
        }
  }
}

}  // namespace
}  // namespace metree
