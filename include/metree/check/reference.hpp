#pragma once
// The reference checkers: the same reports as metree::check's, computed the simple way - every predicate
// in GMP rationals through CGAL's Simple_cartesian<mpq_class>, global queries on an exact box hierarchy,
// one thread. They are slow and obvious on purpose: the fast checkers (check.hpp) are tested against
// them (tests/check/fast_reference_properties.cpp, fuzz/check_fuzzer.cpp), as p4est tests its fast
// routines against their slow `_D` twins.
#include "metree/check.hpp"

namespace metree::check::reference {

Delaunay_report delaunay_violations(const Mesh& mesh);
Theorem_4_report theorem_4_violations(const Mesh& mesh);
Conformity_report conformity_violations(const Mesh& mesh, const Conformity_options& options = {});
Voronoi_report voronoi_vertices_outside(const Mesh& mesh);
Check_report check_mesh(const Mesh& mesh, const Conformity_options& options = {});

}  // namespace metree::check::reference
