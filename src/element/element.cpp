#include "metree/element/element.hpp"

#include <algorithm>

#include "metree/kernel/errors.hpp"

namespace metree::element {
namespace {

// Box corners are numbered c = u + 2v + 4w:
//
//        6-----------7          w
//       /|          /|          |  v
//      4-----------5 |          | /
//      | |         | |          |/
//      | 2---------|-3          +------ u
//      |/          |/
//      0-----------1
//
// Faces are cycles counter-clockwise seen from outside (checked by tests/element/topology_test).
constexpr Element_topology brick_topology{
    8, 12, 6,
    {0, 1, 2, 3, 4, 5, 6, 7},
    {{{0, 1}, {2, 3}, {4, 5}, {6, 7},     // along u
      {0, 2}, {1, 3}, {4, 6}, {5, 7},     // along v
      {0, 4}, {1, 5}, {2, 6}, {3, 7}}},   // along w
    {4, 4, 4, 4, 4, 4},
    {{{0, 4, 6, 2}, {1, 3, 7, 5},         // u = 0, u = 1
      {0, 1, 5, 4}, {2, 6, 7, 3},         // v = 0, v = 1
      {0, 2, 3, 1}, {4, 5, 7, 6}}}};      // w = 0, w = 1

// Prism v <= u, extruded along w. Local vertices 0..5 are box corners 0, 1, 3, 4, 5, 7:
//
//              5            local 3 = corner 4 (0,0,1), 4 = corner 5 (1,0,1), 5 = corner 7 (1,1,1)
//            / |
//          3---4            right angle at local 1 (and 4): edges 0-1 along u, 1-2 along v
//          |   2            hypotenuse 0-2 in the diagonal plane u = v
//          | / |
//          0---1
constexpr Element_topology prism_topology{
    6, 9, 5,
    {0, 1, 3, 4, 5, 7, 0, 0},
    {{{0, 1}, {1, 2}, {0, 2},             // bottom: u, v, diagonal
      {3, 4}, {4, 5}, {3, 5},             // top
      {0, 3}, {1, 4}, {2, 5}}},           // vertical, along w
    {3, 3, 4, 4, 4, 0},
    {{{0, 2, 1, 0}, {3, 4, 5, 0},         // w = 0, w = 1 (triangles)
      {0, 1, 4, 3},                       // v = 0
      {1, 2, 5, 4},                       // u = 1
      {0, 3, 5, 2}}}};                    // u = v (the diagonal face)

// Pyramid w <= min(u, v): base w = 0 (local 0..3 = corners 0, 1, 3, 2), apex local 4 = corner 7
// straight above base vertex local 2 = corner 3 (1,1,0).
constexpr Element_topology pyramid_topology{
    5, 8, 5,
    {0, 1, 3, 2, 7, 0, 0, 0},
    {{{0, 1}, {1, 2}, {2, 3}, {3, 0},     // base: u, v, u, v
      {0, 4}, {1, 4}, {2, 4}, {3, 4}}},   // lateral: space diagonal, v-w diagonal, w, u-w diagonal
    {4, 3, 3, 3, 3, 0},
    {{{0, 3, 2, 1},                       // w = 0 (base)
      {1, 2, 4, 0},                       // u = 1
      {2, 3, 4, 0},                       // v = 1
      {0, 1, 4, 0},                       // w = v
      {0, 4, 3, 0}}}};                    // w = u

constexpr Corner_mask mask_of(const Element_topology& t) {
  unsigned m = 0;
  for (int k = 0; k < t.vertex_count; ++k) m |= 1u << t.vertex_corner[static_cast<std::size_t>(k)];
  return static_cast<Corner_mask>(m);
}

// The orbit of orientation 0 under the 48 symmetries, in order of first appearance by symmetry index:
// orientation k is the k-th distinct corner set found, with the first symmetry that produced it.
struct Orientation_table {
  int count = 0;
  std::array<Corner_mask, 48> mask{};
  std::array<std::uint8_t, 48> symmetry{};
};

constexpr Orientation_table make_orientations(const Element_topology& t) {
  Orientation_table table;
  const Corner_mask canonical = mask_of(t);
  for (int s = 0; s < cube_symmetry_count; ++s) {
    const Corner_mask m = Cube_symmetry::from_index(s).apply_to_corners(canonical);
    bool seen = false;
    for (int k = 0; k < table.count; ++k) seen = seen || table.mask[static_cast<std::size_t>(k)] == m;
    if (!seen) {
      table.mask[static_cast<std::size_t>(table.count)] = m;
      table.symmetry[static_cast<std::size_t>(table.count)] = static_cast<std::uint8_t>(s);
      ++table.count;
    }
  }
  return table;
}

constexpr std::array<Orientation_table, 3> orientation_tables{
    make_orientations(brick_topology), make_orientations(prism_topology), make_orientations(pyramid_topology)};

static_assert(orientation_tables[0].count == 1, "a brick has one orientation");
static_assert(orientation_tables[1].count == 12, "a prism has 12 orientations");
static_assert(orientation_tables[2].count == 24, "a pyramid has 24 orientations");
static_assert(mask_of(prism_topology) == 0xBB && mask_of(pyramid_topology) == 0x8F);

void check_type(Element_type type) {
  if (static_cast<unsigned>(type) > 2)
    throw Input_error("element type " + std::to_string(static_cast<unsigned>(type)) + " is unknown");
}

const Orientation_table& orientations(Element_type type) {
  check_type(type);
  return orientation_tables[static_cast<std::size_t>(type)];
}

const Orientation_table& checked_orientations(Element_type type, int orientation) {
  const auto& table = orientations(type);
  if (orientation < 0 || orientation >= table.count)
    throw Input_error("orientation " + std::to_string(orientation) + " of a " + to_string(type) +
                      " is out of range 0.." + std::to_string(table.count - 1));
  return table;
}

Rational unit_fraction(Lattice_coordinate numerator, Lattice_coordinate denominator) {
  return make_rational(numerator, denominator);
}

}  // namespace

const char* to_string(Element_type type) {
  switch (type) {
    case Element_type::brick: return "brick";
    case Element_type::prism: return "prism";
    case Element_type::pyramid: return "pyramid";
  }
  return "?";
}

Lattice_point Lattice_box::corner(int c) const {
  Lattice_point p;
  for (int axis = 0; axis < 3; ++axis) p[axis] = ((c >> axis) & 1) ? max[axis] : min[axis];
  return p;
}

std::string to_string(const Element& e) {
  return std::string(to_string(e.type)) + " orientation " + std::to_string(e.orientation) + " in box " +
         metree::to_string(e.box.min) + " - " + metree::to_string(e.box.max);
}

const Element_topology& topology(Element_type type) {
  switch (type) {
    case Element_type::brick: return brick_topology;
    case Element_type::prism: return prism_topology;
    case Element_type::pyramid: return pyramid_topology;
  }
  check_type(type);
  throw Internal_error("unknown element type");
}

int orientation_count(Element_type type) { return orientations(type).count; }

Corner_mask corner_mask(Element_type type, int orientation) {
  return checked_orientations(type, orientation).mask[static_cast<std::size_t>(orientation)];
}

Cube_symmetry orientation_symmetry(Element_type type, int orientation) {
  return Cube_symmetry::from_index(checked_orientations(type, orientation).symmetry[static_cast<std::size_t>(orientation)]);
}

std::optional<int> orientation_of(Element_type type, Corner_mask corners) {
  const auto& t = orientations(type);
  for (int k = 0; k < t.count; ++k)
    if (t.mask[static_cast<std::size_t>(k)] == corners) return k;
  return std::nullopt;
}

std::optional<std::pair<Element_type, int>> element_of_corners(Corner_mask corners) {
  for (auto type : all_element_types)
    if (auto o = orientation_of(type, corners)) return std::pair{type, *o};
  return std::nullopt;
}

void validate(const Element& e) {
  checked_orientations(e.type, e.orientation);
  for (int axis = 0; axis < 3; ++axis)
    if (!(e.box.min[axis] < e.box.max[axis]))
      throw Input_error("element box " + to_string(e.box.min) + " - " + to_string(e.box.max) +
                        " is empty along axis " + std::to_string(axis));
}

std::vector<Lattice_point> vertices(const Element& e) {
  const auto& t = topology(e.type);
  const Cube_symmetry s = orientation_symmetry(e);
  std::vector<Lattice_point> v;
  for (int k = 0; k < t.vertex_count; ++k)
    v.push_back(e.box.corner(s.apply_to_corner(t.vertex_corner[static_cast<std::size_t>(k)])));
  return v;
}

std::vector<Lattice_point> face_vertices(const Element& e, int face) {
  const auto& t = topology(e.type);
  const auto all = vertices(e);
  const auto f = static_cast<std::size_t>(face);
  std::vector<Lattice_point> cycle;
  for (int k = 0; k < t.face_size.at(f); ++k) cycle.push_back(all[t.faces[f][static_cast<std::size_t>(k)]]);
  // A reflection turns counter-clockwise into clockwise.
  if (orientation_symmetry(e).parity() < 0) std::reverse(cycle.begin() + 1, cycle.end());
  return cycle;
}

Rational_point to_rational(const Lattice_point& p) {
  return {Rational(static_cast<long>(p[0])), Rational(static_cast<long>(p[1])), Rational(static_cast<long>(p[2]))};
}

Convex_polytope polytope(const Element& e) {
  validate(e);
  const Rational_point lo = to_rational(e.box.min), hi = to_rational(e.box.max);
  std::vector<Half_space> h = Convex_polytope::box(lo, hi).half_spaces();

  // Local coordinate j of the canonical frame as an affine form in lattice coordinates:
  // s_j = t_a or 1 - t_a with t_a = (x_a - min_a) / extent_a, where a and the flip come from s^-1.
  const Cube_symmetry inverse = orientation_symmetry(e).inverse();
  auto add_local = [&](Half_space& half, int j, int sign) {
    const int a = inverse.source_axis(j);
    const Rational slope = unit_fraction(inverse.flips(j) ? -sign : sign, e.box.extent(a));
    const Rational constant = inverse.flips(j) ? Rational(sign) : Rational(0);
    half.normal[static_cast<std::size_t>(a)] += slope;
    half.offset -= constant - slope * static_cast<long>(e.box.min[a]);
  };
  auto local_at_most = [&](int j, int k) {  // s_j <= s_k
    Half_space half{{0, 0, 0}, 0};
    add_local(half, j, 1);
    add_local(half, k, -1);
    h.push_back(half);
  };
  if (e.type == Element_type::prism) local_at_most(1, 0);
  if (e.type == Element_type::pyramid) {
    local_at_most(2, 0);
    local_at_most(2, 1);
  }
  return Convex_polytope(std::move(h));
}

Rational volume(const Element& e) {
  validate(e);
  const Rational box_volume = Rational(static_cast<long>(e.box.extent(0))) * static_cast<long>(e.box.extent(1)) *
                              static_cast<long>(e.box.extent(2));
  switch (e.type) {
    case Element_type::brick: return box_volume;
    case Element_type::prism: return Rational(box_volume / 2);
    case Element_type::pyramid: return Rational(box_volume / 3);
  }
  throw Internal_error("unknown element type");
}

int side_of(const Element& e, const Rational_point& point) { return polytope(e).side_of(point); }

Element transformed(const Element& e, Cube_symmetry s) {
  validate(e);
  const Lattice_point a = s.apply_to_lattice(e.box.min), b = s.apply_to_lattice(e.box.max);
  Element image;
  image.type = e.type;
  for (int axis = 0; axis < 3; ++axis) {
    image.box.min[axis] = std::min(a[axis], b[axis]);
    image.box.max[axis] = std::max(a[axis], b[axis]);
  }
  // In unit coordinates the image is s applied to the element's corner set.
  const auto o = orientation_of(e.type, s.apply_to_corners(corner_mask(e)));
  if (!o) throw Internal_error("a cube symmetry mapped a " + std::string(to_string(e.type)) + " to a non-element");
  image.orientation = static_cast<std::uint8_t>(*o);
  return image;
}

}  // namespace metree::element
