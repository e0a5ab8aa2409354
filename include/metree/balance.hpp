#pragma once
// Make_Irregular_Leaves_Splittable, first half: Algorithm 2 of Section 4.4.1 makes a mixed element
// forest 1-irregular (Definition 5: no leaf edge is bisected more than once).
//
// A leaf edge pq is bisected more than once when its midpoint m is in the point table and the midpoint
// of pm or of mq is too. Such a leaf is refined across the axes parallel to its offending edges (both
// axes of a face diagonal, all three of a space diagonal), closed by Forest::refine.
//
// Two implementations of Algorithm 2 that produce the identical forest (docs/balance.md gives the argument):
//   balance_reference  Algorithm 2 as printed: full passes over the leaves until a pass splits nothing,
//                      with the reference leaf check.
//   balance            a work list: after a split only the leaves that hold one of its new points are
//                      checked again (found by Forest::leaves_meeting); close to linear in the leaves.
// and balance_synchronous, an order-independent variant (see there), likewise with its reference.
#include <cstddef>
#include <vector>

#include "metree/forest/forest.hpp"

namespace metree::balance {

struct Balance_statistics {
  /// balance_reference: full passes, the last of which splits nothing.
  /// balance: rounds of the work list, each the leaves queued during the previous round.
  std::size_t passes = 0;
  std::size_t leaf_checks = 0;  // leaves whose edges were examined
  std::size_t splits = 0;       // leaves refined
};

/// The interior quarter positions of a leaf face: 4 P = 4 A + s (B - A) + t (L - A) for the face's
/// first, second and last vertices A, B, L, with s, t in 1..3 except the centre (rectangles) or
/// s + t <= 3 (triangles); those that are lattice points. `axes` are the axes the face extends along.
struct Face_quarter_points {
  element::Axis_set axes;
  std::vector<Lattice_point> points;
};
std::vector<Face_quarter_points> face_quarter_points(const element::Element& element);

/// The global axes across which Algorithm 2 refines this leaf (probe positions tabulated per type and
/// orientation; equal to overrefined_edge_axes_reference): the union of the axes of its edges that
/// are bisected more than once according to the forest's point table, and of its faces that carry a
/// point of the table at an interior quarter position; empty when the leaf is 1-irregular in this sense.
///
/// The face rule extends Definition 5 (docs/balance.md, "Faces"): with edges alone, a leaf prism next
/// to a refined prism across their diagonal face can carry a point inside that face, on the line where
/// the neighbour's brick child touches the diagonal, without any point on its own edges; the leaf's
/// point set of Definition 6 would then miss a vertex of its neighbours.
element::Axis_set overrefined_edge_axes(const forest::Forest& forest, forest::Node_index leaf);
/// The same verdict computed as it is defined: the leaf's vertices, its edges' midpoints and quarter
/// points by lattice_midpoint, its faces' points by face_quarter_points.
element::Axis_set overrefined_edge_axes_reference(const forest::Forest& forest, forest::Node_index leaf);

/// Algorithm 2 with a work list. \throws Limit_error (the forest then partly balanced) when a split
/// would exhaust the lattice resolution.
Balance_statistics balance(forest::Forest& forest);

/// Algorithm 2 verbatim: repeated traversals of all leaves in depth-first order, each leaf judged by
/// overrefined_edge_axes_reference. \throws Limit_error as balance.
Balance_statistics balance_reference(forest::Forest& forest);

/// A variant that does not depend on the order of the leaves: each pass first decides for every leaf on
/// the point table as it was at the start of the pass, then splits them all (a Jacobi sweep instead of
/// Algorithm 2's Gauss-Seidel sweep). Algorithm 2's result depends on the traversal order, because a
/// leaf that sees two over-refined edges at once splits across both axes while one that sees them one
/// after the other may split only some children the second time; this variant therefore commutes with
/// the cube symmetries, balance and balance_reference do not. After the first pass only the children of
/// the last pass's splits and the leaves holding their new points are decided again, which changes
/// leaf_checks only. Each pass's decisions are made on `threads` threads (0: one per core); the forest
/// does not depend on their number. \throws Limit_error as balance.
Balance_statistics balance_synchronous(forest::Forest& forest, unsigned threads = 1);

/// balance_synchronous when only some leaves can be over-refined: its first pass decides for
/// `candidates` only. \pre every leaf not among them passes the leaf check (overrefined_edge_axes is
/// empty), as after a balance followed by changes whose new leaves and whose leaves holding new points
/// are the candidates (a leaf's verdict depends only on the points on its own boundary). Then the first
/// pass splits what the full one would, and the forest, passes and splits are balance_synchronous's.
Balance_statistics balance_synchronous(forest::Forest& forest, std::vector<forest::Node_index> candidates,
                                       unsigned threads = 1);

/// balance_synchronous as stated: every pass decides for all leaves, by overrefined_edge_axes_reference.
/// The same forest, passes and splits as balance_synchronous. \throws Limit_error as balance.
Balance_statistics balance_synchronous_reference(forest::Forest& forest);

/// The checker, independent of both: every leaf edge of the forest carries at most one midpoint in the
/// point table. Returns the leaves that violate it (empty when the forest is 1-irregular).
std::vector<forest::Node_index> overrefined_leaves(const forest::Forest& forest);

}  // namespace metree::balance
