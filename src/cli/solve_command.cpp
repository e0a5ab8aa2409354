// `metree solve FILE --contact NAME=V ...`: the pipeline to the mesh and its box data, then the
// box-method solve with the device's contacts (pipeline::solve_contacts, metree/solve.hpp).
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>

#include "commands.hpp"
#include "metree/kernel/decimal.hpp"
#include "metree/kernel/errors.hpp"
#include "usage_error.hpp"

namespace metree::cli {

namespace {

// "NAME=V" to the name and the voltage (exact decimal or p/q, then a double: the solve is in doubles).
std::map<std::string, double> parse_biases(const std::vector<std::string>& arguments) {
  std::map<std::string, double> biases;
  for (const auto& argument : arguments) {
    const auto equals = argument.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == argument.size())
      throw Usage_error("--contact takes NAME=V (e.g. --contact drain=1.5), not '" + argument + "'");
    const std::string name = argument.substr(0, equals);
    Rational voltage;
    try {
      voltage = parse_rational(argument.substr(equals + 1));
    } catch (const Input_error& e) {
      throw Usage_error("--contact " + argument + ": the voltage is not an exact number: " + e.what());
    }
    if (!biases.emplace(name, voltage.get_d()).second) throw Usage_error("--contact " + name + " is given twice");
  }
  return biases;
}

std::string to_text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

}  // namespace

int run_solve(const Pipeline_command_options& options, const Solve_command_options& solve_options) {
  const auto biases = parse_biases(solve_options.contacts);  // usage errors before any work
  pipeline::Pipeline_input input = pipeline::read_pipeline_input(options.device.file, {options.device.grid});
  pipeline::check_contact_names(input, biases);  // and unknown contacts
  pipeline::Pipeline_options pipeline_options = to_pipeline_options(options);
  pipeline_options.mesh.check = pipeline::Check_policy::never;
  const pipeline::Pipeline_result p = pipeline::run_pipeline(std::move(input), pipeline_options);
  const geometry::Device& device = p.input.device;
  const Mesh& mesh = *p.meshed.mesh;
  const auto started = std::chrono::steady_clock::now();
  const solve::Solution s = pipeline::solve_contacts(p, biases, solve_options.max_unknowns);
  const double solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  if (solve_options.output) {
    std::string csv = "i,potential\n";
    for (std::size_t i = 0; i < s.field.potentials.size(); ++i) csv += std::to_string(i) + "," + to_text(s.field.potentials[i]) + "\n";
    io::write_file_atomically(*solve_options.output, csv);
  }

  double total_current = 0;
  for (const auto& c : s.contacts) total_current += c.current;
  if (options.json) {
    nlohmann::json j;
    j["device"] = device.name;
    j["points"] = mesh.points.size();
    j["cells"] = mesh.cells.size();
    j["unknowns"] = s.field.unknowns;
    for (const auto& c : s.contacts)
      j["contacts"].push_back({{"name", c.name}, {"points", c.points.size()}, {"voltage", c.voltage}, {"current", c.current}});
    j["sum_of_currents"] = total_current;
    j["residual"] = s.field.residual;
    j["m_matrix"] = {{"holds", s.m_matrix.is_m_matrix}, {"reason", s.m_matrix.reason},
                     {"strictly_dominant_rows", s.m_matrix.strictly_dominant_rows}, {"free_rows", s.m_matrix.free_rows}};
    j["seconds"] = {{"voronoi", p.seconds.voronoi}, {"solve", solve_seconds}};
    if (solve_options.output) j["output"] = *solve_options.output;
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::cout << "device '" << device.name << "': " << mesh.points.size() << " points, " << mesh.cells.size() << " cells, "
            << s.field.unknowns << " unknowns\n";
  for (const auto& c : s.contacts)
    std::cout << "contact '" << c.name << "': " << c.points.size() << " points, " << to_text(c.voltage) << " V"
              << (biases.count(c.name) != 0 ? "" : " (default)") << ", current " << to_text(c.current) << "\n";
  std::cout << "sum of currents: " << to_text(total_current) << " (zero up to round-off: the box method conserves)\n"
            << "residual: " << to_text(s.field.residual) << "\n"
            << "M-matrix: "
            << (s.m_matrix.is_m_matrix ? "yes, nonsingular (" + std::to_string(s.m_matrix.strictly_dominant_rows) + " of " +
                                             std::to_string(s.m_matrix.free_rows) + " free rows strictly dominant)"
                                       : "no: " + s.m_matrix.reason)
            << "\n";
  if (solve_options.output) std::cout << "potentials written to " << *solve_options.output << "\n";
  return 0;
}

}  // namespace metree::cli
