// `metree check MESH`: the exact checkers (docs/check.md) on any mesh file, reported per region.
// A violation whose exact relative size is at most --tolerance is decimal round-off: listed apart, and
// it does not make the mesh inadmissible (docs/cli.md, "metree check").
#include <iostream>
#include <map>

#include "commands.hpp"
#include "metree/check/findings.hpp"
#include "metree/kernel/decimal.hpp"
#include "metree/kernel/errors.hpp"
#include "usage_error.hpp"

namespace metree::cli {
namespace {

using check::Finding;
using check::Findings;

constexpr int exit_not_admissible = 1;

std::string exact_text(const Rational& r) { return std::to_string(r.get_d()) + " (" + to_exact_string(r) + ")"; }

std::string region_label(const Mesh& mesh, std::optional<std::uint32_t> region) {
  return region ? "region '" + region_name(mesh, *region) + "'" : "the whole mesh";
}

void print_groups(const std::vector<Finding>& all, std::optional<std::uint32_t> region) {
  constexpr std::size_t listed = pipeline::listed_findings_per_group;
  for (const auto& [key, items] : pipeline::group_findings(all, region)) {
    std::cout << "  " << (key.first ? "round-off " : "") << key.second << ": " << items.size() << "\n";
    for (std::size_t i = 0; i < items.size() && i < listed; ++i) std::cout << "    " << items[i]->text << "\n";
    if (items.size() > listed) std::cout << "    ... and " << items.size() - listed << " more\n";
  }
}

void print_region(const Mesh& mesh, const Findings& f, std::uint32_t r) {
  const check::Region_summary& region = f.regions[r];
  std::cout << region_label(mesh, r) << ": " << region.cells << " cells, volume " << exact_text(region.volume);
  if (region.box_volume) std::cout << ", box volumes " << exact_text(*region.box_volume);
  if (f.box_data_compared) {
    auto largest = [](const std::optional<Rational>& d) { return d ? exact_text(*d) : std::string("none"); };
    if (region.box_volume) std::cout << ", largest box volume disagreement " << largest(region.largest_volume_difference);
    std::cout << ", largest coupling disagreement " << largest(region.largest_coupling_difference);
  }
  std::cout << "\n";
  print_groups(f.items, r);
}

void print_text(const std::string& file, const pipeline::Check_file_result& result, bool quiet) {
  const Mesh& mesh = result.mesh;
  const Findings& f = result.findings;
  if (!quiet) {
    std::map<Cell_type, std::size_t> types;
    for (const Cell& c : mesh.cells) ++types[c.type];
    std::cout << file << ": " << mesh.points.size() << " points, " << mesh.cells.size() << " cells (" << types[Cell_type::tetrahedron]
              << " tetrahedra, " << types[Cell_type::pyramid] << " pyramids, " << types[Cell_type::prism] << " prisms, "
              << types[Cell_type::hexahedron] << " hexahedra), " << f.regions.size() << " regions, "
              << result.report.theorem_4.boundary_faces << " boundary and " << result.report.theorem_4.interface_faces
              << " interface faces\n";
    if (f.tolerance)
      std::cout << "tolerance " << to_exact_string(*f.tolerance) << ": sphere violations of relative size at most this are round-off\n";
    if (f.cells_without_circumsphere > 0)
      std::cout << "box data not compared with the mesh's own: " << f.cells_without_circumsphere << " cells have no circumsphere\n";
    for (std::uint32_t r = 0; r < f.regions.size(); ++r) print_region(mesh, f, r);
    if (!pipeline::group_findings(f.items, std::nullopt).empty()) {
      std::cout << region_label(mesh, std::nullopt) << ":\n";
      print_groups(f.items, std::nullopt);
    }
  }
  std::cout << file << ": " << (f.admissible() ? "admissible" : "not admissible") << " (" << f.violations() << " violations, "
            << f.round_off() << " round-off)\n";
}

std::optional<Rational> parse_tolerance(const std::optional<std::string>& text) {
  if (!text) return std::nullopt;
  Rational value;
  try {
    value = parse_rational(*text);
  } catch (const Input_error&) {
    throw Usage_error("--tolerance: '" + *text + "' is not an exact decimal or p/q");
  }
  if (value < 0) throw Usage_error("--tolerance must not be negative");
  return value;
}

}  // namespace

int run_check(const Check_options& options) {
  pipeline::Check_file_options check_options;
  check_options.mesh = options.mesh;
  check_options.tolerance = parse_tolerance(options.tolerance);
  check_options.edges = options.edges;
  check_options.volumes = options.volumes;
  check_options.threads = options.threads;
  check_options.reference = options.reference;
  const pipeline::Check_file_result result = pipeline::check_mesh_file(check_options);
  if (options.json) std::cout << pipeline::check_json(options.mesh, result) << "\n";
  else print_text(options.mesh, result, options.quiet);
  return result.findings.admissible() ? 0 : exit_not_admissible;
}

}  // namespace metree::cli
