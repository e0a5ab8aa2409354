// `metree refine FILE`: fitting, refinement (Section 4.3) and balance (Algorithm 2), with counts.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "metree/balance.hpp"
#include "metree/check.hpp"
#include "metree/forest.hpp"
#include "metree/geometry/device_reader.hpp"
#include "metree/kernel/decimal.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/tessellate.hpp"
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

class Stopwatch {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return seconds;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

int run_refine(const Device_options& options, const Refinement_overrides& overrides, const Output_options& output) {
  const bool progress = !output.quiet && isatty(STDERR_FILENO) == 1;
  Stopwatch clock;
  const Device device = read_device_file(options.file);
  Refinement_and_doping inputs = read_refinement_file(options.file, device);
  apply(overrides, inputs.refinement);
  const int max_depth = inputs.refinement.max_depth.value_or(20);
  const double read_seconds = clock.lap();

  // Two lattice levels beyond max_depth stay free for the points Algorithm 3 inserts.
  const Macro_grid grid = fit_device(device, {options.grid, max_depth + 2});
  const double fit_seconds = clock.lap();
  if (progress) std::cerr << "fit: " << grid.elements.size() << " macro-elements\n";

  std::vector<Sample_field> fields;
  const auto directory = std::filesystem::path(options.file).parent_path();
  for (const auto& f : inputs.refinement.fields) {
    const std::filesystem::path path(f.csv_path);
    fields.push_back(Sample_field::from_csv_file(path.is_absolute() ? path.string() : (directory / path).string()));
  }
  std::vector<std::string> region_names;
  for (const auto& r : device.regions) region_names.push_back(r.name);
  Doping_field doping(inputs.doping, inputs.refinement.intrinsic_density, region_names);
  const Refinement_criteria criteria(device, grid, inputs.refinement, std::move(doping), std::move(fields));

  std::vector<Forest::Root> roots;
  for (const auto& m : grid.elements) roots.push_back({m.element, m.region});
  Forest forest(roots);
  Refine_options refine_options;
  refine_options.isotropic = overrides.isotropic;
  refine_options.max_depth = max_depth;
  if (inputs.refinement.max_points) refine_options.max_points = *inputs.refinement.max_points;
  if (progress)
    refine_options.progress = [&forest](const Refine_statistics& s) {
      std::cerr << "\rrefine: round " << s.rounds << ", " << s.splits << " splits, " << forest.point_count() << " points"
                << std::flush;
    };
  clock.lap();
  const Refine_statistics refined = refine_forest(forest, criteria, refine_options);
  const double refine_seconds = clock.lap();
  if (progress) std::cerr << "\n";
  const std::size_t leaves_after_refinement = forest.counts().leaves;

  const Balance_statistics balanced = overrides.balance == "algorithm2" ? balance(forest) : balance_synchronous(forest);
  const double balance_seconds = clock.lap();
  if (progress) std::cerr << "balance: " << balanced.passes << " passes, " << balanced.splits << " splits\n";

  if (overrides.no_smoothing) {
    const Forest_counts c = forest.counts();
    if (output.json)
      std::cout << "{\"device\": \"" << device.name << "\", \"macro_elements\": " << grid.elements.size()
                << ", \"leaves\": " << c.leaves << ", \"points\": " << c.points << ", \"refine_splits\": " << refined.splits
                << ", \"balance_splits\": " << balanced.splits << ", \"smoothing\": \"skipped\"}\n";
    else
      std::cout << "device '" << device.name << "': " << grid.elements.size() << " macro-elements\n"
                << "refinement: " << refined.splits << " splits in " << refined.rounds << " rounds, "
                << leaves_after_refinement << " leaves\n"
                << "balance (" << overrides.balance << "): " << balanced.splits << " splits in " << balanced.passes
                << " passes\n"
                << "The forest has " << c.leaves << " leaves: " << c.leaves_by_type[0] << " bricks, " << c.leaves_by_type[1]
                << " prisms and " << c.leaves_by_type[2] << " pyramids; " << c.points << " points\n"
                << "smoothing and tessellation: skipped (--no-smoothing)\n";
    return 0;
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
  const Smoothing_statistics smoothed = make_leaves_splittable(forest, grid.frame, cache, smoothing_options);
  const double smoothing_seconds = clock.lap();
  if (progress) std::cerr << "\n";
  const Forest_counts counts = forest.counts();

  Tessellation_counts cells;
  const Mesh mesh = assemble_mesh(forest, grid.frame, cache, region_names, &cells);
  const double tessellate_seconds = clock.lap();
  const double leaves_per_second =
      static_cast<double>(smoothed.leaf_decisions + cells.leaves) / std::max(1e-9, smoothing_seconds + tessellate_seconds);

  const bool run_checks = overrides.check || (!overrides.no_check && mesh.points.size() < 100'000);
  std::optional<check::Check_report> report;
  if (run_checks) {
    if (progress) std::cerr << "check: " << mesh.points.size() << " points, " << mesh.cells.size() << " cells\n";
    check::Conformity_options expected;
    Rational total = 0;
    for (const auto& m : grid.elements) {
      const Rational v = physical_volume(m.element, grid.frame);
      expected.region_volumes[m.region] += v;
      total += v;
    }
    expected.domain_volume = total;
    report = check::check_mesh(mesh, expected);
  }
  const double check_seconds = clock.lap();
  const auto verdict = [&](bool ok, std::size_t n) { return ok ? std::string("ok") : std::to_string(n) + " violations"; };

  if (output.json) {
    std::cout << std::setprecision(6) << "{\"device\": \"" << device.name << "\", \"macro_elements\": " << grid.elements.size()
              << ", \"leaves\": " << counts.leaves << ", \"bricks\": " << counts.leaves_by_type[0]
              << ", \"prisms\": " << counts.leaves_by_type[1] << ", \"pyramids\": " << counts.leaves_by_type[2]
              << ", \"points\": " << counts.points << ", \"leaves_after_refinement\": " << leaves_after_refinement
              << ", \"refine_rounds\": " << refined.rounds << ", \"refine_splits\": " << refined.splits
              << ", \"splits_by_size\": " << refined.by_size << ", \"splits_by_doping\": " << refined.by_doping
              << ", \"splits_by_interface\": " << refined.by_interface << ", \"splits_by_field\": " << refined.by_field
              << ", \"blocked_by_min_size\": " << refined.blocked_by_min_size << ", \"doping_ties\": " << refined.doping_ties
              << ", \"balance\": \"" << overrides.balance << "\", \"balance_passes\": " << balanced.passes
              << ", \"balance_splits\": " << balanced.splits << ", \"smoothing_loops\": " << smoothed.loops
              << ", \"points_before_smoothing\": " << smoothed.points_before << ", \"added_points\": " << smoothed.points_added
              << ", \"added_points_percent\": " << smoothed.added_percent()
              << ", \"inserted_points\": " << smoothed.points_inserted << ", \"smoothing_refinements\": " << smoothed.refinements
              << ", \"deeper_refinements\": " << smoothed.deeper_refinements << ", \"elements\": " << mesh.cells.size()
              << ", \"tetrahedra\": " << cells.cells_by_type[0] << ", \"pyramid_elements\": " << cells.cells_by_type[1]
              << ", \"prism_elements\": " << cells.cells_by_type[2] << ", \"hexahedra\": " << cells.cells_by_type[3]
              << ", \"templates\": " << cache.misses() << ", \"leaves_per_second\": " << leaves_per_second
              << ", \"bytes_per_leaf\": " << counts.bytes_per_leaf << ", \"bytes_per_point\": " << counts.bytes_per_point;
    if (report)
      std::cout << ", \"check\": {\"admissible\": " << (report->admissible() ? "true" : "false")
                << ", \"conformity_violations\": " << report->conformity.violations.size()
                << ", \"delaunay_violations\": " << report->delaunay.violations.size()
                << ", \"theorem_4_violations\": " << report->theorem_4.violations.size()
                << ", \"voronoi_violations\": " << report->voronoi.violations.size() << "}";
    std::cout << ", \"seconds\": {\"read\": " << read_seconds << ", \"fit\": " << fit_seconds << ", \"refine\": "
              << refine_seconds << ", \"balance\": " << balance_seconds << ", \"smoothing\": " << smoothing_seconds
              << ", \"tessellate\": " << tessellate_seconds << ", \"check\": " << check_seconds << "}}\n";
  } else {
    std::cout << std::setprecision(3) << std::fixed;
    std::cout << "device '" << device.name << "': " << grid.elements.size() << " macro-elements"
              << (overrides.isotropic ? " (isotropic refinement)" : "") << "\n"
              << "refinement: " << refined.splits << " splits in " << refined.rounds << " rounds (size " << refined.by_size
              << ", doping " << refined.by_doping << ", interface " << refined.by_interface << ", field "
              << refined.by_field << "), " << refined.blocked_by_min_size << " stopped by min_size, "
              << leaves_after_refinement << " leaves\n"
              << "balance (" << overrides.balance << "): " << balanced.splits << " splits in " << balanced.passes
              << " passes\n"
              << "smoothing (Algorithm 3): " << smoothed.loops << " loops, " << smoothed.points_added << " points added ("
              << smoothed.added_percent() << "% of " << smoothed.points_before << "): " << smoothed.points_inserted
              << " inserted, " << smoothed.refinements << " refinements (" << smoothed.deeper_refinements
              << " past the tree's depth)\n"
              << "The forest has " << counts.leaves << " leaves: " << counts.leaves_by_type[0] << " bricks, "
              << counts.leaves_by_type[1] << " prisms and " << counts.leaves_by_type[2] << " pyramids; " << counts.points
              << " points\n"
              << "The mesh has " << mesh.cells.size() << " elements: " << cells.cells_by_type[0] << " tetrahedra, "
              << cells.cells_by_type[1] << " pyramids, " << cells.cells_by_type[2] << " prisms, "
              << cells.cells_by_type[3] << " hexahedra (" << cache.misses() << " leaf templates, "
              << std::setprecision(0) << leaves_per_second << " leaves per second)\n"
              << std::setprecision(3);
    if (report)
      std::cout << "check: " << (report->admissible() ? "admissible" : "NOT admissible") << " (conformity "
                << verdict(report->conformity.ok(), report->conformity.violations.size()) << ", Delaunay "
                << verdict(report->delaunay.ok(), report->delaunay.violations.size()) << ", Theorem 4 "
                << verdict(report->theorem_4.ok(), report->theorem_4.violations.size()) << ", Voronoi vertices "
                << verdict(report->voronoi.ok(), report->voronoi.violations.size()) << ")\n";
    else
      std::cout << "check: skipped (--check runs it)\n";
    std::cout << "memory: " << counts.bytes_per_leaf << " bytes per leaf, " << counts.bytes_per_point << " bytes per point\n"
              << "seconds: read " << read_seconds << ", fit " << fit_seconds << ", refine " << refine_seconds
              << ", balance " << balance_seconds << ", smoothing " << smoothing_seconds << ", tessellate "
              << tessellate_seconds << ", check " << check_seconds << "\n";
  }
  if (report && !report->admissible()) {
    std::size_t shown = 0;
    const auto show = [&](const std::string& line) {
      if (shown++ < 10) std::cerr << "metree: " << line << "\n";
    };
    for (const auto& v : report->conformity.violations) show(check::describe(mesh, v));
    for (const auto& v : report->delaunay.violations) show(check::describe(mesh, v));
    for (const auto& v : report->theorem_4.violations) show(check::describe(mesh, v));
    for (const auto& v : report->voronoi.violations) show(check::describe(mesh, v));
    throw Internal_error("the mesh failed the exact checkers (a bug in metree, or an erratum of the paper)");
  }
  return 0;
}

}  // namespace metree::cli
