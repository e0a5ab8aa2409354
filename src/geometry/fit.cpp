#include "metree/geometry/fit.hpp"

#include <algorithm>
#include <cstdio>

#include "metree/geometry/cut_patterns.hpp"

namespace metree {
namespace {

using Vec = std::array<Rational, 3>;

Vec sub(const Rational_point& a, const Rational_point& b) {
  return {Rational(a[0] - b[0]), Rational(a[1] - b[1]), Rational(a[2] - b[2])};
}
Rational dot(const Vec& a, const Vec& b) { return Rational(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]); }
Vec cross(const Vec& a, const Vec& b) {
  return {Rational(a[1] * b[2] - a[2] * b[1]), Rational(a[2] * b[0] - a[0] * b[2]), Rational(a[0] * b[1] - a[1] * b[0])};
}


// Where a point of a polygon's plane lies relative to the polygon, in the projection that drops the
// normal's largest coordinate: -1 inside, 0 on an edge, +1 outside (crossing number, half-open rule).
int side_in_polygon(const std::vector<Rational_point>& polygon, const Vec& normal, const Rational_point& x) {
  std::size_t drop = 0;
  for (std::size_t k = 1; k < 3; ++k)
    if (abs(normal[k]) > abs(normal[drop])) drop = k;
  const std::size_t a = (drop + 1) % 3, b = (drop + 2) % 3;
  bool inside = false;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& p = polygon[i];
    const auto& q = polygon[(i + 1) % polygon.size()];
    const Rational c = (q[a] - p[a]) * (x[b] - p[b]) - (q[b] - p[b]) * (x[a] - p[a]);
    if (c == 0 && std::min(p[a], q[a]) <= x[a] && x[a] <= std::max(p[a], q[a]) && std::min(p[b], q[b]) <= x[b] &&
        x[b] <= std::max(p[b], q[b]))
      return 0;
    if ((p[b] > x[b]) != (q[b] > x[b])) {
      const Rational at = p[a] + (x[b] - p[b]) * (q[a] - p[a]) / (q[b] - p[b]);
      if (x[a] < at) inside = !inside;
    }
  }
  return inside ? -1 : 1;
}

std::vector<Rational_point> face_polygon(const Region_polyhedron& p, const std::vector<int>& face) {
  std::vector<Rational_point> polygon;
  for (int i : face) polygon.push_back(p.vertices.at(static_cast<std::size_t>(i)));
  return polygon;
}

// Parity of the crossings of the ray point + s * direction (s > 0) with the faces; nothing when the ray
// touches an edge, a vertex or lies in a face's plane (then another direction is tried).
std::optional<bool> ray_parity(const Region_polyhedron& p, const Rational_point& point, const Vec& direction) {
  bool odd = false;
  for (const auto& face : p.faces) {
    const auto polygon = face_polygon(p, face);
    const Vec n = polygon_normal(polygon);
    const Rational along = dot(n, direction);
    const Rational height = dot(n, sub(polygon[0], point));  // n . (p0 - point)
    if (along == 0) {
      if (height == 0) return std::nullopt;  // the ray lies in the face's plane
      continue;
    }
    const Rational s = height / along;
    if (s <= 0) continue;
    Rational_point hit;
    for (std::size_t k = 0; k < 3; ++k) hit[k] = point[k] + s * direction[k];
    const int side = side_in_polygon(polygon, n, hit);
    if (side == 0) return std::nullopt;
    if (side < 0) odd = !odd;
  }
  return odd;
}

bool on_boundary(const Region_polyhedron& p, const Rational_point& point) {
  for (const auto& face : p.faces) {
    const auto polygon = face_polygon(p, face);
    const Vec n = polygon_normal(polygon);
    if (dot(n, sub(point, polygon[0])) == 0 && side_in_polygon(polygon, n, point) <= 0) return true;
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
    const Vec direction{Rational(1), make_rational(n, 97), make_rational(n * n, 89)};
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
      six_volume += dot(Vec{polygon[0][0], polygon[0][1], polygon[0][2]},
                        cross(Vec{polygon[i][0], polygon[i][1], polygon[i][2]},
                              Vec{polygon[i + 1][0], polygon[i + 1][1], polygon[i + 1][2]}));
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

Macro_grid fit_device(const Device& device, const Fit_options& options) {
  const auto faces = boundary_faces(device);
  const Tensor_grid grid = close_tensor_grid(faces, options.grid);
  Macro_grid result{Lattice_frame(grid.lines, options.max_depth), {}, grid.passes};

  std::vector<Region_polyhedron> regions;
  for (const auto& r : device.regions) regions.push_back(boundary(r.shape));
  // Bounding boxes of the slanted faces: only cells that meet one can hold more than one region part.
  struct Box {
    Rational_point lo, hi;
  };
  std::vector<Box> slanted;
  for (const auto& f : faces) {
    const Vec n = polygon_normal(f.polygon);
    if ((n[0] == 0) + (n[1] == 0) + (n[2] == 0) != 1) continue;
    Box b{f.polygon[0], f.polygon[0]};
    for (const auto& p : f.polygon)
      for (std::size_t k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], p[k]), b.hi[k] = std::max(b.hi[k], p[k]);
    slanted.push_back(b);
  }
  auto region_at = [&](const Rational_point& p) -> int {
    for (std::size_t r = 0; r < regions.size(); ++r)
      if (side_of(regions[r], p) < 0) return static_cast<int>(r);
    return -1;
  };

  const auto too_many_elements = [&] {
    throw Limit_error("more than " + std::to_string(options.max_macro_elements) +
                      " macro-elements (raise --max-macro-elements)");
  };
  const auto& X = grid.lines;
  std::vector<Diagnostic> refused;
  for (std::size_t i = 0; i + 1 < X[0].size(); ++i)
    for (std::size_t j = 0; j + 1 < X[1].size(); ++j)
      for (std::size_t k = 0; k + 1 < X[2].size(); ++k) {
        const std::array<std::size_t, 3> index{i, j, k};
        Rational_point lo, hi;
        for (std::size_t a = 0; a < 3; ++a) lo[a] = X[a][index[a]], hi[a] = X[a][index[a] + 1];
        bool is_cut = false;
        for (const auto& b : slanted) {
          bool overlaps = true;
          for (std::size_t a = 0; a < 3; ++a) overlaps = overlaps && lo[a] < b.hi[a] && b.lo[a] < hi[a];
          is_cut = is_cut || overlaps;
        }
        auto physical = [&](const Rational_point& t) {
          Rational_point p;
          for (std::size_t a = 0; a < 3; ++a) p[a] = lo[a] + t[a] * (hi[a] - lo[a]);
          return p;
        };
        std::vector<Atom_mask> parts(regions.size(), 0);
        if (!is_cut) {
          const int r = region_at(physical({make_rational(1, 2), make_rational(1, 2), make_rational(1, 2)}));
          if (r >= 0) parts[static_cast<std::size_t>(r)] = full_atom_mask();
        } else {
          for (int atom = 0; atom < atom_count(); ++atom) {
            const int r = region_at(physical(atom_interior_point(atom)));
            if (r >= 0) parts[static_cast<std::size_t>(r)] |= Atom_mask{1} << atom;
          }
        }
        Lattice_box box{result.frame.corner(static_cast<std::int64_t>(i), static_cast<std::int64_t>(j), static_cast<std::int64_t>(k)),
                        result.frame.corner(static_cast<std::int64_t>(i + 1), static_cast<std::int64_t>(j + 1),
                                            static_cast<std::int64_t>(k + 1))};
        for (std::size_t r = 0; r < regions.size(); ++r) {
          if (parts[r] == 0) continue;
          const auto pieces = decompose(parts[r]);
          if (!pieces) {
            const Region& region = device.regions[r];
            refused.push_back({region.location, "E0601",
                               "region '" + region.name + "' cannot be fitted by bricks, prisms and pyramids in the "
                               "tensor cell [" + to_exact_string(lo[0]) + ", " + to_exact_string(hi[0]) + "] x [" +
                                   to_exact_string(lo[1]) + ", " + to_exact_string(hi[1]) + "] x [" +
                                   to_exact_string(lo[2]) + ", " + to_exact_string(hi[2]) +
                                   "]: its part of the cell (atoms 0x" + [&] {
                                     char hex[16];
                                     std::snprintf(hex, sizeof hex, "%06x", parts[r]);
                                     return std::string(hex);
                                   }() + ") is no union of macro-elements (e.g. a corner tetrahedron, Figure 4)"});
            continue;
          }
          for (const auto& [type, orientation] : *pieces) {
            if (result.elements.size() >= options.max_macro_elements) too_many_elements();
            result.elements.push_back({Element{type, static_cast<std::uint8_t>(orientation), box}, static_cast<std::uint32_t>(r)});
          }
        }
      }
  if (!refused.empty()) throw Device_error(std::move(refused));
  cut_bricks_along_neighbour_diagonals(result.elements);
  if (result.elements.size() > options.max_macro_elements) too_many_elements();
  return result;
}

}  // namespace metree
