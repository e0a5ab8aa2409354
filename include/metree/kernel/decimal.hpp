#pragma once
// Exact parsing of decimal and fractional numbers: "0.01" is exactly 1/100, never a double.
#include <string_view>

#include "metree/kernel/number.hpp"

namespace metree {

/// The largest decimal exponent accepted, in absolute value after normalisation ("1e999999" is
/// refused). Device sizes in micrometres span far less; the bound keeps the rationals small.
inline constexpr int max_decimal_exponent = 1000;
/// The longest number text accepted, in characters.
inline constexpr std::size_t max_number_length = 4096;

/// Parses `text` as an exact rational.
///
/// Accepted: `[+-]? digits ('.' digits)? ([eE] [+-]? digits)?` and `[+-]? digits '/' digits`
/// (denominator non-zero). Everything else - empty text, "nan", "inf", hexadecimal, a decimal comma,
/// white space, trailing characters, an exponent beyond `max_decimal_exponent` - is refused.
/// \throws Input_error whose message quotes `text` and says what is wrong with it.
Rational parse_rational(std::string_view text);

}  // namespace metree
