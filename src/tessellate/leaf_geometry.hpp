#pragma once
// Private to the tessellate stage: the exact geometry of one leaf's point set. Points are small
// integers (Leaf_key), held as doubles that represent them exactly, and every decision is one of
// CGAL's filtered predicates (exact on such input). Indices are positions in the point list, and the
// list is sorted in the global lexicographic order, so that "the smallest vertex" means the same
// point in every leaf that has it.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <vector>

#include "metree/kernel/mesh.hpp"

namespace metree::tessellate::detail {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Epick::Point_3;

/// The Delaunay subdivision: each cell the sorted indices of a maximal set of cospherical points whose
/// sphere holds no point strictly inside. Cells sorted. \pre the points span 3-D space.
std::vector<std::vector<int>> delaunay_subdivision(const std::vector<Point>& points);

/// The faces of the convex hull of the points `cell` (all of them extreme, as for a Delaunay cell):
/// each a cycle counter-clockwise seen from outside, starting at its smallest index.
std::vector<std::vector<int>> hull_faces(const std::vector<Point>& points, const std::vector<int>& cell);

/// A final cell: its type and its vertices (indices) in Gmsh order, positively oriented.
struct Final_cell {
  Cell_type type;
  std::vector<int> vertices;
};

/// A Delaunay cell as final cells: whole when it is a tetrahedron, pyramid, prism or hexahedron
/// (by its faces), else cut by coning from its smallest vertex that lies on no quadrilateral and is the
/// smallest vertex of every polygon of five or more vertices through it; polygons of five or more
/// vertices are fanned from their smallest vertex. Empty when no vertex qualifies (a cube without one
/// corner, say): then no cut keeps every quadrilateral whole, and the leaf is not splittable.
std::vector<Final_cell> final_cells(const std::vector<Point>& points, const std::vector<int>& cell);

/// Whether final_cells' rule keeps the cell whole or cuts it under each of these numberings of the
/// points (ranks[k][i]: the number of point i in numbering k). "Smallest" follows the lattice order,
/// which a cube symmetry does not preserve: asked for the numberings of all 48 images of the leaf, this
/// says whether every image of the leaf can be cut, so that being splittable is a property of the
/// leaf's shape, not of its orientation (TESS-7).
bool cut_in_every_numbering(const std::vector<Point>& points, const std::vector<int>& cell,
                            const std::vector<std::vector<int>>& ranks);

}  // namespace metree::tessellate::detail
