// `metree solve` (pipeline.hpp): the device's contacts at the given voltages, on the box-method matrix of
// the pipeline's mesh.
#include <algorithm>

#include "metree/kernel/errors.hpp"
#include "metree/pipeline.hpp"

namespace metree::pipeline {

void check_contact_names(const Pipeline_input& input, const std::map<std::string, double>& voltages) {
  const auto& contacts = input.device.contacts;
  for (const auto& entry : voltages) {
    const std::string& name = entry.first;
    if (std::none_of(contacts.begin(), contacts.end(), [&name](const geometry::Contact& c) { return c.name == name; })) {
      std::string known;
      for (const geometry::Contact& c : contacts) known += (known.empty() ? "" : ", ") + c.name;
      throw Input_error(input.file + ": error[E1206]: --contact " + name + ": the device has no contact '" + name + "' (its contacts: " +
                        (known.empty() ? "none" : known) + ")");
    }
  }
}

solve::Solution solve_contacts(const Pipeline_result& result, const std::map<std::string, double>& voltages,
                               std::size_t max_unknowns) {
  check_contact_names(result.input, voltages);
  if (!result.meshed.mesh || !result.meshed.box_data)
    throw Internal_error("solve_contacts needs a mesh and its box data (Mesh_options::smoothing and box_data)");
  std::vector<solve::Biased_contact> contacts;
  for (const geometry::Contact& c : result.input.device.contacts) {
    const auto voltage = voltages.find(c.name);
    contacts.push_back({c.name, c.min, c.max, c.location.file + ":" + std::to_string(c.location.line),
                        voltage == voltages.end() ? 0.0 : voltage->second});
  }
  solve::Solve_options options;
  options.max_unknowns = max_unknowns;
  options.source = result.input.file;
  return solve::solve_contacts(*result.meshed.mesh, *result.meshed.box_data, contacts, options);
}

}  // namespace metree::pipeline
