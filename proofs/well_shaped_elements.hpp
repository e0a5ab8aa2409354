#pragma once
// proofs/well_shaped_elements: the 1-irregular right triangular prism and the rectangular pyramid with
// its apex over a base corner, on the brick's 3x3x3 lattice (well_shaped_brick.hpp). With legs / base
// sides a, b along x, y and height c along z, every point of such a 1-irregular leaf is a lattice point
// (i a/2, j b/2, k c/2):
//
//   prism  {x, y >= 0, x + y <= 2, 0 <= z <= 2}       pyramid  {z >= 0, x >= 0, y >= 0, x + z <= 2, y + z <= 2}
//     6 vertices, 9 edge midpoints,                      5 vertices (apex 002), 8 edge midpoints,
//     3 rectangle centres (011, 101, 111)                1 base centre (110)
//
// Physical inner products stay linear in the squared lengths A, B, C because the lattice axes are the
// physical axes, so the encoding of well_shaped_encoding.hpp (sphere_test, Poly, Z3) applies unchanged;
// only the faces differ, and they are not all axis-aligned (x + y = 2, x + z = 2, y + z = 2).
#include <gmpxx.h>

#include <array>
#include <string>
#include <vector>

#include "well_shaped_brick.hpp"
#include "well_shaped_encoding.hpp"

namespace well_shaped {


/// n.x <= d in lattice coordinates.
struct Half_space {
  Lattice normal;
  int offset = 0;
};

struct Element_face {
  std::vector<Point> positions;  ///< the element's lattice points on the face's plane
  Point centre = -1;             ///< the centre of a quadrilateral face, -1 for a triangle
  std::vector<Point> edges;      ///< the edge midpoints on the face
};

struct Element {
  std::string name;
  std::vector<Half_space> half_spaces;
  Pattern vertices = 0;
  std::vector<Point> edge_midpoints;
  std::vector<Point> face_centres;
  std::vector<Element_face> faces;
  std::vector<Symmetry> symmetries;  ///< the cube symmetries mapping the element onto itself
};

Element right_prism();
Element corner_pyramid();

/// A face centre only on a face whose edge midpoints all exist (the closed-face space of well_shaped.md).
bool closed_faces(const Element& e, Pattern m);
Pattern canonical(const Element& e, Pattern m);
/// The canonical representatives of the closed-face patterns, increasing; `total` the pattern count.
std::vector<Pattern> orbit_representatives(const Element& e, long& total);

/// The face triangles of the element's faces with their Delaunay and emptiness conditions (unpruned:
/// the pruning of the brick relies on axis-aligned faces; empty_pruned is a copy of empty).
std::vector<Face_triangle> face_triangles(const Element& e, Pattern m);

/// The formula of the triangles evaluated exactly at squared lengths (A, B, C), without Z3.
bool formula_holds(const std::vector<Face_triangle>& triangles, const std::array<mpq_class, 3>& squares);

/// Brute force with the squared lengths as the metric, in lattice coordinates (Gaussian elimination,
/// not the Q_T formula): the Theorem 4 face test, and Definition 6 (every Voronoi vertex of the points,
/// the centre of an empty sphere through 4 affinely independent points, in the closed element).
bool brute_force_face_test(const Element& e, Pattern m, const std::array<mpq_class, 3>& squares);
bool brute_force_definition_6(const Element& e, Pattern m, const std::array<mpq_class, 3>& squares);

}  // namespace well_shaped
