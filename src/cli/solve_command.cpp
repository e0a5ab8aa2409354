// `metree solve FILE --contact NAME=V ...`: the pipeline to the mesh (pipeline.hpp), its box data (the
// voronoi stage) and the box-method solver (metree/solve.hpp). The only place that joins them.
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>

#include "commands.hpp"
#include "metree/io.hpp"
#include "metree/kernel/decimal.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/solve.hpp"
#include "metree/voronoi.hpp"
#include "pipeline.hpp"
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

std::string where(const Source_location& location) { return location.file + ":" + std::to_string(location.line); }

}  // namespace

int run_solve(const Device_options& device_options, const Refinement_overrides& overrides, const Solve_command_options& options) {
  const auto biases = parse_biases(options.contacts);  // usage errors before any work
  const bool progress = !options.quiet && isatty(STDERR_FILENO) == 1;
  const Pipeline_result p = run_pipeline(device_options, overrides, progress);
  const Device& device = p.device;

  std::vector<solve::Biased_contact> contacts;
  for (const Contact& c : device.contacts) {
    const auto bias = biases.find(c.name);
    contacts.push_back({c.name, c.min, c.max, where(c.location), bias == biases.end() ? 0.0 : bias->second});
  }
  for (const auto& [name, voltage] : biases)
    if (std::none_of(device.contacts.begin(), device.contacts.end(), [&](const Contact& c) { return c.name == name; })) {
      std::string known;
      for (const Contact& c : device.contacts) known += (known.empty() ? "" : ", ") + c.name;
      throw Input_error(device_options.file + ": error[E1206]: --contact " + name + ": the device has no contact '" + name +
                        "' (its contacts: " + (known.empty() ? "none" : known) + ")");
    }

  const Mesh& mesh = *p.mesh;
  Stopwatch clock;
  const Box_data data = assemble_voronoi_surfaces(mesh);
  const double voronoi_seconds = clock.lap();
  solve::Solve_options solve_options;
  solve_options.max_unknowns = options.max_unknowns;
  solve_options.source = device_options.file;
  const solve::Solution s = solve::solve_contacts(mesh, data, contacts, solve_options);
  const double solve_seconds = clock.lap();

  if (options.output) {
    std::string csv = "i,potential\n";
    for (std::size_t i = 0; i < s.field.potentials.size(); ++i) csv += std::to_string(i) + "," + to_text(s.field.potentials[i]) + "\n";
    io::write_file_atomically(*options.output, csv);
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
    j["seconds"] = {{"voronoi", voronoi_seconds}, {"solve", solve_seconds}};
    if (options.output) j["output"] = *options.output;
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
  if (options.output) std::cout << "potentials written to " << *options.output << "\n";
  return 0;
}

}  // namespace metree::cli
