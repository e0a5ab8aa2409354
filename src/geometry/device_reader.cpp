// The TOML device reader (docs/geometry.md, "The device file"). toml++ is used header-only and only
// in the geometry stage's readers; its doubles are never used: a float is re-read exactly from its source text.
#include "metree/geometry/device_reader.hpp"

#include "toml_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "metree/geometry/poly_reader.hpp"
#include "metree/geometry/validation.hpp"
#include "metree/kernel/decimal.hpp"

namespace metree::geometry {

namespace {

using detail::type_name;

class Reader : public detail::Toml_reader {
 public:
  using Toml_reader::Toml_reader;

  // Whether the document has a `region` key, even if no region could be read from it.
  bool has_region_key() const { return has_region_key_; }

  // ---- Shapes ---------------------------------------------------------------------------------

  std::optional<Region_shape> box(const toml::node& node, const std::string& context) {
    const auto* t = table(node, context + " box");
    if (t == nullptr) return std::nullopt;
    const auto k = keys(*t, {"min", "max"}, context + " box");
    std::optional<Rational_point> lo, hi;
    if (k[0]) lo = point<3>(*k[0], context + " box min"); else missing(node, "min", context + " box");
    if (k[1]) hi = point<3>(*k[1], context + " box max"); else missing(node, "max", context + " box");
    if (!lo || !hi) return std::nullopt;
    return Box_shape{*lo, *hi};
  }

  std::optional<Region_shape> extrude(const toml::node& node, const std::string& context) {
    const auto* t = table(node, context + " extrude");
    if (t == nullptr) return std::nullopt;
    const std::string where = context + " extrude";
    const auto k = keys(*t, {"axis", "from", "to", "polygon"}, where);
    std::optional<int> axis;
    std::optional<Rational> from, to;
    std::optional<std::vector<std::array<Rational, 2>>> polygon;
    if (k[0]) {
      if (auto s = string(*k[0], where + " axis")) {
        if (*s == "x" || *s == "y" || *s == "z") axis = *s == "x" ? 0 : *s == "y" ? 1 : 2;
        else error(location(*k[0]), "E0302", where + " axis must be \"x\", \"y\" or \"z\", not \"" + *s + "\"");
      }
    } else {
      missing(node, "axis", where);
    }
    if (k[1]) from = number(*k[1], where + " from"); else missing(node, "from", where);
    if (k[2]) to = number(*k[2], where + " to"); else missing(node, "to", where);
    if (k[3]) polygon = points<2>(*k[3], where + " polygon vertex"); else missing(node, "polygon", where);
    if (!axis || !from || !to || !polygon) return std::nullopt;
    return Extrusion_shape{*axis, *from, *to, *polygon};
  }

  std::optional<Region_shape> polyhedron(const toml::node& node, const std::string& context) {
    const auto* t = table(node, context + " polyhedron");
    if (t == nullptr) return std::nullopt;
    const std::string where = context + " polyhedron";
    const auto k = keys(*t, {"vertices", "faces"}, where);
    std::optional<std::vector<Rational_point>> vertices;
    std::optional<std::vector<std::vector<int>>> faces;
    if (k[0]) vertices = points<3>(*k[0], where + " vertex"); else missing(node, "vertices", where);
    if (k[1]) {
      if (const auto* a = array(*k[1], where + " faces")) {
        faces.emplace();
        for (std::size_t f = 0; f < a->size() && faces; ++f) {
          const auto* face = array(*a->get(f), where + " face " + std::to_string(f));
          if (face == nullptr) {
            faces.reset();
            break;
          }
          std::vector<int> indices;
          for (const auto& index : *face) {
            const auto* i = index.as_integer();
            if (i == nullptr) {
              error(location(index), "E0104", where + " face " + std::to_string(f) + ": a vertex index must be an integer, not " +
                                                  type_name(index.type()));
              faces.reset();
              break;
            }
            if (i->get() < 0 || i->get() > std::numeric_limits<int>::max()) {
              error(location(index), "E0401", where + " face " + std::to_string(f) + ": face index out of range: " +
                                                  std::to_string(i->get()));
              faces.reset();
              break;
            }
            indices.push_back(static_cast<int>(i->get()));
          }
          if (faces) faces->push_back(std::move(indices));
        }
      }
    } else {
      missing(node, "faces", where);
    }
    if (!vertices || !faces) return std::nullopt;
    return Polyhedron_shape{*vertices, *faces};
  }

  // ---- The document ---------------------------------------------------------------------------

  struct Named {
    std::string name;
    Source_location location;
    bool is_complete;
  };

  Device device(const toml::table& root) {
    Device d;
    d.location = {file(), 1, 1};
    const auto k = keys(root, {"name", "region", "refinement", "doping", "contact"}, "the device");
    if (k[0]) {
      if (auto s = string(*k[0], "device name")) d.name = *s;
    } else {
      error(d.location, "E0103", "missing key 'name' in the device");
      d.name = "device";
    }
    if (k[2] && !k[2]->is_table())
      error(location(*k[2]), "E0104", std::string("'refinement' must be a table, not ") + type_name(k[2]->type()));
    for (std::size_t r : {3u, 4u})
      if (k[r] && !(k[r]->is_array() && k[r]->as_array()->is_array_of_tables()))
        error(location(*k[r]), "E0104", std::string(r == 3 ? "'doping'" : "'contact'") + " must be an array of tables ([[...]])");

    std::vector<Named> named;
    if (k[1]) {
      const auto* regions = k[1]->as_array();
      if (regions == nullptr || !regions->is_array_of_tables()) {
        error(location(*k[1]), "E0104", "'region' must be an array of tables ([[region]])");
      } else {
        for (std::size_t r = 0; r < regions->size(); ++r) {
          const auto& node = *regions->get(r);
          Region region;
          region.location = location(node);
          const bool complete = read_region(*node.as_table(), r, region);
          named.push_back({region.name, region.location, complete});
          if (complete) d.regions.push_back(std::move(region));
        }
      }
    }
    // Duplicate names that involve a region not read completely (validate_device sees only the others).
    std::map<std::string, std::size_t> first_with_name;
    for (std::size_t r = 0; r < named.size(); ++r) {
      if (named[r].name.empty()) continue;
      const auto [it, inserted] = first_with_name.insert({named[r].name, r});
      const auto& first = named[it->second];
      if (!inserted && (!first.is_complete || !named[r].is_complete))
        error(named[r].location, "E0107", "duplicate region name, first defined at line " +
                                              std::to_string(first.location.line) + " (region '" + named[r].name + "')");
    }
    has_region_key_ = k[1] != nullptr;
    if (k[4] && k[4]->is_array() && k[4]->as_array()->is_array_of_tables()) d.contacts = contacts(*k[4]->as_array());
    return d;
  }

  // The [[contact]] tables (docs/geometry.md, "Contacts"): every problem is reported, and only the
  // contacts read completely and validly are returned.
  std::vector<Contact> contacts(const toml::array& tables) {
    std::vector<Contact> result;
    std::map<std::string, int> first_line;
    for (std::size_t c = 0; c < tables.size(); ++c) {
      const toml::table& t = *tables.get(c)->as_table();
      Contact contact;
      contact.location = location(t);
      std::string label = "contact " + std::to_string(c);
      if (const auto* name = t.get("name"); name != nullptr && name->is_string() && !name->as_string()->get().empty())
        label = "contact '" + name->as_string()->get() + "'";
      const auto k = keys(t, {"name", "box"}, label);
      bool ok = true;
      if (!k[0]) {
        error(contact.location, "E0103", "missing key 'name' in " + label);
        ok = false;
      } else if (auto s = string(*k[0], label + " name")) {
        contact.name = *s;
        if (!is_valid_name(*s)) {
          error(location(*k[0]), "E1101", "contact name does not match [A-Za-z0-9_.-]+ (" + label + ")");
          ok = false;
        } else if (const auto [it, inserted] = first_line.insert({*s, contact.location.line}); !inserted) {
          error(contact.location, "E1102", "duplicate contact name, first defined at line " + std::to_string(it->second) +
                                               " (" + label + ")");
          ok = false;
        }
      } else {
        ok = false;
      }
      std::optional<Region_shape> shape;
      if (k[1]) shape = box(*k[1], label); else missing(t, "box", label);
      if (!shape) continue;
      const auto& b = std::get<Box_shape>(*shape);
      for (std::size_t axis = 0; axis < 3; ++axis)
        if (b.min[axis] > b.max[axis]) {
          error(contact.location, "E1103", "contact box is empty: min > max along " + std::string(1, "xyz"[axis]) + " (" +
                                               label + ", min " + to_exact_string(b.min[axis]) + ", max " +
                                               to_exact_string(b.max[axis]) + ")");
          ok = false;
        }
      contact.min = b.min;
      contact.max = b.max;
      if (ok) result.push_back(std::move(contact));
    }
    return result;
  }

  // Reads one [[region]]; returns whether it could be read completely (it is then validated).
  bool read_region(const toml::table& t, std::size_t index, Region& region) {
    std::string context = "region " + std::to_string(index);
    if (const auto* name = t.get("name"); name != nullptr && name->is_string() && !name->as_string()->get().empty())
      context = "region '" + name->as_string()->get() + "'";
    const auto k = keys(t, {"name", "material", "box", "extrude", "polyhedron"}, context);
    bool ok = true;
    if (k[0]) {
      if (auto s = string(*k[0], context + " name")) region.name = *s; else ok = false;
    } else {
      error(region.location, "E0103", "missing key 'name' in " + context);
      ok = false;
    }
    const std::string label = region.name.empty() ? context : "region '" + region.name + "'";
    const bool complete = read_material_and_shape(k, label, region) && ok;
    // validate_device checks the names of the regions read completely; these are checked here.
    if (!complete && !region.name.empty() && !is_valid_name(region.name))
      error(region.location, "E0106", "region name does not match [A-Za-z0-9_.-]+ (" + label + ")");
    if (!complete && !region.material.empty() && !is_valid_name(region.material))
      error(region.location, "E0106", "material name '" + region.material + "' does not match [A-Za-z0-9_.-]+ (" + label + ")");
    return complete;
  }

  bool read_material_and_shape(const std::vector<const toml::node*>& k, const std::string& label, Region& region) {
    bool ok = true;
    if (k[1]) {
      if (auto s = string(*k[1], label + " material")) region.material = *s; else ok = false;
    } else {
      error(region.location, "E0103", "missing key 'material' in " + label);
      ok = false;
    }
    const int shapes = (k[2] ? 1 : 0) + (k[3] ? 1 : 0) + (k[4] ? 1 : 0);
    if (shapes != 1) {
      error(region.location, "E0105", label + " must have exactly one of 'box', 'extrude' and 'polyhedron', not " +
                                          std::to_string(shapes));
      return false;
    }
    std::optional<Region_shape> shape = k[2] ? box(*k[2], label) : k[3] ? extrude(*k[3], label) : polyhedron(*k[4], label);
    if (!shape) return false;
    region.shape = std::move(*shape);
    return ok;
  }

 private:
  bool has_region_key_ = false;
};

// TOML 1.0 allows non-ASCII text only inside strings and comments. toml++ 3.3.0 takes some non-ASCII
// characters for white space (U+00A0, U+2000 to U+200B, U+3000, ...) and reports others in terms of
// whatever it was parsing, so they are refused here, before toml++ sees the text, with one message.
// (Whether toml++ can be asked about any code point safely is toml.hpp's business, not this scan's.)
// Returns the 1-based line and column (in code points) of the first such character.
std::optional<std::pair<int, int>> find_non_ascii_outside_strings(std::string_view text) {
  enum class State { normal, comment, basic, multi_basic, literal, multi_literal } state = State::normal;
  int line = 1, column = 0;
  const auto starts = [&text](std::size_t i, std::string_view what) { return text.substr(i, what.size()) == what; };
  std::size_t i = starts(0, "\xEF\xBB\xBF") ? 3 : 0;  // toml++ skips a byte order mark
  for (; i < text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if ((byte & 0xC0) != 0x80) ++column;  // a new code point
    if (byte == '\n') {
      ++line;
      column = 0;
      if (state == State::comment || state == State::basic || state == State::literal) state = State::normal;
      continue;
    }
    switch (state) {
      case State::normal:
        if (byte >= 0x80) return std::pair{line, column};
        if (byte == '#') {
          state = State::comment;
        } else if (starts(i, R"(""")")) {
          state = State::multi_basic;
          i += 2, column += 2;
        } else if (starts(i, "'''")) {
          state = State::multi_literal;
          i += 2, column += 2;
        } else if (byte == '"') {
          state = State::basic;
        } else if (byte == '\'') {
          state = State::literal;
        }
        break;
      case State::comment: break;
      case State::basic:
        if (byte == '\\' && i + 1 < text.size() && text[i + 1] != '\n') {
          ++i, ++column;
        } else if (byte == '"') {
          state = State::normal;
        }
        break;
      case State::multi_basic:
        if (byte == '\\') {
          // A line-ending backslash: toml++ skips the white space and line breaks that follow, and with
          // them non-ASCII characters that TOML does not count as white space, so the next character must
          // be ASCII. Otherwise an escape, whose character must be ASCII too (every TOML escape is).
          std::size_t j = i + 1;
          while (j < text.size() && (text[j] == ' ' || text[j] == '\t' || text[j] == '\r' || text[j] == '\n')) ++j;
          if (j < text.size() && static_cast<unsigned char>(text[j]) >= 0x80) return std::pair{line, column};
          if (j == i + 1 && j < text.size()) ++i, ++column;
        } else if (starts(i, R"(""")")) {
          i += 2, column += 2;
          // Up to two more quotes belong to the string's content.
          for (int extra = 0; extra < 2 && i + 1 < text.size() && text[i + 1] == '"'; ++extra) ++i, ++column;
          state = State::normal;
        }
        break;
      case State::literal:
        if (byte == '\'') state = State::normal;
        break;
      case State::multi_literal:
        if (starts(i, "'''")) {
          i += 2, column += 2;
          for (int extra = 0; extra < 2 && i + 1 < text.size() && text[i + 1] == '\''; ++extra) ++i, ++column;
          state = State::normal;
        }
        break;
    }
  }
  return std::nullopt;
}

}  // namespace

toml::table detail::parse_toml(std::string_view text, const std::string& file_name) {
  if (const auto where = find_non_ascii_outside_strings(text))
    throw Device_error({{Source_location{file_name, where->first, where->second}, "E0101",
                         "TOML syntax error: a non-ASCII character outside a string or comment"}});
  try {
    return toml::parse(text, std::string_view(file_name));
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    throw Device_error({{Source_location{file_name, static_cast<int>(begin.line), static_cast<int>(begin.column)}, "E0101",
                         "TOML syntax error: " + std::string(e.description())}});
  }
}

void detail::throw_sorted(std::vector<Diagnostic> diagnostics) {
  std::stable_sort(diagnostics.begin(), diagnostics.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.location.line < b.location.line; });
  throw Device_error(std::move(diagnostics));
}

std::string read_text_file(const std::string& path) {
  const Source_location where{path, 0, 0};
  // A directory opens as a stream that reads as empty; it would be reported as a device without a name.
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw Device_error({{where, "E0110", "cannot read '" + path + "': it is a directory"}});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Device_error({{where, "E0110", "cannot open '" + path + "': " + std::strerror(errno)}});
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw Device_error({{where, "E0110", "cannot read '" + path + "': " + std::strerror(errno)}});
  return buffer.str();
}

Device read_device_toml(std::string_view text, const std::string& file_name) {
  Reader reader(text, file_name);
  const toml::table root = detail::parse_toml(text, file_name);
  Device device = reader.device(root);
  auto& diagnostics = reader.diagnostics();
  for (auto& d : validate_device(device))
    if (!(d.code == "E0109" && reader.has_region_key())) diagnostics.push_back(std::move(d));
  if (!diagnostics.empty()) detail::throw_sorted(std::move(diagnostics));
  return device;
}

void require_device_file_name(const std::string& file_name) {
  if (!file_name.ends_with(".toml") && !file_name.ends_with(".poly"))
    throw Device_error({{Source_location{file_name, 0, 0}, "E0110",
                         "cannot read '" + file_name + "': only .toml and .poly (TetGen) device files are supported"}});
}

Device read_device(std::string_view text, const std::string& file_name, const Poly_options& poly) {
  require_device_file_name(file_name);
  if (file_name.ends_with(".poly")) return read_device_poly(text, file_name, poly);
  return read_device_toml(text, file_name);
}

Device read_device_file(const std::string& path, const Poly_options& poly) {
  require_device_file_name(path);
  return read_device(read_text_file(path), path, poly);
}

}  // namespace metree::geometry
