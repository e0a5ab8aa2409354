// Fuzz harness for the device readers, validation and fitting (fuzz/README.md, docs/geometry.md).
//
// An input that starts with the line "#!poly" is TetGen .poly text for metree::read_device_poly (the
// line is a comment there); any other input is TOML text for metree::read_device_toml. Oracles:
//   - the reader either returns a Device or throws Device_error; any other exception aborts;
//   - a returned Device passes validate_device with no diagnostic, and written back as TOML with exact
//     "p/q" strings it reads again to exactly the same device (names, materials, shapes, rationals);
//   - a Device_error has at least one diagnostic, each with a code E followed by four digits and a
//     non-empty message, and what() is the diagnostics rendered by to_string, one per line;
//   - the .poly reader may also throw Limit_error (the grid closure's line limit, Figure 12);
//   - a small accepted device (at most 6 regions, 40 faces, 64 tensor cells) is fitted with small limits;
//     the fit ends in a macro-grid or in Device_error (E0601) or Limit_error, and a macro-grid of at most
//     150 elements satisfies
//     FIT-INSIDE, FIT-FACES and FIT-NESTED (tests/geometry/macro_grid_oracles.hpp).
// Inputs longer than max_input_bytes return -1: validation is polynomial in the input size and the
// bound keeps every run short.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <string_view>
#include <typeinfo>

#include "metree/testing/macro_grid_oracles.hpp"
#include "decode.h"
#include "metree/geometry/device_reader.hpp"
#include "metree/geometry/fit.hpp"
#include "metree/geometry/poly_reader.hpp"
#include "metree/geometry/validation.hpp"
#include "metree/kernel/decimal.hpp"

using namespace metree::geometry;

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

// Fits a small valid device with small limits and checks the macro-grid's properties.
void check_fit(const Device& d, std::string_view text) {
  // Small devices only, so that every run stays well under a second: fitting classifies every atom of
  // a cut cell against every region, and the oracles do it again for every element.
  if (d.regions.size() > 6) return;
  std::size_t faces = 0;
  for (const auto& r : d.regions) faces += boundary(r.shape).faces.size();
  if (faces > 40) return;
  Fit_options options;
  options.grid.max_lines_per_axis = 24;
  try {
    const Tensor_grid grid = close_tensor_grid(boundary_faces(d), options.grid);
    std::size_t cells = 1;
    for (const auto& lines : grid.lines) cells *= lines.size() - 1;
    if (cells > 64) return;
  } catch (const Limit_error&) {
    return;
  }
  options.max_macro_elements = 2000;
  Macro_grid g{Lattice_frame({{{0, 1}, {0, 1}, {0, 1}}}, 1), {}, 0};
  try {
    g = fit_device(d, options);
  } catch (const Device_error& e) {
    check_error(e, text);
    for (const auto& diagnostic : e.diagnostics())
      METREE_FUZZ_CHECK(diagnostic.code == "E0601", "fitting a valid device refuses only with E0601", to_string(diagnostic));
    return;
  } catch (const Limit_error&) {
    return;
  }
  if (g.elements.size() > 150) return;
  for (const auto& violation : {testing::inside_violation(d, g), testing::boundary_faces_violation(d, g), testing::nested_faces_violation(g)})
    METREE_FUZZ_CHECK(!violation, "the macro-grid satisfies FIT-INSIDE, FIT-FACES and FIT-NESTED",
                      (violation ? *violation : std::string()) + "\n--- input:\n" + std::string(text));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > max_input_bytes) return -1;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const bool is_poly = text.substr(0, 7) == "#!poly\n";
  try {
    Device d;
    if (is_poly) {
      Poly_options options;
      options.grid.max_lines_per_axis = 24;
      options.max_cells = 2000;
      d = read_device_poly(text, "fuzz.poly", options);
    } else {
      d = read_device_toml(text, "fuzz.toml");
    }
    check_device(d, text);
    check_fit(d, text);
  } catch (const Device_error& e) {
    check_error(e, text);
  } catch (const Limit_error& e) {
    if (!is_poly) fail("read_device_toml throws only Device_error", std::string("Limit_error: ") + e.what() + "\n--- input:\n" + std::string(text));
  } catch (const std::exception& e) {
    fail(is_poly ? "read_device_poly throws only Device_error and Limit_error" : "read_device_toml throws only Device_error",
         std::string(typeid(e).name()) + ": " + e.what() + "\n--- input:\n" + std::string(text));
  }
  return 0;
}
