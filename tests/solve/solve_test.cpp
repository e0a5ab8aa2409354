// The solver on brick devices: linear solutions exact to machine precision, the exact conductance, the
// patch test, and the errors that name contacts, regions and points (SOLVE-3, SOLVE-4, SOLVE-5).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "metree/kernel/errors.hpp"
#include "solve_support.hpp"


namespace metree {
namespace {

using namespace metree::testing;

// A flat contact box on the face x = x of the brick spanned by `lines`.
solve::Biased_contact face_contact(const std::string& name, const std::array<std::vector<Rational>, 3>& lines,
                                   const Rational& x, double voltage) {
  return {name, {x, lines[1].front(), lines[2].front()}, {x, lines[1].back(), lines[2].back()}, "d.toml:9", voltage};
}

// SOLVE-3: contacts on the faces x = x0 (0 V) and x = x1 (V): u = V (x - x0) / L at every point to
// machine precision, and the currents are +-V W H / L, the exact conductance times the voltage.
RC_GTEST_PROP(Solve, LinearSolutionAndConductanceAreExact, ()) {
  const Brick_case c = *brick_case(1, 4);
  const double voltage = *rc::gen::inRange(-50, 51) / 10.0;
  const auto& [x, y, z] = c.lines;
  const std::vector<solve::Biased_contact> contacts{face_contact("low", c.lines, x.front(), 0.0),
                                                    face_contact("high", c.lines, x.back(), voltage)};
  const solve::Solution s = solve::solve_contacts(c.mesh, c.data, contacts);
  const Rational length = x.back() - x.front();
  const double potential_tolerance = 1e-12 * (1 + std::abs(voltage));
  for (std::size_t i = 0; i < c.mesh.points.size(); ++i) {
    const double exact = voltage * to_double((c.mesh.points[i][0] - x.front()) / length);
    RC_ASSERT(std::abs(s.field.potentials[i] - exact) <= potential_tolerance);
  }
  const Rational area = (y.back() - y.front()) * (z.back() - z.front());
  const double conductance = to_double(area / length);
  RC_ASSERT(s.contacts[0].points.size() == y.size() * z.size());
  // A contact's current flows through the edges to the next grid line, whose couplings add up to
  // area / step; the potentials there are within potential_tolerance, so the current within that
  // times the couplings (twice, for the rounding of the sums).
  const double low_slack = 2 * potential_tolerance * to_double(area / (x[1] - x[0]));
  const double high_slack = 2 * potential_tolerance * to_double(area / (x[x.size() - 1] - x[x.size() - 2]));
  RC_ASSERT(std::abs(s.contacts[1].current - conductance * voltage) <= high_slack);
  RC_ASSERT(std::abs(s.contacts[0].current + conductance * voltage) <= low_slack);
  RC_ASSERT(s.m_matrix.is_m_matrix);
  RC_ASSERT(s.field.residual <= 1e-13);
}

// SOLVE-4, the patch test: every boundary point fixed at a random linear function f; every interior
// potential is f to machine precision (the box method reproduces linear functions exactly).
RC_GTEST_PROP(Solve, PatchTestReproducesLinearFunctions, ()) {
  const Brick_case c = *brick_case(2, 4);
  const auto r = patch_test(c.mesh, solve::assemble_box_matrix(c.mesh.points.size(), c.data), *linear_function());
  RC_ASSERT(r.unknowns >= 1u);
  RC_ASSERT(r.error <= 1e-12);
  RC_CLASSIFY(r.unknowns > 1, "several interior points");
}

// The boundary of a 2 x 2 x 2 brick grid is all 27 points but the centre.
TEST(Solve, BoundaryPointsOfABrickGrid) {
  const std::vector<Rational> l{Rational(0), Rational(1), Rational(2)};
  const Mesh mesh = brick_mesh({l, l, l});
  const auto boundary = solve::boundary_points(mesh);
  EXPECT_EQ(boundary.size(), 26u);
  for (const auto p : boundary) EXPECT_NE(mesh.points[p], (Rational_point{Rational(1), Rational(1), Rational(1)}));
}

struct Two_bricks {
  std::array<std::vector<Rational>, 3> lines{{{Rational(0), Rational(1), Rational(2)}, {Rational(0), Rational(1)}, {Rational(0), Rational(1)}}};
  Mesh mesh = brick_mesh(lines, {0, 1});
  Two_bricks() { mesh.region_names = {"left", "right"}; }
};

std::string error_of(const Mesh& mesh, const std::vector<solve::Biased_contact>& contacts) {
  try {
    solve::solve_contacts(mesh, brick_box_data(mesh), contacts, {1'000'000, "d.toml"});
  } catch (const Input_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(SolveErrors, AContactThatMeetsNoBoundaryIsNamed) {
  // 2 x 2 x 2 bricks; the box holds only the interior point (1, 1, 1).
  const std::vector<Rational> l{Rational(0), Rational(1), Rational(2)};
  const Mesh mesh = brick_mesh({l, l, l});
  const Rational half = make_rational(1, 2), three_halves = make_rational(3, 2);
  const std::string what = error_of(mesh, {face_contact("source", {l, l, l}, Rational(0), 0),
                                           {"inside", {half, half, half}, {three_halves, three_halves, three_halves}, "d.toml:12", 1}});
  EXPECT_NE(what.find("d.toml:12: error[E1201]: contact 'inside' selects no boundary point"), std::string::npos) << what;
}

TEST(SolveErrors, TwoContactsSharingAPointAreNamed) {
  const Two_bricks b;
  const std::string what = error_of(b.mesh, {face_contact("a", b.lines, Rational(0), 0),
                                             {"b", {Rational(0), Rational(0), Rational(0)}, {Rational(2), Rational(0), Rational(0)}, "d.toml:15", 1}});
  EXPECT_NE(what.find("error[E1202]: contacts 'a' and 'b' share the boundary point"), std::string::npos) << what;
}

TEST(SolveErrors, AFloatingRegionIsNamedWithAPoint) {
  // Two bricks apart: the right one has no contact.
  Mesh mesh = brick_mesh({{{Rational(0), Rational(1)}, {Rational(0), Rational(1)}, {Rational(0), Rational(1)}}});
  add_box(mesh, point(2, 0, 0), point(3, 1, 1), 1);
  mesh.region_names = {"left", "island"};
  const std::array<std::vector<Rational>, 3> lines{{{Rational(0), Rational(1)}, {Rational(0), Rational(1)}, {Rational(0), Rational(1)}}};
  const std::string what = error_of(mesh, {face_contact("a", lines, Rational(0), 0)});
  EXPECT_NE(what.find("d.toml: error[E1203]: no contact reaches the part of the device in region(s) 'island' (8 points"),
            std::string::npos)
      << what;
}

TEST(SolveErrors, NoContactAndTheUnknownLimit) {
  const Two_bricks b;
  EXPECT_NE(error_of(b.mesh, {}).find("error[E1204]"), std::string::npos);
  EXPECT_THROW(solve::solve_contacts(b.mesh, brick_box_data(b.mesh), {face_contact("a", b.lines, Rational(0), 1)}, {3, "d.toml"}),
               Limit_error);
}

}  // namespace
}  // namespace metree
