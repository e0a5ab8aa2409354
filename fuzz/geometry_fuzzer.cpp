// Fuzz harness for the device reader and validation (fuzz/README.md, docs/geometry.md).
//
// The whole input is TOML text for metree::read_device_toml. Oracles:
//   - the reader either returns a Device or throws Device_error; any other exception aborts;
//   - a returned Device passes validate_device with no diagnostic, and written back as TOML with exact
//     "p/q" strings it reads again to exactly the same device (names, materials, shapes, rationals);
//   - a Device_error has at least one diagnostic, each with a code E followed by four digits and a
//     non-empty message, and what() is the diagnostics rendered by to_string, one per line.
// Inputs longer than max_input_bytes return -1: validation is polynomial in the input size and the
// bound keeps every run short.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <string_view>
#include <typeinfo>

#include "decode.h"
#include "metree/geometry/device_reader.hpp"
#include "metree/geometry/validation.hpp"
#include "metree/kernel/decimal.hpp"

namespace {

using namespace metree;
using metree::fuzz::fail;

constexpr std::size_t max_input_bytes = 8 * 1024;

std::string quoted(const std::string& s) { return "\"" + s + "\""; }  // names match [A-Za-z0-9_.-]+
std::string exact(const Rational& r) { return quoted(to_exact_string(r)); }

template <std::size_t N>
std::string point(const std::array<Rational, N>& p) {
  std::string s = "[";
  for (std::size_t k = 0; k < N; ++k) s += (k ? ", " : "") + exact(p[k]);
  return s + "]";
}

// The device as TOML text with every number as an exact "p/q" string.
std::string write_toml(const Device& d) {
  std::string text = "name = " + quoted(d.name) + "\n";
  for (const auto& r : d.regions) {
    text += "[[region]]\nname = " + quoted(r.name) + "\nmaterial = " + quoted(r.material) + "\n";
    if (const auto* box = std::get_if<Box_shape>(&r.shape)) {
      text += "box = { min = " + point(box->min) + ", max = " + point(box->max) + " }\n";
    } else if (const auto* e = std::get_if<Extrusion_shape>(&r.shape)) {
      text += std::string("extrude = { axis = \"") + "xyz"[e->axis] + "\", from = " + exact(e->from) + ", to = " + exact(e->to) +
              ", polygon = [";
      for (std::size_t i = 0; i < e->polygon.size(); ++i) text += (i ? ", " : "") + point(e->polygon[i]);
      text += "] }\n";
    } else {
      const auto& p = std::get<Polyhedron_shape>(r.shape);
      text += "polyhedron = { vertices = [";
      for (std::size_t i = 0; i < p.vertices.size(); ++i) text += (i ? ", " : "") + point(p.vertices[i]);
      text += "], faces = [";
      for (std::size_t f = 0; f < p.faces.size(); ++f) {
        text += f ? ", [" : "[";
        for (std::size_t i = 0; i < p.faces[f].size(); ++i) text += (i ? ", " : "") + std::to_string(p.faces[f][i]);
        text += "]";
      }
      text += "] }\n";
    }
  }
  return text;
}

bool same_shape(const Region_shape& a, const Region_shape& b) {
  if (a.index() != b.index()) return false;
  if (const auto* x = std::get_if<Box_shape>(&a)) {
    const auto& y = std::get<Box_shape>(b);
    return x->min == y.min && x->max == y.max;
  }
  if (const auto* x = std::get_if<Extrusion_shape>(&a)) {
    const auto& y = std::get<Extrusion_shape>(b);
    return x->axis == y.axis && x->from == y.from && x->to == y.to && x->polygon == y.polygon;
  }
  const auto& x = std::get<Polyhedron_shape>(a);
  const auto& y = std::get<Polyhedron_shape>(b);
  return x.vertices == y.vertices && x.faces == y.faces;
}

bool is_code(const std::string& code) {
  if (code.size() != 5 || code[0] != 'E') return false;
  for (std::size_t i = 1; i < 5; ++i)
    if (code[i] < '0' || code[i] > '9') return false;
  return true;
}

void check_error(const Device_error& e, std::string_view text) {
  const auto& ds = e.diagnostics();
  METREE_FUZZ_CHECK(!ds.empty(), "Device_error has a diagnostic", std::string(text));
  std::string joined;
  for (const auto& d : ds) {
    METREE_FUZZ_CHECK(is_code(d.code), "diagnostic code is E and four digits", to_string(d));
    METREE_FUZZ_CHECK(!d.message.empty(), "diagnostic message is not empty", to_string(d));
    joined += (joined.empty() ? "" : "\n") + to_string(d);
  }
  METREE_FUZZ_CHECK(joined == e.what(), "what() lists every diagnostic", joined + "\n--- what():\n" + e.what());
}

void check_device(const Device& d, std::string_view text) {
  const auto found = validate_device(d);
  METREE_FUZZ_CHECK(found.empty(), "an accepted device passes validate_device",
                    to_string(found.front()) + "\n--- input:\n" + std::string(text));
  const std::string written = write_toml(d);
  Device again;
  try {
    again = read_device_toml(written, "rewritten.toml");
  } catch (const Device_error& e) {
    fail("an accepted device written back as TOML is accepted again", written + "\n--- error:\n" + e.what());
  }
  METREE_FUZZ_CHECK(again.name == d.name && again.regions.size() == d.regions.size(), "round trip keeps the device", written);
  for (std::size_t r = 0; r < d.regions.size(); ++r)
    METREE_FUZZ_CHECK(again.regions[r].name == d.regions[r].name && again.regions[r].material == d.regions[r].material &&
                          same_shape(again.regions[r].shape, d.regions[r].shape),
                      "round trip keeps every region exactly", written);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > max_input_bytes) return -1;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const Device d = read_device_toml(text, "fuzz.toml");
    check_device(d, text);
  } catch (const Device_error& e) {
    check_error(e, text);
  } catch (const std::exception& e) {
    fail("read_device_toml throws only Device_error",
         std::string(typeid(e).name()) + ": " + e.what() + "\n--- input:\n" + std::string(text));
  }
  return 0;
}
