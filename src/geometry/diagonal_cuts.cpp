// Cut_Bricks_Along_Neighbour_Diagonals: the step that makes the macro-grid face to face (Fig. 9's
// cut_information, docs/geometry.md "Face to face"). The cut patterns decompose every tensor cell on its
// own, so a brick can meet, on one of its square faces, the triangle of a prism in the next cell: the
// neighbour is cut along a diagonal of that square and the brick is not (FIT-NESTED: a square against one
// or two triangles). The brick is cut along the same diagonal into two prisms, which turns its opposite
// face into two triangles as well, so the cut runs on along the axis through every brick of the column,
// until it meets a cell that is cut that way already or the end of the device.
#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <vector>

#include "metree/geometry/fit.hpp"

namespace metree::geometry {
using element::Corner_mask;
using element::Element;
using element::Element_topology;
using element::Element_type;
using element::Lattice_box;
using element::orientation_of;
using element::topology;

namespace {

using Face_key = std::vector<Lattice_point>;  // sorted vertices

Face_key sorted(std::vector<Lattice_point> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// The corner bits of a box corner (bit i: at the upper end along axis i).
int corner_bits(const Lattice_box& box, const Lattice_point& p) {
  int bits = 0;
  for (int i = 0; i < 3; ++i)
    if (p[i] == box.max[i]) bits |= 1 << i;
  return bits;
}

// A cut of a brick's box by the plane through a diagonal of one face and the face's normal axis: the two
// in-face axes u < v, and whether the diagonal joins the corners with equal bits along u and v.
struct Diagonal_cut {
  int u = 0, v = 0;
  bool equal_bits = false;
  friend auto operator<=>(const Diagonal_cut&, const Diagonal_cut&) = default;
};

// The two prisms of the cut, as corner masks: every corner but those of one side.
std::array<Corner_mask, 2> prism_masks(const Diagonal_cut& cut) {
  std::array<Corner_mask, 2> masks{0, 0};
  for (int c = 0; c < 8; ++c) {
    const int bu = c >> cut.u & 1, bv = c >> cut.v & 1;
    const bool on_plane = (bu == bv) == cut.equal_bits;
    // The two sides: for the diagonal with equal bits, (1, 0) and (0, 1); else (0, 0) and (1, 1).
    const int side = on_plane ? -1 : (cut.equal_bits ? bu : bu & bv);
    if (side != 1) masks[0] |= static_cast<Corner_mask>(1u << c);
    if (side != 0) masks[1] |= static_cast<Corner_mask>(1u << c);
  }
  return masks;
}

}  // namespace

std::size_t cut_bricks_along_neighbour_diagonals(std::vector<Macro_element>& elements) {
  std::size_t cut_count = 0;
  for (;;) {
    std::set<Face_key> triangles;
    for (const auto& m : elements) {
      if (m.element.type == Element_type::brick) continue;
      const Element_topology& top = topology(m.element.type);
      for (int f = 0; f < top.face_count; ++f) {
        auto v = face_vertices(m.element, f);
        if (v.size() == 3) triangles.insert(sorted(std::move(v)));
      }
    }
    // Each brick's cuts asked for by a neighbour's triangle on one of its faces; ordered by element.
    std::map<std::size_t, std::set<Diagonal_cut>> wanted;
    for (std::size_t e = 0; e < elements.size(); ++e) {
      const Element& brick = elements[e].element;
      if (brick.type != Element_type::brick) continue;
      for (int f = 0; f < topology(brick.type).face_count; ++f) {
        const auto q = face_vertices(brick, f);  // a cycle: q[0], q[2] and q[1], q[3] are the diagonals
        for (int d = 0; d < 2; ++d) {
          const Lattice_point& a = q[static_cast<std::size_t>(d)];
          const Lattice_point& b = q[static_cast<std::size_t>(d + 2)];
          if (triangles.count(sorted({a, b, q[static_cast<std::size_t>(d + 1)]})) == 0 &&
              triangles.count(sorted({a, b, q[static_cast<std::size_t>((d + 3) % 4)]})) == 0)
            continue;
          const int ba = corner_bits(brick.box, a), bb = corner_bits(brick.box, b);
          Diagonal_cut cut;
          std::vector<int> axes;
          for (int i = 0; i < 3; ++i)
            if ((ba >> i & 1) != (bb >> i & 1)) axes.push_back(i);
          cut.u = axes.at(0);
          cut.v = axes.at(1);
          cut.equal_bits = (ba >> cut.u & 1) == (ba >> cut.v & 1);
          wanted[e].insert(cut);
        }
      }
    }
    std::vector<Macro_element> next;
    next.reserve(elements.size() + wanted.size());
    std::size_t cut_now = 0;
    for (std::size_t e = 0; e < elements.size(); ++e) {
      const auto w = wanted.find(e);
      // Two different cuts asked for cannot both be met by prisms; the brick stays (FIT-NESTED still
      // holds, and Algorithm 3 makes its faces match: docs/geometry.md).
      if (w == wanted.end() || w->second.size() != 1) {
        next.push_back(elements[e]);
        continue;
      }
      for (const Corner_mask mask : prism_masks(*w->second.begin())) {
        const auto orientation = orientation_of(Element_type::prism, mask);
        next.push_back({Element{Element_type::prism, static_cast<std::uint8_t>(orientation.value()), elements[e].element.box},
                        elements[e].region});
      }
      ++cut_now;
    }
    if (cut_now == 0) return cut_count;
    cut_count += cut_now;
    elements = std::move(next);
  }
}

}  // namespace metree::geometry
