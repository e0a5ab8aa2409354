// The conformity tests on vertex sets, shared by the fast checker and the reference: faces of three or
// more cells, faces run through the same way twice, declared faces that no cell has, and the volume
// sums. They decide on vertex indices and exact sums only, so they are the same code for both
// (docs/check.md).
#include <algorithm>

#include "exact.hpp"

namespace metree::check::detail {

namespace {

/// The cyclic vertex sequence rotated to start at its smallest vertex.
Face_cycle canonical_cycle(Face_cycle cycle) {
  std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
  return cycle;
}

/// Two faces with one vertex set must run through it in opposite directions: B is A reversed.
bool opposite_cycles(const Face_cycle& a, const Face_cycle& b) {
  const Face_cycle reversed(b.rbegin(), b.rend());
  return canonical_cycle(a) == canonical_cycle(reversed);
}

}  // namespace

void check_shared_faces(const Mesh& mesh, const std::vector<Face_group>& groups, Conformity_report& report) {
  for (const Face_group& group : groups) {
    if (group.faces.size() >= 3) {
      Conformity_violation v = violation(Conformity_problem::face_shared_by_many);
      for (const Face_ref& f : group.faces) v.cells.push_back(f.cell);
      v.faces.assign(group.faces.begin(), group.faces.end());
      report.violations.push_back(v);
    } else if (group.faces.size() == 2 &&
               !opposite_cycles(face_cycle(mesh, group.faces[0]), face_cycle(mesh, group.faces[1]))) {
      Conformity_violation v = violation(Conformity_problem::face_orientation_mismatch);
      v.cells = {group.faces[0].cell, group.faces[1].cell};
      v.faces.assign(group.faces.begin(), group.faces.end());
      report.violations.push_back(v);
    }
  }
}

/// Every face the file declares (Mesh::surfaces) must be a face of a cell: otherwise the mesh does not
/// keep a facet its own file says it keeps.
void check_declared_faces(const Mesh& mesh, const std::vector<Face_group>& groups, Conformity_report& report) {
  for (std::uint32_t f = 0; f < mesh.surfaces.size(); ++f) {
    // The groups are sorted by key; a declared face of more than four vertices is no face of a cell.
    const std::vector<std::uint32_t>& vertices = mesh.surfaces[f].vertices;
    if (vertices.size() <= 4) {
      const auto key = face_key(vertices);
      const auto found = std::lower_bound(groups.begin(), groups.end(), key, [](const Face_group& g, const auto& k) { return g.key < k; });
      if (found != groups.end() && found->key == key) continue;
    }
    Conformity_violation v = violation(Conformity_problem::missing_declared_face);
    v.declared_face = f;
    report.violations.push_back(v);
  }
}

void check_volumes(const Conformity_options& options, Conformity_report& report) {
  for (const auto& [region, expected] : options.region_volumes) {
    const auto found = report.region_volumes.find(region);
    const Rational actual = found == report.region_volumes.end() ? Rational(0) : found->second;
    if (actual != expected) {
      Conformity_violation v = violation(Conformity_problem::region_volume_mismatch);
      v.region = region;
      v.expected = expected;
      v.actual = actual;
      report.violations.push_back(v);
    }
  }
  if (options.domain_volume && report.total_volume != *options.domain_volume) {
    Conformity_violation v = violation(Conformity_problem::domain_volume_mismatch);
    v.expected = *options.domain_volume;
    v.actual = report.total_volume;
    report.violations.push_back(v);
  }
}

}  // namespace metree::check::detail
