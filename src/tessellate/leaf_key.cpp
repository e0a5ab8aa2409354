// The leaf's view for tessellation: lattice positions, the point pattern and the exact extent ratios.
#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <tuple>
#include <utility>

#include "metree/element/element.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/kernel/parallel.hpp"
#include "metree/tessellate.hpp"
#include "leaf_positions.hpp"

namespace metree::tessellate {
using element::all_element_types;
using element::Cube_symmetry;
using element::Element;
using element::Element_topology;
using element::Element_type;
using element::Lattice_box;
using element::orientation_count;
using element::side_of;
using element::topology;
using element::vertices;
using forest::Forest;
using forest::Forest_node;
using forest::Lattice_point_hash;
using forest::Node_index;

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
  // Pairs of positions on one face of the element but not on one edge of it: the segments that run
  // across a face (a neighbour's subdivision may have them as edges).
  std::array<std::array<std::vector<std::array<Leaf_position, 2>>, 24>, 3> across;
};

Leaf_position middle(const Lattice_point& a, const Lattice_point& b) {
  Lattice_point m;
  for (int axis = 0; axis < 3; ++axis) m[axis] = (a[axis] + b[axis]) / 2;
  return position_of(m);
}

// The centres of the element's quadrilateral faces.
std::uint32_t quadrilateral_centres(const Element& e) {
  std::uint32_t centres = 0;
  const Element_topology& top = topology(e.type);
  for (int f = 0; f < top.face_count; ++f) {
    const auto v = face_vertices(e, f);
    if (v.size() == 4) centres |= 1u << middle(v[0], v[2]);
  }
  return centres;
}

// The position pairs on a common face and on no common edge, each (smaller, larger), sorted.
std::vector<std::array<Leaf_position, 2>> across_faces(const Element& e, std::uint32_t closed) {
  const auto on_line = [](const Lattice_point& a, const Lattice_point& b, const Lattice_point& p) {
    const Lattice_coordinate d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, q[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
    return d[1] * q[2] == d[2] * q[1] && d[2] * q[0] == d[0] * q[2] && d[0] * q[1] == d[1] * q[0];
  };
  const auto corners = vertices(e);
  const Element_topology& top = topology(e.type);
  std::set<std::array<Leaf_position, 2>> pairs;
  for (int f = 0; f < top.face_count; ++f) {
    const auto v = face_vertices(e, f);
    const Lattice_coordinate u[3] = {v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2]};
    const Lattice_coordinate w[3] = {v[2][0] - v[0][0], v[2][1] - v[0][1], v[2][2] - v[0][2]};
    const Lattice_coordinate n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    std::vector<Leaf_position> on_face;  // the closed element meets the face's plane in the face
    for (Leaf_position p = 0; p < leaf_position_count; ++p) {
      if ((closed >> p & 1u) == 0) continue;
      const auto o = leaf_position_offsets(p);
      if (n[0] * (o[0] - v[0][0]) + n[1] * (o[1] - v[0][1]) + n[2] * (o[2] - v[0][2]) == 0) on_face.push_back(p);
    }
    for (std::size_t i = 0; i < on_face.size(); ++i)
      for (std::size_t j = i + 1; j < on_face.size(); ++j) {
        const auto a = leaf_position_offsets(on_face[i]), b = leaf_position_offsets(on_face[j]);
        const Lattice_point pa{{a[0], a[1], a[2]}}, pb{{b[0], b[1], b[2]}};
        bool on_one_edge = false;
        for (int k = 0; k < top.edge_count && !on_one_edge; ++k) {
          const auto& [x, y] = top.edges[static_cast<std::size_t>(k)];
          on_one_edge = on_line(corners[x], corners[y], pa) && on_line(corners[x], corners[y], pb);
        }
        if (!on_one_edge) pairs.insert({on_face[i], on_face[j]});
      }
  }
  return {pairs.begin(), pairs.end()};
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
      t.face_centres[ti][oi] = quadrilateral_centres(e);
      t.across[ti][oi] = across_faces(e, t.closed[ti][oi]);
    }
  }
  return t;
}

const Position_tables& tables() {
  static const Position_tables t = make_tables();  // immutable once built; C++ guarantees one init
  return t;
}

}  // namespace

Leaf_position image_position(Leaf_position p, Cube_symmetry s) {
  const auto o = leaf_position_offsets(p);
  int image = 0;
  for (int i = 2; i >= 0; --i) {
    const int v = o[static_cast<std::size_t>(s.source_axis(i))];
    image = 3 * image + (s.flips(i) ? 2 - v : v);
  }
  return static_cast<Leaf_position>(image);
}

Leaf_key image_key(const Leaf_key& key, Cube_symmetry s) {
  Leaf_key image;
  for (int i = 0; i < 3; ++i)
    image.half_extents[static_cast<std::size_t>(i)] = key.half_extents[static_cast<std::size_t>(s.source_axis(i))];
  for (Leaf_position p = 0; p < leaf_position_count; ++p)
    if ((key.points >> p & 1u) != 0) image.points |= 1u << image_position(p, s);
  return image;
}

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

const std::vector<std::array<Leaf_position, 2>>& detail::across_face_pairs(Element_type type, int orientation) {
  return tables().across[static_cast<std::size_t>(type)][static_cast<std::size_t>(orientation)];
}

std::uint32_t face_centre_positions(Element_type type, int orientation) {
  return tables().face_centres[static_cast<std::size_t>(type)][static_cast<std::size_t>(orientation)];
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

namespace {

template <class Is_point>
Leaf_key key_of(const Element& e, const Lattice_frame& frame, const Is_point& is_point) {
  Leaf_key key;
  const auto ti = static_cast<std::size_t>(e.type);
  const auto oi = static_cast<std::size_t>(e.orientation);
  const std::uint32_t closed = tables().closed[ti][oi];
  const std::uint32_t interior = tables().interior[ti][oi];
  for (Leaf_position p = 0; p < leaf_position_count; ++p) {
    if ((closed >> p & 1u) == 0) continue;
    const auto q = position_point(e.box, p);
    if (!q || !is_point(*q)) continue;
    if ((interior >> p & 1u) != 0)
      throw Internal_error("tessellate: the point " + to_string(*q) + " lies inside the leaf " + to_string(e));
    key.points |= 1u << p;
  }
  key.half_extents = extent_ratios(e, frame);
  return key;
}

}  // namespace

Leaf_key element_key(const Element& e, const Lattice_frame& frame, const std::function<bool(const Lattice_point&)>& is_point) {
  return key_of(e, frame, is_point);
}

Leaf_key leaf_key(const Forest& forest, const Lattice_frame& frame, Node_index leaf) {
  return key_of(forest.node(leaf).element, frame, [&](const Lattice_point& q) { return forest.contains_point(q); });
}

std::vector<Leaf_key> leaf_keys(const Forest& forest, const Lattice_frame& frame, const std::vector<Node_index>& leaves,
                                unsigned threads) {
  return parallel::parallel_concatenation<Leaf_key>(leaves.size(), threads, [&](std::size_t i) {
    return std::vector<Leaf_key>{leaf_key(forest, frame, leaves[i])};
  });
}

}  // namespace metree::tessellate
