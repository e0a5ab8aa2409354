// overrefined_edge_axes: the leaf check of Algorithm 2 (Section 4.4.1) on tabulated probe positions.
//
// Every point the check asks about is a box position of the leaf in quarters: coordinate k is
// min_k + c_k * extent_k / 4 with c_k in 0..4 (an edge's midpoint and quarter points; a face's interior
// quarter points, 4 P = 4 A + s (B - A) + t (L - A) with A, B, L box corners). Which c the check asks
// about depends only on the type and the orientation, so the positions are tabulated once, by running
// the reference's own geometry (vertices, lattice_midpoint, face_quarter_points) on the box [0, 4]^3,
// where quarters are lattice units. A position is a lattice point of the real leaf exactly when
// c_k * extent_k is divisible by 4 on every axis, which is the reference's parity test.
#include <array>
#include <cstdint>

#include "metree/balance.hpp"
#include "metree/kernel/errors.hpp"

namespace metree::balance {
using element::Axis_set;
using element::Element;
using element::Lattice_box;
using forest::Forest;
using forest::Node_index;

namespace {

// A box position in quarters: c_0, c_1, c_2, each in 0..4.
using Position = std::array<std::uint8_t, 3>;

struct Edge_probe {
  Position midpoint, first_quarter, second_quarter;
  std::uint8_t axes;  // the axes along which the edge's ends differ
};

struct Face_probe {
  std::uint8_t axes = 0;  // the axes the face extends along
  std::uint8_t count = 0;
  std::array<Position, 8> positions{};  // its interior quarter positions
};

struct Probe_set {
  int edge_count = 0, face_count = 0;
  std::array<Edge_probe, 12> edges{};
  std::array<Face_probe, 6> faces{};
};

Position position_of(const Lattice_point& quarters) {
  return {static_cast<std::uint8_t>(quarters[0]), static_cast<std::uint8_t>(quarters[1]),
          static_cast<std::uint8_t>(quarters[2])};
}

Probe_set probe_set(element::Element_type type, int orientation) {
  const Element unit{type, static_cast<std::uint8_t>(orientation), Lattice_box{{{0, 0, 0}}, {{4, 4, 4}}}};
  const auto& t = element::topology(type);
  const auto v = element::vertices(unit);
  Probe_set set;
  set.edge_count = t.edge_count;
  for (int k = 0; k < t.edge_count; ++k) {
    const Lattice_point& p = v[t.edges[static_cast<std::size_t>(k)][0]];
    const Lattice_point& q = v[t.edges[static_cast<std::size_t>(k)][1]];
    const Lattice_point m = *forest::lattice_midpoint(p, q);
    set.edges[static_cast<std::size_t>(k)] = {position_of(m), position_of(*forest::lattice_midpoint(p, m)),
                                              position_of(*forest::lattice_midpoint(m, q)),
                                              static_cast<std::uint8_t>(forest::axes_of_edge(p, q).bits())};
  }
  const auto faces = face_quarter_points(unit);
  set.face_count = static_cast<int>(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    Face_probe& probe = set.faces[f];
    if (faces[f].points.size() > probe.positions.size())
      throw Internal_error("balance: a face with more than 8 interior quarter positions");
    probe.axes = static_cast<std::uint8_t>(faces[f].axes.bits());
    for (const auto& x : faces[f].points) probe.positions[probe.count++] = position_of(x);
  }
  return set;
}

struct Probe_tables {
  std::array<std::array<Probe_set, 24>, 3> sets;
  Probe_tables() {
    for (const auto type : element::all_element_types)
      for (int o = 0; o < element::orientation_count(type); ++o)
        sets[static_cast<std::size_t>(type)][static_cast<std::size_t>(o)] = probe_set(type, o);
  }
};

// The quarter positions of one leaf's box: per axis the five coordinates, which of them are lattice
// points, and their terms of point_table_hash, so that a probe's hash is two xors and the finaliser.
// Unsigned arithmetic: the extent of a box may exceed the signed range, its quarters do not.
class Quarter_grid {
 public:
  explicit Quarter_grid(const Lattice_box& box) {
    for (int axis = 0; axis < 3; ++axis) {
      const auto min = static_cast<std::uint64_t>(box.min[axis]);
      const std::uint64_t extent = static_cast<std::uint64_t>(box.max[axis]) - min;
      const std::array<std::uint64_t, 5> c = {min, min + extent / 4, min + extent / 2, min + extent / 4 * 3,
                                              static_cast<std::uint64_t>(box.max[axis])};
      for (std::size_t k = 0; k < 5; ++k) {
        coordinate_[static_cast<std::size_t>(axis)][k] = static_cast<Lattice_coordinate>(c[k]);
        term_[static_cast<std::size_t>(axis)][k] = forest::point_table_hash_term(axis, static_cast<Lattice_coordinate>(c[k]));
      }
      // Bit c: quarter c is a lattice coordinate. The ends always are, the middle when the extent is
      // even, the quarters when it is divisible by 4.
      lattice_[static_cast<std::size_t>(axis)] = static_cast<std::uint8_t>(
          0b10001u | ((extent % 2 == 0) ? 0b00100u : 0u) | ((extent % 4 == 0) ? 0b01010u : 0u));
    }
  }

  bool is_lattice(const Position& position) const {
    return ((lattice_[0] >> position[0]) & (lattice_[1] >> position[1]) & (lattice_[2] >> position[2]) & 1u) != 0;
  }
  Lattice_point point(const Position& position) const {
    return {{coordinate_[0][position[0]], coordinate_[1][position[1]], coordinate_[2][position[2]]}};
  }
  std::uint64_t hash(const Position& position) const {
    return forest::point_table_hash_finish(term_[0][position[0]] ^ term_[1][position[1]] ^ term_[2][position[2]]);
  }

 private:
  std::array<std::array<Lattice_coordinate, 5>, 3> coordinate_;
  std::array<std::array<std::uint64_t, 5>, 3> term_;
  std::array<std::uint8_t, 3> lattice_;
};

// Points the check asks about, each hashed and its slot requested ahead of the look-up. Kept in
// parallel arrays and written field by field: a probe assembled in a struct and copied as a whole was
// read back with wider loads than it was written with, which stalls on store forwarding.
template <std::size_t N>
class Probes {
 public:
  Probes(const forest::Point_table& table, const Quarter_grid& grid) : table_(table), grid_(grid) {}

  /// Requests position k; returns whether it is a lattice point (otherwise it is never in the table).
  bool request(std::size_t k, const Position& position) {
    if (!grid_.is_lattice(position)) return false;
    position_[k] = position;
    hash_[k] = grid_.hash(position);
    table_.prefetch(hash_[k]);
    return true;
  }
  /// Whether the point requested as k is in the table.
  bool is_point(std::size_t k) const { return table_.contains(grid_.point(position_[k]), hash_[k]); }
  /// False only when the point requested as k is not in the table (its hash's tags alone).
  bool may_be_point(std::size_t k) const { return table_.may_contain(hash_[k]); }

 private:
  const forest::Point_table& table_;
  const Quarter_grid& grid_;
  std::array<Position, N> position_;
  std::array<std::uint64_t, N> hash_;
};

}  // namespace

// In three waves, each requested before it is looked up: the edge midpoints and face positions (all
// independent), then the quarter points of the edges whose midpoint may exist. The verdict is a union of
// axis sets, so a probe whose axes are all in it already cannot change it and is skipped.
//
// A midpoint is asked about by its hash's tags only (may_be_point), and confirmed by its key only when a
// quarter point of its edge is there: most leaves have bisected edges and no quarter points, and the
// key comparison, two dependent cache misses, would be half of the check.
Axis_set overrefined_edge_axes(const Forest& forest, Node_index leaf) {
  static const Probe_tables tables;
  const Element& element = forest.node(leaf).element;
  const Probe_set& set = tables.sets[static_cast<std::size_t>(element.type)][element.orientation];
  const Quarter_grid grid(element.box);
  const auto& table = forest.point_table();
  // Probe k < 12 is edge k's midpoint, 12 + 8 f + j face f's position j, 60 + 2 k + i edge k's quarter i.
  constexpr std::size_t face_base = 12, quarter_base = 60;
  Probes<84> probes(table, grid);
  unsigned midpoints = 0;  // the edges whose midpoint is a lattice point
  for (int k = 0; k < set.edge_count; ++k)
    if (probes.request(static_cast<std::size_t>(k), set.edges[static_cast<std::size_t>(k)].midpoint)) midpoints |= 1u << k;
  std::array<std::uint8_t, 6> face_lattice{};  // per face, its positions that are lattice points
  for (int f = 0; f < set.face_count; ++f) {
    const Face_probe& face = set.faces[static_cast<std::size_t>(f)];
    for (int j = 0; j < face.count; ++j)
      if (probes.request(face_base + 8 * static_cast<std::size_t>(f) + static_cast<std::size_t>(j),
                         face.positions[static_cast<std::size_t>(j)]))
        face_lattice[static_cast<std::size_t>(f)] |= static_cast<std::uint8_t>(1u << j);
  }
  unsigned quarters = 0;  // bit 2 k + i: quarter i of edge k is a lattice point on a bisected edge
  for (int k = 0; k < set.edge_count; ++k) {
    if (((midpoints >> k) & 1u) == 0 || !probes.may_be_point(static_cast<std::size_t>(k))) continue;
    const Edge_probe& e = set.edges[static_cast<std::size_t>(k)];
    const auto q = quarter_base + 2 * static_cast<std::size_t>(k);
    if (probes.request(q, e.first_quarter)) quarters |= 1u << (2 * k);
    if (probes.request(q + 1, e.second_quarter)) quarters |= 2u << (2 * k);
  }
  unsigned bits = 0;
  for (int k = 0; k < set.edge_count; ++k) {
    const unsigned asked = (quarters >> (2 * k)) & 3u;
    if (asked == 0) continue;
    const auto axes = set.edges[static_cast<std::size_t>(k)].axes;
    if ((bits & axes) == axes) continue;
    const auto q = quarter_base + 2 * static_cast<std::size_t>(k);
    if (((asked & 1u) != 0 && probes.is_point(q)) || ((asked & 2u) != 0 && probes.is_point(q + 1)))
      if (probes.is_point(static_cast<std::size_t>(k))) bits |= axes;
  }
  for (int f = 0; f < set.face_count; ++f) {
    const Face_probe& face = set.faces[static_cast<std::size_t>(f)];
    if ((bits & face.axes) == face.axes) continue;
    for (unsigned asked = face_lattice[static_cast<std::size_t>(f)]; asked != 0; asked &= asked - 1)
      if (probes.is_point(face_base + 8 * static_cast<std::size_t>(f) + static_cast<std::size_t>(__builtin_ctz(asked)))) {
        bits |= face.axes;
        break;
      }
  }
  return Axis_set(bits);
}

}  // namespace metree::balance
