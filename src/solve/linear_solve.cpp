// The reduced Dirichlet system in doubles, solved with Eigen's SimplicialLDLT (docs/solve.md says why a
// direct solver). The only file that sees Eigen: the public header stays free of it.
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>

#include "metree/kernel/errors.hpp"
#include "metree/solve.hpp"

namespace metree::solve {

Dirichlet_solution solve_dirichlet(const Box_matrix& matrix, const Dirichlet_values& fixed, const Solve_options& options) {
  const std::size_t n = matrix.size();
  if (fixed.size() != n) throw Internal_error("solve_dirichlet: one Dirichlet value per point expected");
  std::vector<bool> is_fixed(n);
  for (std::size_t i = 0; i < n; ++i) is_fixed[i] = fixed[i].has_value();
  if (const auto floating = floating_parts(matrix, is_fixed); !floating.empty())
    throw Input_error(options.source + ": error[E1203]: " + std::to_string(floating.size()) +
                      " part(s) of the mesh reach no fixed point, e.g. the " + std::to_string(floating.front().size()) +
                      " points around point " + std::to_string(floating.front().front()) +
                      ": their potential is undetermined");

  // Free points get consecutive unknowns in point order.
  std::vector<long> unknown(n, -1);
  std::size_t unknowns = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!is_fixed[i]) unknown[i] = static_cast<long>(unknowns++);
  if (unknowns > options.max_unknowns)
    throw Limit_error("the system has " + std::to_string(unknowns) + " unknowns, more than max_unknowns = " +
                      std::to_string(options.max_unknowns) + " (raise it with --max-unknowns)");

  Dirichlet_solution s;
  s.unknowns = unknowns;
  s.potentials.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    if (is_fixed[i]) s.potentials[i] = *fixed[i];

  if (unknowns > 0) {
    // Row i of A u = 0 for a free i: sum_{j free} A_ij u_j = -sum_{j fixed} A_ij u_j.
    std::vector<Eigen::Triplet<double>> triplets;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(unknowns));
    for (std::size_t i = 0; i < n; ++i) {
      if (is_fixed[i]) continue;
      const auto r = static_cast<Eigen::Index>(unknown[i]);
      for (const auto& e : matrix.rows[i]) {
        const double a = e.value.get_d();
        if (is_fixed[e.column]) rhs[r] -= a * s.potentials[e.column];
        else triplets.emplace_back(r, static_cast<Eigen::Index>(unknown[e.column]), a);
      }
    }
    Eigen::SparseMatrix<double> k(static_cast<Eigen::Index>(unknowns), static_cast<Eigen::Index>(unknowns));
    k.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(k);
    if (ldlt.info() != Eigen::Success)
      throw Input_error(options.source + ": error[E1207]: the reduced box-method matrix could not be factorised "
                                         "(not symmetric positive definite: is the mesh admissible?)");
    const Eigen::VectorXd u = ldlt.solve(rhs);
    for (std::size_t i = 0; i < n; ++i)
      if (!is_fixed[i]) s.potentials[i] = u[static_cast<Eigen::Index>(unknown[i])];
  }

  // Fluxes as sum_j lambda_ij (u_i - u_j): differences first, so a constant offset does not cancel away
  // the digits of the current.
  s.flux.assign(n, 0.0);
  double largest_residual = 0, largest_term = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double flux = 0, term = 0;
    for (const auto& e : matrix.rows[i]) {
      if (e.column == i) continue;
      const double lambda = -e.value.get_d();
      flux += lambda * (s.potentials[i] - s.potentials[e.column]);
      term += std::abs(lambda) * (std::abs(s.potentials[i]) + std::abs(s.potentials[e.column]));
    }
    s.flux[i] = flux;
    if (!is_fixed[i]) {
      largest_residual = std::max(largest_residual, std::abs(flux));
      largest_term = std::max(largest_term, term);
    }
  }
  s.residual = largest_term > 0 ? largest_residual / largest_term : 0.0;
  return s;
}

}  // namespace metree::solve
