#pragma once
// Fit_Device_Geometry (Section 4.2): cover every region of a device exactly with macro-elements.
//
// The closed tensor grid (tensor_grid.hpp) cuts space into cells; inside a cell every region boundary
// runs along the cell's faces or diagonal planes, so each region's part of the cell is a union of the
// cell's 24 atoms (cut_patterns.hpp), found by classifying one interior point of each atom. Each part
// is decomposed into bricks, prisms and pyramids of the cell by the pattern table; a part that has no
// such decomposition (e.g. a corner tetrahedron, Figure 4) is refused with the cell and the region
// ("aborted with a proper message", Section 4.2.2). Cells outside every region are dropped. The
// geometry is never changed.
#include <cstdint>
#include <vector>

#include "metree/element/element.hpp"
#include "metree/geometry/device.hpp"
#include "metree/geometry/tensor_grid.hpp"

namespace metree::geometry {

struct Fit_options {
  Tensor_grid_options grid;
  /// The lattice resolution D (lattice.hpp): macro-element corners are multiples of 2^D.
  int max_depth = default_max_depth;
  /// The most macro-elements allowed (Limit_error beyond).
  std::size_t max_macro_elements = 20'000'000;
};

struct Macro_element {
  element::Element element;       // its box is one tensor cell
  std::uint32_t region;  // index into Device::regions
  friend bool operator==(const Macro_element&, const Macro_element&) = default;
};

struct Macro_grid {
  Lattice_frame frame;
  /// Ordered by cell (grid indices i, j, k lexicographically), then region, then the pattern's pieces.
  std::vector<Macro_element> elements;
  /// Passes of the tensor-grid closure.
  int grid_passes = 0;
};

/// Cuts every brick whose square face meets a neighbour's triangle (the neighbour's cell is cut along a
/// diagonal of that face, FIT-NESTED) into the two prisms of that diagonal, and so on along the column,
/// until no brick meets a triangle; a brick asked for two different cuts stays. Returns the bricks cut.
/// fit_device ends with it (docs/geometry.md, "Face to face").
std::size_t cut_bricks_along_neighbour_diagonals(std::vector<Macro_element>& elements);

/// The macro-grid of a valid device (run validate_device first).
/// \throws Device_error (E0601) for a cell part that no macro-elements can fill, naming region and
///         cell; Limit_error for the grid line or element limits; Input_error for unfittable faces.
Macro_grid fit_device(const Device& device, const Fit_options& options = {});

/// Whether `point` lies strictly inside (-1), on the boundary (0) or outside (+1) the polyhedron, exact.
int side_of(const Region_polyhedron& polyhedron, const Rational_point& point);

/// The exact volume enclosed by a closed, outward-oriented polyhedron with planar faces.
Rational volume(const Region_polyhedron& polyhedron);

/// The exact physical volume of an element that lies in one cell of the frame's tensor grid.
/// \throws Input_error when its box spans more than one tensor cell.
Rational physical_volume(const element::Element& element, const Lattice_frame& frame);

}  // namespace metree::geometry
