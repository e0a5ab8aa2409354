#pragma once
// Assemble_Voronoi_Surfaces (Algorithm 1, Section 4.5): the box-method data of a Delaunay mesh, exactly
// (docs/voronoi.md).
//
// For every mesh edge ij and region R, the coupling lambda_ij^R = |the part in R of the Voronoi face of
// ij| / |p_j - p_i|; for every point i and region R it touches, the volume V_i^R of the part in R of
// its Voronoi box. Both are exact rationals: the Voronoi face lies in the plane normal to e = p_j - p_i,
// so its area over |e| is (vector area . e) / |e|^2, with no square root (../shared/notes/geometry.md).
//
// The paper assembles leaf by leaf ("each leaf is considered a grid per se"); this stage assembles cell
// by cell, which gives the same sums: a leaf's surfaces are the sums over its cells. Each cell K of the
// mesh contributes, for each of its edges ij and each of the two faces F of K that contain ij, the
// signed triangle (m, c_F, c_K) - m the midpoint of ij, c_F and c_K the circumcentres of F and K - which
// lies in the bisector plane of ij. Signed: positive when c_F lies on F's side of ij and c_K on K's side
// of F, so that pieces of circumcentres outside their cells cancel against their neighbours'.
// V_i^R = sum_j lambda_ij^R |e_ij|^2 / 6: the box is a union of pyramids with apex p_i over the face
// pieces (height |e_ij| / 2); its parts on the faces of the cells lie in planes through p_i and add no
// volume.
//
// On an admissible mesh (Definitions 3, 4, 6: every cell's circumsphere empty, no Voronoi vertex outside
// its region) these are the Voronoi diagram of all mesh points cut to each region, every lambda >= 0
// and every V > 0; tests/voronoi checks this against CGAL's global Delaunay triangulation.
//
// The computation runs on the points' integer lattice with fixed-width integers whose bit bounds are
// derived in docs/voronoi.md, and divides once per result; meshes off a small lattice go to
// voronoi::reference (metree/voronoi/reference.hpp), whose rationals it returns exactly.
#include <cstdint>

#include "metree/kernel/box_data.hpp"
#include "metree/kernel/mesh.hpp"

namespace metree::voronoi {

/// The box-method data of `mesh`, in Box_data's sort orders; deterministic, no global state.
/// - couplings: one row per (edge of a cell of region R, R) whose coupling is not zero. Only edges of
///   cells count; a quadrilateral's diagonals are not edges (their Voronoi faces have zero area).
/// - degenerate_edges: the (edge, region) pairs whose coupling is exactly zero: a degenerate Voronoi face,
///   e.g. an edge whose cells' circumcentres and faces' circumcentres all coincide with its midpoint.
/// - volumes: one row per (point, region R) for every point that is a vertex of a cell of R.
/// Negative couplings and non-positive volumes are kept as computed: they mean the mesh is not
/// admissible, which is for the checkers to report.
/// \throws Input_error when a cell's vertex index is out of range, its vertex count is wrong for its type,
///         its vertices span no tetrahedron or do not lie on one sphere (the formulas need a circumcentre).
/// The cells' pieces are summed on `threads` threads (0: one per core); the data does not depend on it.
Box_data assemble_voronoi_surfaces(const Mesh& mesh, unsigned threads = 1);

}  // namespace metree::voronoi
