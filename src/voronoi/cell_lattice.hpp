#pragma once
// One cell's pieces of the couplings in integers (docs/voronoi.md, "Integers on the lattice").
//
// With the cell's vertices relative to its first, y_k = X_k - X_0 (lattice integers), its circumcentre is
// c - p_0 = N / Q with Q = 2 det(y_b, y_c, y_d) and N = |y_b|^2 (y_c x y_d) + |y_c|^2 (y_d x y_b) +
// |y_d|^2 (y_b x y_c) for the first vertices b, c, d that span a tetrahedron with p_0. For a face side
// (a, b), q the vertex after b and r a vertex off the face, with n = (b - a) x (q - a), the reference's
// piece s ((c_F - m) x (c_K - c_F)) . e / (2 |e|^2) is exactly
//
//     sign(n . (r - a)) ((q - a) . (q - b)) (n . M_a) / (4 |n|^2 Q),   M_a = Q (c - p_a) = N - Q y_a.
//
// `Narrow` holds the products of two or three coordinate differences, `Wide` everything else; the bit
// bounds that decide which pair a lattice may use are derived in docs/voronoi.md.
#include <array>
#include <cstddef>
#include <optional>
#include <span>

#include "lattice_points.hpp"
#include "metree/kernel/integer_vectors.hpp"

namespace metree::voronoi::detail {

/// numerator / denominator, denominator > 0, not reduced.
template <class Wide>
struct Fraction {
  Wide numerator;
  Wide denominator;
};

inline constexpr std::size_t max_cell_vertices = 8;

template <class Narrow, class Wide>
class Cell_lattice {
 public:
  static constexpr std::size_t max_vertices = max_cell_vertices;

  /// The cell with vertices `vertices` (lattice coordinates), or nothing when they span no tetrahedron or
  /// do not lie on one sphere. \pre 4 <= vertices.size() <= max_vertices
  static std::optional<Cell_lattice> make(std::span<const Lattice_vector> vertices);

  /// The piece of face side (a, b) (local vertex numbers), q the face's vertex after b, r a vertex off the
  /// face; nothing when a, b, q are collinear (the reference's face circumcentre does not exist).
  std::optional<Fraction<Wide>> face_piece(std::size_t a, std::size_t b, std::size_t q, std::size_t r) const;

 private:
  std::array<Lattice_vector, max_vertices> y_{};
  std::array<std::array<Wide, 3>, max_vertices> centre_from_{};  ///< M_k = Q (c - p_k)
  Wide twice_determinant_{};                                     ///< Q
};

using integer_vectors::cross;
using integer_vectors::dot;
using integer_vectors::Vec;

template <class T>
Vec<T> widened(const Lattice_vector& v) {
  return {T(v[0]), T(v[1]), T(v[2])};
}

inline Lattice_vector difference(const Lattice_vector& a, const Lattice_vector& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

template <class T>
int sign(const T& x) {
  return x > 0 ? 1 : (x < 0 ? -1 : 0);
}

template <class Narrow, class Wide>
std::optional<Cell_lattice<Narrow, Wide>> Cell_lattice<Narrow, Wide>::make(std::span<const Lattice_vector> vertices) {
  Cell_lattice cell;
  const std::size_t count = vertices.size();
  for (std::size_t k = 0; k < count; ++k) cell.y_[k] = difference(vertices[k], vertices[0]);
  // The first tetrahedron through vertex 0, in the reference's order: when any four vertices span one,
  // so do vertex 0 and three others (their differences from p_0 span space).
  for (std::size_t b = 1; b < count; ++b)
    for (std::size_t c = b + 1; c < count; ++c)
      for (std::size_t d = c + 1; d < count; ++d) {
        const Vec<Wide> u = widened<Wide>(cell.y_[b]), v = widened<Wide>(cell.y_[c]), w = widened<Wide>(cell.y_[d]);
        const Wide determinant = dot(u, cross(v, w));
        if (determinant == 0) continue;
        Vec<Wide> n{};
        const Vec<Wide> terms[3] = {cross(v, w), cross(w, u), cross(u, v)};
        const Wide lengths[3] = {dot(u, u), dot(v, v), dot(w, w)};
        for (std::size_t t = 0; t < 3; ++t)
          for (std::size_t i = 0; i < 3; ++i) n[i] += lengths[t] * terms[t][i];
        // |c - y_k|^2 = |c|^2 with c = N / (2 det): det |y_k|^2 = N . y_k for every vertex.
        for (std::size_t k = 1; k < count; ++k) {
          const Vec<Wide> y = widened<Wide>(cell.y_[k]);
          if (determinant * dot(y, y) != dot(n, y)) return std::nullopt;
        }
        cell.twice_determinant_ = 2 * determinant;
        for (std::size_t k = 0; k < count; ++k)
          for (std::size_t i = 0; i < 3; ++i) cell.centre_from_[k][i] = n[i] - cell.twice_determinant_ * cell.y_[k][i];
        return cell;
      }
  return std::nullopt;
}

template <class Narrow, class Wide>
std::optional<Fraction<Wide>> Cell_lattice<Narrow, Wide>::face_piece(std::size_t a, std::size_t b, std::size_t q,
                                                                     std::size_t r) const {
  const Vec<Narrow> e = widened<Narrow>(difference(y_[b], y_[a])), to_q = widened<Narrow>(difference(y_[q], y_[a]));
  const Vec<Narrow> n = cross(e, to_q);
  const Narrow n2 = dot(n, n);
  if (n2 == 0) return std::nullopt;
  const int side = sign(dot(n, widened<Narrow>(difference(y_[r], y_[a]))));
  if (side == 0) return Fraction<Wide>{Wide(0), Wide(1)};
  const Narrow cotangent = dot(to_q, widened<Narrow>(difference(y_[q], y_[b])));  // (q - a) . (q - b)
  const Vec<Wide> wide_n{Wide(n[0]), Wide(n[1]), Wide(n[2])};
  Wide numerator = Wide(cotangent) * dot(wide_n, centre_from_[a]);
  Wide denominator = 4 * Wide(n2) * twice_determinant_;
  if (side < 0) numerator = -numerator;
  if (denominator < 0) numerator = -numerator, denominator = -denominator;
  return Fraction<Wide>{numerator, denominator};
}

}  // namespace metree::voronoi::detail
