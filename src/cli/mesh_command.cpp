// `metree mesh FILE [-o DIR]`: the whole pipeline (pipeline.hpp), checked, written into one directory
// atomically (docs/cli.md, "metree mesh"; the files in docs/formats.md).
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "metree/io.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/version.hpp"
#include "metree/voronoi.hpp"
#include "pipeline.hpp"
#include "sha256.hpp"

namespace metree::cli {
namespace {

using Json = nlohmann::ordered_json;

std::string exact_text(const Rational& q) { return q.get_str(); }

/// The net doping at each point: in the lowest-numbered region with a doping profile among the regions
/// of the cells at the point (an interface point between silicon and oxide takes silicon's), 0 where
/// no such region touches the point.
std::vector<double> net_doping_at_points(const Mesh& mesh, const Doping_field& doping) {
  constexpr std::uint32_t none = ~std::uint32_t{0};
  std::vector<std::uint32_t> region(mesh.points.size(), none);
  for (const Cell& cell : mesh.cells)
    if (doping.doping_class(cell.region) != 0)
      for (const std::uint32_t v : cell.vertices) region[v] = std::min(region[v], cell.region);
  std::vector<double> values(mesh.points.size(), 0.0);
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    if (region[i] != none) values[i] = doping.net_doping(mesh.points[i], region[i]);
  return values;
}

/// Each point's whole Voronoi box: the sum over its regions, exactly, then the nearest double.
std::vector<double> box_volume_at_points(const Mesh& mesh, const Box_data& data) {
  std::vector<Rational> sums(mesh.points.size(), Rational(0));
  for (const Box_volume& v : data.volumes) sums.at(v.point) += v.volume;
  std::vector<double> values;
  values.reserve(sums.size());
  for (const Rational& v : sums) values.push_back(v.get_d());
  return values;
}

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

Json check_summary(const std::optional<check::Check_report>& report) {
  if (!report) return Json{{"run", false}};
  return Json{{"run", true},
              {"admissible", report->admissible()},
              {"conformity_violations", report->conformity.violations.size()},
              {"delaunay_violations", report->delaunay.violations.size()},
              {"theorem_4_violations", report->theorem_4.violations.size()},
              {"voronoi_violations", report->voronoi.violations.size()}};
}

/// Peak resident memory of this process (getrusage; Linux reports kibibytes).
std::uint64_t peak_memory_bytes() {
  rusage usage{};
  if (::getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<std::uint64_t>(usage.ru_maxrss) * 1024;
}

std::filesystem::path output_directory(const Device_options& device, const Mesh_options& options) {
  if (options.output) return *options.output;
  return std::filesystem::path(device.file).stem().string() + ".metree";
}

}  // namespace

int run_mesh(const Device_options& device_options, const Refinement_overrides& overrides, const Output_options& output,
             const Mesh_options& options) {
  const bool progress = !output.quiet && isatty(STDERR_FILENO) == 1;
  const std::filesystem::path directory = output_directory(device_options, options);
  const Pipeline_result p = run_pipeline(device_options, overrides, progress);
  const std::string input_sha256 = sha256_hex(io::read_file(device_options.file));
  Stopwatch clock;
  Stopwatch total;

  Mesh mesh = *p.mesh;
  if (options.tets_only) mesh = cut_into_tetrahedra(mesh);
  const double tets_only_seconds = clock.lap();
  if (progress && options.tets_only) std::cerr << "tets-only: " << mesh.cells.size() << " tetrahedra" << elapsed(tets_only_seconds) << "\n";
  const std::optional<check::Check_report> report = run_checks(mesh, p, overrides, progress);
  const double check_seconds = clock.lap();
  if (report) require_admissible(mesh, *report);
  if (progress && report) std::cerr << "check: " << verdict_text(*report) << elapsed(check_seconds) << "\n";

  const Box_data box_data = assemble_voronoi_surfaces(mesh);
  const double voronoi_seconds = clock.lap();
  if (progress)
    std::cerr << "voronoi: " << box_data.couplings.size() << " couplings, " << box_data.volumes.size() << " box volumes"
              << elapsed(voronoi_seconds) << "\n";

  std::vector<io::Point_data> point_data{{"box_volume", box_volume_at_points(mesh, box_data)}};
  if (!p.inputs.doping.empty()) {
    const Doping_field doping(p.inputs.doping, p.inputs.refinement.intrinsic_density, p.region_names);
    point_data.push_back({"net_doping", net_doping_at_points(mesh, doping)});
  }
  std::map<std::string, std::string> files;
  files["mesh.msh"] = io::write_msh(mesh, options.msh_version == "2.2" ? io::Msh_version::v2_2 : io::Msh_version::v4_1);
  files["mesh.vtu"] = io::write_vtu(mesh, point_data);
  files["points.csv"] = io::write_points_csv(mesh);
  files["edges.csv"] = io::write_edges_csv(mesh, box_data);
  files["volumes.csv"] = io::write_volumes_csv(mesh, box_data);
  const double files_seconds = clock.lap();

  std::array<std::size_t, 3> macro{};
  for (const auto& m : p.grid.elements) ++macro[static_cast<std::size_t>(m.element.type)];
  Json summary;
  summary["metree_version"] = version_string;
  summary["input"] = {{"file", device_options.file}, {"sha256", input_sha256}};
  summary["device"] = p.device.name;
  summary["options"] = {{"tets_only", options.tets_only},
                        {"msh_version", options.msh_version},
                        {"isotropic", overrides.isotropic},
                        {"balance", overrides.balance}};
  Json counts;
  counts["points"] = mesh.points.size();
  counts["elements"] = element_counts(cells_by_type(mesh));
  if (options.tets_only) counts["elements_before_tets_only"] = element_counts(p.cells.cells_by_type);
  counts["macro_elements"] = {{"total", p.grid.elements.size()},
                              {"brick", macro[static_cast<std::size_t>(Element_type::brick)]},
                              {"prism", macro[static_cast<std::size_t>(Element_type::prism)]},
                              {"pyramid", macro[static_cast<std::size_t>(Element_type::pyramid)]}};
  counts["leaves"] = p.counts.leaves;
  counts["smoothing_loops"] = p.smoothed.loops;
  counts["points_before_smoothing"] = p.smoothed.points_before;
  counts["added_points"] = p.smoothed.points_added;
  counts["added_points_percent"] = p.smoothed.added_percent();
  summary["counts"] = counts;
  Json regions = Json::array();
  for (std::uint32_t r = 0; r < p.region_names.size(); ++r) {
    std::size_t cells = 0;
    for (const Cell& cell : mesh.cells) cells += cell.region == r;
    Json region{{"name", p.region_names[r]}, {"cells", cells}};
    if (report) {
      const auto v = report->conformity.region_volumes.find(r);
      const Rational volume = v == report->conformity.region_volumes.end() ? Rational(0) : v->second;
      region["volume"] = volume.get_d();
      region["volume_exact"] = exact_text(volume);
    }
    regions.push_back(region);
  }
  summary["regions"] = regions;
  summary["check"] = check_summary(report);
  Json file_list = Json::array();
  for (const auto& [name, contents] : files) file_list.push_back(name);
  file_list.push_back("summary.json");
  summary["files"] = file_list;
  // Everything above is the same from run to run; "run" is not (docs/formats.md, "summary.json").
  summary["run"] = {{"seconds",
                     {{"read", p.seconds.read},
                      {"fit", p.seconds.fit},
                      {"refine", p.seconds.refine},
                      {"balance", p.seconds.balance},
                      {"smoothing", p.seconds.smoothing},
                      {"tessellate", p.seconds.tessellate},
                      {"tets_only", tets_only_seconds},
                      {"check", check_seconds},
                      {"voronoi", voronoi_seconds},
                      {"files", files_seconds}}},
                    {"peak_memory_bytes", peak_memory_bytes()}};
  const std::string summary_text = summary.dump(2) + "\n";
  files["summary.json"] = summary_text;

  io::write_directory_atomically(directory, files);
  if (progress) std::cerr << "write: " << directory.string() << elapsed(total.lap()) << "\n";

  if (output.json) {
    std::cout << summary_text;
    return 0;
  }
  const auto by_type = cells_by_type(mesh);
  std::cout << "device '" << p.device.name << "': " << p.grid.elements.size() << " macro-elements, " << p.counts.leaves
            << " leaves\n"
            << "smoothing (Algorithm 3): " << p.smoothed.loops << " loops, " << p.smoothed.points_added << " points added ("
            << std::fixed << std::setprecision(3) << p.smoothed.added_percent() << "% of " << p.smoothed.points_before << ")\n"
            << "The mesh has " << mesh.points.size() << " points and " << mesh.cells.size() << " elements: " << by_type[0]
            << " tetrahedra, " << by_type[1] << " pyramids, " << by_type[2] << " prisms, " << by_type[3] << " hexahedra"
            << (options.tets_only ? " (--tets-only)" : "") << "\n"
            << "check: " << (report ? verdict_text(*report) : std::string("skipped (--check runs it)")) << "\n"
            << "wrote " << directory.string() << "/:";
  for (const auto& [name, contents] : files) std::cout << " " << name;
  std::cout << "\n";
  return 0;
}

}  // namespace metree::cli
