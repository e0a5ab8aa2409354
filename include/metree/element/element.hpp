#pragma once
// The three macro-element types of Section 3.2 in an axis-aligned lattice box: brick, right-triangular
// prism and rectangular pyramid. docs/element.md draws the numberings used here.
//
// Every macro-element is the convex hull of some corners of its box, so an element is its type, its
// box and its orientation, which says which corners: in the box's unit coordinates (u, v, w) the
// canonical orientation 0 of each type is
//   brick    the whole box                                    (8 corners)
//   prism    v <= u: right angle on the edge u=1, v=0; extruded along w   (6 corners)
//   pyramid  w <= u and w <= v: base w = 0, apex over the base corner u = v = 1   (5 corners)
// and orientation k is the image of orientation 0 under one of the 48 cube symmetries.
#include <array>
#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "metree/element/symmetry.hpp"
#include "metree/kernel/lattice.hpp"
#include "metree/kernel/polytope.hpp"

namespace metree::element {

enum class Element_type : std::uint8_t { brick = 0, prism = 1, pyramid = 2 };
inline constexpr std::array<Element_type, 3> all_element_types{Element_type::brick, Element_type::prism,
                                                               Element_type::pyramid};
const char* to_string(Element_type type);

/// A closed axis-aligned box of the lattice, min < max along every axis.
struct Lattice_box {
  Lattice_point min, max;
  Lattice_coordinate extent(int axis) const { return max[axis] - min[axis]; }
  /// Corner c: upper end along axis i iff bit i of c is set.
  Lattice_point corner(int c) const;
  friend auto operator<=>(const Lattice_box&, const Lattice_box&) = default;
};

struct Element {
  Element_type type = Element_type::brick;
  std::uint8_t orientation = 0;
  Lattice_box box;
  friend auto operator<=>(const Element&, const Element&) = default;
};

std::string to_string(const Element& element);

/// Local numbering tables of one type in its canonical orientation (orientation 0).
struct Element_topology {
  int vertex_count;
  int edge_count;
  int face_count;
  /// The box corner of each local vertex.
  std::array<std::uint8_t, 8> vertex_corner;
  /// Each edge as a pair of local vertices.
  std::array<std::array<std::uint8_t, 2>, 12> edges;
  /// Each face as a cycle of 3 or 4 local vertices, counter-clockwise seen from outside.
  std::array<std::uint8_t, 6> face_size;
  std::array<std::array<std::uint8_t, 4>, 6> faces;
};

const Element_topology& topology(Element_type type);
int orientation_count(Element_type type);  // 1, 12, 24

/// The corners of the box that orientation `orientation` of `type` consists of.
Corner_mask corner_mask(Element_type type, int orientation);
/// The canonical symmetry of an orientation: the one of smallest index that maps orientation 0 to it.
Cube_symmetry orientation_symmetry(Element_type type, int orientation);
/// The orientation of `type` with these corners, if there is one.
std::optional<int> orientation_of(Element_type type, Corner_mask corners);
/// The type and orientation with these corners, if they are a macro-element.
std::optional<std::pair<Element_type, int>> element_of_corners(Corner_mask corners);

/// \throws Input_error naming what is wrong (empty box, orientation out of range).
void validate(const Element& element);
inline Corner_mask corner_mask(const Element& e) { return corner_mask(e.type, e.orientation); }
inline Cube_symmetry orientation_symmetry(const Element& e) { return orientation_symmetry(e.type, e.orientation); }

/// The vertices in local order: local vertex k is the image of canonical vertex k.
std::vector<Lattice_point> vertices(const Element& element);
/// Face f's vertices, counter-clockwise seen from outside (cycles reverse under reflections).
std::vector<Lattice_point> face_vertices(const Element& element, int face);

/// The element as a set of lattice points, by half-spaces (exact rational coefficients).
Convex_polytope polytope(const Element& element);
/// The exact volume in cubic lattice units.
Rational volume(const Element& element);
/// -1 strictly inside, 0 on the boundary, +1 outside; `point` in lattice coordinates.
int side_of(const Element& element, const Rational_point& point);
Rational_point to_rational(const Lattice_point& p);

/// The image of an element under a cube symmetry acting on the lattice (signed axis permutation).
Element transformed(const Element& element, Cube_symmetry symmetry);

}  // namespace metree::element
