// Algorithm 3's rules on hand-made forests whose outcome can be worked out on paper (smoothing.cpp).
#include <gtest/gtest.h>

#include <bit>
#include <string>

#include "metree/balance.hpp"
#include "metree/check.hpp"
#include "metree/tessellate.hpp"
#include "../../src/tessellate/encroachment.hpp"

using namespace metree::element;
using namespace metree::forest;
using namespace metree::balance;
using namespace metree::tessellate;

namespace metree {
namespace {

Node_index leaf_with_corner(const Forest& forest, const Lattice_point& min) {
  for (const auto leaf : forest.leaves())
    if (forest.node(leaf).element.box.min == min) return leaf;
  ADD_FAILURE() << "no leaf has its lower corner at " << to_string(min);
  return no_node;
}

// One brick of 32 x 1024 x 100, split across x into A (x < 16) and B, and A's lower half split across z
// again. Balance then splits B across z, and B's lower half B1 (16 x 1024 x 50) sees the midpoints of A's
// second split on its face x = 16: its face x = 32 has a diametral sphere of radius^2 512^2 + 25^2, which
// holds those midpoints at distance^2 16^2 + 512^2 (Theorem 4 fails: 16 < 25). No single midpoint mends
// that, and refining B1 across z within the tree's depth gives two regular bricks (rule 2), where
// inserting all its edge midpoints (rule 3) would have put points on the edges of every neighbour.
std::uint32_t points_of(const std::string& picture) {  // '#' at position p = i + 3j + 9k: a point
  std::uint32_t points = 0;
  for (std::size_t p = 0; p < picture.size(); ++p)
    if (picture[p] == '#') points |= 1u << p;
  return points;
}

// A slab 2 x 80 x 20 (half-extents 1, 40, 10) from examples/paper/ecl.toml, where neighbours gave its face
// x = 2 the midpoints of both z-edges but its face x = 0 neither: its Voronoi vertices leave it, and no
// single point mends that. The two midpoints on the face x = 0 do (the slab is then an extrusion across
// its thin axis); inserting all missing edge midpoints, the rule that follows, would put points on the
// long y-edges too, shared with the neighbours in the slab's layer, and did so over and over until ECL
// had 1.5 million points in 45 passes.
TEST(Smoothing, TheFewestPointsThatSettleALeafAreInsertedTogether) {
  const Element slab{Element_type::brick, 0, Lattice_box{{{0, 0, 0}}, {{4, 160, 40}}}};
  const Leaf_key key{{1, 40, 10}, points_of("#.##.##.#..#.....#####.####")};
  Tessellation_cache cache;
  ASSERT_FALSE(cache.get(key).splittable());
  const std::uint32_t candidates =
      (edge_midpoint_positions(slab.type, 0) | face_centre_positions(slab.type, 0)) & ~key.points;
  for (Leaf_position p = 0; p < leaf_position_count; ++p)
    if ((candidates >> p & 1u) != 0) {
      EXPECT_FALSE(cache.get(Leaf_key{key.half_extents, key.points | 1u << p}).splittable()) << "position " << p;
    }

  const auto inserted = fewest_settling_insertions(slab, key, cache);
  EXPECT_EQ(inserted, (std::vector<Leaf_position>{9, 15}));  // (0, 0, 1) and (0, 2, 1)
  std::uint32_t with = key.points;
  for (const auto p : inserted) with |= 1u << p;
  EXPECT_TRUE(cache.get(Leaf_key{key.half_extents, with}).splittable());
  EXPECT_GT(std::popcount(edge_midpoint_positions(slab.type, 0) & ~key.points), 2);
}

// settling_insertion keeps the rules' order: rule 1 before the caller's rule 2, rule 2 before rule 3. The
// brick 2 x 8 x 4 of docs/table1.md (the CMOS leaf) is settled by its fourth y-edge midpoint (2, 4, 4)
// alone, so rule 2 is never asked; the slab above needs two points, so rule 2 is asked, and when it
// refines, nothing is inserted. (All in the first round: the points lie in mid-planes the keys occupy.)
TEST(Smoothing, TheInsertionRulesComeInTheirOrderAroundRule2) {
  Tessellation_cache cache;
  const Element thin{Element_type::brick, 0, Lattice_box{{{0, 0, 0}}, {{2, 8, 4}}}};
  const Leaf_key thin_key{{1, 4, 2}, points_of("#.##.##.#.........#.##..#.#")};
  int asked = 0;
  const auto refines = [&](bool) {
    ++asked;
    return true;
  };
  const Leaf_insertion one = settling_insertion(thin, thin_key, cache, refines);
  EXPECT_EQ(one.rule, 1);
  EXPECT_EQ(one.points, (std::vector<Leaf_position>{23}));
  EXPECT_EQ(asked, 0);

  const Element slab{Element_type::brick, 0, Lattice_box{{{0, 0, 0}}, {{2, 80, 20}}}};
  const Leaf_key slab_key{{1, 40, 10}, points_of("#.##.##.#..#.....#####.####")};
  const Leaf_insertion refined = settling_insertion(slab, slab_key, cache, refines);
  EXPECT_EQ(refined.rule, 2);
  EXPECT_TRUE(refined.points.empty());
  EXPECT_EQ(asked, 1);
  const Leaf_insertion two = settling_insertion(slab, slab_key, cache, [](bool) { return false; });
  EXPECT_EQ(two.rule, 3);
  EXPECT_EQ(two.points, (std::vector<Leaf_position>{9, 15}));
  EXPECT_EQ(settling_insertion(slab, slab_key, cache).points, two.points);
}

// Rules 1 to 4 look first at the points in the leaf's occupied mid-planes. A cube with the midpoints of
// three of its four z-edges (from neighbours split across z) is settled by the fourth, (0, 0, 1), in the
// plane z = 1 that its points occupy, and by each of its six face centres too, which are on its longest
// "edges" (a face centre counts with its face's diagonal). Rule 1 took those six, before the first round:
// each opens the mid-plane across x or y, which lies on the faces of the neighbours across the two other
// axes, and where those are thin, each passes the plane on to the next (docs/table1.md, CMOS).
TEST(Smoothing, PointsInTheLeafsOccupiedMidPlanesComeFirst) {
  Tessellation_cache cache;
  const Element cube{Element_type::brick, 0, Lattice_box{{{0, 0, 0}}, {{2, 2, 2}}}};
  const Leaf_key key{{1, 1, 1}, points_of("#.#...#.#..#...#.##.#...#.#")};
  ASSERT_FALSE(cache.get(key).splittable());
  for (const Leaf_position centre : {4, 10, 12, 14, 16, 22})
    EXPECT_TRUE(cache.get(Leaf_key{key.half_extents, key.points | 1u << centre}).splittable()) << "centre " << centre;
  const Leaf_insertion insertion = settling_insertion(cube, key, cache);
  EXPECT_EQ(insertion.rule, 1);
  EXPECT_EQ(insertion.points, (std::vector<Leaf_position>{9}));
  EXPECT_FALSE(insertion.opens_mid_planes);
}

// Where nothing in the occupied mid-planes settles the leaf, the second round looks at every candidate,
// and rule 2 is asked in both rounds: first for a refinement whose new corners open no mid-plane, then
// for any. Figure 16 (c)'s flat prism (docs/tessellate.md): its one point (2, 0, 0) occupies the plane
// across x; there the only candidate is the top midpoint (2, 0, 2), which does not settle it, and the
// two hypotenuse midpoints that do open the plane across y.
TEST(Smoothing, TheSecondRoundOpensMidPlanesAndAsksRule2Again) {
  Tessellation_cache cache;
  const Element prism{Element_type::prism, 0, Lattice_box{{{0, 0, 0}}, {{4, 4, 2}}}};
  const Leaf_key key{{2, 2, 1}, points_of("###.....#.........#.#.....#")};
  std::vector<bool> asked;
  const Leaf_insertion insertion = settling_insertion(prism, key, cache, [&](bool may_open_mid_planes) {
    asked.push_back(may_open_mid_planes);
    return false;
  });
  EXPECT_EQ(asked, (std::vector<bool>{false, true}));
  EXPECT_EQ(insertion.rule, 3);
  EXPECT_EQ(insertion.points, (std::vector<Leaf_position>{4, 22}));
  EXPECT_TRUE(insertion.opens_mid_planes);
}

// Of the sets that settle a leaf, the rule takes those of least total squared edge length: on this brick
// 4 x 10 x 20 (in its key's units) two pairs do, the midpoints of its x-edges at y = 0 (squared lengths
// 16 + 16) and those of its z-edges at y = 0 (400 + 400); the first pair is inserted.
TEST(Smoothing, OfTheSettlingSetsThoseOnTheShortestEdgesAreInserted) {
  const Element brick{Element_type::brick, 0, Lattice_box{{{0, 0, 0}}, {{8, 20, 40}}}};
  const Leaf_key key{{2, 5, 10}, points_of("#.#...#.#......####.#...###")};
  Tessellation_cache cache;
  ASSERT_FALSE(cache.get(key).splittable());
  ASSERT_TRUE(cache.get(Leaf_key{key.half_extents, key.points | 1u << 9 | 1u << 11}).splittable());
  EXPECT_EQ(fewest_settling_insertions(brick, key, cache), (std::vector<Leaf_position>{1, 19}));
}

TEST(Smoothing, ALeafIsRefinedAcrossTheAxisThatSettlesIt) {
  const Lattice_frame frame({std::vector<Rational>{0, 32}, std::vector<Rational>{0, 1024}, std::vector<Rational>{0, 100}},
                            20);
  const Lattice_coordinate n = frame.coordinate(0, 1);  // one cell per axis: 2^20 lattice steps
  Forest forest({{Element{Element_type::brick, 0, Lattice_box{frame.corner(0, 0, 0), frame.corner(1, 1, 1)}}, 0}});
  forest.refine(0, Axis_set::of(0));
  forest.refine(leaf_with_corner(forest, {{0, 0, 0}}), Axis_set::of(2));
  forest.refine(leaf_with_corner(forest, {{0, 0, 0}}), Axis_set::of(2));
  balance_synchronous(forest);
  const Node_index b1 = leaf_with_corner(forest, {{n / 2, 0, 0}});
  ASSERT_EQ(forest.node(b1).element.box.max[2], n / 2) << "balance splits B across z once";
  Tessellation_cache cache;
  ASSERT_FALSE(cache.get(leaf_key(forest, frame, b1)).well_shaped());

  const Smoothing_statistics stats = make_leaves_splittable(forest, frame, cache);
  EXPECT_EQ(stats.points_inserted, 0u);
  EXPECT_EQ(stats.settling_refinements, 1u);
  EXPECT_EQ(stats.refinements, 1u);
  EXPECT_EQ(stats.loops, 2u);
  EXPECT_EQ(forest.leaves().size(), 6u);
  // Six regular bricks: A's three and B's three, face to face.
  const Mesh mesh = assemble_mesh(forest, frame, cache, {"r0"});
  EXPECT_EQ(mesh.cells.size(), 6u);
  for (const Cell& cell : mesh.cells) EXPECT_EQ(cell.type, Cell_type::hexahedron);
  check::Conformity_options volumes;
  volumes.region_volumes[0] = Rational(32 * 1024 * 100);
  volumes.domain_volume = Rational(32 * 1024 * 100);
  EXPECT_TRUE(check::check_mesh(mesh, volumes).admissible());
}

// The two rules of leaves_encroached_across_the_boundary apart, on two tetrahedra A = p0 p1 p2 p3 and
// B = p0 p1 p2 p4 (cells 0 and 1, of leaves 7 and 8) that share the face p0 p1 p2, found by a search
// with exact rationals. Joined, they are not Delaunay: p4 lies inside A's circumsphere (centre
// (111/26, 61/14, 565/182), radius^2 686939/33124; p4 at distance^2 662915/33124) and p3 inside B's,
// but no diametral sphere of their six boundary faces holds a point: only the cell rule finds them.
// With B moved 100 along x (its own copies of p0, p1, p2), p0 p1 p2 is a boundary face of both, and
// its diametral sphere (radius^2 1357/68) holds B's p4 (distance^2 4561/340) but not A's p3
// (10037/340): the face rule finds B alone, and A's circumsphere now holds no point.
Mesh two_tetrahedra(bool joined) {
  const std::int64_t shift = joined ? 0 : 100;
  const auto point = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    return Rational_point{Rational(x), Rational(y), Rational(z)};
  };
  Mesh mesh;
  mesh.points = {point(5, 0, 2), point(2, 5, 7), point(7, 8, 3), point(1, 5, 0), point(6 + shift, 3, 7)};
  mesh.cells = {Cell{Cell_type::tetrahedron, {0, 1, 2, 3}, 0}, Cell{Cell_type::tetrahedron, {0, 1, 2, 4}, 0}};
  if (!joined) {  // B's own p0, p1, p2
    mesh.points.insert(mesh.points.end(), {point(105, 0, 2), point(102, 5, 7), point(107, 8, 3)});
    mesh.cells[1].vertices = {5, 6, 7, 4};
  }
  mesh.region_names = {"r"};
  return mesh;
}

TEST(Smoothing, TheBoundaryLeavesCellAndFaceSpheresAreTestedBoth) {
  const std::vector<Node_index> cell_leaf{7, 8};
  for (const unsigned threads : {1u, 2u}) {
    EXPECT_EQ(tessellate::detail::leaves_encroached_across_the_boundary(two_tetrahedra(true), cell_leaf, threads),
              (std::vector<Node_index>{7, 8}));
    EXPECT_EQ(tessellate::detail::leaves_encroached_across_the_boundary(two_tetrahedra(false), cell_leaf, threads),
              std::vector<Node_index>{8});
  }
}
}  // namespace
}  // namespace metree
