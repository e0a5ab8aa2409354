#include "metree/geometry/fit.hpp"

#include <algorithm>
#include <cstdio>

#include "metree/geometry/cut_patterns.hpp"
#include "metree/kernel/vector.hpp"

namespace metree::geometry {
using element::Element;
using element::Lattice_box;

namespace {


std::vector<Rational_point> face_polygon(const Region_polyhedron& p, const std::vector<int>& face) {
  std::vector<Rational_point> polygon;
  for (int i : face) polygon.push_back(p.vertices.at(static_cast<std::size_t>(i)));
  return polygon;
}

// Parity of the crossings of the ray point + s * direction (s > 0) with the faces; nothing when the ray
// touches an edge, a vertex or lies in a face's plane (then another direction is tried).
std::optional<bool> ray_parity(const Region_polyhedron& p, const Rational_point& point, const Rational_point& direction) {
  bool odd = false;
  for (const auto& face : p.faces) {
    const auto polygon = face_polygon(p, face);
    const Rational_point n = polygon_normal(polygon);
    const Rational along = dot(n, direction);
    const Rational height = dot(n, subtract(polygon[0], point));  // n . (p0 - point)
    if (along == 0) {
      if (height == 0) return std::nullopt;  // the ray lies in the face's plane
      continue;
    }
    const Rational s = height / along;
    if (s <= 0) continue;
    Rational_point hit;
    for (std::size_t k = 0; k < 3; ++k) hit[k] = point[k] + s * direction[k];
    const int side = side_of_polygon_3d(polygon, n, hit);
    if (side == 0) return std::nullopt;
    if (side < 0) odd = !odd;
  }
  return odd;
}

bool on_boundary(const Region_polyhedron& p, const Rational_point& point) {
  for (const auto& face : p.faces) {
    const auto polygon = face_polygon(p, face);
    const Rational_point n = polygon_normal(polygon);
    if (dot(n, subtract(point, polygon[0])) == 0 && side_of_polygon_3d(polygon, n, point) <= 0) return true;
  }
  return false;
}

}  // namespace

int side_of(const Region_polyhedron& polyhedron, const Rational_point& point) {
  if (on_boundary(polyhedron, point)) return 0;
  // Rays in the directions (1, n / 97, n^2 / 89), n = 1, 2, ...; a ray that meets an edge or a vertex
  // or runs in a face's plane is discarded. The degenerate directions of a polyhedron form finitely many
  // segments and lines in the (y, z) plane of directions, and this parabola meets each at most twice,
  // so the loop ends after at most 2 (edges + faces) + vertices + 1 attempts.
  for (long n = 1;; ++n) {
    const Rational_point direction{Rational(1), make_rational(n, 97), make_rational(n * n, 89)};
    if (const auto odd = ray_parity(polyhedron, point, direction)) return *odd ? -1 : 1;
  }
}

Rational volume(const Region_polyhedron& polyhedron) {
  // Divergence theorem: the sum over faces of the signed volumes of the tetrahedra from the origin to a
  // fan of the face; the fan's signed areas add up correctly for any simple planar polygon.
  Rational six_volume = 0;
  for (const auto& face : polyhedron.faces) {
    const auto polygon = face_polygon(polyhedron, face);
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
      six_volume += determinant(polygon[0], polygon[i], polygon[i + 1]);
  }
  return Rational(six_volume / 6);
}

Rational physical_volume(const Element& element, const Lattice_frame& frame) {
  Rational scale = 1;
  const Lattice_coordinate unit = Lattice_coordinate{1} << frame.max_depth();
  for (int axis = 0; axis < 3; ++axis) {
    const Lattice_coordinate lo = element.box.min[axis], hi = element.box.max[axis];
    // One cell: both ends in [i * unit, (i + 1) * unit].
    const Lattice_coordinate cell = lo / unit;
    if (lo < 0 || hi > (cell + 1) * unit)
      throw Input_error(to_string(element) + " spans more than one tensor cell along axis " + std::to_string(axis));
    scale *= frame.physical(axis, hi) - frame.physical(axis, lo);
    scale /= static_cast<long>(hi - lo);
  }
  return Rational(volume(element) * scale);
}

namespace {

// An axis-aligned box: a tensor cell, or the bounding box of a face.
struct Box {
  Rational_point lo, hi;
};

// Bounding boxes of the slanted faces: only cells that meet one can hold more than one region part.
std::vector<Box> slanted_face_boxes(const std::vector<Grid_face>& faces) {
  std::vector<Box> slanted;
  for (const auto& f : faces) {
    const Rational_point n = polygon_normal(f.polygon);
    if ((n[0] == 0) + (n[1] == 0) + (n[2] == 0) != 1) continue;
    Box b{f.polygon[0], f.polygon[0]};
    for (const auto& p : f.polygon)
      for (std::size_t k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], p[k]), b.hi[k] = std::max(b.hi[k], p[k]);
    slanted.push_back(b);
  }
  return slanted;
}

// Whether the cell's interior meets the bounding box of a slanted face.
bool is_cut(const Box& cell, const std::vector<Box>& slanted) {
  bool cut = false;
  for (const auto& b : slanted) {
    bool overlaps = true;
    for (std::size_t a = 0; a < 3; ++a) overlaps = overlaps && cell.lo[a] < b.hi[a] && b.lo[a] < cell.hi[a];
    cut = cut || overlaps;
  }
  return cut;
}

// The point of the cell at unit coordinates t.
Rational_point physical(const Box& cell, const Rational_point& t) {
  Rational_point p;
  for (std::size_t a = 0; a < 3; ++a) p[a] = cell.lo[a] + t[a] * (cell.hi[a] - cell.lo[a]);
  return p;
}

// The first region whose interior holds p, or -1.
int region_at(const std::vector<Region_polyhedron>& regions, const Rational_point& p) {
  for (std::size_t r = 0; r < regions.size(); ++r)
    if (side_of(regions[r], p) < 0) return static_cast<int>(r);
  return -1;
}

// The atoms of the cell that each region holds. A cell that no slanted face cuts lies in one region or
// none, so its centre decides; otherwise the interior point of each atom does.
std::vector<Atom_mask> region_parts(const std::vector<Region_polyhedron>& regions, const Box& cell, bool cut) {
  std::vector<Atom_mask> parts(regions.size(), 0);
  if (!cut) {
    const int r = region_at(regions, physical(cell, {make_rational(1, 2), make_rational(1, 2), make_rational(1, 2)}));
    if (r >= 0) parts[static_cast<std::size_t>(r)] = full_atom_mask();
  } else {
    for (int atom = 0; atom < atom_count(); ++atom) {
      const int r = region_at(regions, physical(cell, atom_interior_point(atom)));
      if (r >= 0) parts[static_cast<std::size_t>(r)] |= Atom_mask{1} << atom;
    }
  }
  return parts;
}

// E0601: the region's part of the cell is no union of macro-elements.
Diagnostic unfittable_part(const Region& region, const Box& cell, Atom_mask part) {
  char hex[16];
  std::snprintf(hex, sizeof hex, "%06x", part);
  return {region.location, "E0601",
          "region '" + region.name + "' cannot be fitted by bricks, prisms and pyramids in the "
          "tensor cell [" + to_exact_string(cell.lo[0]) + ", " + to_exact_string(cell.hi[0]) + "] x [" +
              to_exact_string(cell.lo[1]) + ", " + to_exact_string(cell.hi[1]) + "] x [" +
              to_exact_string(cell.lo[2]) + ", " + to_exact_string(cell.hi[2]) + "]: its part of the cell (atoms 0x" +
              std::string(hex) + ") is no union of macro-elements (e.g. a corner tetrahedron, Figure 4)"};
}

[[noreturn]] void throw_too_many_elements(const Fit_options& options) {
  throw Limit_error("more than " + std::to_string(options.max_macro_elements) + " macro-elements (raise --max-macro-elements)");
}

// What fitting the cells one by one needs and gathers: the device, its region polyhedra, the boxes of
// its slanted faces, the macro-elements so far and the refusals (thrown together at the end).
struct Fit_state {
  const Device& device;
  const Fit_options& options;
  std::vector<Region_polyhedron> regions;
  std::vector<Box> slanted;
  Macro_grid result;
  std::vector<Diagnostic> refused;
};

// Fits the tensor cell `index` of the grid lines X: the macro-elements of each region's part of it.
void fit_cell(Fit_state& state, const std::array<std::vector<Rational>, 3>& X, const std::array<std::size_t, 3>& index) {
  Box cell;
  for (std::size_t a = 0; a < 3; ++a) cell.lo[a] = X[a][index[a]], cell.hi[a] = X[a][index[a] + 1];
  const std::vector<Atom_mask> parts = region_parts(state.regions, cell, is_cut(cell, state.slanted));
  const auto corner = [&](std::size_t d) {  // the cell's lower (d = 0) or upper (d = 1) lattice corner
    return state.result.frame.corner(static_cast<std::int64_t>(index[0] + d), static_cast<std::int64_t>(index[1] + d),
                                     static_cast<std::int64_t>(index[2] + d));
  };
  const Lattice_box box{corner(0), corner(1)};
  for (std::size_t r = 0; r < state.regions.size(); ++r) {
    if (parts[r] == 0) continue;
    const auto pieces = decompose(parts[r]);
    if (!pieces) {
      state.refused.push_back(unfittable_part(state.device.regions[r], cell, parts[r]));
      continue;
    }
    for (const auto& [type, orientation] : *pieces) {
      if (state.result.elements.size() >= state.options.max_macro_elements) throw_too_many_elements(state.options);
      state.result.elements.push_back(
          {Element{type, static_cast<std::uint8_t>(orientation), box}, static_cast<std::uint32_t>(r)});
    }
  }
}

}  // namespace

Macro_grid fit_device(const Device& device, const Fit_options& options) {
  const auto faces = boundary_faces(device);
  const Tensor_grid grid = close_tensor_grid(faces, options.grid);
  Fit_state state{device, options, {}, slanted_face_boxes(faces),
                  Macro_grid{Lattice_frame(grid.lines, options.max_depth), {}, grid.passes}, {}};
  for (const auto& r : device.regions) state.regions.push_back(boundary(r.shape));
  const auto& X = grid.lines;
  for (std::size_t i = 0; i + 1 < X[0].size(); ++i)
    for (std::size_t j = 0; j + 1 < X[1].size(); ++j)
      for (std::size_t k = 0; k + 1 < X[2].size(); ++k) fit_cell(state, X, {i, j, k});
  if (!state.refused.empty()) throw Device_error(std::move(state.refused));
  cut_bricks_along_neighbour_diagonals(state.result.elements);
  if (state.result.elements.size() > options.max_macro_elements) throw_too_many_elements(options);
  return std::move(state.result);
}

}  // namespace metree::geometry
