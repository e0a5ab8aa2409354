#pragma once
// A small box-method solver, the first client of the box data (Section 4.5, issue 6; docs/solve.md): the
// Laplace equation div(grad u) = 0 with Dirichlet contacts and zero flux elsewhere, on the matrix that
// the exact couplings lambda_ij^R define. Uses only plain data (Mesh, Box_data); the matrix is exact, the
// linear solve and the reports are in doubles.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "metree/kernel/box_data.hpp"
#include "metree/kernel/mesh.hpp"

namespace metree::solve {

struct Matrix_entry {
  std::uint32_t column = 0;
  Rational value;
};

/// The box-method matrix, exact: A_ij = -sum_R lambda_ij^R for i != j, A_ii = -sum_{j != i} A_ij (the
/// net flux out of box i is (A u)_i). Each row is sorted by column and holds its diagonal; zero
/// off-diagonal entries (degenerate Voronoi faces) are left out.
struct Box_matrix {
  std::vector<std::vector<Matrix_entry>> rows;

  std::size_t size() const { return rows.size(); }
  /// A_ij (zero when not stored).
  Rational at(std::uint32_t i, std::uint32_t j) const;
};

/// \throws Input_error when a coupling row has i >= j or names a point beyond `point_count`.
Box_matrix assemble_box_matrix(std::size_t point_count, const Box_data& data);

/// Whether the matrix with the fixed (Dirichlet) rows and columns removed is a nonsingular M-matrix,
/// decided exactly: every off-diagonal entry <= 0, every free row weakly diagonally dominant, and every
/// connected part of the free rows' graph holding a strictly dominant row (each diagonal block is then
/// irreducibly diagonally dominant, hence nonsingular; Varga, Matrix Iterative Analysis, Thm. 1.21).
struct M_matrix_verdict {
  bool is_m_matrix = false;
  std::string reason;                    ///< the first failing entry, row or part; empty when it holds
  std::size_t free_rows = 0;
  std::size_t strictly_dominant_rows = 0;  ///< free rows with A_ii > sum_{j free, j != i} |A_ij|
  std::size_t parts = 0;                 ///< connected parts of the free rows' graph
};
M_matrix_verdict decide_m_matrix(const Box_matrix& matrix, const std::vector<bool>& is_fixed);

/// The connected parts of the graph of non-zero off-diagonal entries that hold no fixed point: each
/// makes the reduced system singular (a floating part). Each part is sorted.
std::vector<std::vector<std::uint32_t>> floating_parts(const Box_matrix& matrix, const std::vector<bool>& is_fixed);

/// The points on faces that belong to exactly one cell (faces compared as vertex sets, as the checkers
/// do: the mesh must be conforming), sorted.
std::vector<std::uint32_t> boundary_points(const Mesh& mesh);

struct Solve_options {
  /// The most unknowns (free points) the direct solver takes; above it Limit_error (--max-unknowns).
  std::size_t max_unknowns = 1'000'000;
  /// What names the input in messages that have no line (a floating part): the device file.
  std::string source = "mesh";
};

/// A potential per point, fixed (Dirichlet) or free (nullopt: zero flux, the box method's natural
/// boundary condition).
using Dirichlet_values = std::vector<std::optional<double>>;

struct Dirichlet_solution {
  std::vector<double> potentials;  ///< per point
  std::vector<double> flux;        ///< (A u)_i per point: the net flux out of box i (zero at free points up to round-off)
  double residual = 0;             ///< max_free |(A u)_i| / max_free sum_j lambda_ij (|u_i| + |u_j|) (0 when u = 0)
  std::size_t unknowns = 0;
};

/// Solves A u = 0 on the free points with u fixed where given (SimplicialLDLT on the reduced system).
/// \throws Input_error (E1203) when a floating part exists; Limit_error beyond options.max_unknowns.
Dirichlet_solution solve_dirichlet(const Box_matrix& matrix, const Dirichlet_values& fixed, const Solve_options& options = {});

/// A contact with its voltage: the boundary points in the closed box [min, max] are fixed at `voltage`.
struct Biased_contact {
  std::string name;
  Rational_point min, max;
  std::string where;  ///< "file:line" of its [[contact]] table, for messages
  double voltage = 0;
};

struct Contact_result {
  std::string name;
  std::vector<std::uint32_t> points;  ///< its boundary points, sorted
  double voltage = 0;
  double current = 0;  ///< sum of the fluxes out of its boxes into the device (conductivity 1)
};

struct Solution {
  Dirichlet_solution field;
  std::vector<Contact_result> contacts;  ///< in the order given
  M_matrix_verdict m_matrix;
};

/// Assembles, checks and solves. \throws Input_error: no contact (E1204), a contact that selects no
/// boundary point (E1201), two contacts sharing a point (E1202), a part of the device that no contact
/// reaches (E1203, naming its regions and a point); Limit_error beyond options.max_unknowns.
Solution solve_contacts(const Mesh& mesh, const Box_data& data, const std::vector<Biased_contact>& contacts,
                        const Solve_options& options = {});

}  // namespace metree::solve
