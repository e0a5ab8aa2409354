#pragma once
// Reading values from a toml++ document exactly, with diagnostics that name file, line and column:
// shared by the readers of the device file's sections (device_reader.cpp, refinement_reader.cpp).
// Private to the geometry stage: toml++ is a header-only library used only in these files.
#include "toml.hpp"  // toml++ with its undefined behaviour on bad input made safe

#include <algorithm>
#include <array>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "metree/geometry/device.hpp"
#include "metree/kernel/decimal.hpp"

namespace metree::geometry::detail {

/// Parses TOML text, refusing first non-ASCII text outside strings and comments (device_reader.cpp says why).
/// \throws Device_error (E0101) with line and column.
toml::table parse_toml(std::string_view text, const std::string& file_name);

/// Throws the diagnostics as one Device_error, sorted by line (stable).
[[noreturn]] void throw_sorted(std::vector<Diagnostic> diagnostics);


inline const char* type_name(toml::node_type type) {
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

class Toml_reader {
 public:
  Toml_reader(std::string_view text, const std::string& file) : text_(text), file_(file) {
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

  const std::string& file() const { return file_; }

 private:
  std::string_view text_;
  std::string file_;
  std::vector<std::size_t> line_starts_;
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace metree::geometry::detail
