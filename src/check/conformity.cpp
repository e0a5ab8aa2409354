// Conformity, fast (docs/check.md): the per-cell tests (convex and positive, exact volumes) and the
// hanging points run in parallel on the filtered predicates; the exact volume sums are integers on the
// points' lattice; the partly covered faces in covered_faces.cpp. The tests on vertex sets are shared
// with the reference (faces.cpp).
#include <algorithm>
#include <map>
#include <numeric>

#include "mesh_geometry.hpp"
#include "metree/kernel/errors.hpp"
#include "parallel.hpp"

namespace metree::check {

namespace detail {

namespace {

/// Lexicographic order of exact coordinates, ties by index: the order of the reference's stable sort.
void check_duplicate_points(const Mesh_geometry& geometry, Conformity_report& report) {
  std::vector<std::uint32_t> order(geometry.mesh.points.size());
  std::iota(order.begin(), order.end(), 0u);
  const auto compare = [&](std::uint32_t a, std::uint32_t b) {
    for (std::size_t axis = 0; axis < 3; ++axis)
      if (const CGAL::Comparison_result c = geometry.points.compare(a, b, axis); c != CGAL::EQUAL) return c;
    return CGAL::EQUAL;
  };
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return compare(a, b) == CGAL::SMALLER; });
  for (std::size_t i = 1; i < order.size(); ++i)
    if (compare(order[i], order[i - 1]) == CGAL::EQUAL) {
      Conformity_violation v = violation(Conformity_problem::duplicate_point);
      v.point = std::max(order[i], order[i - 1]);
      v.other_point = std::min(order[i], order[i - 1]);
      report.violations.push_back(v);
    }
}

struct Cells_part {
  std::vector<Conformity_violation> violations;
  std::map<std::uint32_t, predicates::Point_set::Volume_sum> six_volumes;  // per region
};

/// The reference's classification of a cell that is not convex and positive (rare: rationals).
Conformity_violation invalid_cell(const Mesh& mesh, std::uint32_t c) {
  const Rational volume = signed_volume_of_valid(mesh, c);
  Conformity_problem problem = Conformity_problem::non_convex_cell;
  if (has_repeated_vertex(mesh.cells[c]) || volume == 0) problem = Conformity_problem::flat_cell;
  else if (volume < 0) problem = Conformity_problem::inverted_cell;
  else if (has_non_planar_face(mesh, c)) problem = Conformity_problem::non_planar_face;
  Conformity_violation v = violation(problem);
  v.cells = {c};
  v.actual = volume;
  return v;
}

/// Six times the signed volume of cell c by the divergence theorem over its faces, as
/// signed_volume_of_valid computes it.
void add_six_volume(const Mesh& mesh, std::uint32_t c, predicates::Point_set::Volume_sum& sum) {
  const std::vector<std::uint32_t>& v = mesh.cells[c].vertices;
  for (const Local_face& face : cell_faces(mesh.cells[c].type))
    for (std::size_t k = 1; k + 1 < face.size; ++k) sum.add(v[0], v[face.vertices[0]], v[face.vertices[k]], v[face.vertices[k + 1]]);
}

/// Per cell: convex and positive, or the reason why not; the exact volume sums. Returns the valid cells.
std::vector<bool> check_cells(const Mesh_geometry& geometry, Conformity_report& report) {
  const Mesh& mesh = geometry.mesh;
  std::vector<char> valid(mesh.cells.size(), 0);  // not vector<bool>: threads write neighbouring entries
  std::vector<Cells_part> parts =
      parallel_chunks<Cells_part>(mesh.cells.size(), geometry.threads, [&](std::size_t begin, std::size_t end) {
        Cells_part part;
        for (auto c = static_cast<std::uint32_t>(begin); c < end; ++c) {
          auto found = part.six_volumes.find(mesh.cells[c].region);
          if (found == part.six_volumes.end()) found = part.six_volumes.emplace(mesh.cells[c].region, geometry.points).first;
          add_six_volume(mesh, c, found->second);
          valid[c] = !has_repeated_vertex(mesh.cells[c]) && geometry.cells[c].convex;
          if (!valid[c]) part.violations.push_back(invalid_cell(mesh, c));
        }
        return part;
      });
  std::map<std::uint32_t, predicates::Point_set::Volume_sum> six_volumes;
  for (Cells_part& part : parts) {
    report.violations.insert(report.violations.end(), part.violations.begin(), part.violations.end());
    for (auto& [region, sum] : part.six_volumes) {
      auto found = six_volumes.find(region);
      if (found == six_volumes.end()) six_volumes.emplace(region, std::move(sum));
      else found->second.add(sum);
    }
  }
  for (const auto& [region, sum] : six_volumes) {
    report.region_volumes[region] = sum.value() / 6;
    report.total_volume += report.region_volumes[region];
  }
  return std::vector<bool>(valid.begin(), valid.end());
}

std::vector<Conformity_violation> hanging_points_of(const Mesh_geometry& geometry, std::uint32_t c) {
  const std::vector<std::uint32_t>& vertices = geometry.mesh.cells[c].vertices;
  std::vector<std::uint32_t> hanging;
  geometry.point_tree.visit_box(geometry.cell_box(c), [&](std::uint32_t p) {
    if (std::find(vertices.begin(), vertices.end(), p) == vertices.end() && geometry.holds_point(c, p)) hanging.push_back(p);
  });
  std::sort(hanging.begin(), hanging.end());
  std::vector<Conformity_violation> found;
  for (std::uint32_t p : hanging) {
    Conformity_violation v = violation(Conformity_problem::hanging_point);
    v.cells = {c};
    v.point = p;
    found.push_back(v);
  }
  return found;
}

void check_hanging_points(const Mesh_geometry& geometry, const std::vector<bool>& valid, Conformity_report& report) {
  const std::vector<Conformity_violation> found = parallel_concatenation<Conformity_violation>(
      geometry.mesh.cells.size(), geometry.threads, [&](std::size_t c) {
        return valid[c] ? hanging_points_of(geometry, static_cast<std::uint32_t>(c)) : std::vector<Conformity_violation>{};
      });
  report.violations.insert(report.violations.end(), found.begin(), found.end());
}

}  // namespace

Conformity_report conformity_violations(const Mesh_geometry& geometry, const Conformity_options& options) {
  Conformity_report report;
  check_duplicate_points(geometry, report);
  const std::vector<bool> valid = check_cells(geometry, report);
  check_shared_faces(geometry.mesh, geometry.faces, report);
  check_hanging_points(geometry, valid, report);
  check_partly_covered_faces(geometry, valid, report);
  check_declared_faces(geometry.mesh, geometry.faces, report);
  check_volumes(options, report);
  return report;
}

}  // namespace detail

Conformity_report conformity_violations(const Mesh& mesh, const Conformity_options& options, unsigned threads) {
  validate_mesh(mesh);
  return detail::conformity_violations(detail::Mesh_geometry(mesh, threads), options);
}

bool is_conforming(const Mesh& mesh, const Conformity_options& options) { return conformity_violations(mesh, options).ok(); }

}  // namespace metree::check
