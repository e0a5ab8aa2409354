#include "metree/kernel/decimal.hpp"

#include <cctype>
#include <cstdint>
#include <numeric>
#include <optional>
#include <string>

#include "metree/kernel/errors.hpp"

namespace metree {

std::string to_exact_string(const Rational& value) {
  Rational v = value;
  v.canonicalize();
  if (v.get_den() == 1) return v.get_num().get_str();
  return v.get_num().get_str() + "/" + v.get_den().get_str();
}

namespace {

[[noreturn]] void refuse(std::string_view text, const std::string& why) {
  throw Input_error("not an exact number: \"" + std::string(text) + "\": " + why);
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Reads a run of decimal digits starting at `pos`; returns them (possibly empty).
std::string_view digits_at(std::string_view text, std::size_t& pos) {
  const std::size_t start = pos;
  while (pos < text.size() && is_digit(text[pos])) ++pos;
  return text.substr(start, pos - start);
}

Rational power_of_ten(long exponent) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(exponent < 0 ? -exponent : exponent));
  return exponent < 0 ? Rational(mpz_class(1), p) : Rational(p);
}

std::string describe_character(char c) {
  if (std::isprint(static_cast<unsigned char>(c))) return std::string("'") + c + "'";
  return "byte " + std::to_string(static_cast<unsigned>(static_cast<unsigned char>(c)));
}

std::string magnitude_reason() {
  return "the magnitude exceeds the supported range of 10^-" + std::to_string(max_decimal_exponent) +
         " to 10^" + std::to_string(max_decimal_exponent + 1) + " (exclusive)";
}

// The limits hold for the value, whichever way it was written, so that its exact text
// (to_exact_string) is always accepted again.
void check_value_limits(std::string_view text, const Rational& value) {
  if (value == 0) return;
  const Rational magnitude = abs(value);
  if (magnitude < power_of_ten(-max_decimal_exponent) || magnitude >= power_of_ten(max_decimal_exponent + 1))
    refuse(text, magnitude_reason());
  if (magnitude.get_num().get_str().size() > max_value_digits || magnitude.get_den().get_str().size() > max_value_digits)
    refuse(text, "the numerator or denominator in lowest terms has more than " + std::to_string(max_value_digits) +
                     " digits");
}

/// mantissa 10^exponent in lowest terms by 64-bit arithmetic, when the mantissa has at most 19 digits and
/// the denominator 10^-exponent at most 10^19 (every coordinate a mesh generator prints): one gcd instead
/// of GMP's. Such a value lies between 10^-19 and 10^19 and has at most 20 digits above and below, well
/// inside the limits, so it needs no check.
static_assert(sizeof(unsigned long) == sizeof(std::uint64_t), "mpz_set_ui takes the 64-bit values");

std::optional<Rational> small_decimal(std::string_view mantissa, long exponent) {
  if (mantissa.size() > 19 || exponent > 0 || exponent < -19) return std::nullopt;
  std::uint64_t m = 0;
  for (const char c : mantissa) m = m * 10 + static_cast<std::uint64_t>(c - '0');
  std::uint64_t d = 1;
  for (long i = 0; i < -exponent; ++i) d *= 10;
  Rational value;
  if (m == 0) return value;
  const std::uint64_t g = std::gcd(m, d);
  mpz_set_ui(value.get_num_mpz_t(), m / g);
  mpz_set_ui(value.get_den_mpz_t(), d / g);
  return value;
}

}  // namespace

Rational parse_rational(std::string_view text) {
  if (text.empty()) refuse(text, "the text is empty");
  if (text.size() > max_number_length)
    refuse(text.substr(0, 40), "longer than " + std::to_string(max_number_length) + " characters");

  std::size_t pos = 0;
  bool negative = false;
  if (text[pos] == '+' || text[pos] == '-') negative = text[pos++] == '-';

  const std::string_view integer = digits_at(text, pos);
  if (integer.empty()) {
    if (pos < text.size() && (std::isalpha(static_cast<unsigned char>(text[pos]))))
      refuse(text, "only finite decimal numbers and fractions p/q are accepted");
    refuse(text, pos < text.size() ? "expected a digit at " + describe_character(text[pos])
                                   : "expected a digit after the sign");
  }
  if (pos < text.size() && (text[pos] == 'x' || text[pos] == 'X'))
    refuse(text, "hexadecimal numbers are not accepted");

  Rational value;
  if (pos < text.size() && text[pos] == '/') {
    ++pos;
    const std::string_view denominator = digits_at(text, pos);
    if (denominator.empty()) refuse(text, "expected the digits of a denominator after '/'");
    if (pos != text.size()) refuse(text, "unexpected " + describe_character(text[pos]) + " after the fraction");
    const mpz_class den(std::string(denominator), 10);
    if (den == 0) refuse(text, "the denominator is zero");
    value = Rational(mpz_class(std::string(integer), 10), den);
    value.canonicalize();
    check_value_limits(text, value);
    return negative ? Rational(-value) : value;
  }

  std::string mantissa(integer);
  if (pos < text.size() && text[pos] == ',')
    refuse(text, "a decimal comma is not accepted; write a decimal point");
  if (pos < text.size() && text[pos] == '.') {
    ++pos;
    const std::string_view fraction = digits_at(text, pos);
    if (fraction.empty()) refuse(text, "expected digits after the decimal point");
    mantissa += fraction;
  }
  // The value is mantissa * 10^(exponent - fraction digits).
  long exponent = -static_cast<long>(mantissa.size() - integer.size());
  bool huge_exponent = false;
  if (pos < text.size() && (text[pos] == 'e' || text[pos] == 'E')) {
    ++pos;
    bool negative_exponent = false;
    if (pos < text.size() && (text[pos] == '+' || text[pos] == '-')) negative_exponent = text[pos++] == '-';
    std::string_view exponent_digits = digits_at(text, pos);
    if (exponent_digits.empty()) refuse(text, "expected the digits of an exponent");
    while (exponent_digits.size() > 1 && exponent_digits[0] == '0') exponent_digits.remove_prefix(1);
    // An exponent of seven or more digits is beyond any supported magnitude (unless the mantissa is 0).
    huge_exponent = exponent_digits.size() > 6;
    const long e = huge_exponent ? 0 : std::stol(std::string(exponent_digits));
    exponent += negative_exponent ? -e : e;
  }
  if (pos != text.size()) refuse(text, "unexpected " + describe_character(text[pos]) + " after the number");

  if (!huge_exponent)
    if (const auto small = small_decimal(mantissa, exponent)) return negative ? Rational(-*small) : *small;
  mpz_class m(mantissa, 10);
  if (m != 0) {
    if (huge_exponent) refuse(text, magnitude_reason());
    // The exponent of the leading digit decides the range: 1e999999 and 1e-999999 are refused,
    // whatever the number of trailing zeros written.
    std::size_t leading_zeros = 0;
    while (leading_zeros + 1 < mantissa.size() && mantissa[leading_zeros] == '0') ++leading_zeros;
    const long leading_exponent = exponent + static_cast<long>(mantissa.size() - leading_zeros) - 1;
    if (leading_exponent > max_decimal_exponent || leading_exponent < -max_decimal_exponent)
      refuse(text, magnitude_reason());
    value = Rational(m) * power_of_ten(exponent);
    value.canonicalize();
    check_value_limits(text, value);
  }
  return negative ? Rational(-value) : value;
}

}  // namespace metree
