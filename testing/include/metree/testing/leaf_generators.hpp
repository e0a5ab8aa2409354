#pragma once
// Random leaf keys and the leaf as a plain mesh, for the tessellate tests.
#include <rapidcheck.h>

#include "metree/testing/generators.hpp"
#include "metree/check.hpp"
#include "metree/tessellate.hpp"

namespace metree::testing {
using namespace metree::element;
using namespace metree::tessellate;


/// The exact points of a key, in position order.
inline std::vector<Rational_point> key_points(const Leaf_key& key) {
  std::vector<Rational_point> points;
  for (Leaf_position p = 0; p < leaf_position_count; ++p)
    if ((key.points >> p & 1u) != 0) {
      const auto o = leaf_position_offsets(p);
      points.push_back({Rational(o[0] * key.half_extents[0]), Rational(o[1] * key.half_extents[1]),
                        Rational(o[2] * key.half_extents[2])});
    }
  return points;
}

/// One leaf's tessellation as a mesh on the key's points (point i = the i-th position of the key).
inline Mesh leaf_mesh(const Leaf_key& key, const Leaf_tessellation& t) {
  Mesh mesh;
  mesh.points = key_points(key);
  std::array<std::uint32_t, leaf_position_count> index{};
  std::uint32_t n = 0;
  for (Leaf_position p = 0; p < leaf_position_count; ++p)
    if ((key.points >> p & 1u) != 0) index[p] = n++;
  for (const auto& c : t.cells) {
    Cell cell{c.type, {}, 0};
    for (const auto p : c.vertices) cell.vertices.push_back(index[p]);
    mesh.cells.push_back(cell);
  }
  return mesh;
}

/// A leaf of a random type and orientation with random small coprime-ish half-extents and a random
/// subset of its edge midpoints and face centres (corners always; a brick never has its centre).
inline rc::Gen<Leaf_key> random_leaf_key() {
  return rc::gen::exec([] {
    const auto type = all_element_types[*uniform_in_range<std::size_t>(0, 3)];
    const int orientation = *uniform_in_range(0, orientation_count(type));
    Leaf_key key;
    for (auto& h : key.half_extents) h = *rc::gen::inRange<std::int64_t>(1, 9);
    const std::uint32_t closed = element_positions(type, orientation);
    std::uint32_t corners = 0;
    for (Leaf_position p = 0; p < leaf_position_count; ++p) {
      const auto o = leaf_position_offsets(p);
      if (o[0] != 1 && o[1] != 1 && o[2] != 1) corners |= 1u << p;
    }
    const std::uint32_t optional = closed & ~corners & ~(1u << 13);
    const auto chosen = *rc::gen::inRange<std::uint32_t>(0, 1u << 27);
    key.points = (closed & corners) | (optional & chosen);
    return key;
  });
}

}  // namespace metree::testing

namespace metree::tessellate {
/// Readable counterexamples: the half-extents and the points as offsets in {0, 1, 2}^3.
inline void showValue(const Leaf_key& key, std::ostream& os) {
  os << "half-extents (" << key.half_extents[0] << ", " << key.half_extents[1] << ", " << key.half_extents[2] << "), points";
  for (Leaf_position p = 0; p < leaf_position_count; ++p)
    if ((key.points >> p & 1u) != 0) {
      const auto o = leaf_position_offsets(p);
      os << " " << o[0] << o[1] << o[2];
    }
}
}  // namespace metree::tessellate
