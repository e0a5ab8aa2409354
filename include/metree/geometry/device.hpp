#pragma once
// The device as read from its file (Algorithm 1's Read_Device_Geometry): material regions, each a box,
// an extruded polygon or a closed polyhedron, with exact rational coordinates in micrometres.
#include <array>
#include <string>
#include <variant>
#include <vector>

#include "metree/kernel/errors.hpp"
#include "metree/kernel/polytope.hpp"

namespace metree::geometry {

/// Where something was written: file, 1-based line and column (0 when unknown).
struct Source_location {
  std::string file;
  int line = 0;
  int column = 0;
  friend bool operator==(const Source_location&, const Source_location&) = default;
};

/// `box = { min = [...], max = [...] }`.
struct Box_shape {
  Rational_point min, max;
  friend bool operator==(const Box_shape&, const Box_shape&) = default;
};

/// `extrude = { axis, from, to, polygon }`: the polygon lies in the plane of the two other axes, its
/// points given in (x, y, z) order without the extrusion axis ((x, z) for axis y).
struct Extrusion_shape {
  int axis = 2;
  Rational from, to;
  std::vector<std::array<Rational, 2>> polygon;
  friend bool operator==(const Extrusion_shape&, const Extrusion_shape&) = default;
};

/// `polyhedron = { vertices, faces }`: faces are cycles of vertex indices.
struct Polyhedron_shape {
  std::vector<Rational_point> vertices;
  std::vector<std::vector<int>> faces;
  friend bool operator==(const Polyhedron_shape&, const Polyhedron_shape&) = default;
};

using Region_shape = std::variant<Box_shape, Extrusion_shape, Polyhedron_shape>;

struct Region {
  std::string name;      // unique, [A-Za-z0-9_.-]+
  std::string material;
  Region_shape shape;
  Source_location location;  // of the [[region]] table
  friend bool operator==(const Region&, const Region&) = default;
};

/// `[[contact]]`: a named closed box that selects the device's boundary vertices inside it (the solver's
/// Dirichlet conditions, docs/solve.md). The box may be flat (min = max on an axis) to pick one face.
struct Contact {
  std::string name;  // unique among the contacts, [A-Za-z0-9_.-]+
  Rational_point min, max;  // min <= max on every axis
  Source_location location;  // of the [[contact]] table
  friend bool operator==(const Contact&, const Contact&) = default;
};

struct Device {
  std::string name;
  std::vector<Region> regions;
  Source_location location;
  std::vector<Contact> contacts;  // in file order; empty for TetGen .poly files
  friend bool operator==(const Device&, const Device&) = default;
};

/// One problem found in an input: `file:line: error[CODE]: message`.
struct Diagnostic {
  Source_location location;
  std::string code;     // e.g. "E0101"; docs/geometry.md lists every code
  std::string message;  // what is wrong and where (region, face, point)
};

std::string to_string(const Diagnostic& d);

/// An input with one or more problems; what() holds every diagnostic, one per line.
class Device_error : public Input_error {
 public:
  explicit Device_error(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// A region's boundary as a polyhedron: exact vertices and planar faces, each a cycle of vertex
/// indices counter-clockwise seen from outside. Boxes give 8 vertices and 6 faces; an extrusion of an
/// n-gon 2n vertices, n side faces and the two caps.
struct Region_polyhedron {
  std::vector<Rational_point> vertices;
  std::vector<std::vector<int>> faces;
};

/// The boundary of a region's shape. For an extrusion the polygon's orientation is normalised so that
/// faces point outward; a polyhedron is returned as written (validation checks its orientation).
Region_polyhedron boundary(const Region_shape& shape);

}  // namespace metree::geometry
