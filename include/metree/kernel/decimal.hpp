#pragma once
// Exact parsing of decimal and fractional numbers: "0.01" is exactly 1/100, never a double.
#include <string_view>

#include "metree/kernel/number.hpp"

namespace metree {

/// Non-zero values must satisfy 10^-max_decimal_exponent <= |value| < 10^(max_decimal_exponent + 1)
/// ("1e999999" is refused). Device sizes in micrometres span far less; the bound keeps rationals small.
inline constexpr int max_decimal_exponent = 1000;
/// The numerator and the denominator of the value in lowest terms have at most this many digits, so
/// that the exact text of every accepted value ("p/q") is itself accepted.
inline constexpr std::size_t max_value_digits = 2000;
/// The longest number text accepted, in characters.
inline constexpr std::size_t max_number_length = 4096;

/// Parses `text` as an exact rational.
///
/// Accepted: `[+-]? digits ('.' digits)? ([eE] [+-]? digits)?` and `[+-]? digits '/' digits`
/// (denominator non-zero). Everything else - empty text, "nan", "inf", hexadecimal, a decimal comma,
/// white space, trailing characters, a value beyond the limits above - is refused. The exponent's
/// digits may have leading zeros ("1e0001" is 10).
/// \throws Input_error whose message quotes `text` and says what is wrong with it.
Rational parse_rational(std::string_view text);

}  // namespace metree
