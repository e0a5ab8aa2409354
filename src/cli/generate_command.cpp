// `metree generate --seed N`: a random valid device in metree's TOML, TetGen .poly or Gmsh .geo
// (docs/generate.md).
#include <charconv>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "commands.hpp"
#include "metree/generate.hpp"
#include "usage_error.hpp"

namespace metree::cli {

std::uint64_t parse_seed(const std::string& text, const std::string& option) {
  std::uint64_t seed = 0;
  const char* end = text.data() + text.size();
  const auto [at, error] = std::from_chars(text.data(), end, seed);
  if (text.empty() || text[0] == '-' || error != std::errc{} || at != end)
    throw Usage_error(option + ": '" + text + "' is no integer from 0 to 18446744073709551615");
  return seed;
}

generate::Invalid_class parse_fault(const std::string& name, const std::string& format) {
  const generate::Invalid_class fault = generate::parse_invalid_class(name);
  // A .poly facet or a .geo surface has no outside: a turned face is no fault there.
  if (fault == generate::Invalid_class::flipped_face && format != "toml")
    throw Usage_error("--invalid flipped-face: faces have no orientation in --format " + format + "; --format toml has");
  return fault;
}

int run_generate(const Generate_command_options& o) {
  generate::Generate_options options;
  options.seed = parse_seed(o.seed, "--seed");
  options.regions = o.regions;
  if (o.features) {
    options.features.clear();
    std::stringstream in(*o.features);
    for (std::string name; std::getline(in, name, ',');) {
      if (name.empty()) continue;
      try {
        options.features.push_back(generate::parse_feature(name));
      } catch (const Input_error& e) {
        throw Usage_error(std::string("--features: ") + e.what());
      }
    }
    if (options.features.empty()) throw Usage_error("--features: at least one feature is needed (boxes, extrusions, slanted, pyramids)");
  }
  geometry::Device device = generate::generate_device(options);
  std::string comment = generate::command_line(options) + " --format " + o.format;
  if (o.invalid) {
    try {
      const generate::Invalid_class fault = parse_fault(*o.invalid, o.format);
      device = generate::make_invalid(std::move(device), fault, options.seed);
      comment += " --invalid " + *o.invalid;
      if (o.format == "toml") comment += " (metree refuses it: " + generate::expected_code(fault) + ")";
    } catch (const Input_error& e) {
      throw Usage_error(std::string("--invalid: ") + e.what());
    }
  }
  std::string text;
  try {
    text = generate::write_device(device, o.format, comment);
  } catch (const std::logic_error& e) {
    if (!o.invalid) throw;
    throw Usage_error("--invalid " + *o.invalid + ": the faulty device cannot be written as " + o.format + " (" + e.what() +
                      "); --format toml can");
  }
  if (o.output)
    io::write_file_atomically(*o.output, text);
  else
    std::cout << text;
  return 0;
}

}  // namespace metree::cli
