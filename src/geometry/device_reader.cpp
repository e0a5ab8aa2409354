// The TOML device reader (docs/geometry.md, "The device file"). toml++ is used header-only and only
// in this file; its doubles are never used: a float is re-read exactly from its source text.
#include "metree/geometry/device_reader.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "metree/geometry/validation.hpp"
#include "metree/kernel/decimal.hpp"

namespace metree {
namespace {

const char* type_name(toml::node_type type) {
  switch (type) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

class Reader {
 public:
  Reader(std::string_view text, const std::string& file) : text_(text), file_(file) {
    line_starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') line_starts_.push_back(i + 1);
  }

  Source_location location(const toml::source_region& source) const {
    return {file_, static_cast<int>(source.begin.line), static_cast<int>(source.begin.column)};
  }
  Source_location location(const toml::node& node) const { return location(node.source()); }

  void error(const Source_location& where, const std::string& code, const std::string& message) {
    diagnostics_.push_back({where, code, message});
  }

  std::vector<Diagnostic>& diagnostics() { return diagnostics_; }
  // Whether the document has a `region` key, even if no region could be read from it.
  bool has_region_key() const { return has_region_key_; }

  // ---- Values ---------------------------------------------------------------------------------

  // The source text of a float literal: from its first character, the longest run of characters a
  // TOML float can contain. toml++ counts columns in code points, so the column is walked in UTF-8.
  std::string float_literal(const toml::node& node) const {
    const auto& begin = node.source().begin;
    if (begin.line == 0 || begin.line > line_starts_.size()) return {};
    std::size_t pos = line_starts_[begin.line - 1];
    // toml++ skips a UTF-8 byte order mark without counting it as a column.
    if (begin.line == 1 && text_.substr(0, 3) == "\xEF\xBB\xBF") pos = 3;
    for (std::size_t c = 1; c < begin.column && pos < text_.size() && text_[pos] != '\n'; ++c) {
      ++pos;
      while (pos < text_.size() && (static_cast<unsigned char>(text_[pos]) & 0xC0) == 0x80) ++pos;
    }
    std::string literal;
    while (pos < text_.size()) {
      const char ch = text_[pos];
      const bool is_float_char = (ch >= '0' && ch <= '9') || (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                                 ch == '_' || ch == '+' || ch == '-' || ch == '.';
      if (!is_float_char) break;
      literal += ch;
      ++pos;
    }
    return literal;
  }

  std::optional<Rational> number(const toml::node& node, const std::string& what) {
    try {
      if (const auto* i = node.as_integer()) return Rational(mpz_class(static_cast<long>(i->get())));
      if (node.is_floating_point()) {
        std::string literal = float_literal(node);
        literal.erase(std::remove(literal.begin(), literal.end(), '_'), literal.end());
        if (literal.find("inf") != std::string::npos || literal.find("nan") != std::string::npos) {
          error(location(node), "E0202", what + " is not finite: " + literal);
          return std::nullopt;
        }
        return parse_rational(literal);
      }
      if (const auto* s = node.as_string()) return parse_rational(s->get());
    } catch (const Input_error& e) {
      error(location(node), "E0201", what + ": " + e.what());
      return std::nullopt;
    }
    error(location(node), "E0104", what + " must be a number (integer, float or string \"p/q\"), not " + type_name(node.type()));
    return std::nullopt;
  }

  const toml::array* array(const toml::node& node, const std::string& what, std::optional<std::size_t> size = {}) {
    const auto* a = node.as_array();
    if (a == nullptr) {
      error(location(node), "E0104", what + " must be an array, not " + type_name(node.type()));
      return nullptr;
    }
    if (size && a->size() != *size) {
      error(location(node), "E0108", what + " must have " + std::to_string(*size) + " elements, not " + std::to_string(a->size()));
      return nullptr;
    }
    return a;
  }

  template <std::size_t N>
  std::optional<std::array<Rational, N>> point(const toml::node& node, const std::string& what) {
    const auto* a = array(node, what, N);
    if (a == nullptr) return std::nullopt;
    std::array<Rational, N> p;
    bool ok = true;
    for (std::size_t k = 0; k < N; ++k) {
      auto x = number(*a->get(k), what + " coordinate " + std::to_string(k));
      if (x) p[k] = *x;
      ok = ok && x.has_value();
    }
    if (!ok) return std::nullopt;
    return p;
  }

  template <std::size_t N>
  std::optional<std::vector<std::array<Rational, N>>> points(const toml::node& node, const std::string& what) {
    const auto* a = array(node, what);
    if (a == nullptr) return std::nullopt;
    std::vector<std::array<Rational, N>> result;
    bool ok = true;
    for (std::size_t i = 0; i < a->size(); ++i) {
      auto p = point<N>(*a->get(i), what + " " + std::to_string(i));
      if (p) result.push_back(*p);
      ok = ok && p.has_value();
    }
    if (!ok) return std::nullopt;
    return result;
  }

  std::optional<std::string> string(const toml::node& node, const std::string& what) {
    if (const auto* s = node.as_string()) return s->get();
    error(location(node), "E0104", what + " must be a string, not " + type_name(node.type()));
    return std::nullopt;
  }

  const toml::table* table(const toml::node& node, const std::string& what) {
    if (const auto* t = node.as_table()) return t;
    error(location(node), "E0104", what + " must be a table, not " + type_name(node.type()));
    return nullptr;
  }

  // Reports every key of `t` not in `known` (E0102); returns the node of each known key present.
  std::vector<const toml::node*> keys(const toml::table& t, std::initializer_list<std::string_view> known,
                                      const std::string& context) {
    std::vector<const toml::node*> found(known.size(), nullptr);
    for (auto&& [key, node] : t) {
      const auto it = std::find(known.begin(), known.end(), key.str());
      if (it == known.end()) {
        std::string list;
        for (auto k : known) list += (list.empty() ? "" : ", ") + std::string(k);
        error(location(key.source()), "E0102", "unknown key '" + std::string(key.str()) + "' in " + context + " (known: " + list + ")");
      } else {
        found[static_cast<std::size_t>(it - known.begin())] = &node;
      }
    }
    return found;
  }

  void missing(const toml::node& where, const std::string& key, const std::string& context) {
    error(location(where), "E0103", "missing key '" + key + "' in " + context);
  }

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
    d.location = {file_, 1, 1};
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
    return d;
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
  std::string_view text_;
  std::string file_;
  std::vector<std::size_t> line_starts_;
  std::vector<Diagnostic> diagnostics_;
  bool has_region_key_ = false;
};

// toml++ 3.3.0's is_non_ascii_horizontal_whitespace reaches TOML_UNREACHABLE (__builtin_unreachable,
// undefined behaviour) for many non-ASCII code points, e.g. U+00E9, whenever the parser asks whether
// such a character is white space: outside strings and comments, and after the line-ending backslash
// of a multi-line basic string (found by fuzz/geometry_fuzzer.cpp). TOML 1.0 allows non-ASCII text only
// inside strings and comments, so these places are refused here, before toml++ sees the text.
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
          // A line-ending backslash: toml++ skips the white space and line breaks that follow and asks
          // whether the next character is white space, so that one must be ASCII. Otherwise an escape,
          // whose character must be ASCII too (every TOML escape is).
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

[[noreturn]] void throw_sorted(std::vector<Diagnostic> diagnostics) {
  std::stable_sort(diagnostics.begin(), diagnostics.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.location.line < b.location.line; });
  throw Device_error(std::move(diagnostics));
}

}  // namespace

Device read_device_toml(std::string_view text, const std::string& file_name) {
  Reader reader(text, file_name);
  if (const auto where = find_non_ascii_outside_strings(text))
    throw Device_error({{Source_location{file_name, where->first, where->second}, "E0101",
                         "TOML syntax error: a non-ASCII character outside a string or comment"}});
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(file_name));
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    throw Device_error({{Source_location{file_name, static_cast<int>(begin.line), static_cast<int>(begin.column)}, "E0101",
                         "TOML syntax error: " + std::string(e.description())}});
  }
  Device device = reader.device(root);
  auto& diagnostics = reader.diagnostics();
  for (auto& d : validate_device(device))
    if (!(d.code == "E0109" && reader.has_region_key())) diagnostics.push_back(std::move(d));
  if (!diagnostics.empty()) throw_sorted(std::move(diagnostics));
  return device;
}

Device read_device_file(const std::string& path) {
  const Source_location where{path, 0, 0};
  const auto dot = path.rfind('.');
  const std::string extension = dot == std::string::npos ? std::string() : path.substr(dot);
  if (extension != ".toml")
    throw Device_error({{where, "E0110", "cannot read '" + path + "': only .toml device files are supported"}});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Device_error({{where, "E0110", "cannot open '" + path + "'"}});
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw Device_error({{where, "E0110", "cannot read '" + path + "'"}});
  return read_device_toml(buffer.str(), path);
}

}  // namespace metree
