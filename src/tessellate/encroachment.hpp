#pragma once
// Private to the tessellate stage: the spheres of a leaf that reach across the outside of the domain.
//
// Algorithm 3 decides every leaf on its own points (Definition 6), and Theorem 8 joins well-shaped leaves
// that meet face to face into a Delaunay mesh. Where the domain is not convex, a sphere of a leaf on the
// boundary can bulge through the outside of the domain onto another leaf that is no neighbour of it: a
// slanted oxide face whose diametral sphere holds a point on the face of a box across the empty half of
// the oxide's cell. No leaf sees that point, so the rule that settles it is global: such a leaf is
// refined until its spheres have shrunk past the point (the point lies at a positive distance from the
// leaf, so this ends).
#include <string>
#include <vector>

#include "metree/tessellate.hpp"

namespace metree::tessellate::detail {

/// The leaves (sorted, once each) that own a boundary face (a face of exactly one cell) whose diametral
/// sphere holds a mesh point strictly inside, or a cell whose circumsphere does - looked at on the cells
/// of leaves with a boundary face, where Theorem 8's argument does not reach. cell_leaf[c] is the leaf
/// of mesh.cells[c]. Exact: boxes of doubles that enclose the spheres only preselect the points; each
/// decision is one of the kernel's exact predicates (include/metree/kernel/predicates.hpp). The tests run
/// on `threads` threads (0: one per core); the result does not depend on their number.
std::vector<forest::Node_index> leaves_encroached_across_the_boundary(const Mesh& mesh,
                                                                      const std::vector<forest::Node_index>& cell_leaf,
                                                                      unsigned threads);

/// The forest's leaves with their keys and edge table, as the caller has them for the forest as it is.
struct Known_leaves {
  const std::vector<forest::Node_index>& leaves;  // forest.leaves()
  const std::vector<Leaf_key>& keys;              // leaf_keys(forest, frame, leaves)
  const Leaf_edge_table& edges;                   // of those leaves and keys
};

/// assemble_mesh on what the caller knows already, also giving the leaf of every cell; `threads` as
/// assemble_mesh's.
Mesh assemble_leaves(const forest::Forest& forest, const Lattice_frame& frame, Tessellation_cache& cache,
                     const Known_leaves& known, std::vector<std::string> region_names, Tessellation_counts* counts,
                     std::vector<forest::Node_index>* cell_leaf, unsigned threads);

}  // namespace metree::tessellate::detail
