// The reference check_mesh: every reference checker, in the order of check_mesh.
#include "metree/check/reference.hpp"

namespace metree::check::reference {

Check_report check_mesh(const Mesh& mesh, const Conformity_options& options) {
  Check_report report;
  report.conformity = reference::conformity_violations(mesh, options);
  report.delaunay = reference::delaunay_violations(mesh);
  report.theorem_4 = reference::theorem_4_violations(mesh);
  report.voronoi = reference::voronoi_vertices_outside(mesh);
  return report;
}

}  // namespace metree::check::reference
