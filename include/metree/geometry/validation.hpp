#pragma once
// Validation of a device before any meshing (Section 4.2): every violation of the accepted class of
// geometries is reported as a Diagnostic with a stable code (docs/geometry.md lists them all).
//
// Every decision is exact (GMP rationals; CGAL's exact predicates on metree::Kernel); nothing uses a
// tolerance. The checks, per region: names, shape parameters, polygons (extrusions and the faces of
// polyhedra) simple and of non-zero area, polyhedra closed, manifold, consistently and outward oriented,
// of positive volume and without self-intersection, every face fit for bricks, prisms and pyramids (its
// normal has a zero component); then, between regions, no overlap in a volume.
#include <cstddef>
#include <vector>

#include "metree/geometry/device.hpp"

namespace metree::geometry {

/// Size limits that keep validation bounded (diagnostic E0111 when exceeded).
inline constexpr std::size_t max_device_regions = 1000;
inline constexpr std::size_t max_shape_vertices = 1000;  // per polygon or polyhedron
inline constexpr std::size_t max_polyhedron_faces = 1000;
/// The overlap test of two non-convex regions splits their common bounding box into at most this many
/// convex cells (diagnostic E0502 when exceeded).
inline constexpr std::size_t max_overlap_cells = 1024;

/// Every problem of `device`, in region order (an empty list means the device is valid). Overlaps are
/// only checked between regions that have no problem of their own.
std::vector<Diagnostic> validate_device(const Device& device);

/// Whether `name` matches [A-Za-z0-9_.-]+.
bool is_valid_name(const std::string& name);

}  // namespace metree::geometry
