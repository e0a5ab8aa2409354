// Voronoi vertices outside their region, fast: a cell's circumcentre is located first by walking from the
// cell itself through the face the centre lies beyond, at most max_walk steps; a cell of the same region
// that holds it settles the question. Otherwise (the walk leaves the mesh, meets a non-convex cell or a
// cell of another region, or is too long) every convex cell whose enclosure meets a box holding the
// centre is asked, as the reference asks every cell. Each test is the filtered orientation of the
// circumcentre against a face plane. The exact centre is built only for a violation, to report it.
#include <algorithm>
#include <limits>

#include "mesh_geometry.hpp"
#include "parallel.hpp"

namespace metree::check {

namespace detail {

namespace {

constexpr int max_walk = 32;
constexpr std::uint32_t no_neighbour = std::numeric_limits<std::uint32_t>::max();

/// The cell across each face of exactly two cells: neighbours[6 c + local face] (6: the most faces).
std::vector<std::uint32_t> face_neighbours(const Mesh_geometry& geometry) {
  std::vector<std::uint32_t> neighbours(6 * geometry.mesh.cells.size(), no_neighbour);
  for (const Face_group& group : geometry.faces)
    if (group.faces.size() == 2) {
      neighbours[6 * std::size_t{group.faces[0].cell} + group.faces[0].local_face] = group.faces[1].cell;
      neighbours[6 * std::size_t{group.faces[1].cell} + group.faces[1].local_face] = group.faces[0].cell;
    }
  return neighbours;
}

/// Whether walking from c towards its circumcentre reaches a cell of c's region that holds it.
bool walk_finds_holder_in_region(const Mesh_geometry& geometry, const std::vector<std::uint32_t>& neighbours, std::uint32_t c,
                                 const predicates::Circumcentre& centre) {
  const Mesh& mesh = geometry.mesh;
  std::uint32_t d = c;
  for (int step = 0; step < max_walk && geometry.cells[d].convex; ++step) {
    const auto faces = cell_faces(mesh.cells[d].type);
    std::size_t beyond = faces.size();
    for (std::size_t f = 0; f < faces.size() && beyond == faces.size(); ++f) {
      const std::vector<std::uint32_t>& v = mesh.cells[d].vertices;
      if (centre.orientation(v[faces[f].vertices[0]], v[faces[f].vertices[1]], v[faces[f].vertices[2]]) == CGAL::POSITIVE) beyond = f;
    }
    if (beyond == faces.size()) return mesh.cells[d].region == mesh.cells[c].region;  // d holds it
    d = neighbours[6 * std::size_t{d} + beyond];
    if (d == no_neighbour) return false;
  }
  return false;
}

struct Walk_part {
  std::vector<std::uint32_t> unsettled;  ///< cells whose walk settled nothing
  std::size_t cells_without_circumsphere = 0;
};

std::vector<predicates::Box> cell_boxes(const Mesh_geometry& geometry) {
  std::vector<predicates::Box> boxes;
  boxes.reserve(geometry.mesh.cells.size());
  for (std::uint32_t c = 0; c < geometry.mesh.cells.size(); ++c) boxes.push_back(geometry.cell_box(c));
  return boxes;
}

/// Nothing when the circumcentre of c lies in a closed cell of its region; otherwise the violation.
/// The reference's question, asked of every convex cell whose box may hold the centre of c.
std::optional<Voronoi_violation> outside(const Mesh_geometry& geometry, const Enclosure_tree& cells, std::uint32_t c) {
  const Cell_shape& shape = geometry.cells[c];
  const predicates::Circumcentre centre(geometry.points, shape.span);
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
  const std::vector<std::uint32_t> neighbours = face_neighbours(geometry);
  const std::vector<Walk_part> walks = parallel_chunks<Walk_part>(
      geometry.mesh.cells.size(), geometry.threads, [&](std::size_t begin, std::size_t end) {
        Walk_part part;
        for (auto c = static_cast<std::uint32_t>(begin); c < end; ++c) {
          const Cell_shape& shape = geometry.cells[c];
          if (!shape.spans || !shape.cospherical) ++part.cells_without_circumsphere;
          else if (!walk_finds_holder_in_region(geometry, neighbours, c, predicates::Circumcentre(geometry.points, shape.span)))
            part.unsettled.push_back(c);
        }
        return part;
      });
  Voronoi_report report;
  std::vector<std::uint32_t> unsettled;
  for (const Walk_part& part : walks) {
    unsettled.insert(unsettled.end(), part.unsettled.begin(), part.unsettled.end());
    report.cells_without_circumsphere += part.cells_without_circumsphere;
  }
  if (unsettled.empty()) return report;
  const Enclosure_tree cells(cell_boxes(geometry));  // only for the few cells the walks left
  report.violations = parallel_concatenation<Voronoi_violation>(unsettled.size(), geometry.threads, [&](std::size_t k) {
    auto v = outside(geometry, cells, unsettled[k]);
    return v ? std::vector<Voronoi_violation>{*v} : std::vector<Voronoi_violation>{};
  });
  return report;
}

}  // namespace detail

Voronoi_report voronoi_vertices_outside(const Mesh& mesh, unsigned threads) {
  validate_mesh(mesh);
  return detail::voronoi_vertices_outside(detail::Mesh_geometry(mesh, threads));
}

}  // namespace metree::check
