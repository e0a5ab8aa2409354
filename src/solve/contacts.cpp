// Contacts on the mesh: boundary points, the points a contact's box selects, and the whole solve with
// the diagnostics that name contacts, regions and points (docs/solve.md, "Contacts").
#include <algorithm>
#include <map>
#include <set>

#include "metree/kernel/errors.hpp"
#include "metree/solve.hpp"
#include "metree/kernel/vector.hpp"

namespace metree::solve {
namespace {

bool is_in_box(const Rational_point& p, const Rational_point& min, const Rational_point& max) {
  for (std::size_t a = 0; a < 3; ++a)
    if (p[a] < min[a] || p[a] > max[a]) return false;
  return true;
}

// The names of the regions whose cells use any of `points`, comma-separated and quoted.
std::string region_names_of(const Mesh& mesh, const std::vector<std::uint32_t>& points) {
  std::vector<bool> wanted(mesh.points.size(), false);
  for (const auto p : points) wanted[p] = true;
  std::set<std::uint32_t> regions;
  for (const auto& cell : mesh.cells)
    if (std::any_of(cell.vertices.begin(), cell.vertices.end(), [&](std::uint32_t v) { return wanted[v]; }))
      regions.insert(cell.region);
  std::string names;
  for (const auto r : regions) names += (names.empty() ? "'" : ", '") + region_name(mesh, r) + "'";
  return names;
}

}  // namespace

std::vector<std::uint32_t> boundary_points(const Mesh& mesh) {
  // A face as its sorted vertex set; triangles pad the fourth slot. Boundary faces occur once.
  using Face_key = std::array<std::uint32_t, 4>;
  std::map<Face_key, int> count;
  for (const auto& cell : mesh.cells)
    for (const Local_face& f : cell_faces(cell.type)) {
      Face_key key{UINT32_MAX, UINT32_MAX, UINT32_MAX, UINT32_MAX};
      for (std::size_t k = 0; k < f.size; ++k) key[k] = cell.vertices.at(f.vertices[k]);
      std::sort(key.begin(), key.end());
      ++count[key];
    }
  std::vector<bool> on_boundary(mesh.points.size(), false);
  for (const auto& [key, n] : count)
    if (n == 1)
      for (const auto v : key)
        if (v != UINT32_MAX) on_boundary.at(v) = true;
  std::vector<std::uint32_t> result;
  for (std::uint32_t i = 0; i < on_boundary.size(); ++i)
    if (on_boundary[i]) result.push_back(i);
  return result;
}

Solution solve_contacts(const Mesh& mesh, const Box_data& data, const std::vector<Biased_contact>& contacts,
                        const Solve_options& options) {
  if (contacts.empty())
    throw Input_error(options.source + ": error[E1204]: the device has no contact: add a [[contact]] table "
                                       "(docs/geometry.md, \"Contacts\")");
  const std::vector<std::uint32_t> boundary = boundary_points(mesh);
  Solution s;
  Dirichlet_values fixed(mesh.points.size());
  std::vector<long> owner(mesh.points.size(), -1);
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Biased_contact& contact = contacts[c];
    Contact_result r{contact.name, {}, contact.voltage, 0.0};
    for (const auto p : boundary)
      if (is_in_box(mesh.points[p], contact.min, contact.max)) r.points.push_back(p);
    if (r.points.empty())
      throw Input_error(contact.where + ": error[E1201]: contact '" + contact.name + "' selects no boundary point: its box " +
                        to_exact_string(contact.min) + " to " + to_exact_string(contact.max) +
                        " meets no boundary of the device (a flat box must lie in a boundary face)");
    for (const auto p : r.points) {
      if (owner[p] >= 0)
        throw Input_error(contact.where + ": error[E1202]: contacts '" + contacts[static_cast<std::size_t>(owner[p])].name +
                          "' and '" + contact.name + "' share the boundary point " + std::to_string(p) + " at " +
                          to_exact_string(mesh.points[p]));
      owner[p] = static_cast<long>(c);
      fixed[p] = contact.voltage;
    }
    s.contacts.push_back(std::move(r));
  }

  const Box_matrix matrix = assemble_box_matrix(mesh.points.size(), data);
  std::vector<bool> is_fixed(mesh.points.size());
  for (std::size_t i = 0; i < is_fixed.size(); ++i) is_fixed[i] = fixed[i].has_value();
  if (const auto floating = floating_parts(matrix, is_fixed); !floating.empty()) {
    const auto& part = floating.front();
    throw Input_error(options.source + ": error[E1203]: no contact reaches the part of the device in region(s) " +
                      region_names_of(mesh, part) + " (" + std::to_string(part.size()) + " points, e.g. point " +
                      std::to_string(part.front()) + " at " + to_exact_string(mesh.points[part.front()]) +
                      "): its potential is undetermined; add a contact there" +
                      (floating.size() > 1 ? " (and to " + std::to_string(floating.size() - 1) + " more such parts)" : ""));
  }
  s.m_matrix = decide_m_matrix(matrix, is_fixed);
  s.field = solve_dirichlet(matrix, fixed, options);
  for (auto& r : s.contacts)
    for (const auto p : r.points) r.current += s.field.flux[p];
  return s;
}

}  // namespace metree::solve
