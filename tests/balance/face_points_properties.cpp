// BAL-7 (docs/balance.md): after balance, the only points of the point table on a leaf's boundary are
// its corners, its edge midpoints and, on a rectangular face, the face centre. This is what Definition 6
// builds on: a 1-irregular leaf's point set lies on its own 3x3x3 lattice.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <string>

#include "metree/testing/forest_generators.hpp"
#include "metree/balance.hpp"
#include "metree/forest.hpp"
#include "metree/kernel/vector.hpp"

using namespace metree::element;
using namespace metree::forest;
using namespace metree::balance;

namespace metree {
namespace {

using testing::apply_steps;
using testing::forest_case;
using testing::random_steps;

Rational_point exact(const Lattice_point& p) { return {Rational(p[0]), Rational(p[1]), Rational(p[2])}; }


// Whether p lies on the closed convex polygon (vertices in order), exactly.
bool on_polygon(const std::vector<Lattice_point>& polygon, const Lattice_point& p) {
  const Rational_point q = exact(p), a = exact(polygon[0]);
  const Rational_point normal = cross(subtract(exact(polygon[1]), a), subtract(exact(polygon[2]), a));
  if (sgn(dot(normal, subtract(q, a))) != 0) return false;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Rational_point u = exact(polygon[i]), v = exact(polygon[(i + 1) % polygon.size()]);
    if (sgn(dot(normal, cross(subtract(v, u), subtract(q, u)))) < 0) return false;
  }
  return true;
}

// The points of the table on a leaf face other than its corners, edge midpoints and (rectangles) centre.
std::vector<std::string> unexpected_face_points(const Forest& forest) {
  std::vector<std::string> found;
  for (const Node_index leaf : forest.leaves()) {
    const Element& e = forest.node(leaf).element;
    for (int f = 0; f < topology(e.type).face_count; ++f) {
      const auto face = face_vertices(e, f);
      std::vector<Lattice_point> allowed = face;
      for (std::size_t i = 0; i < face.size(); ++i)
        if (const auto m = lattice_midpoint(face[i], face[(i + 1) % face.size()])) allowed.push_back(*m);
      if (face.size() == 4)
        if (const auto c = lattice_midpoint(face[0], face[2])) allowed.push_back(*c);
      Lattice_point lo = face[0], hi = face[0];
      for (const auto& v : face)
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
      for (const auto& p : forest.points()) {
        bool inside_box = true;
        for (int k = 0; k < 3; ++k) inside_box = inside_box && lo[k] <= p[k] && p[k] <= hi[k];
        if (!inside_box || std::find(allowed.begin(), allowed.end(), p) != allowed.end()) continue;
        if (on_polygon(face, p)) found.push_back(to_string(e) + " face " + std::to_string(f) + ": " + to_string(p));
      }
    }
  }
  return found;
}

RC_GTEST_PROP(BalanceProperties, LeafFacesCarryOnlyCornersMidpointsAndCentres, ()) {
  const auto c = *forest_case();
  Forest forest(c.roots);
  apply_steps(forest, *random_steps());
  const bool synchronous = *rc::gen::arbitrary<bool>();
  if (synchronous) balance_synchronous(forest); else balance::balance(forest);
  RC_CLASSIFY(synchronous, "synchronous");
  const auto found = unexpected_face_points(forest);
  if (!found.empty()) {
    std::string leaves;
    for (const Node_index leaf : forest.leaves()) leaves += "\n  " + to_string(forest.node(leaf).element);
    RC_FAIL(c.shape + ": " + found.front() + " (" + std::to_string(found.size()) + " in all); leaves:" + leaves);
  }
}

// The checker itself can fail: before balance, a refined neighbour leaves quarter points on a face.
TEST(BalanceProperties, FacePointCheckerFindsAQuarterPoint) {
  constexpr Lattice_coordinate edge = 1 << 10;
  Forest forest({{Element{Element_type::brick, 0, Lattice_box{{{0, 0, 0}}, {{edge, edge, edge}}}}, 0},
                 {Element{Element_type::brick, 0, Lattice_box{{{edge, 0, 0}}, {{2 * edge, edge, edge}}}}, 1}});
  const Node_index first = forest.refine(0, Axis_set::all());
  for (Node_index c = first; c < first + 8; ++c)
    if (forest.node(c).element.box.max[0] == edge) {  // a child touching the right brick
      forest.refine(c, Axis_set::all());
      break;
    }
  EXPECT_FALSE(unexpected_face_points(forest).empty());
  balance::balance(forest);
  EXPECT_TRUE(unexpected_face_points(forest).empty());
}

}  // namespace
}  // namespace metree
