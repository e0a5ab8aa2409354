// The files of `metree mesh` (docs/formats.md): the mesh in MSH and VTU, its exact points, its box data
// and summary.json.
#include <nlohmann/json.hpp>

#include <array>
#include <functional>

#include "detail.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/kernel/parallel.hpp"
#include "metree/version.hpp"

namespace metree::pipeline {
namespace {

using Json = nlohmann::ordered_json;

std::array<std::size_t, 4> cells_by_type(const Mesh& mesh) {
  std::array<std::size_t, 4> counts{};
  for (const Cell& cell : mesh.cells) ++counts[static_cast<std::size_t>(cell.type)];
  return counts;
}

Json element_counts(const std::array<std::size_t, 4>& counts) {
  Json j;
  j["total"] = counts[0] + counts[1] + counts[2] + counts[3];
  for (const Cell_type type : all_cell_types) j[to_string(type)] = counts[static_cast<std::size_t>(type)];
  return j;
}

Json counts_summary(const Pipeline_result& p) {
  const Mesh& mesh = *p.meshed.mesh;
  std::array<std::size_t, 3> macro{};
  for (const auto& m : p.grid.elements) ++macro[static_cast<std::size_t>(m.element.type)];
  Json counts;
  counts["points"] = mesh.points.size();
  counts["elements"] = element_counts(cells_by_type(mesh));
  if (p.options.mesh.tets_only) counts["elements_before_tets_only"] = element_counts(p.meshed.cells.cells_by_type);
  counts["macro_elements"] = {{"total", p.grid.elements.size()},
                              {"brick", macro[static_cast<std::size_t>(element::Element_type::brick)]},
                              {"prism", macro[static_cast<std::size_t>(element::Element_type::prism)]},
                              {"pyramid", macro[static_cast<std::size_t>(element::Element_type::pyramid)]}};
  const tessellate::Smoothing_statistics& smoothed = p.meshed.smoothed;
  counts["leaves"] = p.meshed.counts.leaves;
  counts["smoothing_loops"] = smoothed.loops;
  counts["points_before_smoothing"] = smoothed.points_before;
  counts["added_points"] = smoothed.points_added;
  counts["added_points_percent"] = smoothed.added_percent();
  counts["inserted_points"] = smoothed.points_inserted;  // Algorithm 3 inserted these (rules 1 and 3)
  counts["smoothing_refinements"] = smoothed.refinements;  // and refined this many leaves (rules 2, 4, 5)
  return counts;
}

Json regions_summary(const Pipeline_result& p) {
  const Mesh& mesh = *p.meshed.mesh;
  const std::optional<check::Check_report>& report = p.meshed.report;
  Json regions = Json::array();
  for (std::uint32_t r = 0; r < p.region_names.size(); ++r) {
    std::size_t cells = 0;
    for (const Cell& cell : mesh.cells) cells += cell.region == r;
    Json region{{"name", p.region_names[r]}, {"cells", cells}};
    if (report) {
      const auto v = report->conformity.region_volumes.find(r);
      const Rational volume = v == report->conformity.region_volumes.end() ? Rational(0) : v->second;
      region["volume"] = volume.get_d();
      region["volume_exact"] = volume.get_str();
    }
    regions.push_back(region);
  }
  return regions;
}

Json check_summary(const std::optional<check::Check_report>& report) {
  if (!report) return Json{{"run", false}};
  return Json{{"run", true},
              {"admissible", report->admissible()},
              {"conformity_violations", report->conformity.violations.size()},
              {"delaunay_violations", report->delaunay.violations.size()},
              {"theorem_4_violations", report->theorem_4.violations.size()},
              {"voronoi_violations", report->voronoi.violations.size()}};
}

Json run_summary(const Stage_seconds& s, double files_seconds) {
  return {{"seconds",
           {{"read", s.read},
            {"fit", s.fit},
            {"refine", s.refine},
            {"balance", s.balance},
            {"smoothing", s.smoothing},
            {"tessellate", s.tessellate},
            {"tets_only", s.tets_only},
            {"check", s.check},
            {"voronoi", s.voronoi},
            {"fields", s.fields},
            {"files", files_seconds}}},
          {"peak_memory_bytes", detail::peak_memory_bytes()},
          {"peak_memory_bytes_after",
           {{"read", s.peak_bytes.read},
            {"fit", s.peak_bytes.fit},
            {"refine", s.peak_bytes.refine},
            {"balance", s.peak_bytes.balance},
            {"smoothing", s.peak_bytes.smoothing},
            {"tessellate", s.peak_bytes.tessellate},
            {"tets_only", s.peak_bytes.tets_only},
            {"check", s.peak_bytes.check},
            {"voronoi", s.peak_bytes.voronoi},
            {"fields", s.peak_bytes.fields}}}};
}

/// summary.json: Table 1's counts, the checkers' verdicts, the input's SHA-256 and the files.
std::string summary_text(const Pipeline_result& p, const Mesh_file_options& options, const std::map<std::string, std::string>& files) {
  Json summary;
  summary["metree_version"] = version_string;
  summary["input"] = {{"file", p.input.file}, {"sha256", sha256_hex(p.input.bytes)}};
  summary["device"] = p.input.device.name;
  summary["options"] = {{"tets_only", p.options.mesh.tets_only},
                        {"msh_version", io::to_string(options.msh_version)},
                        {"isotropic", p.options.isotropic},
                        {"balance", to_string(p.options.mesh.balance)}};
  summary["counts"] = counts_summary(p);
  summary["regions"] = regions_summary(p);
  summary["check"] = check_summary(p.meshed.report);
  Json file_list = Json::array();
  for (const auto& [name, contents] : files) file_list.push_back(name);
  file_list.push_back("summary.json");
  summary["files"] = file_list;
  // Nothing here differs from run to run: the times and the memory are run_json's.
  return summary.dump(2) + "\n";
}

}  // namespace

std::map<std::string, std::string> mesh_files(const Pipeline_result& result, const Mesh_file_options& options) {
  if (!result.meshed.mesh || !result.meshed.box_data)
    throw Internal_error("mesh_files needs a mesh and its box data (Mesh_options::smoothing and box_data)");
  const Mesh& mesh = *result.meshed.mesh;
  const Box_data& box_data = *result.meshed.box_data;
  // The files are independent texts: each is written on a thread of its own (the largest first).
  constexpr std::size_t file_count = 5;
  const std::array<std::pair<const char*, std::function<std::string()>>, file_count> writers{{
      {"mesh.msh", [&] { return io::write_msh(mesh, options.msh_version); }},
      {"edges.csv", [&] { return io::write_edges_csv(mesh, box_data); }},
      {"mesh.vtu", [&] { return io::write_vtu(mesh, result.point_fields); }},
      {"points.csv", [&] { return io::write_points_csv(mesh); }},
      {"volumes.csv", [&] { return io::write_volumes_csv(mesh, box_data); }},
  }};
  std::array<std::string, file_count> texts;
  parallel::parallel_for(file_count, result.options.mesh.threads, [&](std::size_t i) { texts[i] = writers[i].second(); });
  std::map<std::string, std::string> files;
  for (std::size_t i = 0; i < file_count; ++i) files[writers[i].first] = std::move(texts[i]);
  files["summary.json"] = summary_text(result, options, files);
  return files;
}

std::string run_json(const Pipeline_result& result, double files_seconds) { return run_summary(result.seconds, files_seconds).dump(2); }

}  // namespace metree::pipeline
