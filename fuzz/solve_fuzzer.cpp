// Fuzz harness for the solve stage: the box-method matrix, its M-matrix verdict and the Dirichlet solve
// (docs/solve.md), on box data decoded directly (no mesh), so that every graph of couplings is reached.
//
// Oracles, each aborting with a message:
// - assemble_box_matrix throws Input_error (E1205) exactly when a coupling is not an edge i < j of the
//   points; otherwise the matrix is symmetric, each row sums to zero exactly, and A_ij = -(the sum of the
//   edge's couplings over its regions);
// - decide_m_matrix, against a verdict derived here from the couplings alone: where an edge's summed
//   coupling is negative (a positive off-diagonal entry) it is no M-matrix; else it is one exactly when
//   no free part floats (floating_parts: weak dominance holds by the zero row sums, and a part is strictly
//   dominant exactly where it touches a fixed point);
// - solve_dirichlet throws Input_error (E1203) when a part floats; otherwise (non-negative couplings) the
//   fixed potentials are kept, every free potential lies between the smallest and the largest fixed one
//   (the discrete maximum principle), the fluxes sum to zero and the residual is small (doubles: 1e-9).
//
// Input layout (fuzz/README.md):
//   byte 0   the number of points, 2 + (byte % 23)
//   byte 1   mode: bit 0 couplings may be negative, bit 1 edges are kept as decoded (i >= j allowed)
//   bytes 2-4  fixed points: bit k of these 24 bits fixes point k
//   then one byte per point: its potential, (byte % 17) - 8 (read for fixed points only)
//   then per coupling (at most 64): i, j (one byte each, modulo the number of points + 1, so one past
//            the last point is reachable), region (byte % 3), numerator (one signed byte), denominator
//            1 + (byte % 16)
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "decode.h"
#include "metree/kernel.hpp"
#include "metree/solve.hpp"

namespace {

using metree::Rational;
using metree::solve::Box_matrix;

constexpr std::size_t max_input_size = 512;
constexpr int max_couplings = 64;

void check_matrix(const Box_matrix& m, const std::map<std::pair<std::uint32_t, std::uint32_t>, Rational>& edges) {
  for (std::uint32_t i = 0; i < m.size(); ++i) {
    Rational sum = 0;
    for (const auto& e : m.rows[i]) {
      sum += e.value;
      METREE_FUZZ_CHECK(m.at(e.column, i) == e.value, "the box-method matrix is symmetric",
                        "A(" + std::to_string(i) + ", " + std::to_string(e.column) + ") = " + metree::to_exact_string(e.value) +
                            ", A(" + std::to_string(e.column) + ", " + std::to_string(i) + ") = " +
                            metree::to_exact_string(m.at(e.column, i)));
    }
    METREE_FUZZ_CHECK(sgn(sum) == 0, "each row of the box-method matrix sums to zero",
                      "row " + std::to_string(i) + " sums to " + metree::to_exact_string(sum));
  }
  for (const auto& [edge, lambda] : edges)
    METREE_FUZZ_CHECK(m.at(edge.first, edge.second) == -lambda, "A_ij is minus the edge's summed coupling",
                      "edge (" + std::to_string(edge.first) + ", " + std::to_string(edge.second) + "): A_ij = " +
                          metree::to_exact_string(m.at(edge.first, edge.second)) + ", couplings sum to " +
                          metree::to_exact_string(lambda));
}

int run(const std::uint8_t* data, std::size_t size) {
  if (size < 5 || size > max_input_size) return -1;
  metree::fuzz::Byte_decoder in(data, size);
  const std::uint32_t n = 2 + in.consume_byte() % 23;
  const std::uint8_t mode = in.consume_byte();
  const bool may_be_negative = (mode & 1u) != 0, raw_edges = (mode & 2u) != 0;
  std::uint32_t fixed_bits = 0;
  for (int b = 0; b < 3; ++b) fixed_bits = fixed_bits << 8 | in.consume_byte();
  metree::solve::Dirichlet_values fixed(n);
  std::vector<bool> is_fixed(n, false);
  for (std::uint32_t k = 0; k < n; ++k) {
    const double potential = static_cast<double>(in.consume_byte() % 17) - 8;
    if ((fixed_bits >> k & 1u) != 0) {
      fixed[k] = potential;
      is_fixed[k] = true;
    }
  }

  metree::Box_data box;
  bool malformed = false;
  for (int c = 0; c < max_couplings && !in.is_exhausted(); ++c) {
    std::uint32_t i = in.consume_byte() % (n + 1), j = in.consume_byte() % (n + 1);
    const std::uint32_t region = in.consume_byte() % 3;
    int numerator = static_cast<std::int8_t>(in.consume_byte());
    const int denominator = 1 + in.consume_byte() % 16;
    if (!may_be_negative) numerator = std::abs(numerator);
    if (!raw_edges) {
      if (i == j || i == n || j == n) continue;
      if (i > j) std::swap(i, j);
    }
    malformed = malformed || i >= j || j >= n;
    box.couplings.push_back({i, j, region, metree::make_rational(numerator, denominator)});
  }
  std::sort(box.couplings.begin(), box.couplings.end(), [](const auto& a, const auto& b) {
    return std::tie(a.i, a.j, a.region) < std::tie(b.i, b.j, b.region);
  });

  Box_matrix matrix;
  try {
    matrix = metree::solve::assemble_box_matrix(n, box);
  } catch (const metree::Input_error& error) {
    METREE_FUZZ_CHECK(malformed, "assemble_box_matrix refuses only couplings that are no edge i < j", error.what());
    return 0;
  }
  METREE_FUZZ_CHECK(!malformed, "assemble_box_matrix refuses couplings that are no edge i < j",
                    "a coupling with i >= j or j >= " + std::to_string(n) + " was accepted");
  std::map<std::pair<std::uint32_t, std::uint32_t>, Rational> edges;
  for (const auto& c : box.couplings) edges[{c.i, c.j}] += c.coupling;
  check_matrix(matrix, edges);

  const bool negative = std::any_of(edges.begin(), edges.end(), [](const auto& e) { return sgn(e.second) < 0; });
  const auto floating = metree::solve::floating_parts(matrix, is_fixed);
  const auto verdict = metree::solve::decide_m_matrix(matrix, is_fixed);
  const bool expected = !negative && floating.empty();
  METREE_FUZZ_CHECK(verdict.is_m_matrix == expected, "the M-matrix verdict follows from the couplings",
                    std::string("decided ") + (verdict.is_m_matrix ? "an" : "no") + " M-matrix (" + verdict.reason + "); " +
                        (negative ? "a negative coupling" : "no negative coupling") + ", " +
                        std::to_string(floating.size()) + " floating parts");
  if (negative) return 0;  // the solve assumes an admissible mesh's non-negative couplings

  metree::solve::Dirichlet_solution solution;
  try {
    solution = metree::solve::solve_dirichlet(matrix, fixed);
  } catch (const metree::Input_error& error) {
    METREE_FUZZ_CHECK(!floating.empty(), "solve_dirichlet refuses only floating parts", error.what());
    return 0;
  }
  METREE_FUZZ_CHECK(floating.empty(), "solve_dirichlet refuses floating parts",
                    std::to_string(floating.size()) + " floating parts were solved");
  double low = 0, high = 0;
  bool any_fixed = false;
  for (std::uint32_t k = 0; k < n; ++k)
    if (fixed[k]) {
      low = any_fixed ? std::min(low, *fixed[k]) : *fixed[k];
      high = any_fixed ? std::max(high, *fixed[k]) : *fixed[k];
      any_fixed = true;
    }
  constexpr double tolerance = 1e-9;
  double flux_sum = 0, flux_scale = 0;
  for (std::uint32_t k = 0; k < n; ++k) {
    const double u = solution.potentials[k];
    if (fixed[k])
      METREE_FUZZ_CHECK(u == *fixed[k], "fixed potentials are kept", "point " + std::to_string(k));
    else
      METREE_FUZZ_CHECK(u >= low - tolerance * 8 && u <= high + tolerance * 8, "the discrete maximum principle",
                        "point " + std::to_string(k) + ": " + std::to_string(u) + " outside [" + std::to_string(low) + ", " +
                            std::to_string(high) + "]");
    flux_sum += solution.flux[k];
    flux_scale += std::abs(solution.flux[k]);
  }
  METREE_FUZZ_CHECK(std::abs(flux_sum) <= tolerance * std::max(1.0, flux_scale), "the fluxes sum to zero",
                    "sum " + std::to_string(flux_sum) + " of total " + std::to_string(flux_scale));
  METREE_FUZZ_CHECK(solution.residual <= tolerance, "the solve's residual is small", std::to_string(solution.residual));
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return metree::fuzz::run_guarded(run, data, size);
}
