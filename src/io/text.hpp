#pragma once
// What the io readers share: a token scanner with line numbers, exact numbers from tokens, and the one
// error form `file:line: error[E10xx]: message` (docs/formats.md lists the codes).
#include <cstdint>
#include <functional>
#include <vector>
#include <string>
#include <string_view>

#include "metree/kernel/number.hpp"

namespace metree::io::detail {

/// The most entries of one kind (points, cells, names) a reader takes from a file: 2^32 - 1, as many as
/// a point number holds.
constexpr std::uint64_t max_count = 0xffffffffu;

/// Throws Input_error `file:line: error[code]: message`.
[[noreturn]] void fail(const std::string& file, int line, const char* code, const std::string& message);

/// Throws Input_error `file:offset N: error[code]: message` (N counts bytes from 0): where a binary part of
/// a file goes wrong, a line number would mean nothing.
[[noreturn]] void fail_at_offset(const std::string& file, std::size_t offset, const char* code, const std::string& message);

/// `token` quoted for a message: at most 40 characters, bytes outside printable ASCII as \xNN (a NUL
/// would cut what() short).
std::string quoted_token(std::string_view token);

/// Tokens separated by white space, with the line each starts on. With `hash_comments` (TetGen), '#'
/// starts a comment to the end of the line.
class Token_scanner {
 public:
  Token_scanner(std::string_view text, std::string file, bool hash_comments = false, int first_line = 1)
      : text_(text), file_(std::move(file)), hash_comments_(hash_comments), line_(first_line), token_line_(first_line) {}

  bool at_end();
  /// The line the next token starts on (after at_end() returned false).
  int peek_line() const { return line_; }
  /// The next token; E1002 at the end of the text, saying that `what` was expected.
  std::string_view next(const char* what);
  /// The rest of the current line, trimmed (for $PhysicalNames); E1002 when it is empty.
  std::string_view rest_of_line(const char* what);
  std::uint64_t unsigned_integer(const char* what, std::uint64_t max = UINT64_MAX);
  std::int64_t integer(const char* what);
  /// An exact decimal (E1003 when parse_rational refuses it).
  Rational number(const char* what);
  /// The next token must be `word` (E1004 otherwise).
  void expect(std::string_view word);
  /// The line of the token returned last.
  int line() const { return token_line_; }
  /// The byte just after the last token; where a binary block that follows the current line begins
  /// (after its end of line).
  std::size_t offset() const { return position_; }
  std::size_t start_of_next_line();
  /// Continues after a binary block ending at `offset` (counting the lines it held).
  void seek(std::size_t offset);
  const std::string& file() const { return file_; }
  [[noreturn]] void fail(const char* code, const std::string& message) const { detail::fail(file_, token_line_, code, message); }

 private:
  void skip_blanks();
  std::string_view text_;
  std::string file_;
  bool hash_comments_;
  std::size_t position_ = 0;
  int line_;
  int token_line_;
};

/// Calls `row(fields, line)` for each non-empty line after the header, which must be `header` (`code`
/// otherwise, or when the text is empty). Fields are split at commas; a trailing '\r' is dropped.
void for_each_csv_row(std::string_view text, const std::string& file, std::string_view header, const char* code,
                      const std::function<void(const std::vector<std::string_view>&, int)>& row);

/// An exact CSV field (p/q or a decimal); E1003 otherwise.
Rational exact_field(std::string_view field, const std::string& file, int line);

/// Parses an unsigned integer token; false when it is not one or exceeds `max`.
bool parse_unsigned(std::string_view token, std::uint64_t& value, std::uint64_t max = UINT64_MAX);

}  // namespace metree::io::detail

#include <map>
#include <vector>

#include "metree/kernel/mesh.hpp"

namespace metree::io::detail {

/// A region name every writer can write and every reader reads back: not empty, no '"' (MSH quotes
/// names), no control character.
bool is_writable_name(std::string_view name);

/// Throws Input_error when a region name of `mesh` is not writable (the writers call it).
void require_writable_names(const Mesh& mesh);

/// The cell data arrays that give regions, in the order the readers look for them: metree's own, then
/// what meshio writes for Gmsh and Medit meshes, then VTK's and ParaView's.
inline constexpr const char* region_array_names[] = {"region", "gmsh:physical", "medit:ref", "CellEntityIds"};

/// Region keys of a file (physical tags, TetGen attributes, ...) become regions 0..k-1 in increasing
/// key order, named by `name` or "region <key>".
class Region_numbering {
 public:
  void add(std::int64_t key, const std::string& name = {});
  /// Sets every cell's region from `keys` (one per cell) and returns the region names.
  std::vector<std::string> assign(std::vector<Cell>& cells, const std::vector<std::int64_t>& keys) const;
  /// The same for keys without names: each key is a region "region <key>".
  static std::vector<std::string> assign_unnamed(std::vector<Cell>& cells, const std::vector<std::int64_t>& keys) {
    Region_numbering numbering;
    for (std::int64_t key : keys) numbering.add(key);
    return numbering.assign(cells, keys);
  }

 private:
  std::map<std::int64_t, std::string> names_;
};

/// %.17g of the double nearest to the value, so that the text reads back as that double. Throws
/// Input_error ("cannot be written") beyond the range of doubles.
std::string to_double_text(const Rational& value);
std::string to_double_text(double value);

}  // namespace metree::io::detail
