#pragma once
// The circumcentre of points p_0..p_k *in their affine hull*, for any inner product: o = p0 + sum l_i e_i
// (e_i = p_i - p0) with (o - p0).e_j = |e_j|^2 / 2, i.e. G l = diag(G) / 2 for the Gram matrix G, solved by
// exact Gaussian elimination. Nothing when the points are affinely dependent (G singular). With k equal to
// the dimension this is the centre of the circumsphere; with fewer points (a facet's) the centre of their
// diametral sphere. Shared by proofs/theorem_4 (Euclidean, 2-D and 3-D) and proofs/eccentricity (lattice
// coordinates with the squared edge lengths as the metric).
#include <gmpxx.h>

#include <optional>
#include <vector>

namespace metree::proofs {

/// `Vec` is an array of mpq_class; `inner(u, w)` the inner product.
template <class Vec, class Inner>
std::optional<Vec> gram_centre(const std::vector<Vec>& p, Inner&& inner) {
  const std::size_t k = p.size() - 1;
  std::vector<Vec> e;
  for (std::size_t i = 1; i <= k; ++i) {
    Vec d = p[i];
    for (std::size_t c = 0; c < d.size(); ++c) d[c] -= p[0][c];
    e.push_back(d);
  }
  std::vector<std::vector<mpq_class>> m(k, std::vector<mpq_class>(k + 1));
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = 0; j < k; ++j) m[i][j] = inner(e[i], e[j]);
    m[i][k] = inner(e[i], e[i]) / 2;
  }
  for (std::size_t c = 0; c < k; ++c) {
    std::size_t pivot = c;
    while (pivot < k && m[pivot][c] == 0) ++pivot;
    if (pivot == k) return std::nullopt;
    std::swap(m[c], m[pivot]);
    for (std::size_t r = 0; r < k; ++r) {
      if (r == c || m[r][c] == 0) continue;
      mpq_class f = m[r][c] / m[c][c];
      for (std::size_t j = c; j <= k; ++j) m[r][j] -= f * m[c][j];
    }
  }
  Vec o = p[0];
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t d = 0; d < o.size(); ++d) o[d] += m[i][k] / m[i][i] * e[i][d];
  return o;
}

}  // namespace metree::proofs
