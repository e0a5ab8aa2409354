// `metree check` on any mesh file (pipeline.hpp): io reads it and its box-data files, the checkers judge,
// and check_json gives the report of `metree check --json` (the command line and the Python module).
#include <nlohmann/json.hpp>

#include "metree/check/findings.hpp"
#include "metree/check/reference.hpp"
#include "metree/pipeline.hpp"

namespace metree::pipeline {
namespace {

using check::Findings;
using nlohmann::json;

json region_json(const Mesh& mesh, const Findings& f, std::optional<std::uint32_t> region) {
  json entry{{"name", region ? json(region_name(mesh, *region)) : json(nullptr)}};
  if (region) {
    const check::Region_summary& summary = f.regions[*region];
    entry["cells"] = summary.cells;
    entry["volume"] = summary.volume.get_d();
    entry["volume_exact"] = to_exact_string(summary.volume);
    if (summary.box_volume) entry["box_volume_exact"] = to_exact_string(*summary.box_volume);
    // Relative: |supplied - own| / |own| of the worst entry; null when none differs.
    auto largest = [](const std::optional<Rational>& d) { return d ? json(to_exact_string(*d)) : json(nullptr); };
    if (f.box_data_compared) {
      entry["largest_coupling_difference"] = largest(summary.largest_coupling_difference);
      entry["largest_volume_difference"] = largest(summary.largest_volume_difference);
    }
  }
  json classes = json::array();
  for (const auto& [key, items] : group_findings(f.items, region)) {
    json listed = json::array();
    for (std::size_t i = 0; i < items.size() && i < listed_findings_per_group; ++i) {
      json item{{"text", items[i]->text}};
      if (items[i]->relative_size) item["relative_size"] = to_exact_string(*items[i]->relative_size);
      listed.push_back(item);
    }
    classes.push_back({{"class", key.second}, {"round_off", key.first}, {"count", items.size()}, {"listed", listed}});
  }
  entry["classes"] = classes;
  return entry;
}

}  // namespace

Check_file_result check_mesh_data(Mesh mesh, const Check_file_options& options) {
  check::Check_report report =
      options.reference ? check::reference::check_mesh(mesh) : check::check_mesh(mesh, {}, options.threads);
  check::Supplied_box_data supplied;
  if (options.volumes) supplied.volumes = io::read_volumes_csv(io::read_file(*options.volumes), *options.volumes, mesh);
  if (options.edges) supplied.couplings = io::read_edges_csv(io::read_file(*options.edges), *options.edges, mesh);
  check::Findings findings = check::classify_findings(mesh, report, options.tolerance, supplied);
  return Check_file_result{std::move(mesh), std::move(report), std::move(findings)};
}

Check_file_result check_mesh_file(const Check_file_options& options) {
  return check_mesh_data(io::read_mesh_file(options.mesh), options);
}

Finding_groups group_findings(const std::vector<check::Finding>& findings, std::optional<std::uint32_t> region) {
  Finding_groups groups;
  for (const check::Finding& f : findings)
    if (f.region == region) groups[{f.round_off, f.kind}].push_back(&f);
  return groups;
}

std::string check_json(const std::string& mesh_name, const Check_file_result& result) {
  const Findings& f = result.findings;
  json out{{"mesh", mesh_name},
           {"points", result.mesh.points.size()},
           {"cells", result.mesh.cells.size()},
           {"boundary_faces", result.report.theorem_4.boundary_faces},
           {"interface_faces", result.report.theorem_4.interface_faces},
           {"tolerance", f.tolerance ? json(to_exact_string(*f.tolerance)) : json(nullptr)},
           {"admissible", f.admissible()},
           {"violations", f.violations()},
           {"round_off", f.round_off()},
           {"box_data_compared", f.box_data_compared},
           {"cells_without_circumsphere", f.cells_without_circumsphere}};
  json list = json::array();
  for (std::uint32_t r = 0; r < f.regions.size(); ++r) list.push_back(region_json(result.mesh, f, r));
  if (!group_findings(f.items, std::nullopt).empty()) list.push_back(region_json(result.mesh, f, std::nullopt));
  out["regions"] = list;
  return out.dump(2);
}

}  // namespace metree::pipeline
