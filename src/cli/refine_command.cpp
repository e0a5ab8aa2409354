// `metree refine FILE`: the pipeline up to the mesh (metree/pipeline.hpp), its counts and the checkers'
// verdict, as text or JSON.
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"

namespace metree::cli {
namespace {

using Json = nlohmann::ordered_json;

Json forest_json(const pipeline::Pipeline_result& p) {
  const forest::Forest_counts& c = p.meshed.counts;
  const forest::Refine_statistics& refined = p.refined;
  return {{"device", p.input.device.name},
          {"macro_elements", p.grid.elements.size()},
          {"leaves", c.leaves},
          {"bricks", c.leaves_by_type[0]},
          {"prisms", c.leaves_by_type[1]},
          {"pyramids", c.leaves_by_type[2]},
          {"points", c.points},
          {"leaves_after_refinement", p.leaves_after_refinement},
          {"refine_rounds", refined.rounds},
          {"refine_splits", refined.splits},
          {"splits_by_size", refined.by_size},
          {"splits_by_doping", refined.by_doping},
          {"splits_by_interface", refined.by_interface},
          {"splits_by_field", refined.by_field},
          {"blocked_by_min_size", refined.blocked_by_min_size},
          {"doping_ties", refined.doping_ties},
          {"balance", pipeline::to_string(p.options.mesh.balance)},
          {"balance_passes", p.meshed.balanced.passes},
          {"balance_splits", p.meshed.balanced.splits}};
}

Json mesh_json(const pipeline::Pipeline_result& p) {
  const tessellate::Smoothing_statistics& smoothed = p.meshed.smoothed;
  const auto& cells = p.meshed.cells.cells_by_type;
  Json j{{"smoothing_loops", smoothed.loops},
         {"points_before_smoothing", smoothed.points_before},
         {"added_points", smoothed.points_added},
         {"added_points_percent", smoothed.added_percent()},
         {"inserted_points", smoothed.points_inserted},
         {"smoothing_refinements", smoothed.refinements},
         {"settling_refinements", smoothed.settling_refinements},
         {"deeper_refinements", smoothed.deeper_refinements},
         {"boundary_refinements", smoothed.boundary_refinements},
         {"elements", p.meshed.mesh->cells.size()},
         {"tetrahedra", cells[0]},
         {"pyramid_elements", cells[1]},
         {"prism_elements", cells[2]},
         {"hexahedra", cells[3]},
         {"templates", p.meshed.templates.misses()},
         {"template_hits", p.meshed.templates.hits()},
         {"leaf_decisions", smoothed.leaf_decisions},
         {"leaves_per_second", p.meshed.leaves_per_second},
         {"bytes_per_leaf", p.meshed.counts.bytes_per_leaf},
         {"bytes_per_point", p.meshed.counts.bytes_per_point}};
  if (const auto& report = p.meshed.report)
    j["check"] = {{"admissible", report->admissible()},
                  {"conformity_violations", report->conformity.violations.size()},
                  {"delaunay_violations", report->delaunay.violations.size()},
                  {"theorem_4_violations", report->theorem_4.violations.size()},
                  {"voronoi_violations", report->voronoi.violations.size()}};
  const pipeline::Stage_seconds& s = p.seconds;
  j["seconds"] = {{"read", s.read},         {"fit", s.fit},           {"refine", s.refine}, {"balance", s.balance},
                  {"smoothing", s.smoothing}, {"tessellate", s.tessellate}, {"check", s.check}};
  return j;
}

void print_forest_text(const pipeline::Pipeline_result& p) {
  const forest::Refine_statistics& refined = p.refined;
  std::cout << "device '" << p.input.device.name << "': " << p.grid.elements.size() << " macro-elements"
            << (p.options.isotropic ? " (isotropic refinement)" : "") << "\n"
            << "refinement: " << refined.splits << " splits in " << refined.rounds << " rounds (size " << refined.by_size
            << ", doping " << refined.by_doping << ", interface " << refined.by_interface << ", field " << refined.by_field
            << "), " << refined.blocked_by_min_size << " stopped by min_size, " << p.leaves_after_refinement << " leaves\n"
            << "balance (" << pipeline::to_string(p.options.mesh.balance) << "): " << p.meshed.balanced.splits << " splits in "
            << p.meshed.balanced.passes << " passes\n";
}

void print_leaves_text(const forest::Forest_counts& c) {
  std::cout << "The forest has " << c.leaves << " leaves: " << c.leaves_by_type[0] << " bricks, " << c.leaves_by_type[1]
            << " prisms and " << c.leaves_by_type[2] << " pyramids; " << c.points << " points\n";
}

void print_mesh_text(const pipeline::Pipeline_result& p) {
  const tessellate::Smoothing_statistics& smoothed = p.meshed.smoothed;
  const auto& cells = p.meshed.cells.cells_by_type;
  const forest::Forest_counts& counts = p.meshed.counts;
  const pipeline::Stage_seconds& s = p.seconds;
  std::cout << std::setprecision(3) << std::fixed;
  std::cout << "smoothing (Algorithm 3): " << smoothed.loops << " loops, " << smoothed.points_added << " points added ("
            << smoothed.added_percent() << "% of " << smoothed.points_before << "): " << smoothed.points_inserted << " inserted, "
            << smoothed.refinements << " refinements (" << smoothed.settling_refinements << " across one axis that settles the leaf, "
            << smoothed.deeper_refinements << " past the tree's depth, " << smoothed.boundary_refinements
            << " for a sphere across the boundary)\n";
  print_leaves_text(counts);
  std::cout << "The mesh has " << p.meshed.mesh->cells.size() << " elements: " << cells[0] << " tetrahedra, " << cells[1]
            << " pyramids, " << cells[2] << " prisms, " << cells[3] << " hexahedra (" << p.meshed.templates.misses()
            << " leaf templates, " << std::setprecision(0) << p.meshed.leaves_per_second << " leaves per second)\n"
            << std::setprecision(3);
  if (p.meshed.report)
    std::cout << "check: " << pipeline::verdict_text(*p.meshed.report) << "\n";
  else
    std::cout << "check: skipped (--check runs it)\n";
  std::cout << "memory: " << counts.bytes_per_leaf << " bytes per leaf, " << counts.bytes_per_point << " bytes per point\n"
            << "seconds: read " << s.read << ", fit " << s.fit << ", refine " << s.refine << ", balance " << s.balance
            << ", smoothing " << s.smoothing << ", tessellate " << s.tessellate << ", check " << s.check << "\n";
}

}  // namespace

int run_refine(const Pipeline_command_options& options) {
  pipeline::Pipeline_options pipeline_options = to_pipeline_options(options);
  pipeline_options.mesh.box_data = false;
  pipeline_options.mesh.require_admissible = false;  // the report is printed first, then refused below
  const pipeline::Pipeline_result p =
      pipeline::run_pipeline(pipeline::read_pipeline_input(options.device.file, {options.device.grid}), pipeline_options);

  if (options.json) {
    Json j = forest_json(p);
    if (p.meshed.mesh) j.update(mesh_json(p));
    else j["smoothing"] = "skipped";
    std::cout << j.dump() << "\n";
  } else {
    print_forest_text(p);
    if (p.meshed.mesh) {
      print_mesh_text(p);
    } else {
      print_leaves_text(p.meshed.counts);
      std::cout << "smoothing and tessellation: skipped (--no-smoothing)\n";
    }
  }
  if (p.meshed.report) pipeline::require_admissible(*p.meshed.mesh, *p.meshed.report);
  return 0;
}

}  // namespace metree::cli
