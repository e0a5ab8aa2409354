// A whole device file as metree's TOML (metree/generate.hpp): the device, its contacts, [refinement]
// and [[doping]], every number exact.
#include <sstream>
#include <stdexcept>
#include <variant>

#include "metree/generate.hpp"

namespace metree::generate {
namespace {

using geometry::Axis_lengths;

/// A TOML number where one is exact and within a reader's range: an integer below 10^15, a short
/// decimal ("0.005"), or an integer with its trailing zeros as an exponent ("1e20"); "p/q" (a string,
/// which the readers take with parse_rational) otherwise.
std::string toml_number(const Rational& value) {
  static const mpz_class plain_limit("1000000000000000");
  if (value.get_den() == 1 && abs(value.get_num()) >= plain_limit) {
    mpz_class mantissa = value.get_num();
    int exponent = 0;
    while (mantissa % 10 == 0) mantissa /= 10, ++exponent;
    if (abs(mantissa) < plain_limit) return mantissa.get_str() + "e" + std::to_string(exponent);
    return "\"" + to_exact_string(value) + "\"";
  }
  try {
    return exact_decimal(value);
  } catch (const std::logic_error&) {
    return "\"" + to_exact_string(value) + "\"";
  }
}

std::string toml_point(const Rational_point& p) {
  return "[" + toml_number(p[0]) + ", " + toml_number(p[1]) + ", " + toml_number(p[2]) + "]";
}

std::string toml_box(const Rational_point& min, const Rational_point& max) {
  return "{ min = " + toml_point(min) + ", max = " + toml_point(max) + " }";
}

std::string toml_string(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

std::string toml_shape(const geometry::Region_shape& shape) {
  std::ostringstream out;
  if (const auto* b = std::get_if<geometry::Box_shape>(&shape)) {
    out << "box = " << toml_box(b->min, b->max);
  } else if (const auto* e = std::get_if<geometry::Extrusion_shape>(&shape)) {
    out << "extrude = { axis = \"" << "xyz"[e->axis] << "\", from = " << toml_number(e->from) << ", to = " << toml_number(e->to)
        << ", polygon = [";
    for (std::size_t i = 0; i < e->polygon.size(); ++i)
      out << (i ? ", " : "") << "[" << toml_number(e->polygon[i][0]) << ", " << toml_number(e->polygon[i][1]) << "]";
    out << "] }";
  } else {
    const auto& p = std::get<geometry::Polyhedron_shape>(shape);
    out << "polyhedron = { vertices = [";
    for (std::size_t i = 0; i < p.vertices.size(); ++i) out << (i ? ", " : "") << toml_point(p.vertices[i]);
    out << "], faces = [";
    for (std::size_t f = 0; f < p.faces.size(); ++f) {
      out << (f ? ", " : "") << "[";
      for (std::size_t i = 0; i < p.faces[f].size(); ++i) out << (i ? ", " : "") << p.faces[f][i];
      out << "]";
    }
    out << "] }";
  }
  return out.str();
}

/// `key = ...` for per-axis lengths: one number when the three are equal, nothing when none is given.
/// The readers take all three axes or none, so a partial set cannot be written.
void write_lengths(std::ostream& out, const char* key, const Axis_lengths& lengths) {
  if (!lengths[0] && !lengths[1] && !lengths[2]) return;
  if (!lengths[0] || !lengths[1] || !lengths[2]) throw std::logic_error(std::string("a ") + key + " for some axes only");
  out << key << " = ";
  if (*lengths[0] == *lengths[1] && *lengths[1] == *lengths[2])
    out << toml_number(*lengths[0]) << "\n";
  else
    out << "[" << toml_number(*lengths[0]) << ", " << toml_number(*lengths[1]) << ", " << toml_number(*lengths[2]) << "]\n";
}

void write_string_list(std::ostream& out, const char* key, const std::vector<std::string>& names) {
  out << key << " = [";
  for (std::size_t i = 0; i < names.size(); ++i) out << (i ? ", " : "") << toml_string(names[i]);
  out << "]\n";
}

void write_refinement(std::ostream& out, const geometry::Refinement_input& r) {
  const geometry::Refinement_input defaults;
  std::ostringstream top;
  write_lengths(top, "max_size", r.limits.max_size);
  write_lengths(top, "min_size", r.limits.min_size);
  if (r.max_depth) top << "max_depth = " << *r.max_depth << "\n";
  if (r.max_points) top << "max_points = " << *r.max_points << "\n";
  if (r.max_asinh_difference) top << "max_asinh_difference = " << toml_number(*r.max_asinh_difference) << "\n";
  if (r.intrinsic_density != defaults.intrinsic_density) top << "intrinsic_density = " << toml_number(r.intrinsic_density) << "\n";
  if (!top.str().empty()) out << "\n[refinement]\n" << top.str();
  for (const auto& b : r.boxes) {
    out << "\n[[refinement.box]]\n";
    if (b.min) out << "min = " << toml_point(*b.min) << "\n";
    if (b.max) out << "max = " << toml_point(*b.max) << "\n";
    if (b.region) out << "region = " << toml_string(*b.region) << "\n";
    write_lengths(out, "max_size", b.limits.max_size);
    write_lengths(out, "min_size", b.limits.min_size);
  }
  for (const auto& i : r.interfaces) {
    out << "\n[[refinement.interface]]\n";
    write_string_list(out, "regions", {i.regions[0], i.regions[1]});
    out << "distance = " << toml_number(i.distance) << "\nmax_size = " << toml_number(i.max_size) << "\n";
  }
  for (const auto& f : r.fields)
    out << "\n[[refinement.field]]\nfile = " << toml_string(f.csv_path) << "\nmax_difference = " << toml_number(f.max_difference) << "\n";
}

void write_doping(std::ostream& out, const geometry::Doping_profile& p) {
  static const char* const shapes[] = {"constant", "gaussian", "erfc"};
  out << "\n[[doping]]\n";
  if (!p.name.empty()) out << "name = " << toml_string(p.name) << "\n";
  out << "type = \"" << (p.type == geometry::Dopant_type::donor ? "donor" : "acceptor") << "\"\n"
      << "profile = \"" << shapes[static_cast<int>(p.shape)] << "\"\n"
      << "concentration = " << toml_number(p.concentration) << "\n"
      << "axis = \"" << "xyz"[p.axis] << "\"\nposition = " << toml_number(p.position) << "\n";
  const std::pair<const char*, const std::optional<Rational>*> lengths[] = {
      {"std_dev", &p.std_dev}, {"depth", &p.depth}, {"value", &p.value}, {"length", &p.length}};
  for (const auto& [key, length] : lengths)
    if (*length) out << key << " = " << toml_number(**length) << "\n";
  if (p.window_min && p.window_max) out << "window = " << toml_box(*p.window_min, *p.window_max) << "\n";
  if (p.lateral_std_dev != 0) out << "lateral_std_dev = " << toml_number(p.lateral_std_dev) << "\n";
  if (!p.regions.empty()) write_string_list(out, "regions", p.regions);
}

}  // namespace

std::string write_device_file_toml(const Device_file& file, std::string_view comment) {
  std::ostringstream out;
  out << "# " << comment << "\nname = " << toml_string(file.device.name) << "\n";
  for (const auto& region : file.device.regions)
    out << "\n[[region]]\nname = " << toml_string(region.name) << "\nmaterial = " << toml_string(region.material) << "\n"
        << toml_shape(region.shape) << "\n";
  for (const auto& contact : file.device.contacts)
    out << "\n[[contact]]\nname = " << toml_string(contact.name) << "\nbox = " << toml_box(contact.min, contact.max) << "\n";
  write_refinement(out, file.refinement.refinement);
  for (const auto& profile : file.refinement.doping) write_doping(out, profile);
  return out.str();
}

std::string write_device_toml(const geometry::Device& device, std::string_view comment) {
  return write_device_file_toml(Device_file{device, {}}, comment);
}

}  // namespace metree::generate
