// `metree refine FILE`: the pipeline up to the mesh (pipeline.hpp), its counts and the checkers' verdict.
#include <unistd.h>

#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "metree/check.hpp"
#include "metree/kernel/errors.hpp"
#include "pipeline.hpp"

namespace metree::cli {

int run_refine(const Device_options& options, const Refinement_overrides& overrides, const Output_options& output) {
  const bool progress = !output.quiet && isatty(STDERR_FILENO) == 1;
  const Pipeline_result p = run_pipeline(options, overrides, progress);
  const Device& device = p.device;
  const Macro_grid& grid = p.grid;
  const Refine_statistics& refined = p.refined;
  const Balance_statistics& balanced = p.balanced;
  const std::size_t leaves_after_refinement = p.leaves_after_refinement;

  if (overrides.no_smoothing) {
    const Forest_counts& c = p.counts;
    if (output.json)
      std::cout << "{\"device\": \"" << device.name << "\", \"macro_elements\": " << grid.elements.size()
                << ", \"leaves\": " << c.leaves << ", \"points\": " << c.points << ", \"refine_splits\": " << refined.splits
                << ", \"balance_splits\": " << balanced.splits << ", \"smoothing\": \"skipped\"}\n";
    else
      std::cout << "device '" << device.name << "': " << grid.elements.size() << " macro-elements"
                << (overrides.isotropic ? " (isotropic refinement)" : "") << "\n"
                << "refinement: " << refined.splits << " splits in " << refined.rounds << " rounds, "
                << leaves_after_refinement << " leaves\n"
                << "balance (" << overrides.balance << "): " << balanced.splits << " splits in " << balanced.passes
                << " passes\n"
                << "The forest has " << c.leaves << " leaves: " << c.leaves_by_type[0] << " bricks, " << c.leaves_by_type[1]
                << " prisms and " << c.leaves_by_type[2] << " pyramids; " << c.points << " points\n"
                << "smoothing and tessellation: skipped (--no-smoothing)\n";
    return 0;
  }

  const Smoothing_statistics& smoothed = p.smoothed;
  const Forest_counts& counts = p.counts;
  const Tessellation_counts& cells = p.cells;
  const Mesh& mesh = *p.mesh;
  const double leaves_per_second = p.leaves_per_second;
  const double read_seconds = p.seconds.read, fit_seconds = p.seconds.fit, refine_seconds = p.seconds.refine,
               balance_seconds = p.seconds.balance, smoothing_seconds = p.seconds.smoothing,
               tessellate_seconds = p.seconds.tessellate;
  Stopwatch clock;

  const std::optional<check::Check_report> report = run_checks(mesh, p, overrides, progress);
  const double check_seconds = clock.lap();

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
              << ", \"settling_refinements\": " << smoothed.settling_refinements
              << ", \"deeper_refinements\": " << smoothed.deeper_refinements << ", \"elements\": " << mesh.cells.size()
              << ", \"tetrahedra\": " << cells.cells_by_type[0] << ", \"pyramid_elements\": " << cells.cells_by_type[1]
              << ", \"prism_elements\": " << cells.cells_by_type[2] << ", \"hexahedra\": " << cells.cells_by_type[3]
              << ", \"templates\": " << p.templates << ", \"leaves_per_second\": " << leaves_per_second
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
              << " inserted, " << smoothed.refinements << " refinements (" << smoothed.settling_refinements
              << " across one axis that settles the leaf, " << smoothed.deeper_refinements << " past the tree's depth)\n"
              << "The forest has " << counts.leaves << " leaves: " << counts.leaves_by_type[0] << " bricks, "
              << counts.leaves_by_type[1] << " prisms and " << counts.leaves_by_type[2] << " pyramids; " << counts.points
              << " points\n"
              << "The mesh has " << mesh.cells.size() << " elements: " << cells.cells_by_type[0] << " tetrahedra, "
              << cells.cells_by_type[1] << " pyramids, " << cells.cells_by_type[2] << " prisms, "
              << cells.cells_by_type[3] << " hexahedra (" << p.templates << " leaf templates, "
              << std::setprecision(0) << leaves_per_second << " leaves per second)\n"
              << std::setprecision(3);
    if (report)
      std::cout << "check: " << verdict_text(*report) << "\n";
    else
      std::cout << "check: skipped (--check runs it)\n";
    std::cout << "memory: " << counts.bytes_per_leaf << " bytes per leaf, " << counts.bytes_per_point << " bytes per point\n"
              << "seconds: read " << read_seconds << ", fit " << fit_seconds << ", refine " << refine_seconds
              << ", balance " << balance_seconds << ", smoothing " << smoothing_seconds << ", tessellate "
              << tessellate_seconds << ", check " << check_seconds << "\n";
  }
  if (report) require_admissible(mesh, *report);
  return 0;
}

}  // namespace metree::cli
