// run_pipeline: device file to mesh, the stages of Algorithm 1 in order, with their statistics.
#include "pipeline.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "metree/kernel/decimal.hpp"
#include "metree/kernel/errors.hpp"
#include "usage_error.hpp"

namespace metree::cli {
namespace {

Axis_lengths parse_lengths(const std::string& text, const std::string& option) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) parts.push_back(part);
  if (parts.size() != 1 && parts.size() != 3)
    throw Usage_error(option + " takes one length or three (hx,hy,hz), not '" + text + "'");
  Axis_lengths lengths;
  for (std::size_t k = 0; k < 3; ++k) {
    try {
      const Rational h = parse_rational(parts[parts.size() == 1 ? 0 : k]);
      if (sgn(h) <= 0) throw Usage_error(option + " lengths must be positive, not '" + text + "'");
      lengths[k] = h;
    } catch (const Input_error& e) {
      throw Usage_error(option + ": " + e.what());
    }
  }
  return lengths;
}

void apply(const Refinement_overrides& o, Refinement_input& input) {
  if (o.max_size) input.limits.max_size = parse_lengths(*o.max_size, "--max-size");
  if (o.min_size) input.limits.min_size = parse_lengths(*o.min_size, "--min-size");
  for (std::size_t k = 0; k < 3; ++k)
    if (input.limits.max_size[k] && input.limits.min_size[k] && *input.limits.min_size[k] > *input.limits.max_size[k])
      throw Usage_error("min_size exceeds max_size along " + std::string(1, "xyz"[k]));
  if (o.max_depth) input.max_depth = *o.max_depth;
  if (o.max_points) input.max_points = *o.max_points;
  if (o.max_asinh_difference) {
    try {
      input.max_asinh_difference = parse_rational(*o.max_asinh_difference);
    } catch (const Input_error& e) {
      throw Usage_error(std::string("--max-asinh-difference: ") + e.what());
    }
    if (sgn(*input.max_asinh_difference) <= 0) throw Usage_error("--max-asinh-difference must be positive");
  }
}


}  // namespace

check::Conformity_options Pipeline_result::expected_volumes() const {
  check::Conformity_options expected;
  Rational total = 0;
  for (const auto& m : grid.elements) {
    const Rational v = physical_volume(m.element, grid.frame);
    expected.region_volumes[m.region] += v;
    total += v;
  }
  expected.domain_volume = total;
  return expected;
}

std::string elapsed(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, " (%.2f s)", seconds);
  return text;
}

Pipeline_result run_pipeline(const Device_options& options, const Refinement_overrides& overrides, bool progress) {
  Stopwatch clock;
  Device device = read_device_file(options.file);
  Refinement_and_doping inputs = read_refinement_file(options.file, device);
  apply(overrides, inputs.refinement);
  const int max_depth = inputs.refinement.max_depth.value_or(20);
  const double read_seconds = clock.lap();

  // Two lattice levels beyond max_depth stay free for the points Algorithm 3 inserts.
  Macro_grid grid = fit_device(device, {options.grid, max_depth + 2});
  Pipeline_result r(std::move(device), std::move(inputs), std::move(grid));
  r.seconds.read = read_seconds;
  r.seconds.fit = clock.lap();
  if (progress) std::cerr << "fit: " << r.grid.elements.size() << " macro-elements" << elapsed(r.seconds.read + r.seconds.fit) << "\n";

  std::vector<Sample_field> fields;
  const auto directory = std::filesystem::path(options.file).parent_path();
  for (const auto& f : r.inputs.refinement.fields) {
    const std::filesystem::path path(f.csv_path);
    fields.push_back(Sample_field::from_csv_file(path.is_absolute() ? path.string() : (directory / path).string()));
  }
  for (const auto& region : r.device.regions) r.region_names.push_back(region.name);
  Doping_field doping(r.inputs.doping, r.inputs.refinement.intrinsic_density, r.region_names);
  const Refinement_criteria criteria(r.device, r.grid, r.inputs.refinement, std::move(doping), std::move(fields));

  std::vector<Forest::Root> roots;
  for (const auto& m : r.grid.elements) roots.push_back({m.element, m.region});
  Forest forest(roots);
  Refine_options refine_options;
  refine_options.isotropic = overrides.isotropic;
  refine_options.max_depth = max_depth;
  if (r.inputs.refinement.max_points) refine_options.max_points = *r.inputs.refinement.max_points;
  if (progress)
    refine_options.progress = [&forest](const Refine_statistics& s) {
      std::cerr << "\rrefine: round " << s.rounds << ", " << s.splits << " splits, " << forest.point_count() << " points"
                << std::flush;
    };
  clock.lap();
  r.refined = refine_forest(forest, criteria, refine_options);
  r.seconds.refine = clock.lap();
  if (progress)
    std::cerr << "\rrefine: " << r.refined.rounds << " rounds, " << r.refined.splits << " splits, " << forest.point_count() << " points"
              << elapsed(r.seconds.refine) << "\n";
  r.leaves_after_refinement = forest.counts().leaves;

  r.balanced = overrides.balance == "algorithm2" ? balance(forest) : balance_synchronous(forest);
  r.seconds.balance = clock.lap();
  if (progress) std::cerr << "balance: " << r.balanced.passes << " passes, " << r.balanced.splits << " splits" << elapsed(r.seconds.balance) << "\n";
  if (overrides.no_smoothing) {
    r.counts = forest.counts();
    return r;
  }

  Tessellation_cache cache;
  Smoothing_options smoothing_options;
  smoothing_options.max_loops = overrides.max_smoothing_loops;
  smoothing_options.max_depth = max_depth;
  smoothing_options.max_points = refine_options.max_points;
  if (progress)
    smoothing_options.progress = [&forest](const Smoothing_statistics& s) {
      std::cerr << "\rsmoothing: loop " << s.loops << ", " << s.points_inserted << " points inserted, " << s.refinements
                << " refinements, " << forest.point_count() << " points" << std::flush;
    };
  r.smoothed = make_leaves_splittable(forest, r.grid.frame, cache, smoothing_options);
  r.seconds.smoothing = clock.lap();
  if (progress)
    std::cerr << "\rsmoothing: " << r.smoothed.loops << " loops, " << r.smoothed.points_inserted << " points inserted, "
              << r.smoothed.refinements << " refinements, " << forest.point_count() << " points" << elapsed(r.seconds.smoothing) << "\n";
  r.counts = forest.counts();

  r.mesh = assemble_mesh(forest, r.grid.frame, cache, r.region_names, &r.cells);
  r.seconds.tessellate = clock.lap();
  if (progress) std::cerr << "tessellate: " << r.mesh->cells.size() << " cells, " << r.mesh->points.size() << " points" << elapsed(r.seconds.tessellate) << "\n";
  r.templates = cache.misses();
  r.leaves_per_second = static_cast<double>(r.smoothed.leaf_decisions + r.cells.leaves) /
                        std::max(1e-9, r.seconds.smoothing + r.seconds.tessellate);
  return r;
}

std::optional<check::Check_report> run_checks(const Mesh& mesh, const Pipeline_result& p, const Refinement_overrides& overrides,
                                              bool progress) {
  if (!overrides.check && (overrides.no_check || mesh.points.size() >= 100'000)) return std::nullopt;
  if (progress) std::cerr << "check: " << mesh.points.size() << " points, " << mesh.cells.size() << " cells\n";
  return check::check_mesh(mesh, p.expected_volumes());
}

std::string verdict_text(const check::Check_report& report) {
  const auto verdict = [](bool ok, std::size_t n) { return ok ? std::string("ok") : std::to_string(n) + " violations"; };
  return std::string(report.admissible() ? "admissible" : "NOT admissible") + " (conformity " +
         verdict(report.conformity.ok(), report.conformity.violations.size()) + ", Delaunay " +
         verdict(report.delaunay.ok(), report.delaunay.violations.size()) + ", Theorem 4 " +
         verdict(report.theorem_4.ok(), report.theorem_4.violations.size()) + ", Voronoi vertices " +
         verdict(report.voronoi.ok(), report.voronoi.violations.size()) + ")";
}

void require_admissible(const Mesh& mesh, const check::Check_report& report) {
  if (report.admissible()) return;
  std::size_t shown = 0;
  const auto show = [&](const std::string& line) {
    if (shown++ < 10) std::cerr << "metree: " << line << "\n";
  };
  for (const auto& v : report.conformity.violations) show(check::describe(mesh, v));
  for (const auto& v : report.delaunay.violations) show(check::describe(mesh, v));
  for (const auto& v : report.theorem_4.violations) show(check::describe(mesh, v));
  for (const auto& v : report.voronoi.violations) show(check::describe(mesh, v));
  throw Internal_error("the mesh failed the exact checkers (a bug in metree, or an erratum of the paper)");
}

}  // namespace metree::cli
