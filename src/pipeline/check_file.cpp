// `metree check` on any mesh file (pipeline.hpp): io reads it and its box-data files, the checkers judge.
#include "metree/check/findings.hpp"
#include "metree/check/reference.hpp"
#include "metree/pipeline.hpp"

namespace metree::pipeline {

Check_file_result check_mesh_file(const Check_file_options& options) {
  Mesh mesh = io::read_mesh_file(options.mesh);
  check::Check_report report =
      options.reference ? check::reference::check_mesh(mesh) : check::check_mesh(mesh, {}, options.threads);
  check::Supplied_box_data supplied;
  if (options.volumes) supplied.volumes = io::read_volumes_csv(io::read_file(*options.volumes), *options.volumes, mesh);
  if (options.edges) supplied.couplings = io::read_edges_csv(io::read_file(*options.edges), *options.edges, mesh);
  check::Findings findings = check::classify_findings(mesh, report, options.tolerance, supplied);
  return Check_file_result{std::move(mesh), std::move(report), std::move(findings)};
}

}  // namespace metree::pipeline
