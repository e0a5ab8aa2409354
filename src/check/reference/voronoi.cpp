// Voronoi vertices outside their region. For a Delaunay mesh the Voronoi vertices are the cells'
// circumcentres; the box method integrates each region's control volumes over that region's cells, so a
// cell's circumcentre must lie in the closed union of the cells of its own region (Definition 4 (ii) per
// region polyhedron). Located exactly: the cell itself first (the common case), then every valid convex
// cell whose bounding box holds the centre, found through the exact box hierarchy.
#include <algorithm>

#include "box_tree.hpp"
#include "../exact.hpp"
#include "metree/check/reference.hpp"

namespace metree::check::reference {

Voronoi_report voronoi_vertices_outside(const Mesh& mesh) {
  validate_mesh(mesh);
  Voronoi_report report;
  std::vector<bool> convex(mesh.cells.size());
  std::vector<detail::Box> boxes;
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c) {
    convex[c] = detail::is_convex_positive(mesh, c);
    std::vector<Rational_point> corners;
    for (std::uint32_t v : mesh.cells[c].vertices) corners.push_back(mesh.points[v]);
    boxes.push_back(detail::bounding_box(corners));
  }
  const detail::Box_tree cells(std::move(boxes));

  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c) {
    const detail::Cell_sphere sphere = detail::cell_sphere(mesh, c);
    if (!sphere.sphere) {
      ++report.cells_without_circumsphere;
      continue;
    }
    const Rational_point& centre = sphere.sphere->centre;
    const Point_3 point = to_point_3(centre);
    if (convex[c] && detail::side_of_convex(detail::outward_planes(mesh, c), point) <= 0) continue;
    std::vector<std::uint32_t> holders;  // convex cells holding the centre
    cells.visit_point(centre, [&](std::uint32_t d) {
      if (convex[d] && detail::side_of_convex(detail::outward_planes(mesh, d), point) <= 0) holders.push_back(d);
    });
    std::sort(holders.begin(), holders.end());
    const bool in_region = std::any_of(holders.begin(), holders.end(),
                                       [&](std::uint32_t d) { return mesh.cells[d].region == mesh.cells[c].region; });
    if (in_region) continue;
    Voronoi_violation v{c, centre, std::nullopt};
    if (!holders.empty()) v.found_in_cell = holders.front();
    report.violations.push_back(v);
  }
  return report;
}

}  // namespace metree::check::reference
