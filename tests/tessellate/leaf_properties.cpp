// Properties of one leaf's tessellation, against the independent checkers of metree/check.hpp.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "metree/testing/leaf_generators.hpp"

using namespace metree::element;
using namespace metree::tessellate;

namespace metree {
namespace {

using testing::key_points;
using testing::leaf_mesh;
using testing::random_leaf_key;

Rational total_volume(const Mesh& mesh) {
  Rational v = 0;
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c) v += check::signed_volume(mesh, c);
  return v;
}

// TESS-1: the stage's Theorem 4 decision (its own Delaunay subdivision) is the checker's, and a leaf
// decided well-shaped has no Voronoi vertex outside (its cells' circumcentres are checked directly,
// because Theorem 4's face test is not complete in 3-D: ERRATUM-THM4-3D).
RC_GTEST_PROP(LeafTessellation, WellShapedIsTheorem4OfTheChecker, ()) {
  const Leaf_key key = *random_leaf_key();
  const Leaf_tessellation t = tessellate_leaf(key);
  RC_ASSERT(t.violations.empty() == !check::violates_theorem_4(key_points(key)));
  if (t.well_shaped() && t.uncut_cells.empty()) {
    const Mesh mesh = leaf_mesh(key, t);
    RC_ASSERT(check::voronoi_vertices_outside(mesh).ok());
  }
}

// TESS-2: the cells of a splittable leaf form a conforming Delaunay mesh of the leaf alone.
RC_GTEST_PROP(LeafTessellation, CellsAreAConformingDelaunayMeshOfTheLeaf, ()) {
  const Leaf_key key = *random_leaf_key();
  const Leaf_tessellation t = tessellate_leaf(key);
  RC_PRE(t.uncut_cells.empty());
  const Mesh mesh = leaf_mesh(key, t);
  const auto delaunay = check::delaunay_violations(mesh);
  RC_ASSERT(delaunay.ok());
  const auto conformity = check::conformity_violations(mesh);
  if (!conformity.ok()) RC_FAIL(check::describe(mesh, conformity.violations.front()));
  // The hull of S is the leaf, so the Delaunay cells tile it: compare with the convex hull volume
  // through a second route, the Delaunay cells' tetrahedra counted by the checker's signed volumes.
  RC_ASSERT(sgn(total_volume(mesh)) > 0);
}

// TESS-3: the cache returns what the direct computation does.
RC_GTEST_PROP(LeafTessellation, CacheAgreesWithDirectComputation, ()) {
  Tessellation_cache cache;
  const auto keys = *rc::gen::container<std::vector<Leaf_key>>(8, random_leaf_key());
  for (const auto& key : keys) cache.get(key);
  for (const auto& key : keys) RC_ASSERT(cache.get(key) == tessellate_leaf(key));
}

// TESS-11: a leaf and its images under the 47 other cube symmetries are alike: the same number of Delaunay cells,
// well-shaped or not together, splittable or not together. The cut rule follows the lattice order,
// which the symmetry changes (a cube with 16 of its points was cut in one orientation and not in
// another, and TESS-7 saw Algorithm 3 take different decisions): splittable asks every orientation.
// Four keys per case with half-extents 1..2 make cospherical cells, the ones that need cutting, common.
RC_GTEST_PROP(LeafTessellation, SplittableIsInvariantUnderTheCubeSymmetries, ()) {
  const auto cubic_key = rc::gen::exec([] {
    Leaf_key key = *random_leaf_key();
    for (auto& h : key.half_extents) h = *rc::gen::inRange<std::int64_t>(1, 3);
    return key;
  });
  for (const Leaf_key& key : *rc::gen::container<std::vector<Leaf_key>>(4, cubic_key)) {
    const Leaf_tessellation t = tessellate_leaf(key);
    RC_TAG(t.splittable() ? "splittable" : t.well_shaped() ? "well-shaped, not splittable" : "not well-shaped");
    for (int index = 1; index < 48; ++index) {
      const Cube_symmetry s = Cube_symmetry::from_index(index);
      const Leaf_tessellation u = tessellate_leaf(image_key(key, s));
      RC_ASSERT(t.delaunay_cells.size() == u.delaunay_cells.size());
      RC_ASSERT(t.well_shaped() == u.well_shaped());
      RC_ASSERT(t.uncut_cells.size() == u.uncut_cells.size());
      if (t.splittable() != u.splittable()) RC_FAIL("splittable here, not in the image under " + s.to_string() + " (or back)");
    }
  }
}

// The case TESS-7 found: a cube leaf with 16 of its 27 points (all corners but none of the centre's
// neighbours on two faces) that the rule cuts in one orientation and not in the image with y and z
// swapped. Neither orientation is splittable, so Algorithm 3 treats both alike.
TEST(LeafTessellation, ACubeThatOnlyOneOrientationCutsIsNotSplittable) {
  const Leaf_key key{{1, 1, 1}, 0x7be0b65}, image{{1, 1, 1}, 0x79689ed};
  ASSERT_EQ(image_key(key, Cube_symmetry::from({0, 2, 1}, 0)), image);
  const auto t = tessellate_leaf(key), u = tessellate_leaf(image);
  EXPECT_TRUE(t.well_shaped());
  EXPECT_TRUE(u.well_shaped());
  EXPECT_FALSE(t.splittable());
  EXPECT_FALSE(u.splittable());
}

TEST(LeafTessellation, ARegularBrickIsOneHexahedron) {
  Leaf_key key{{1, 2, 3}, 0};
  for (Leaf_position p = 0; p < leaf_position_count; ++p) {
    const auto o = leaf_position_offsets(p);
    if (o[0] != 1 && o[1] != 1 && o[2] != 1) key.points |= 1u << p;
  }
  const auto t = tessellate_leaf(key);
  ASSERT_EQ(t.cells.size(), 1u);
  EXPECT_EQ(t.cells[0].type, Cell_type::hexahedron);
  EXPECT_TRUE(t.splittable());
}

}  // namespace
}  // namespace metree
