// The verdict of the checkers on the pipeline's own mesh, and the names of the typed options.
#include "metree/kernel/errors.hpp"
#include "metree/pipeline.hpp"

namespace metree::pipeline {
namespace {

constexpr std::size_t listed_violations = 10;

}  // namespace

const char* to_string(Balance_variant variant) {
  return variant == Balance_variant::algorithm_2 ? "algorithm2" : "synchronous";
}

std::optional<Balance_variant> balance_variant_from_string(std::string_view name) {
  for (const Balance_variant v : {Balance_variant::synchronous, Balance_variant::algorithm_2})
    if (name == to_string(v)) return v;
  return std::nullopt;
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
  std::string message = "the mesh failed the exact checkers (a bug in metree, or an erratum of the paper): " + verdict_text(report);
  std::size_t listed = 0;
  const auto list = [&](const std::string& line) {
    if (listed++ < listed_violations) message += "\n  " + line;
  };
  for (const auto& v : report.conformity.violations) list(check::describe(mesh, v));
  for (const auto& v : report.delaunay.violations) list(check::describe(mesh, v));
  for (const auto& v : report.theorem_4.violations) list(check::describe(mesh, v));
  for (const auto& v : report.voronoi.violations) list(check::describe(mesh, v));
  throw Internal_error(message);
}

}  // namespace metree::pipeline
