// The exact box-method matrix and the exact M-matrix decision (docs/solve.md, "The matrix").
#include <algorithm>
#include <numeric>

#include "metree/kernel/errors.hpp"
#include "metree/solve.hpp"

namespace metree::solve {
namespace {

std::string entry_name(std::uint32_t i, std::uint32_t j) {
  return "A(" + std::to_string(i) + ", " + std::to_string(j) + ")";
}

// Labels the connected parts of the free rows' graph (non-zero off-diagonals between free points);
// fixed points get no label. Returns the label per point (-1 when fixed) and the number of parts.
std::pair<std::vector<long>, std::size_t> free_parts(const Box_matrix& matrix, const std::vector<bool>& is_fixed) {
  std::vector<long> label(matrix.size(), -1);
  std::size_t parts = 0;
  std::vector<std::uint32_t> stack;
  for (std::uint32_t start = 0; start < matrix.size(); ++start) {
    if (is_fixed[start] || label[start] >= 0) continue;
    label[start] = static_cast<long>(parts);
    stack.push_back(start);
    while (!stack.empty()) {
      const std::uint32_t i = stack.back();
      stack.pop_back();
      for (const auto& e : matrix.rows[i])
        if (e.column != i && !is_fixed[e.column] && label[e.column] < 0) {
          label[e.column] = static_cast<long>(parts);
          stack.push_back(e.column);
        }
    }
    ++parts;
  }
  return {std::move(label), parts};
}

}  // namespace

Rational Box_matrix::at(std::uint32_t i, std::uint32_t j) const {
  const auto& row = rows.at(i);
  const auto it = std::lower_bound(row.begin(), row.end(), j, [](const Matrix_entry& e, std::uint32_t c) { return e.column < c; });
  return it != row.end() && it->column == j ? it->value : Rational(0);
}

Box_matrix assemble_box_matrix(std::size_t point_count, const Box_data& data) {
  Box_matrix m;
  m.rows.resize(point_count);
  std::vector<Rational> diagonal(point_count);
  // Sum the regions' parts of each edge first: the couplings are sorted by (i, j, region), but a merged
  // list need not be, so sort a copy of the keys.
  std::vector<std::size_t> order(data.couplings.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto& x = data.couplings[a];
    const auto& y = data.couplings[b];
    return std::pair(x.i, x.j) < std::pair(y.i, y.j);
  });
  for (std::size_t k = 0; k < order.size();) {
    const Edge_coupling& first = data.couplings[order[k]];
    if (first.i >= first.j || first.j >= point_count)
      throw Input_error("error[E1205]: coupling of edge (" + std::to_string(first.i) + ", " + std::to_string(first.j) +
                        ") is not an edge i < j of the " + std::to_string(point_count) + " mesh points");
    Rational lambda = 0;
    for (; k < order.size() && data.couplings[order[k]].i == first.i && data.couplings[order[k]].j == first.j; ++k)
      lambda += data.couplings[order[k]].coupling;
    if (sgn(lambda) == 0) continue;
    m.rows[first.i].push_back({first.j, -lambda});
    m.rows[first.j].push_back({first.i, -lambda});
    diagonal[first.i] += lambda;
    diagonal[first.j] += lambda;
  }
  for (std::uint32_t i = 0; i < point_count; ++i) {
    auto& row = m.rows[i];
    row.push_back({i, diagonal[i]});
    std::sort(row.begin(), row.end(), [](const Matrix_entry& a, const Matrix_entry& b) { return a.column < b.column; });
  }
  return m;
}

M_matrix_verdict decide_m_matrix(const Box_matrix& matrix, const std::vector<bool>& is_fixed) {
  M_matrix_verdict v;
  if (is_fixed.size() != matrix.size()) throw Internal_error("decide_m_matrix: is_fixed has the wrong size");
  const auto [label, parts] = free_parts(matrix, is_fixed);
  v.parts = parts;
  std::vector<bool> part_has_strict_row(parts, false);
  for (std::uint32_t i = 0; i < matrix.size(); ++i) {
    for (const auto& e : matrix.rows[i])
      if (e.column != i && sgn(e.value) > 0 && v.reason.empty())
        v.reason = entry_name(i, e.column) + " = " + to_exact_string(e.value) + " > 0: a positive off-diagonal entry";
    if (is_fixed[i]) continue;
    ++v.free_rows;
    Rational diagonal = 0, off = 0;
    for (const auto& e : matrix.rows[i]) {
      if (e.column == i) diagonal = e.value;
      else if (!is_fixed[e.column]) off += abs(e.value);
    }
    if (diagonal < off) {
      if (v.reason.empty())
        v.reason = "row " + std::to_string(i) + " is not diagonally dominant: " + entry_name(i, i) + " = " +
                   to_exact_string(diagonal) + " < " + to_exact_string(off) + " (the free off-diagonals' sum of |A_ij|)";
    } else if (diagonal > off) {
      ++v.strictly_dominant_rows;
      part_has_strict_row[static_cast<std::size_t>(label[i])] = true;
    }
  }
  for (std::uint32_t i = 0; i < matrix.size() && v.reason.empty(); ++i)
    if (!is_fixed[i] && !part_has_strict_row[static_cast<std::size_t>(label[i])])
      v.reason = "the free part around point " + std::to_string(i) +
                 " has no strictly diagonally dominant row: it is coupled to no fixed point (singular)";
  v.is_m_matrix = v.reason.empty();
  return v;
}

std::vector<std::vector<std::uint32_t>> floating_parts(const Box_matrix& matrix, const std::vector<bool>& is_fixed) {
  const auto [label, parts] = free_parts(matrix, is_fixed);
  std::vector<std::vector<std::uint32_t>> members(parts);
  std::vector<bool> touches_fixed(parts, false);
  for (std::uint32_t i = 0; i < matrix.size(); ++i) {
    if (is_fixed[i]) {
      for (const auto& e : matrix.rows[i])
        if (label[e.column] >= 0) touches_fixed[static_cast<std::size_t>(label[e.column])] = true;
    } else {
      members[static_cast<std::size_t>(label[i])].push_back(i);
    }
  }
  std::vector<std::vector<std::uint32_t>> result;
  for (std::size_t p = 0; p < parts; ++p)
    if (!touches_fixed[p]) result.push_back(std::move(members[p]));
  return result;
}

}  // namespace metree::solve
