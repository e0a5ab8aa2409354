#pragma once
// Text appended to one string: what the writers used std::ostringstream for, without the stream (no
// locale, no virtual call per item, no copy of the whole text at the end). For what it takes - strings,
// characters and integers - it writes the characters the stream wrote; doubles and exact rationals go
// through as_double and as_exact, which write what to_double_text and to_exact_string return.
#include <gmpxx.h>

#include <charconv>
#include <concepts>
#include <string>
#include <string_view>

#include "metree/kernel/number.hpp"

namespace metree::io::detail {

/// A double to write as %.17g (to_double_text).
struct As_double {
  double value;
};
inline As_double as_double(double value) { return {value}; }
/// The double nearest to `value`. \throws Input_error as to_double_text does, beyond the doubles' range.
As_double as_double(const Rational& value);

/// A rational to write in lowest terms, "n" or "n/d" (to_exact_string).
struct As_exact {
  const Rational& value;
};
inline As_exact as_exact(const Rational& value) { return {value}; }

class Text_buffer {
 public:
  /// `expected_size`: room reserved at the start, so that a text of about that size is not copied
  /// while it grows.
  explicit Text_buffer(std::size_t expected_size = 0) { text_.reserve(expected_size); }

  Text_buffer& operator<<(std::string_view s) {
    text_.append(s);
    return *this;
  }
  Text_buffer& operator<<(const char* s) { return *this << std::string_view(s); }
  Text_buffer& operator<<(const std::string& s) { return *this << std::string_view(s); }
  Text_buffer& operator<<(char c) {
    text_.push_back(c);
    return *this;
  }
  /// Integers in decimal. Not the character types, which a stream writes as characters, nor bool.
  template <std::integral Integer>
    requires(!std::same_as<Integer, char> && !std::same_as<Integer, signed char> && !std::same_as<Integer, unsigned char> &&
             !std::same_as<Integer, bool>)
  Text_buffer& operator<<(Integer value) {
    char buffer[24];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    text_.append(buffer, result.ptr);
    return *this;
  }
  Text_buffer& operator<<(As_double d);
  Text_buffer& operator<<(As_exact e);

  std::string str() && { return std::move(text_); }

 private:
  void append(const mpz_class& z);

  std::string text_;
  mpz_class gcd_;  // scratch for as_exact
};

}  // namespace metree::io::detail
