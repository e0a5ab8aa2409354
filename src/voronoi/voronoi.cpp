// Assemble_Voronoi_Surfaces, fast and exact (docs/voronoi.md, "The fast path"): the reference's
// formulas on the points' integer lattice, each piece a fraction of fixed-width integers
// (cell_lattice.hpp), summed per edge in flat vectors. Every mesh it cannot take - points off a small
// lattice, a malformed cell, a cell without a circumcentre, a face without one - goes to the reference,
// which then computes or throws what it always did.
#include "metree/voronoi.hpp"

#include <boost/multiprecision/cpp_int.hpp>

#include <algorithm>
#include <bit>
#include <numeric>
#include <utility>
#include <array>
#include <cstdint>
#include <optional>
#include <type_traits>
#include <vector>

#include "cell_lattice.hpp"
#include "key_index.hpp"
#include "lattice_points.hpp"
#include "metree/kernel/parallel.hpp"
#include "metree/voronoi/fraction_sum.hpp"
#include "metree/voronoi/reference.hpp"

namespace metree::voronoi {
namespace {

using detail::Cell_lattice;
using detail::Lattice_points;
using Edge_index = detail::Key_index<3>;    // (i < j, region)
using Volume_index = detail::Key_index<2>;  // (point, region)
__extension__ using Int128 = __int128;
__extension__ using Unsigned128 = unsigned __int128;
using Int256 = boost::multiprecision::int256_t;
using Int512 = boost::multiprecision::int512_t;

/// The largest bits b (every coordinate difference within a cell below 2^b) for which each pair of
/// integer types is safe, and the most bits of a lattice coordinate (docs/voronoi.md, "Integers on the
/// lattice").
constexpr int max_bits_int128 = 14;
constexpr int max_bits_int128_int256 = 30;
constexpr int max_lattice_bits = 62;

/// Whether every cell has its type's vertex count and indices in range (else the reference throws).
bool is_well_formed(const Mesh& mesh) {
  for (const Cell& cell : mesh.cells) {
    if (cell.vertices.size() != vertex_count(cell.type)) return false;
    for (const std::uint32_t v : cell.vertices)
      if (v >= mesh.points.size()) return false;
  }
  return true;
}

/// The local vertex of a cell that is not on `face` (the first; convex cells: not on its plane).
std::size_t off_face_vertex(const Local_face& face) {
  std::uint8_t off = 0;
  while (std::find(face.vertices.begin(), face.vertices.begin() + face.size, off) != face.vertices.begin() + face.size) ++off;
  return off;
}

Edge_index::Key edge_key(const Cell& cell, std::uint8_t a, std::uint8_t b) {
  const auto [i, j] = std::minmax(cell.vertices[a], cell.vertices[b]);
  return {i, j, cell.region};
}

Edge_index edge_index(const Mesh& mesh) {
  std::vector<Edge_index::Key> keys;
  keys.reserve(mesh.cells.size() * 12);
  for (const Cell& cell : mesh.cells)
    for (const Local_face& face : cell_faces(cell.type))
      for (std::size_t s = 0; s < face.size; ++s) {
        // Each edge is a side of two faces: the one that runs from the smaller local vertex keeps it.
        const std::uint8_t a = face.vertices[s], b = face.vertices[(s + 1) % face.size];
        if (a < b) keys.push_back(edge_key(cell, a, b));
      }
  return Edge_index(keys, mesh.points.size());
}

Volume_index volume_index(const Mesh& mesh) {
  std::vector<Volume_index::Key> keys;
  keys.reserve(mesh.cells.size() * 8);
  for (const Cell& cell : mesh.cells)
    for (const std::uint32_t v : cell.vertices) keys.push_back({v, cell.region});
  return Volume_index(keys, mesh.points.size());
}

template <class Int>
void assign(mpz_t out, const Int& x) {
  const auto& backend = x.backend();
  mpz_import(out, backend.size(), -1, sizeof(boost::multiprecision::limb_type), 0, 0, backend.limbs());
  if (x < 0) mpz_neg(out, out);
}

/// A cell's vertices relative to its first, divided by the greatest common divisor of all their
/// coordinates (`scale`): the pieces scale with the cell (a piece is a length), and on these small
/// integers most cells fit the narrowest integer types.
struct Scaled_cell {
  std::array<detail::Lattice_vector, detail::max_cell_vertices> vertices;
  detail::Coordinate scale = 0;  ///< 0 when all the vertices coincide
  int bits = 0;                  ///< every coordinate difference of two vertices is below 2^bits in magnitude
};

Scaled_cell scaled_cell(const Cell& cell, const Lattice_points& points) {
  Scaled_cell result;
  const detail::Lattice_vector& origin = points.coordinates[cell.vertices[0]];
  for (std::size_t k = 0; k < cell.vertices.size(); ++k) {
    result.vertices[k] = detail::difference(points.coordinates[cell.vertices[k]], origin);
    for (const detail::Coordinate x : result.vertices[k]) result.scale = std::gcd(result.scale, x);
  }
  if (result.scale == 0) return result;
  std::array<detail::Coordinate, 3> low{}, high{};
  for (std::size_t k = 0; k < cell.vertices.size(); ++k)
    for (std::size_t i = 0; i < 3; ++i) {
      detail::Coordinate& x = result.vertices[k][i];
      x /= result.scale;
      low[i] = std::min(low[i], x), high[i] = std::max(high[i], x);
    }
  for (std::size_t i = 0; i < 3; ++i) result.bits = std::max(result.bits, static_cast<int>(std::bit_width(static_cast<std::uint64_t>(high[i] - low[i]))));
  return result;
}

/// Adds the cell's pieces to `sums` (lattice units); false when the cell or a face has no circumcentre.
template <class Narrow, class Wide>
bool add_cell_pieces(const Cell& cell, const Scaled_cell& scaled, const Edge_index& edges, std::vector<Fraction_sum>& sums) {
  const auto lattice = Cell_lattice<Narrow, Wide>::make(std::span(scaled.vertices.data(), cell.vertices.size()));
  if (!lattice) return false;
  mpz_class numerator, denominator;
  // Each edge of the cell is a side of exactly two of its faces: one piece per (face, side).
  for (const Local_face& face : cell_faces(cell.type)) {
    const std::size_t off_face = off_face_vertex(face);
    for (std::size_t s = 0; s < face.size; ++s) {
      const std::uint8_t a = face.vertices[s], b = face.vertices[(s + 1) % face.size], q = face.vertices[(s + 2) % face.size];
      const auto fraction = lattice->face_piece(a, b, q, off_face);
      if (!fraction) return false;
      if (fraction->numerator == 0) continue;
      Fraction_sum& sum = sums[edges.position(edge_key(cell, a, b))];
      if constexpr (std::is_same_v<Wide, Int128>) {
        Fraction_sum piece;
        piece.add(fraction->numerator, fraction->denominator);
        sum.add_multiple(piece, static_cast<Unsigned128>(scaled.scale));  // scale > 0
      } else {
        assign(numerator.get_mpz_t(), fraction->numerator);
        mpz_mul_si(numerator.get_mpz_t(), numerator.get_mpz_t(), scaled.scale);
        assign(denominator.get_mpz_t(), fraction->denominator);
        sum.add(numerator, denominator);
      }
    }
  }
  return true;
}

/// The couplings of every edge of `edges` times the lattice denominator (lattice units), or nothing
/// when some cell or face has no circumcentre. Each cell takes the narrowest integers its bits allow.
std::optional<std::vector<Fraction_sum>> lattice_couplings(const Mesh& mesh, std::size_t begin, std::size_t end,
                                                           const Lattice_points& points, const Edge_index& edges) {
  std::vector<Fraction_sum> sums(edges.keys().size());
  for (std::size_t c = begin; c < end; ++c) {
    const Cell& cell = mesh.cells[c];
    const Scaled_cell scaled = scaled_cell(cell, points);
    if (scaled.scale == 0) return std::nullopt;
    const bool added = scaled.bits <= max_bits_int128      ? add_cell_pieces<Int128, Int128>(cell, scaled, edges, sums)
                       : scaled.bits <= max_bits_int128_int256 ? add_cell_pieces<Int128, Int256>(cell, scaled, edges, sums)
                                                           : add_cell_pieces<Int512, Int512>(cell, scaled, edges, sums);
    if (!added) return std::nullopt;
  }
  return sums;
}

/// lattice_couplings of all cells on `threads` threads: each sums a contiguous range of cells into its
/// own vector, and the vectors are added. The sums are exact, so they do not depend on the split.
std::optional<std::vector<Fraction_sum>> lattice_couplings(const Mesh& mesh, const Lattice_points& points, const Edge_index& edges,
                                                           unsigned threads) {
  const std::size_t parts = parallel::thread_count(threads), n = mesh.cells.size();
  auto partial = parallel::parallel_chunks<std::optional<std::vector<Fraction_sum>>>(parts, threads, [&](std::size_t begin, std::size_t end) {
    return lattice_couplings(mesh, n * begin / parts, n * end / parts, points, edges);
  });
  for (const auto& part : partial)
    if (!part) return std::nullopt;
  std::vector<Fraction_sum>& first = *partial.front();
  for (std::size_t k = 1; k < partial.size(); ++k)
    for (std::size_t e = 0; e < first.size(); ++e) first[e].add((*partial[k])[e]);
  return std::move(first);
}

/// |p_j - p_i|^2 in lattice units. \pre |coordinates| < 2^62
Unsigned128 squared_length(const Lattice_points& points, std::uint32_t i, std::uint32_t j) {
  Unsigned128 sum = 0;
  for (std::size_t c = 0; c < 3; ++c) {
    const Int128 d = Int128(points.coordinates[j][c]) - points.coordinates[i][c];
    sum += static_cast<Unsigned128>(d * d);
  }
  return sum;
}

/// The Box_data of couplings given in lattice units: each divided by the denominator once.
Box_data box_data(const Mesh& mesh, const Lattice_points& points, const Edge_index& edges, std::vector<Fraction_sum>& sums) {
  Box_data data;
  data.couplings.reserve(sums.size());
  const Volume_index boxes = volume_index(mesh);
  std::vector<Fraction_sum> volumes(boxes.keys().size());  // times 6 denominator^3
  for (std::size_t k = 0; k < sums.size(); ++k) {
    const auto& [i, j, region] = edges.keys()[k];
    if (sums[k].is_zero()) {
      data.degenerate_edges.push_back({i, j, region});
      continue;
    }
    sums[k].reduce();
    data.couplings.push_back({i, j, region, sums[k].quotient(points.denominator)});
    // The pyramids over the face with apexes p_i and p_j, each of height |e| / 2 (lambda |e|^2 / 6).
    const Unsigned128 length2 = squared_length(points, i, j);
    volumes[boxes.position({i, region})].add_multiple(sums[k], length2);
    volumes[boxes.position({j, region})].add_multiple(sums[k], length2);
  }
  const mpz_class scale = 6 * points.denominator * points.denominator * points.denominator;
  data.volumes.reserve(volumes.size());
  for (std::size_t k = 0; k < volumes.size(); ++k)
    data.volumes.push_back({boxes.keys()[k][0], boxes.keys()[k][1], volumes[k].quotient(scale)});
  return data;
}

std::optional<Box_data> lattice_box_data(const Mesh& mesh, const Lattice_points& points, unsigned threads) {
  const Edge_index edges = edge_index(mesh);
  auto sums = lattice_couplings(mesh, points, edges, threads);
  if (!sums) return std::nullopt;
  return box_data(mesh, points, edges, *sums);
}

}  // namespace

Box_data assemble_voronoi_surfaces(const Mesh& mesh, unsigned threads) {
  if (!is_well_formed(mesh)) return reference::assemble_voronoi_surfaces(mesh);
  const auto points = detail::lattice_points(mesh.points, max_lattice_bits);
  if (!points) return reference::assemble_voronoi_surfaces(mesh);
  auto data = lattice_box_data(mesh, *points, threads);
  if (!data) return reference::assemble_voronoi_surfaces(mesh);
  return std::move(*data);
}

}  // namespace metree::voronoi
