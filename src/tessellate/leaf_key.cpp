// The leaf's view for tessellation: lattice positions, the point pattern and the exact extent ratios.
#include <algorithm>

#include "metree/element/element.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/tessellate.hpp"

namespace metree {
namespace {

// The element of this type and orientation in the box [0, 2]^3: its lattice positions are the
// integer points of that box.
Element unit_element(Element_type type, int orientation) {
  return Element{type, static_cast<std::uint8_t>(orientation), Lattice_box{{{0, 0, 0}}, {{2, 2, 2}}}};
}

Leaf_position position_of(const Lattice_point& p) {
  return static_cast<Leaf_position>(p[0] + 3 * p[1] + 9 * p[2]);
}

struct Position_tables {
  // [type][orientation]
  std::array<std::array<std::uint32_t, 24>, 3> closed{}, edge_midpoints{}, interior{}, face_centres{};
  // Candidate segments per face: {a, b, and the positions that must exist for the segment to be required}.
  struct Segment {
    Leaf_position a, b;
    std::uint32_t needs;
  };
  std::array<std::array<std::vector<Segment>, 24>, 3> segments;
};

Leaf_position middle(const Lattice_point& a, const Lattice_point& b) {
  Lattice_point m;
  for (int axis = 0; axis < 3; ++axis) m[axis] = (a[axis] + b[axis]) / 2;
  return position_of(m);
}

// Quadrilaterals: the two segments joining midpoints of opposite edges. Right triangles: the segments
// from the hypotenuse midpoint to the leg midpoints, needed when all three midpoints exist (a
// neighbour refined across the triangle cuts it along them).
void add_face_segments(const Element& e, std::vector<Position_tables::Segment>& out, std::uint32_t& centres) {
  const Element_topology& top = topology(e.type);
  for (int f = 0; f < top.face_count; ++f) {
    const auto v = face_vertices(e, f);
    if (v.size() == 4) {
      const Leaf_position m[4] = {middle(v[0], v[1]), middle(v[1], v[2]), middle(v[2], v[3]), middle(v[3], v[0])};
      centres |= 1u << middle(v[0], v[2]);
      for (int k = 0; k < 2; ++k)
        out.push_back({m[k], m[k + 2], (1u << m[k]) | (1u << m[k + 2])});
      continue;
    }
    for (int r = 0; r < 3; ++r) {  // the right angle at v[r]
      const auto& R = v[static_cast<std::size_t>(r)];
      const auto& A = v[static_cast<std::size_t>((r + 1) % 3)];
      const auto& B = v[static_cast<std::size_t>((r + 2) % 3)];
      Lattice_coordinate dot = 0;
      for (int axis = 0; axis < 3; ++axis) dot += (A[axis] - R[axis]) * (B[axis] - R[axis]);
      if (dot != 0) continue;
      const Leaf_position h = middle(A, B), ma = middle(R, A), mb = middle(R, B);
      const std::uint32_t all = (1u << h) | (1u << ma) | (1u << mb);
      out.push_back({h, ma, all});
      out.push_back({h, mb, all});
    }
  }
}

Position_tables make_tables() {
  Position_tables t;
  for (const Element_type type : all_element_types) {
    const auto ti = static_cast<std::size_t>(type);
    for (int o = 0; o < orientation_count(type); ++o) {
      const Element e = unit_element(type, o);
      const auto oi = static_cast<std::size_t>(o);
      for (Leaf_position p = 0; p < leaf_position_count; ++p) {
        const auto [i, j, k] = leaf_position_offsets(p);
        const int side = side_of(e, Rational_point{Rational(i), Rational(j), Rational(k)});
        if (side <= 0) t.closed[ti][oi] |= 1u << p;
        if (side < 0) t.interior[ti][oi] |= 1u << p;
      }
      const auto corners = vertices(e);
      const Element_topology& top = topology(type);
      for (int edge = 0; edge < top.edge_count; ++edge) {
        const auto& [a, b] = top.edges[static_cast<std::size_t>(edge)];
        Lattice_point m;
        for (int axis = 0; axis < 3; ++axis) m[axis] = (corners[a][axis] + corners[b][axis]) / 2;
        t.edge_midpoints[ti][oi] |= 1u << position_of(m);
      }
      add_face_segments(e, t.segments[ti][oi], t.face_centres[ti][oi]);
    }
  }
  return t;
}

const Position_tables& tables() {
  static const Position_tables t = make_tables();  // immutable once built; C++ guarantees one init
  return t;
}

}  // namespace

std::size_t Leaf_key_hash::operator()(const Leaf_key& key) const noexcept {
  std::uint64_t h = key.points * 0x9e3779b97f4a7c15ULL;
  for (const auto e : key.half_extents) {
    h ^= static_cast<std::uint64_t>(e) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  }
  return static_cast<std::size_t>(h);
}

std::uint32_t element_positions(Element_type type, int orientation) {
  return tables().closed[static_cast<std::size_t>(type)][static_cast<std::size_t>(orientation)];
}

std::uint32_t edge_midpoint_positions(Element_type type, int orientation) {
  return tables().edge_midpoints[static_cast<std::size_t>(type)][static_cast<std::size_t>(orientation)];
}

std::uint32_t face_centre_positions(Element_type type, int orientation) {
  return tables().face_centres[static_cast<std::size_t>(type)][static_cast<std::size_t>(orientation)];
}

std::vector<std::array<Leaf_position, 2>> face_segments(Element_type type, int orientation, std::uint32_t points) {
  std::vector<std::array<Leaf_position, 2>> result;
  for (const auto& s : tables().segments[static_cast<std::size_t>(type)][static_cast<std::size_t>(orientation)])
    if ((points & s.needs) == s.needs) result.push_back({std::min(s.a, s.b), std::max(s.a, s.b)});
  return result;
}

std::size_t Leaf_edge_table::Hash::operator()(const std::pair<Lattice_point, Lattice_point>& e) const noexcept {
  const Lattice_point_hash h;
  return h(e.first) * 31 + h(e.second);
}

Leaf_edge_table::Leaf_edge_table(const Forest& forest) {
  for (const auto leaf : forest.leaves()) {
    const Element& e = forest.node(leaf).element;
    const auto v = vertices(e);
    const Element_topology& top = topology(e.type);
    for (int k = 0; k < top.edge_count; ++k) {
      const auto& [a, b] = top.edges[static_cast<std::size_t>(k)];
      edges_.insert(std::minmax(v[a], v[b]));
    }
  }
}

bool Leaf_edge_table::contains(const Lattice_point& a, const Lattice_point& b) const {
  return edges_.count(std::minmax(a, b)) != 0;
}

std::vector<std::array<Leaf_position, 2>> Leaf_edge_table::missing_edges(const Forest_node& leaf, const Leaf_key& key,
                                                                         const Leaf_tessellation& t) const {
  std::vector<std::array<Leaf_position, 2>> missing;
  for (const auto& s : face_segments(leaf.element.type, leaf.element.orientation, key.points)) {
    const auto is_edge = [&](Leaf_position a, Leaf_position b) {
      return std::binary_search(t.hull_edges.begin(), t.hull_edges.end(), std::array{std::min(a, b), std::max(a, b)});
    };
    if (is_edge(s[0], s[1])) continue;
    // Or split at its midpoint (a face centre) into two edges.
    const auto m = midpoint_position(s[0], s[1]);
    if (m && (key.points >> *m & 1u) != 0 && is_edge(s[0], *m) && is_edge(*m, s[1])) continue;
    if (contains(*position_point(leaf.element.box, s[0]), *position_point(leaf.element.box, s[1]))) missing.push_back(s);
  }
  return missing;
}

std::optional<Lattice_point> position_point(const Lattice_box& box, Leaf_position p) {
  const auto offsets = leaf_position_offsets(p);
  Lattice_point q;
  for (int axis = 0; axis < 3; ++axis) {
    const int o = offsets[static_cast<std::size_t>(axis)];
    if (o == 1) {
      if ((box.extent(axis) & 1) != 0) return std::nullopt;
      q[axis] = box.min[axis] + box.extent(axis) / 2;
    } else {
      q[axis] = o == 0 ? box.min[axis] : box.max[axis];
    }
  }
  return q;
}

Leaf_key leaf_key(const Forest& forest, const Lattice_frame& frame, Node_index leaf) {
  const Element& e = forest.node(leaf).element;
  Leaf_key key;
  const auto ti = static_cast<std::size_t>(e.type);
  const auto oi = static_cast<std::size_t>(e.orientation);
  const std::uint32_t closed = tables().closed[ti][oi];
  const std::uint32_t interior = tables().interior[ti][oi];
  for (Leaf_position p = 0; p < leaf_position_count; ++p) {
    if ((closed >> p & 1u) == 0) continue;
    const auto q = position_point(e.box, p);
    if (!q || !forest.contains_point(*q)) continue;
    if ((interior >> p & 1u) != 0)
      throw Internal_error("tessellate: the point " + to_string(*q) + " lies inside the leaf " + to_string(e));
    key.points |= 1u << p;
  }
  // Physical half-extents, scaled to coprime integers: one common factor, so that the ratios stay exact.
  std::array<Rational, 3> half;
  for (int axis = 0; axis < 3; ++axis)
    half[static_cast<std::size_t>(axis)] =
        (frame.physical(axis, e.box.max[axis]) - frame.physical(axis, e.box.min[axis])) / 2;
  mpz_class common_denominator = 1;
  for (const auto& h : half) common_denominator = lcm(common_denominator, mpz_class(h.get_den()));
  std::array<mpz_class, 3> n;
  mpz_class g = 0;
  for (std::size_t a = 0; a < 3; ++a) {
    n[a] = half[a].get_num() * (common_denominator / half[a].get_den());
    g = gcd(g, n[a]);
  }
  for (std::size_t a = 0; a < 3; ++a) {
    n[a] /= g;
    if (sgn(n[a]) <= 0 || mpz_sizeinbase(n[a].get_mpz_t(), 2) > 50)
      throw Limit_error("tessellate: the edge-length ratios of leaf " + to_string(e) +
                        " need integers of more than 50 bits (the exact tessellation templates use doubles)");
    key.half_extents[a] = n[a].get_si();
  }
  return key;
}

}  // namespace metree
