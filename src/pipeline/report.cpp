// The verdict of the checkers on the pipeline's own mesh, the names of the typed options and the
// parsing of their exact values.
#include "metree/kernel/decimal.hpp"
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

Rational parse_positive(std::string_view text, const std::string& option) {
  Rational value;
  try {
    value = parse_rational(text);
  } catch (const Input_error& e) {
    throw Input_error(option + ": " + e.what());
  }
  if (sgn(value) <= 0) throw Input_error(option + " must be positive, not '" + std::string(text) + "'");
  return value;
}

geometry::Axis_lengths parse_axis_lengths(const std::vector<std::string>& texts, const std::string& option) {
  if (texts.size() != 1 && texts.size() != 3)
    throw Input_error(option + " takes one length or three (hx,hy,hz), not " + std::to_string(texts.size()));
  geometry::Axis_lengths lengths;
  for (std::size_t k = 0; k < 3; ++k) lengths[k] = parse_positive(texts[texts.size() == 1 ? 0 : k], option);
  return lengths;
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
