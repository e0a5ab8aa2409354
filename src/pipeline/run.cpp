// run_pipeline and mesh_forest: the stages of Algorithm 1 in order, with their statistics and seconds.
#include <algorithm>
#include <chrono>
#include <filesystem>

#include "metree/kernel/errors.hpp"
#include "metree/pipeline.hpp"
#include "metree/voronoi.hpp"
#include "detail.hpp"

namespace metree::pipeline {
namespace {

void report_done(const Progress& progress, Stage stage, const std::string& line, double seconds) {
  if (progress.done) progress.done(stage, line, seconds);
}

std::string count(std::size_t n, const char* what) { return std::to_string(n) + " " + what; }

// ---- Refinement ---------------------------------------------------------------------------------

void apply_overrides(const Refinement_overrides& o, geometry::Refinement_input& input, const std::string& file) {
  if (o.max_size) input.limits.max_size = *o.max_size;
  if (o.min_size) input.limits.min_size = *o.min_size;
  for (std::size_t k = 0; k < 3; ++k)
    if (input.limits.max_size[k] && input.limits.min_size[k] && *input.limits.min_size[k] > *input.limits.max_size[k])
      throw Input_error(file + ": error[E0802]: min_size " + to_exact_string(*input.limits.min_size[k]) + " exceeds max_size " +
                        to_exact_string(*input.limits.max_size[k]) + " along " + std::string(1, "xyz"[k]) +
                        " (the file's [refinement] with the overrides)");
  if (o.max_depth) input.max_depth = *o.max_depth;
  if (o.max_points) input.max_points = *o.max_points;
  if (o.max_asinh_difference) input.max_asinh_difference = *o.max_asinh_difference;
}

Forest_limits forest_limits(const geometry::Refinement_input& input) {
  Forest_limits limits;
  if (input.max_depth) limits.max_depth = *input.max_depth;
  if (input.max_points) limits.max_points = *input.max_points;
  return limits;
}

/// The [[refinement.field]] samples, each CSV path relative to the device file's directory.
std::vector<forest::Sample_field> read_fields(const Pipeline_input& input) {
  std::vector<forest::Sample_field> fields;
  const auto directory = std::filesystem::path(input.file).parent_path();
  for (const auto& f : input.refinement.refinement.fields) {
    const std::filesystem::path path(f.csv_path);
    fields.push_back(forest::Sample_field::from_csv_file(path.is_absolute() ? path.string() : (directory / path).string()));
  }
  return fields;
}

forest::Forest refine(const Pipeline_input& input, const geometry::Macro_grid& grid, const std::vector<std::string>& region_names,
                      const Forest_limits& limits, const Pipeline_options& options, forest::Refine_statistics& statistics) {
  const auto& refinement = input.refinement;
  forest::Doping_field doping(refinement.doping, refinement.refinement.intrinsic_density, region_names);
  const forest::Refinement_criteria criteria(input.device, grid, refinement.refinement, std::move(doping), read_fields(input));
  std::vector<forest::Forest::Root> roots;
  for (const auto& m : grid.elements) roots.push_back({m.element, m.region});
  forest::Forest forest(roots);
  forest::Refine_options refine_options;
  refine_options.isotropic = options.isotropic;
  refine_options.max_depth = limits.max_depth;
  refine_options.max_points = limits.max_points;
  refine_options.threads = options.mesh.threads;
  if (options.progress.update)
    refine_options.progress = [&](const forest::Refine_statistics& s) {
      options.progress.update("refine: round " + std::to_string(s.rounds) + ", " + count(s.splits, "splits") + ", " +
                              count(forest.point_count(), "points"));
    };
  statistics = forest::refine_forest(forest, criteria, refine_options);
  return forest;
}

// ---- From the forest on -------------------------------------------------------------------------

balance::Balance_statistics balance_forest(forest::Forest& forest, Balance_variant variant) {
  return variant == Balance_variant::algorithm_2 ? balance::balance(forest) : balance::balance_synchronous(forest);
}

// Algorithm 3; returns the mesh its last pass assembled (the tessellate stage takes it).
tessellate::Assembled_mesh smooth(Mesh_result& r, const Lattice_frame& frame, const Forest_limits& limits,
                                  const Mesh_options& options, const Progress& progress) {
  tessellate::Smoothing_options smoothing;
  smoothing.max_loops = options.max_smoothing_loops;
  smoothing.max_depth = limits.max_depth;
  smoothing.max_points = limits.max_points;
  smoothing.threads = options.threads;
  const auto line = [&r](const tessellate::Smoothing_statistics& s, const std::string& loops) {
    return "smoothing: " + loops + ", " + count(s.points_inserted, "points inserted") + ", " + count(s.refinements, "refinements") +
           ", " + count(r.forest.point_count(), "points");
  };
  if (progress.update)
    smoothing.progress = [&](const tessellate::Smoothing_statistics& s) { progress.update(line(s, "loop " + std::to_string(s.loops))); };
  tessellate::Assembled_mesh assembled;
  smoothing.final_mesh = &assembled;
  detail::Stopwatch clock;
  r.smoothed = tessellate::make_leaves_splittable(r.forest, frame, r.templates, smoothing);
  r.seconds.smoothing = clock.lap();
  r.seconds.peak_bytes.smoothing = detail::peak_memory_bytes();
  report_done(progress, Stage::smoothing, line(r.smoothed, count(r.smoothed.loops, "loops")), r.seconds.smoothing);
  return assembled;
}

// The tessellate stage: the mesh of smoothing's last pass, named (assemble_mesh's on the final forest).
void assemble(Mesh_result& r, tessellate::Assembled_mesh assembled, std::vector<std::string> region_names,
              const Mesh_options& options, const Progress& progress) {
  detail::Stopwatch clock;
  Mesh mesh = std::move(assembled.mesh);
  mesh.region_names = std::move(region_names);
  r.cells = assembled.counts;
  r.seconds.tessellate = clock.lap();
  r.seconds.peak_bytes.tessellate = detail::peak_memory_bytes();
  report_done(progress, Stage::tessellate, "tessellate: " + count(mesh.cells.size(), "cells") + ", " + count(mesh.points.size(), "points"),
              r.seconds.tessellate);
  r.leaves_per_second = static_cast<double>(r.smoothed.leaf_decisions + r.cells.leaves) /
                        std::max(1e-9, r.seconds.smoothing + r.seconds.tessellate);
  if (options.tets_only) {
    mesh = tessellate::cut_into_tetrahedra(mesh);
    r.seconds.tets_only = clock.lap();
    r.seconds.peak_bytes.tets_only = detail::peak_memory_bytes();
    report_done(progress, Stage::tets_only, "tets-only: " + count(mesh.cells.size(), "tetrahedra"), r.seconds.tets_only);
  }
  r.mesh = std::move(mesh);
}

bool should_check(const Mesh& mesh, Check_policy policy) {
  switch (policy) {
    case Check_policy::always: return true;
    case Check_policy::never: return false;
    case Check_policy::automatic: return mesh.points.size() < automatic_check_max_points;
  }
  return false;
}

void check(Mesh_result& r, const Lattice_frame& frame, const Mesh_options& options, const Progress& progress) {
  if (!should_check(*r.mesh, options.check)) return;
  if (progress.update)
    progress.update("check: " + count(r.mesh->points.size(), "points") + ", " + count(r.mesh->cells.size(), "cells"));
  detail::Stopwatch clock;
  r.report = check::check_mesh(*r.mesh, expected_volumes(r.forest, frame), options.threads);
  r.seconds.check = clock.lap();
  r.seconds.peak_bytes.check = detail::peak_memory_bytes();
  if (options.require_admissible) require_admissible(*r.mesh, *r.report);
  report_done(progress, Stage::check, "check: " + verdict_text(*r.report), r.seconds.check);
}

void assemble_box_data(Mesh_result& r, unsigned threads, const Progress& progress) {
  detail::Stopwatch clock;
  r.box_data = voronoi::assemble_voronoi_surfaces(*r.mesh, threads);
  r.seconds.voronoi = clock.lap();
  r.seconds.peak_bytes.voronoi = detail::peak_memory_bytes();
  report_done(progress, Stage::voronoi,
              "voronoi: " + count(r.box_data->couplings.size(), "couplings") + ", " + count(r.box_data->volumes.size(), "box volumes"),
              r.seconds.voronoi);
}

Stage_seconds add(Stage_seconds a, const Stage_seconds& b) {
  a.balance += b.balance, a.smoothing += b.smoothing, a.tessellate += b.tessellate, a.tets_only += b.tets_only;
  a.check += b.check, a.voronoi += b.voronoi, a.fields += b.fields;
  auto& p = a.peak_bytes;
  const auto& q = b.peak_bytes;
  p.balance = std::max(p.balance, q.balance), p.smoothing = std::max(p.smoothing, q.smoothing);
  p.tessellate = std::max(p.tessellate, q.tessellate), p.tets_only = std::max(p.tets_only, q.tets_only);
  p.check = std::max(p.check, q.check), p.voronoi = std::max(p.voronoi, q.voronoi), p.fields = std::max(p.fields, q.fields);
  return a;
}

}  // namespace

const char* to_string(Stage stage) {
  switch (stage) {
    case Stage::read: return "read";
    case Stage::fit: return "fit";
    case Stage::refine: return "refine";
    case Stage::balance: return "balance";
    case Stage::smoothing: return "smoothing";
    case Stage::tessellate: return "tessellate";
    case Stage::tets_only: return "tets-only";
    case Stage::check: return "check";
    case Stage::voronoi: return "voronoi";
    case Stage::fields: return "fields";
  }
  return "?";
}

check::Conformity_options expected_volumes(const forest::Forest& forest, const Lattice_frame& frame) {
  check::Conformity_options expected;
  Rational total = 0;
  for (forest::Node_index root = 0; root < forest.root_count(); ++root) {
    const forest::Forest_node& node = forest.node(root);
    const Rational v = geometry::physical_volume(node.element, frame);
    expected.region_volumes[node.region] += v;
    total += v;
  }
  expected.domain_volume = total;
  return expected;
}

Mesh_result mesh_forest(forest::Forest forest, const Lattice_frame& frame, std::vector<std::string> region_names,
                        const Forest_limits& limits, const Mesh_options& options, const Progress& progress) {
  Mesh_result r(std::move(forest));
  detail::Stopwatch clock;
  r.balanced = balance_forest(r.forest, options.balance);
  r.seconds.balance = clock.lap();
  r.seconds.peak_bytes.balance = detail::peak_memory_bytes();
  report_done(progress, Stage::balance, "balance: " + count(r.balanced.passes, "passes") + ", " + count(r.balanced.splits, "splits"),
              r.seconds.balance);
  if (!options.smoothing) {
    r.counts = r.forest.counts();
    return r;
  }
  tessellate::Assembled_mesh assembled = smooth(r, frame, limits, options, progress);
  r.counts = r.forest.counts();
  assemble(r, std::move(assembled), std::move(region_names), options, progress);
  check(r, frame, options, progress);
  if (options.box_data) assemble_box_data(r, options.threads, progress);
  return r;
}

Pipeline_result run_pipeline(Pipeline_input input, const Pipeline_options& options) {
  detail::Stopwatch clock;
  apply_overrides(options.refinement, input.refinement.refinement, input.file);
  const Forest_limits limits = forest_limits(input.refinement.refinement);
  Stage_seconds seconds;
  seconds.read = input.seconds + clock.lap();
  seconds.peak_bytes.read = detail::peak_memory_bytes();

  // Two lattice levels beyond max_depth stay free for the points Algorithm 3 inserts.
  geometry::Macro_grid grid = geometry::fit_device(input.device, {options.grid, limits.max_depth + 2});
  seconds.fit = clock.lap();
  seconds.peak_bytes.fit = detail::peak_memory_bytes();
  report_done(options.progress, Stage::fit, "fit: " + count(grid.elements.size(), "macro-elements"), seconds.read + seconds.fit);

  std::vector<std::string> region_names;
  for (const auto& region : input.device.regions) region_names.push_back(region.name);
  forest::Refine_statistics refined;
  forest::Forest forest = refine(input, grid, region_names, limits, options, refined);
  seconds.refine = clock.lap();
  seconds.peak_bytes.refine = detail::peak_memory_bytes();
  report_done(options.progress, Stage::refine,
              "refine: " + count(refined.rounds, "rounds") + ", " + count(refined.splits, "splits") + ", " +
                  count(forest.point_count(), "points"),
              seconds.refine);
  const std::size_t leaves_after_refinement = forest.counts().leaves;

  Mesh_result meshed = mesh_forest(std::move(forest), grid.frame, region_names, limits, options.mesh, options.progress);
  seconds = add(seconds, meshed.seconds);
  Pipeline_options as_run = options;
  as_run.progress = {};
  Pipeline_result result{std::move(input), std::move(as_run), std::move(grid), std::move(region_names), refined,
                         leaves_after_refinement, std::move(meshed), {}, seconds};
  if (result.meshed.box_data) {
    clock.lap();
    result.point_fields = detail::point_fields(result);
    result.seconds.fields = clock.lap();
    result.seconds.peak_bytes.fields = detail::peak_memory_bytes();
  }
  return result;
}

}  // namespace metree::pipeline
