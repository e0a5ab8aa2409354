#pragma once
// What the fast checkers compute once per mesh and share (internal): the points prepared for filtered
// exact predicates, an index over them, the faces grouped by vertex set, and per cell its spanning
// tetrahedron, whether its vertices are cospherical and whether it is convex and positive.
#include <cstdint>
#include <future>
#include <optional>
#include <vector>

#include "enclosure_tree.hpp"
#include "exact.hpp"
#include "metree/kernel/predicates.hpp"

namespace metree::check::detail {

struct Cell_shape {
  std::array<std::uint32_t, 4> span{};  ///< point indices of the first four vertices that span a tetrahedron
  bool spans = false;
  int orientation = 0;       ///< the sign of orientation(span): the inside of its sphere is this side
  bool cospherical = false;  ///< every vertex on the sphere through span (only when it spans)
  bool convex = false;       ///< is_convex_positive
};

class Mesh_geometry {
 public:
  /// \pre validate_mesh(mesh) passed. `threads` 0: one per core.
  Mesh_geometry(const Mesh& mesh, unsigned threads);

  const Mesh& mesh;
  const unsigned threads;
  const predicates::Point_set points;
  const std::vector<Cell_shape> cells;
  const Enclosure_tree point_tree;
  const std::vector<Face_group> faces;

  /// The exact circumsphere of cell c (which must span and be cospherical).
  Sphere exact_circumsphere(std::uint32_t c) const;
  /// A box holding the circumsphere of cell c (which must span and be cospherical).
  predicates::Box circumsphere_box(std::uint32_t c) const;
  /// A box holding the circumcentre of cell c (which must span and be cospherical).
  predicates::Box circumcentre_box(std::uint32_t c, const predicates::Circumcentre& centre) const;
  /// A box holding the diametral sphere of a face whose first three vertices are not collinear.
  predicates::Box diametral_sphere_box(const std::vector<std::uint32_t>& face) const;
  /// The enclosure of a cell's vertices.
  predicates::Box cell_box(std::uint32_t c) const;
  /// Whether point p lies in the closed convex cell c (\pre cells[c].convex).
  bool holds_point(std::uint32_t c, std::uint32_t p) const;
  /// Whether the circumcentre lies in the closed convex cell c (\pre cells[c].convex).
  bool holds_circumcentre(std::uint32_t c, const predicates::Circumcentre& centre) const;

 private:
  Mesh_geometry(const Mesh& mesh, unsigned threads, std::future<std::vector<Face_group>> grouping);
};

/// The reference's check_partly_covered_faces on the filtered predicates (covered_faces.cpp).
void check_partly_covered_faces(const Mesh_geometry& geometry, const std::vector<bool>& valid, Conformity_report& report);

// The fast checkers on shared geometry; check_mesh builds it once for all four.
Conformity_report conformity_violations(const Mesh_geometry& geometry, const Conformity_options& options);
Delaunay_report delaunay_violations(const Mesh_geometry& geometry);
Theorem_4_report theorem_4_violations(const Mesh_geometry& geometry);
Voronoi_report voronoi_vertices_outside(const Mesh_geometry& geometry);

}  // namespace metree::check::detail
