// The exact box-method matrix: symmetry, row sums, and the exact M-matrix decision (SOLVE-1, SOLVE-2).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "metree/kernel/errors.hpp"
#include "solve_support.hpp"

namespace metree {
namespace {

using namespace metree::testing;
using solve::Box_matrix;

std::vector<bool> fixed_on_plane_x(const Mesh& mesh, const Rational& x) {
  std::vector<bool> fixed(mesh.points.size());
  for (std::size_t i = 0; i < fixed.size(); ++i) fixed[i] = mesh.points[i][0] == x;
  return fixed;
}

// SOLVE-1: A is symmetric, each row sums to exactly zero (A_ii = -sum_j A_ij: a constant has no flux),
// and A_ij is minus the sum over regions of the couplings of edge ij.
RC_GTEST_PROP(Matrix, SymmetricWithExactZeroRowSumsAndSummedRegions, ()) {
  const Brick_case c = *brick_case(1, 3);
  const Box_matrix a = solve::assemble_box_matrix(c.mesh.points.size(), c.data);
  RC_ASSERT(a.size() == c.mesh.points.size());
  for (std::uint32_t i = 0; i < a.size(); ++i) {
    Rational sum = 0;
    for (const auto& e : a.rows[i]) {
      sum += e.value;
      RC_ASSERT(a.at(e.column, i) == e.value);
    }
    RC_ASSERT(sum == 0);
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, Rational> by_edge;
  for (const auto& row : c.data.couplings) by_edge[{row.i, row.j}] += row.coupling;
  for (const auto& [edge, lambda] : by_edge) RC_ASSERT(a.at(edge.first, edge.second) == -lambda);
  RC_CLASSIFY(c.data.couplings.size() > by_edge.size(), "edges shared by two regions");
}

// SOLVE-2: with one face of the brick fixed, the reduced matrix is a nonsingular M-matrix.
RC_GTEST_PROP(MMatrix, HoldsOnBrickMeshesWithOneFixedFace, ()) {
  const Brick_case c = *brick_case(1, 3);
  const Box_matrix a = solve::assemble_box_matrix(c.mesh.points.size(), c.data);
  const auto verdict = solve::decide_m_matrix(a, fixed_on_plane_x(c.mesh, c.lines[0].front()));
  RC_ASSERT(verdict.is_m_matrix);
  RC_ASSERT(verdict.reason.empty());
  RC_ASSERT(verdict.parts == 1u);
  RC_ASSERT(verdict.strictly_dominant_rows >= 1u);
}

// SOLVE-2, can fail: a planted positive off-diagonal entry (kept symmetric) is named.
RC_GTEST_PROP(MMatrix, FailsOnAPlantedPositiveOffDiagonal, ()) {
  const Brick_case c = *brick_case(1, 2);
  Box_matrix a = solve::assemble_box_matrix(c.mesh.points.size(), c.data);
  const auto& edge = *rc::gen::elementOf(c.data.couplings);
  for (auto [i, j] : {std::pair(edge.i, edge.j), std::pair(edge.j, edge.i)})
    for (auto& e : a.rows[i])
      if (e.column == j) e.value = make_rational(1, 7);
  const auto verdict = solve::decide_m_matrix(a, fixed_on_plane_x(c.mesh, c.lines[0].front()));
  RC_ASSERT(!verdict.is_m_matrix);
  const std::string expected = "A(" + std::to_string(edge.i) + ", " + std::to_string(edge.j) + ") = 1/7 > 0";
  RC_ASSERT(verdict.reason.find(expected) != std::string::npos);
}

// Without a fixed point the Laplacian is singular: no strictly dominant row, one floating part.
TEST(MMatrix, FailsWithoutAFixedPoint) {
  const Mesh mesh = brick_mesh({{{Rational(0), Rational(1)}, {Rational(0), Rational(1)}, {Rational(0), Rational(1)}}});
  const Box_matrix a = solve::assemble_box_matrix(mesh.points.size(), brick_box_data(mesh));
  const std::vector<bool> none(mesh.points.size(), false);
  const auto verdict = solve::decide_m_matrix(a, none);
  EXPECT_FALSE(verdict.is_m_matrix);
  EXPECT_NE(verdict.reason.find("no strictly diagonally dominant row"), std::string::npos) << verdict.reason;
  EXPECT_EQ(solve::floating_parts(a, none).size(), 1u);
}

// The unit cube as one brick: every edge couples 1/4, each corner's diagonal is 3/4.
TEST(Matrix, UnitCubeByHand) {
  const Mesh mesh = brick_mesh({{{Rational(0), Rational(1)}, {Rational(0), Rational(1)}, {Rational(0), Rational(1)}}});
  const Box_matrix a = solve::assemble_box_matrix(mesh.points.size(), brick_box_data(mesh));
  for (std::uint32_t i = 0; i < 8; ++i) {
    EXPECT_EQ(a.at(i, i), make_rational(3, 4));
    EXPECT_EQ(a.rows[i].size(), 4u);  // the diagonal and three edges; face and body diagonals are zero
  }
  EXPECT_EQ(a.at(0, 1), make_rational(-1, 4));
  EXPECT_EQ(a.at(0, 2), 0);
}

TEST(Matrix, RefusesCouplingsThatAreNoEdgeOfTheMesh) {
  Box_data data;
  data.couplings.push_back({2, 1, 0, Rational(1)});
  EXPECT_THROW(solve::assemble_box_matrix(3, data), Input_error);
  data.couplings = {{0, 3, 0, Rational(1)}};
  EXPECT_THROW(solve::assemble_box_matrix(3, data), Input_error);
}

}  // namespace
}  // namespace metree
