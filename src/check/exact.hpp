#pragma once
// Exact geometric helpers shared by the checkers (internal). Everything is CGAL's exact predicates and
// constructions on metree::Kernel (Simple_cartesian<mpq_class>); nothing here rounds.
#include <CGAL/enum.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "metree/check.hpp"
#include "metree/kernel/vector.hpp"

namespace metree::check::detail {

/// |d2 - r2| / r2 (r2 > 0).
inline Rational relative_size(const Rational& squared_distance_to_centre, const Rational& squared_radius) {
  Rational difference = squared_distance_to_centre - squared_radius;
  if (difference < 0) difference = -difference;
  return difference / squared_radius;
}

inline const Rational_point& vertex(const Mesh& mesh, std::uint32_t cell, std::size_t local) {
  return mesh.points[mesh.cells[cell].vertices[local]];
}

/// The first four vertices (local numbers) of the cell that span a tetrahedron, in order of appearance.
std::optional<std::array<std::size_t, 4>> spanning_vertices(const Mesh& mesh, std::uint32_t cell);

/// A convex cell: its outward face planes (CGAL's positive side is outside). Only built for cells that
/// passed the convexity test of conformity (`is_convex_positive`).
std::vector<Plane_3> outward_planes(const Mesh& mesh, std::uint32_t cell);

/// Whether the cell is a strictly convex, positively oriented polyhedron with planar faces: every face's
/// quadrilateral vertices coplanar, and every vertex not on a face strictly inside the plane of each
/// consecutive vertex triple of that face (which also makes each face a convex polygon).
bool is_convex_positive(const Mesh& mesh, std::uint32_t cell);

/// -1 strictly inside, 0 on the boundary, +1 outside; `planes` from outward_planes.
int side_of_convex(const std::vector<Plane_3>& planes, const Point_3& p);

/// A cell's circumsphere, or why it has none (flat_cell, or the first vertex off the sphere through its
/// first four spanning vertices: not_cospherical). Defined in delaunay.cpp.
struct Cell_sphere {
  std::optional<Sphere> sphere;
  std::optional<Delaunay_violation> problem;
};
Cell_sphere cell_sphere(const Mesh& mesh, std::uint32_t cell);

/// The exact signed volume, without validating the mesh (conformity.cpp).
Rational signed_volume_of_valid(const Mesh& mesh, std::uint32_t cell);

/// Faces that share one vertex set, found by sorting (deterministic order: by sorted vertex list).
struct Face_group {
  std::vector<std::uint32_t> sorted_vertices;
  std::vector<Face_ref> faces;
};
std::vector<Face_group> group_faces(const Mesh& mesh);

/// "point 7 (x, y, z)".
std::string point_text(const Mesh& mesh, std::uint32_t point);

}  // namespace metree::check::detail
