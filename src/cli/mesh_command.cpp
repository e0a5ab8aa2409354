// `metree mesh FILE [-o DIR]`: the whole pipeline (metree/pipeline.hpp), checked, its files written into
// one directory atomically (docs/cli.md, "metree mesh"; the files in docs/formats.md).
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "huge_pages.hpp"

namespace metree::cli {
namespace {

std::filesystem::path output_directory(const std::string& device_file, const Mesh_options& options) {
  if (options.output) return *options.output;
  return std::filesystem::path(device_file).stem().string() + ".metree";
}

void print_summary(const pipeline::Pipeline_result& p, bool tets_only, const std::filesystem::path& directory,
                   const std::map<std::string, std::string>& files) {
  const Mesh& mesh = *p.meshed.mesh;
  std::array<std::size_t, 4> by_type{};
  for (const Cell& cell : mesh.cells) ++by_type[static_cast<std::size_t>(cell.type)];
  const tessellate::Smoothing_statistics& smoothed = p.meshed.smoothed;
  std::cout << "device '" << p.input.device.name << "': " << p.grid.elements.size() << " macro-elements, " << p.meshed.counts.leaves
            << " leaves\n"
            << "smoothing (Algorithm 3): " << smoothed.loops << " loops, " << smoothed.points_added << " points added (" << std::fixed
            << std::setprecision(3) << smoothed.added_percent() << "% of " << smoothed.points_before << ")\n"
            << "The mesh has " << mesh.points.size() << " points and " << mesh.cells.size() << " elements: " << by_type[0]
            << " tetrahedra, " << by_type[1] << " pyramids, " << by_type[2] << " prisms, " << by_type[3] << " hexahedra"
            << (tets_only ? " (--tets-only)" : "") << "\n"
            << "check: " << (p.meshed.report ? pipeline::verdict_text(*p.meshed.report) : std::string("skipped (--check runs it)")) << "\n"
            << "wrote " << directory.string() << "/:";
  for (const auto& [name, contents] : files) std::cout << " " << name;
  std::cout << "\n";
}

}  // namespace

int run_mesh(const Pipeline_command_options& options, const Mesh_options& mesh_options) {
  const std::filesystem::path directory = output_directory(options.device.file, mesh_options);
  pipeline::Pipeline_options pipeline_options = to_pipeline_options(options);
  pipeline_options.mesh.tets_only = mesh_options.tets_only;
  const pipeline::Pipeline_result p =
      pipeline::run_pipeline(pipeline::read_pipeline_input(options.device.file, {options.device.grid}), pipeline_options);

  const auto started = std::chrono::steady_clock::now();
  const auto files = pipeline::mesh_files(p, {mesh_options.msh_version});
  const double files_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  io::write_directory_atomically(directory, files);
  if (pipeline_options.progress.done)
    std::cerr << "write: " << directory.string()
              << elapsed(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()) << "\n";
  if (options.json) {
    // summary.json and, on stdout only, what differs from run to run.
    auto summary = nlohmann::ordered_json::parse(files.at("summary.json"));
    summary["run"] = nlohmann::ordered_json::parse(pipeline::run_json(p, files_seconds));
    summary["run"]["malloc_tunables"] = malloc_tunables();
    std::cout << summary.dump(2) << "\n";
    return 0;
  }
  print_summary(p, mesh_options.tets_only, directory, files);
  return 0;
}

}  // namespace metree::cli
