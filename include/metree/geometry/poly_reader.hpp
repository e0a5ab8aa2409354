#pragma once
// Reading a TetGen `.poly` file (a piecewise linear complex, PLC) as a device (docs/geometry.md, "The
// TetGen .poly format").
//
// A PLC gives facets, not solids: the regions are the closed parts of space the facets enclose, named by
// region points (seeds) and removed by volume hole points. The reader finds them exactly on the closed
// tensor grid of the facets (tensor_grid.hpp): every cell is cut into its 24 atoms (cut_patterns.hpp),
// two atoms that share a triangle no facet covers belong to the same part (a flood fill by union-find),
// and each region's boundary - the atom triangles between the region and anything else - is written as a
// Polyhedron_shape made of whole cell faces, whole diagonal rectangles and their halves, so that it has
// only grid vertices and fitting it gives the macro-elements the same solids would give in TOML.
// Coordinates are read exactly with parse_rational; nothing passes through a double.
#include <cstddef>
#include <string>
#include <string_view>

#include "metree/geometry/device.hpp"
#include "metree/geometry/tensor_grid.hpp"

namespace metree::geometry {

/// Size limits of a .poly file (diagnostic E0703 when one is exceeded, E0714 for the cells).
inline constexpr std::size_t max_poly_nodes = 10'000;
inline constexpr std::size_t max_poly_facets = 10'000;
inline constexpr std::size_t max_poly_polygons_per_facet = 1'000;
inline constexpr std::size_t max_poly_corners_per_polygon = 1'000;
inline constexpr std::size_t max_poly_points = 1'000;  // facet holes, volume holes, regions (each list)

struct Poly_options {
  Tensor_grid_options grid;
  /// The most tensor cells the region flood fill may visit (E0714 beyond): the reader's work is about
  /// 24 atoms per cell.
  std::size_t max_cells = 100'000;
};

/// Reads a device from the text of a TetGen .poly file; `file_name` names it in diagnostics and gives the
/// device its name (the file's stem, characters outside [A-Za-z0-9_.-] replaced by '_').
///
/// Region attribute N (an integer) becomes region `region_N` of material `region_N`; a further enclosed
/// part with the same attribute becomes `region_N.2`, `region_N.3`, ... Without a region list every
/// enclosed part that no volume hole removes gets attribute 0. The result has passed validate_device.
/// \throws Device_error (E07xx, and any E04xx/E05xx of validate_device) with every diagnostic found,
///         sorted by line; Limit_error when the tensor-grid closure reaches its line limit (Figure 12).
Device read_device_poly(std::string_view text, const std::string& file_name, const Poly_options& options = {});

}  // namespace metree::geometry
