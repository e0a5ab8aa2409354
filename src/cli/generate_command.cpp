// `metree generate --seed N`: a random valid device in metree's TOML, TetGen .poly or Gmsh .geo
// (docs/generate.md).
#include <charconv>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "metree/generate.hpp"
#include "usage_error.hpp"

namespace metree::cli {

namespace {

/// The seed's decimal digits as a 64-bit integer: no sign, no other character, no wrap-around.
std::uint64_t parse_seed(const std::string& text) {
  std::uint64_t seed = 0;
  const char* end = text.data() + text.size();
  const auto [at, error] = std::from_chars(text.data(), end, seed);
  if (text.empty() || text[0] == '-' || error != std::errc{} || at != end)
    throw Usage_error("--seed: '" + text + "' is no integer from 0 to 18446744073709551615");
  return seed;
}

}  // namespace

int run_generate(const Generate_command_options& o) {
  generate::Generate_options options;
  options.seed = parse_seed(o.seed);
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
  const geometry::Device device = generate::generate_device(options);
  const std::string comment = generate::command_line(options) + " --format " + o.format;
  const std::string text = generate::write_device(device, o.format, comment);
  if (o.output)
    io::write_file_atomically(*o.output, text);
  else
    std::cout << text;
  return 0;
}

}  // namespace metree::cli
