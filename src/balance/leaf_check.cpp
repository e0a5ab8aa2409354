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

// The quarter positions of one leaf's box: per axis the five coordinates and which of them are lattice
// points. Unsigned arithmetic: the extent of a box may exceed the signed range, its quarters do not.
class Quarter_grid {
 public:
  explicit Quarter_grid(const Lattice_box& box) {
    for (int axis = 0; axis < 3; ++axis) {
      const auto min = static_cast<std::uint64_t>(box.min[axis]);
      const std::uint64_t extent = static_cast<std::uint64_t>(box.max[axis]) - min;
      auto& c = coordinate_[static_cast<std::size_t>(axis)];
      c = {min, min + extent / 4, min + extent / 2, min + extent / 4 * 3, static_cast<std::uint64_t>(box.max[axis])};
      // Bit c: quarter c is a lattice coordinate. The ends always are, the middle when the extent is
      // even, the quarters when it is divisible by 4.
      lattice_[static_cast<std::size_t>(axis)] = static_cast<std::uint8_t>(
          0b10001u | ((extent % 2 == 0) ? 0b00100u : 0u) | ((extent % 4 == 0) ? 0b01010u : 0u));
    }
  }

  /// The lattice point at a position, if it is one.
  bool point(const Position& position, Lattice_point& p) const {
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const unsigned c = position[axis];
      if (((lattice_[axis] >> c) & 1u) == 0) return false;
      p[static_cast<int>(axis)] = static_cast<Lattice_coordinate>(coordinate_[axis][c]);
    }
    return true;
  }

 private:
  std::array<std::array<std::uint64_t, 5>, 3> coordinate_;
  std::array<std::uint8_t, 3> lattice_;
};

// A point the check asks about, its hash computed and its slot requested ahead of the look-up.
struct Probe {
  Lattice_point point;
  std::uint64_t hash;
  bool is_lattice;
};

class Probes {
 public:
  Probes(const forest::Point_table& table, const Lattice_box& box) : table_(table), grid_(box) {}

  Probe request(const Position& position) const {
    Probe probe;
    probe.hash = 0;
    probe.is_lattice = grid_.point(position, probe.point);
    if (probe.is_lattice) {
      probe.hash = forest::point_table_hash(probe.point);
      table_.prefetch(probe.hash);
    }
    return probe;
  }
  bool is_point(const Probe& probe) const { return probe.is_lattice && table_.contains(probe.point, probe.hash); }

 private:
  const forest::Point_table& table_;
  Quarter_grid grid_;
};

}  // namespace

// In three waves, each requested before it is looked up: the edge midpoints and face positions (all
// independent), then the quarter points of the edges whose midpoint exists. The verdict is a union of
// axis sets, so a probe whose axes are all in it already cannot change it and is skipped.
Axis_set overrefined_edge_axes(const Forest& forest, Node_index leaf) {
  static const Probe_tables tables;
  const Element& element = forest.node(leaf).element;
  const Probe_set& set = tables.sets[static_cast<std::size_t>(element.type)][element.orientation];
  const Probes probes(forest.point_table(), element.box);
  std::array<Probe, 12> midpoints;
  std::array<std::array<Probe, 8>, 6> face_points;
  for (int k = 0; k < set.edge_count; ++k)
    midpoints[static_cast<std::size_t>(k)] = probes.request(set.edges[static_cast<std::size_t>(k)].midpoint);
  for (int f = 0; f < set.face_count; ++f) {
    const Face_probe& face = set.faces[static_cast<std::size_t>(f)];
    for (int k = 0; k < face.count; ++k)
      face_points[static_cast<std::size_t>(f)][static_cast<std::size_t>(k)] =
          probes.request(face.positions[static_cast<std::size_t>(k)]);
  }
  std::array<std::array<Probe, 2>, 12> quarters;
  unsigned bisected = 0;  // the edges whose midpoint exists
  for (int k = 0; k < set.edge_count; ++k) {
    const Edge_probe& e = set.edges[static_cast<std::size_t>(k)];
    if (!probes.is_point(midpoints[static_cast<std::size_t>(k)])) continue;
    bisected |= 1u << k;
    quarters[static_cast<std::size_t>(k)] = {probes.request(e.first_quarter), probes.request(e.second_quarter)};
  }
  unsigned bits = 0;
  for (int k = 0; k < set.edge_count; ++k) {
    const auto axes = set.edges[static_cast<std::size_t>(k)].axes;
    const auto& q = quarters[static_cast<std::size_t>(k)];
    if (((bisected >> k) & 1u) != 0 && (bits & axes) != axes && (probes.is_point(q[0]) || probes.is_point(q[1])))
      bits |= axes;
  }
  for (int f = 0; f < set.face_count; ++f) {
    const Face_probe& face = set.faces[static_cast<std::size_t>(f)];
    if ((bits & face.axes) == face.axes) continue;
    for (int k = 0; k < face.count; ++k)
      if (probes.is_point(face_points[static_cast<std::size_t>(f)][static_cast<std::size_t>(k)])) {
        bits |= face.axes;
        break;
      }
  }
  return Axis_set(bits);
}

}  // namespace metree::balance
