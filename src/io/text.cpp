#include "text.hpp"
#include "text_buffer.hpp"

#include <mpfr.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "metree/kernel/decimal.hpp"
#include "metree/kernel/errors.hpp"

namespace metree::io::detail {

void fail(const std::string& file, int line, const char* code, const std::string& message) {
  throw Input_error(file + ":" + std::to_string(line) + ": error[" + code + "]: " + message);
}

void fail_at_offset(const std::string& file, std::size_t offset, const char* code, const std::string& message) {
  throw Input_error(file + ":offset " + std::to_string(offset) + ": error[" + code + "]: " + message);
}

std::string quoted_token(std::string_view token) {
  constexpr std::size_t longest = 40;
  std::string s = "'";
  for (std::size_t i = 0; i < token.size() && i < longest; ++i) {
    const auto byte = static_cast<unsigned char>(token[i]);
    if (byte >= 0x20 && byte < 0x7f) {
      s += token[i];
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", byte);
      s += hex;
    }
  }
  if (token.size() > longest) s += "...";
  return s + "'";
}

void for_each_csv_row(std::string_view text, const std::string& file, std::string_view header, const char* code,
                      const std::function<void(const std::vector<std::string_view>&, int)>& row) {
  int line = 0;
  for (std::size_t begin = 0; begin < text.size();) {
    const std::size_t end = text.find('\n', begin);
    std::string_view content = text.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin);
    begin = end == std::string_view::npos ? text.size() : end + 1;
    ++line;
    if (!content.empty() && content.back() == '\r') content.remove_suffix(1);
    if (line == 1) {
      if (content != header) fail(file, line, code, "the header must be '" + std::string(header) + "', found " + quoted_token(content));
      continue;
    }
    if (content.empty()) continue;
    std::vector<std::string_view> fields;
    for (std::size_t from = 0;;) {
      const std::size_t comma = content.find(',', from);
      fields.push_back(content.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from));
      if (comma == std::string_view::npos) break;
      from = comma + 1;
    }
    row(fields, line);
  }
  if (line == 0) fail(file, 1, code, "the file is empty; the header must be '" + std::string(header) + "'");
}

Rational exact_field(std::string_view field, const std::string& file, int line) {
  try {
    return parse_rational(field);
  } catch (const Input_error&) {
    fail(file, line, "E1003", "an exact value must be p/q or a decimal, found " + quoted_token(field));
  }
}

bool parse_unsigned(std::string_view token, std::uint64_t& value, std::uint64_t max) {
  const char* end = token.data() + token.size();
  const auto [ptr, error] = std::from_chars(token.data(), end, value);
  return error == std::errc{} && ptr == end && value <= max;
}

void Token_scanner::skip_blanks() {
  while (position_ < text_.size()) {
    const char c = text_[position_];
    if (c == '\n') {
      ++line_, ++position_;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++position_;
    } else if (hash_comments_ && c == '#') {
      while (position_ < text_.size() && text_[position_] != '\n') ++position_;
    } else {
      return;
    }
  }
}

std::size_t Token_scanner::start_of_next_line() {
  const std::size_t end = text_.find('\n', position_);
  return end == std::string_view::npos ? text_.size() : end + 1;
}

void Token_scanner::seek(std::size_t offset) {
  if (offset > text_.size()) offset = text_.size();
  if (offset > position_) line_ += static_cast<int>(std::count(text_.begin() + static_cast<std::ptrdiff_t>(position_), text_.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
  position_ = offset;
}

bool Token_scanner::at_end() {
  skip_blanks();
  return position_ == text_.size();
}

std::string_view Token_scanner::next(const char* what) {
  skip_blanks();
  token_line_ = line_;
  if (position_ == text_.size()) fail("E1002", std::string("unexpected end of file: expected ") + what);
  const std::size_t begin = position_;
  while (position_ < text_.size()) {
    const char c = text_[position_];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v' || (hash_comments_ && c == '#')) break;
    ++position_;
  }
  return text_.substr(begin, position_ - begin);
}

std::string_view Token_scanner::rest_of_line(const char* what) {
  while (position_ < text_.size() && (text_[position_] == ' ' || text_[position_] == '\t')) ++position_;
  token_line_ = line_;
  const std::size_t begin = position_;
  while (position_ < text_.size() && text_[position_] != '\n') ++position_;
  std::string_view rest = text_.substr(begin, position_ - begin);
  while (!rest.empty() && (rest.back() == '\r' || rest.back() == ' ' || rest.back() == '\t')) rest.remove_suffix(1);
  if (rest.empty()) fail("E1002", std::string("expected ") + what + " on this line");
  return rest;
}

std::uint64_t Token_scanner::unsigned_integer(const char* what, std::uint64_t max) {
  const std::string_view token = next(what);
  std::uint64_t value = 0;
  if (!parse_unsigned(token, value, max))
    fail("E1002", std::string("expected ") + what + " (an integer from 0 to " + std::to_string(max) + "), found " + quoted_token(token));
  return value;
}

std::int64_t Token_scanner::integer(const char* what) {
  const std::string_view token = next(what);
  std::int64_t value = 0;
  const char* end = token.data() + token.size();
  const auto [ptr, error] = std::from_chars(token.data(), end, value);
  if (error != std::errc{} || ptr != end) fail("E1002", std::string("expected ") + what + " (an integer), found " + quoted_token(token));
  return value;
}

Rational Token_scanner::number(const char* what) {
  const std::string_view token = next(what);
  try {
    return parse_rational(token);
  } catch (const Input_error&) {
    fail("E1003", std::string("expected ") + what + " (an exact decimal such as 0.1 or 1e-5), found " + quoted_token(token));
  }
}

void Token_scanner::expect(std::string_view word) {
  const std::string_view token = next(std::string(word).c_str());
  if (token != word) fail("E1004", "expected '" + std::string(word) + "', found " + quoted_token(token));
}

}  // namespace metree::io::detail

namespace metree::io::detail {

bool is_writable_name(std::string_view name) {
  if (name.empty()) return false;
  for (const char c : name)
    if (c == '"' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  return true;
}

void require_writable_names(const Mesh& mesh) {
  for (const std::string& name : mesh.region_names)
    if (!is_writable_name(name)) throw Input_error("region name " + quoted_token(name) + " cannot be written: it is empty or holds a '\"' or a control character");
}

void Region_numbering::add(std::int64_t key, const std::string& name) {
  auto [it, inserted] = names_.try_emplace(key, name.empty() ? "region " + std::to_string(key) : name);
  if (!inserted && !name.empty()) it->second = name;
}

std::vector<std::string> Region_numbering::assign(std::vector<Cell>& cells, const std::vector<std::int64_t>& keys) const {
  std::map<std::int64_t, std::uint32_t> index;
  std::vector<std::string> names;
  for (const auto& [key, name] : names_) {
    index[key] = static_cast<std::uint32_t>(names.size());
    names.push_back(name);
  }
  for (std::size_t c = 0; c < cells.size(); ++c) cells[c].region = index.at(keys[c]);
  return names;
}

namespace {

// The nearest double (GMP's mpq_get_d truncates: 9/10 would print as 0.89999999999999991). A numerator
// and denominator below 2^53 are doubles exactly, and IEEE division rounds their quotient to nearest
// (the rounding mode here is the default), as MPFR does.
double nearest_double(const Rational& value) {
  const mpz_class& num = value.get_num();
  const mpz_class& den = value.get_den();
  if (mpz_sizeinbase(num.get_mpz_t(), 2) <= 53 && mpz_sizeinbase(den.get_mpz_t(), 2) <= 53)
    return static_cast<double>(num.get_si()) / static_cast<double>(den.get_si());
  mpfr_t nearest;
  mpfr_init2(nearest, 53);
  mpfr_set_q(nearest, value.get_mpq_t(), MPFR_RNDN);
  const double d = mpfr_get_d(nearest, MPFR_RNDN);
  mpfr_clear(nearest);
  return d;
}

}  // namespace

As_double as_double(const Rational& value) {
  const double d = nearest_double(value);
  if (!std::isfinite(d)) throw Input_error("the value " + to_exact_string(value).substr(0, 40) + "... cannot be written as a double: beyond its range");
  return {d};
}

std::string to_double_text(const Rational& value) { return to_double_text(as_double(value).value); }

std::string to_double_text(double value) { return std::move(Text_buffer() << as_double(value)).str(); }

Text_buffer& Text_buffer::operator<<(As_double d) {
  // std::to_chars with a precision is printf's %.17g in the C locale, without the locale and the stream.
  char buffer[40];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, d.value, std::chars_format::general, 17);
  text_.append(buffer, result.ptr);
  return *this;
}

Text_buffer& Text_buffer::operator<<(As_exact e) {
  const mpz_class& num = e.value.get_num();
  const mpz_class& den = e.value.get_den();
  // A rational that GMP computed is in lowest terms; one assembled from parts may not be, and is
  // written as to_exact_string writes it, reduced.
  bool lowest = sgn(den) > 0;
  if (lowest && den != 1) {
    mpz_gcd(gcd_.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
    lowest = gcd_ == 1;
  }
  if (!lowest) return *this << to_exact_string(e.value);
  append(num);
  if (den != 1) {
    text_.push_back('/');
    append(den);
  }
  return *this;
}

void Text_buffer::append(const mpz_class& z) {
  const std::size_t start = text_.size();
  text_.resize(start + mpz_sizeinbase(z.get_mpz_t(), 10) + 2);  // digits (perhaps one too many), sign, NUL
  mpz_get_str(text_.data() + start, 10, z.get_mpz_t());
  text_.resize(start + std::char_traits<char>::length(text_.data() + start));
}

}  // namespace metree::io::detail
