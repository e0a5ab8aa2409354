#pragma once
// Two exact constructions on the regions of a device, used by the writers and by shrinking
// (docs/generate.md): the convex hull of a region's vertices, and the check that the regions' faces
// conform (two faces that share a piece of a plane are the same face).
#include <optional>
#include <vector>

#include "metree/geometry/device.hpp"

namespace metree::generate::detail {

/// The convex polyhedron of `points` with faces counter-clockwise seen from outside, indexing `points`
/// in their order; nothing when the points are coplanar or one of them is no vertex of their hull
/// (inside it, or inside one of its faces or edges: metree takes no such polyhedron vertex).
std::optional<geometry::Polyhedron_shape> convex_hull(const std::vector<Rational_point>& points);

/// \throws std::logic_error naming both regions when a face of one region and a face of another share
///         a piece of a plane of positive area without having the same corners.
void require_conforming_faces(const geometry::Device& device);

}  // namespace metree::generate::detail
