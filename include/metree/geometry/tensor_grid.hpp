#pragma once
// The tensor-product grid of a device and its closure (Section 4.2.1, Figures 10-12).
//
// Planes orthogonal to the axes are drawn through every vertex coordinate of every region. A slanted
// boundary face (its plane contains one axis direction; its normal has two non-zero components) then
// crosses grid lines at points that are not yet grid vertices, and face edges cross grid planes at
// such points: the coordinates of every such crossing become grid planes too, and the process repeats
// until every crossing is a grid vertex. Then every slanted face crosses each grid cell along one of
// the cell's diagonal planes, through cell corners only, and the cells can be fitted with bricks,
// prisms and pyramids (cut patterns).
//
// Two slanted faces of different slopes can feed each other new planes forever (Figure 12). The paper
// ended that loop by "a slight modification of the device geometry"; metree never modifies the geometry:
// it stops at an explicit limit on the lines per axis and names the faces that kept adding lines.
#include <array>
#include <string>
#include <vector>

#include "metree/geometry/device.hpp"

namespace metree::geometry {

/// A boundary face to respect: a planar polygon with exact vertices, and who it belongs to (for
/// messages).
struct Grid_face {
  std::vector<Rational_point> polygon;
  std::string description;  // e.g. "region 'oxide' face 3"
};

struct Tensor_grid_options {
  /// The most grid lines allowed along one axis before the closure is declared not to terminate.
  std::size_t max_lines_per_axis = 2048;
  /// The most passes of crossing insertion. A closure that settles does so in few passes (every device
  /// in examples/ and tests/data/good/ in 1 or 2); the Figure 12 loop adds about one line per pass and
  /// would otherwise run up to max_lines_per_axis passes, each slower than the last.
  int max_passes = 64;
};

struct Tensor_grid {
  /// Strictly increasing, exact, per axis.
  std::array<std::vector<Rational>, 3> lines;
  /// Passes of crossing insertion until nothing changed (the first pass included).
  int passes = 0;
};

/// The faces of every region of a device, in region and face order.
std::vector<Grid_face> boundary_faces(const Device& device);

/// The closed tensor grid of a set of faces.
/// \throws Input_error for a face whose normal has three non-zero components (it cannot be fitted),
///         Limit_error when an axis would need more than options.max_lines_per_axis lines, or when
///         options.max_passes passes still add lines; the message names the faces whose crossings were
///         still adding lines.
Tensor_grid close_tensor_grid(const std::vector<Grid_face>& faces, const Tensor_grid_options& options = {});

/// Whether every crossing of a face with a grid line, and of a face edge with a grid plane, is a grid
/// vertex: the postcondition of close_tensor_grid, checked independently of how it was reached.
bool is_closed(const Tensor_grid& grid, const std::vector<Grid_face>& faces);

}  // namespace metree::geometry
