// Fuzz harness for metree generate (fuzz/README.md, docs/generate.md). Layout: the seed (8 bytes,
// big-endian), the number of regions (1 byte: 1 to 12), the feature mask (1 byte: 1 to 15, bit i the
// i-th of generate::all_features). Oracles, those of tests/generate on the fuzzer's seeds:
//   - GEN-1: the device has the regions asked for and passes validate_device; fit_device fills every
//     region with macro-elements of exactly its volume;
//   - the TOML reads back (read_device_toml) to a device whose TOML is the same text;
//   - GEN-3: the .poly reads back (read_device_poly) to one region per attribute, each of exactly the
//     volume of the region of that attribute;
//   - no exception at all escapes (every option decoded is valid).
// Inputs longer than 10 bytes return -1: the rest would not be read.
#include <cstddef>
#include <cstdint>
#include <string>

#include "decode.h"
#include "metree/generate.hpp"
#include "metree/geometry/device_reader.hpp"
#include "metree/geometry/fit.hpp"
#include "metree/geometry/poly_reader.hpp"
#include "metree/geometry/validation.hpp"

namespace {

using namespace metree;
using metree::fuzz::Byte_decoder;

std::vector<Rational> region_volumes(const geometry::Device& device) {
  std::vector<Rational> volumes;
  for (const auto& region : device.regions) volumes.push_back(geometry::volume(geometry::boundary(region.shape)));
  return volumes;
}

int run(const std::uint8_t* data, std::size_t size) {
  if (size > 10) return -1;
  Byte_decoder in(data, size);
  generate::Generate_options options;
  options.seed = in.consume_integral<std::uint64_t>();
  options.regions = in.consume_integral_in_range<int>(1, 12);
  const int mask = in.consume_integral_in_range<int>(1, 15);
  options.features.clear();
  for (std::size_t f = 0; f < generate::all_features.size(); ++f)
    if (mask & (1 << f)) options.features.push_back(generate::all_features[f]);
  const std::string command = generate::command_line(options);

  const geometry::Device device = generate::generate_device(options);
  METREE_FUZZ_CHECK(device.regions.size() == static_cast<std::size_t>(options.regions), "GEN-1 region count", command);
  const auto diagnostics = geometry::validate_device(device);
  METREE_FUZZ_CHECK(diagnostics.empty(), "GEN-1 valid", command + "\n" + geometry::to_string(diagnostics.front()));
  const std::vector<Rational> volumes = region_volumes(device);
  const geometry::Macro_grid grid = geometry::fit_device(device);
  std::vector<Rational> filled(device.regions.size());
  for (const auto& m : grid.elements) filled[m.region] += geometry::physical_volume(m.element, grid.frame);
  METREE_FUZZ_CHECK(filled == volumes, "GEN-1 the fit fills every region", command);

  const std::string toml = generate::write_device_toml(device, command);
  METREE_FUZZ_CHECK(generate::write_device_toml(geometry::read_device_toml(toml, "g.toml"), command) == toml,
                    "the TOML reads back to the same text", command);

  const geometry::Device from_poly = geometry::read_device_poly(generate::write_device_poly(device, command), "g.poly");
  METREE_FUZZ_CHECK(from_poly.regions.size() == device.regions.size(), "GEN-3 .poly region count", command);
  const std::vector<Rational> poly_volumes = region_volumes(from_poly);
  for (std::size_t r = 0; r < from_poly.regions.size(); ++r) {
    const std::string& name = from_poly.regions[r].name;  // region_<attribute>
    const std::size_t attribute = std::stoul(name.substr(name.find('_') + 1));
    METREE_FUZZ_CHECK(attribute >= 1 && attribute <= volumes.size() && poly_volumes[r] == volumes[attribute - 1],
                      "GEN-3 .poly region volume", command + ": " + name);
  }
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return metree::fuzz::run_guarded(run, data, size);
}
