// Voronoi vertices outside their region, fast: a cell's circumcentre is located first in the cell itself,
// then in the convex cells whose enclosures meet a box holding the centre, each decided by the filtered
// orientation of the circumcentre against the cell's face planes. The exact centre is built only for a
// violation, to report it.
#include <algorithm>

#include "mesh_geometry.hpp"
#include "parallel.hpp"

namespace metree::check {

namespace detail {

namespace {

struct Voronoi_part {
  std::vector<Voronoi_violation> violations;
  std::size_t cells_without_circumsphere = 0;
};

std::vector<predicates::Box> cell_boxes(const Mesh_geometry& geometry) {
  std::vector<predicates::Box> boxes;
  boxes.reserve(geometry.mesh.cells.size());
  for (std::uint32_t c = 0; c < geometry.mesh.cells.size(); ++c) boxes.push_back(geometry.cell_box(c));
  return boxes;
}

/// Nothing when the circumcentre of c lies in a closed cell of its region; otherwise the violation.
std::optional<Voronoi_violation> outside(const Mesh_geometry& geometry, const Enclosure_tree& cells, std::uint32_t c) {
  const Cell_shape& shape = geometry.cells[c];
  const predicates::Circumcentre centre(geometry.points, shape.span);
  if (shape.convex && geometry.holds_circumcentre(c, centre)) return std::nullopt;
  std::vector<std::uint32_t> holders;
  cells.visit_box(geometry.circumcentre_box(c, centre), [&](std::uint32_t d) {
    if (geometry.cells[d].convex && geometry.holds_circumcentre(d, centre)) holders.push_back(d);
  });
  std::sort(holders.begin(), holders.end());
  const Mesh& mesh = geometry.mesh;
  if (std::any_of(holders.begin(), holders.end(), [&](std::uint32_t d) { return mesh.cells[d].region == mesh.cells[c].region; }))
    return std::nullopt;
  Voronoi_violation v{c, geometry.points.circumcentre(shape.span), std::nullopt};
  if (!holders.empty()) v.found_in_cell = holders.front();
  return v;
}

}  // namespace

Voronoi_report voronoi_vertices_outside(const Mesh_geometry& geometry) {
  const Enclosure_tree cells(cell_boxes(geometry));
  const std::vector<Voronoi_part> parts = parallel_chunks<Voronoi_part>(
      geometry.mesh.cells.size(), geometry.threads, [&](std::size_t begin, std::size_t end) {
        Voronoi_part part;
        for (std::size_t c = begin; c < end; ++c) {
          const Cell_shape& shape = geometry.cells[c];
          if (!shape.spans || !shape.cospherical) {
            ++part.cells_without_circumsphere;
            continue;
          }
          if (auto v = outside(geometry, cells, static_cast<std::uint32_t>(c))) part.violations.push_back(std::move(*v));
        }
        return part;
      });
  Voronoi_report report;
  for (const Voronoi_part& part : parts) {
    report.violations.insert(report.violations.end(), part.violations.begin(), part.violations.end());
    report.cells_without_circumsphere += part.cells_without_circumsphere;
  }
  return report;
}

}  // namespace detail

Voronoi_report voronoi_vertices_outside(const Mesh& mesh, unsigned threads) {
  validate_mesh(mesh);
  return detail::voronoi_vertices_outside(detail::Mesh_geometry(mesh, threads));
}

}  // namespace metree::check
