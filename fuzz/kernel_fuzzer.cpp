// Fuzz harness for the exact kernel: exact number parsing and checked lattice arithmetic.
//
// Every input is used twice (fuzz/README.md):
//   1. as text for metree::parse_rational, compared with an independent reference reading of the
//      grammar and limits documented in include/metree/kernel/decimal.hpp: the parser must accept
//      exactly what the reference accepts, with the same exact value, and refuse everything else
//      with Input_error. Accepted values are rendered again - to_exact_string, "p/q", and when the
//      denominator is 2^a 5^b three decimal forms - and each rendering must parse back to the same
//      value unless it exceeds a documented limit (length, magnitude), in which case it must be
//      refused with Input_error.
//   2. through fuzz/decode.h as two lattice points for metree::midpoint (Limit_error exactly when a
//      coordinate sum is odd or does not fit 64 bits, otherwise 2m = a + b) and checked_add/mul.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <typeinfo>

#include "decode.h"
#include "metree/kernel.hpp"

namespace {

using metree::Rational;
using metree::fuzz::fail;

// ---- An independent reading of parse_rational's contract -------------------------------------------

enum class Verdict {
  accepted,
  empty,             // the text is empty
  too_long,          // more than max_number_length characters
  not_grammatical,   // not [+-]? d+ ('.' d+)? ([eE] [+-]? d+)?  nor  [+-]? d+ '/' d+
  zero_denominator,  // p/0
  magnitude,         // a non-zero value outside [10^-max_decimal_exponent, 10^(max_decimal_exponent+1))
  too_many_digits,   // numerator or denominator in lowest terms longer than max_value_digits
};

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::accepted: return "accepted";
    case Verdict::empty: return "empty";
    case Verdict::too_long: return "too long";
    case Verdict::not_grammatical: return "not grammatical";
    case Verdict::zero_denominator: return "zero denominator";
    case Verdict::magnitude: return "magnitude out of range";
    case Verdict::too_many_digits: return "too many digits in lowest terms";
  }
  return "?";
}

struct Reading {
  Verdict verdict;
  Rational value;
};

mpz_class power_of_ten(unsigned long exponent) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, exponent);
  return p;
}

// The limits on the value itself, whichever way it was written (decimal.hpp).
Reading within_value_limits(const Rational& value) {
  if (value == 0) return {Verdict::accepted, value};
  const Rational magnitude = abs(value);
  const auto limit = static_cast<unsigned long>(metree::max_decimal_exponent);
  if (magnitude < Rational(mpz_class(1), power_of_ten(limit)) || magnitude >= Rational(power_of_ten(limit + 1)))
    return {Verdict::magnitude, 0};
  if (magnitude.get_num().get_str().size() > metree::max_value_digits ||
      magnitude.get_den().get_str().size() > metree::max_value_digits)
    return {Verdict::too_many_digits, 0};
  return {Verdict::accepted, value};
}

Reading read_reference(std::string_view text) {
  if (text.empty()) return {Verdict::empty, 0};
  if (text.size() > metree::max_number_length) return {Verdict::too_long, 0};
  std::size_t pos = 0;
  auto digits = [&] {
    const std::size_t start = pos;
    while (pos < text.size() && text[pos] >= '0' && text[pos] <= '9') ++pos;
    return std::string(text.substr(start, pos - start));
  };
  const bool negative = text[0] == '-';
  if (text[0] == '+' || text[0] == '-') ++pos;
  const std::string integer = digits();
  if (integer.empty()) return {Verdict::not_grammatical, 0};

  if (pos < text.size() && text[pos] == '/') {
    ++pos;
    const std::string denominator = digits();
    if (denominator.empty() || pos != text.size()) return {Verdict::not_grammatical, 0};
    const mpz_class q(denominator, 10);
    if (q == 0) return {Verdict::zero_denominator, 0};
    Rational value(mpz_class(integer, 10), q);
    value.canonicalize();
    return within_value_limits(negative ? Rational(-value) : value);
  }

  std::string fraction;
  if (pos < text.size() && text[pos] == '.') {
    ++pos;
    fraction = digits();
    if (fraction.empty()) return {Verdict::not_grammatical, 0};
  }
  std::string exponent_digits;
  bool negative_exponent = false;
  if (pos < text.size() && (text[pos] == 'e' || text[pos] == 'E')) {
    ++pos;
    if (pos < text.size() && (text[pos] == '+' || text[pos] == '-')) negative_exponent = text[pos++] == '-';
    exponent_digits = digits();
    if (exponent_digits.empty()) return {Verdict::not_grammatical, 0};
  }
  if (pos != text.size()) return {Verdict::not_grammatical, 0};
  // Leading zeros of the exponent do not count; seven significant digits are beyond any magnitude.
  const std::size_t first_significant = exponent_digits.find_first_not_of('0');
  exponent_digits = first_significant == std::string::npos ? "0" : exponent_digits.substr(first_significant);

  // value = N * 10^(e - |fraction|); the leading digit of N stands at 10^(digits(N) - 1 - |fraction| + e).
  const mpz_class n(integer + fraction, 10);
  if (n == 0) return {Verdict::accepted, 0};
  if (exponent_digits.size() > 6) return {Verdict::magnitude, 0};
  const long e = exponent_digits.empty() ? 0 : std::stol(exponent_digits) * (negative_exponent ? -1 : 1);
  const long scale = e - static_cast<long>(fraction.size());
  const long leading = static_cast<long>(n.get_str().size()) - 1 + scale;
  if (leading > metree::max_decimal_exponent || leading < -metree::max_decimal_exponent)
    return {Verdict::magnitude, 0};
  Rational value = scale >= 0 ? Rational(n * power_of_ten(static_cast<unsigned long>(scale)))
                              : Rational(n, power_of_ten(static_cast<unsigned long>(-scale)));
  value.canonicalize();
  return within_value_limits(negative ? Rational(-value) : value);
}

// ---- Checks -------------------------------------------------------------------------------------

std::string quote(std::string_view text) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string s = "\"";
  for (std::size_t i = 0; i < text.size() && i < 200; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\') {
      s += static_cast<char>(c);
    } else {
      s += "\\x";
      s += hex[c >> 4];
      s += hex[c & 15];
    }
  }
  if (text.size() > 200) s += "...(" + std::to_string(text.size()) + " characters)";
  return s + "\"";
}

std::string abbreviated(const Rational& value) {
  const std::string s = metree::to_exact_string(value);
  return s.size() <= 200 ? s : s.substr(0, 100) + "...(" + std::to_string(s.size()) + " characters)";
}

bool is_canonical(const Rational& value) {
  Rational c = value;
  c.canonicalize();
  return c.get_num() == value.get_num() && c.get_den() == value.get_den();
}

/// parse_rational agrees with the reference; returns the value when it accepts.
std::optional<Rational> check_parse(std::string_view text, const char* source) {
  const Reading reference = read_reference(text);
  const std::string context = std::string(source) + " " + quote(text) + ", reference: " + to_string(reference.verdict);
  try {
    const Rational value = metree::parse_rational(text);
    METREE_FUZZ_CHECK(reference.verdict == Verdict::accepted, "parse_rational accepts only the documented language",
                      context + ", parse_rational returned " + abbreviated(value));
    METREE_FUZZ_CHECK(value == reference.value, "parse_rational returns the exact value",
                      context + ", parse_rational returned " + abbreviated(value) + ", the reference " +
                          abbreviated(reference.value));
    METREE_FUZZ_CHECK(is_canonical(value), "parse_rational returns a canonical rational", context);
    return value;
  } catch (const metree::Input_error& error) {
    METREE_FUZZ_CHECK(reference.verdict != Verdict::accepted, "parse_rational accepts the documented language",
                      context + ", parse_rational threw: " + error.what());
    // what() is a C string: the quotation ends at a NUL byte of the text.
    const std::string what = error.what();
    const std::string_view quoted = text.substr(0, std::min<std::size_t>(40, text.find('\0')));
    METREE_FUZZ_CHECK(what.find("\"" + std::string(quoted)) != std::string::npos, "Input_error quotes the text",
                      context + ", message: " + what);
    return std::nullopt;
  }
}

/// A rendering of an accepted `value` parses back to it; only a decimal rendering (not an exact one) may
/// be refused, and only for its length.
void check_round_trip(const char* rendering, const std::string& text, const Rational& value, bool is_exact = false) {
  const Reading reference = read_reference(text);
  METREE_FUZZ_CHECK(reference.verdict == Verdict::accepted || (!is_exact && reference.verdict == Verdict::too_long),
                    "renderings are in the documented language (harness self-check)",
                    std::string(rendering) + " of " + abbreviated(value) + " is " + quote(text) + ": " +
                        to_string(reference.verdict));
  const auto parsed = check_parse(text, rendering);
  if (parsed)
    METREE_FUZZ_CHECK(*parsed == value, "renderings parse back to the same value",
                      std::string(rendering) + " " + quote(text) + " of " + abbreviated(value) + " parsed as " +
                          abbreviated(*parsed));
}

void check_renderings(const Rational& value) {
  const mpz_class& p = value.get_num();
  const mpz_class& q = value.get_den();

  const std::string exact = metree::to_exact_string(value);
  const std::string expected_exact = q == 1 ? p.get_str() : p.get_str() + "/" + q.get_str();
  METREE_FUZZ_CHECK(exact == expected_exact, "to_exact_string is \"p\" or \"p/q\" in lowest terms",
                    "to_exact_string gave " + quote(exact) + ", expected " + quote(expected_exact));
  check_round_trip("to_exact_string", exact, value, true);
  check_round_trip("canonical p/q", p.get_str() + "/" + q.get_str(), value, true);

  // Decimal renderings exist when q = 2^a 5^b: value = N / 10^k with k = max(a, b).
  mpz_class rest = q;
  const auto twos = mpz_scan1(q.get_mpz_t(), 0);
  mpz_tdiv_q_2exp(rest.get_mpz_t(), rest.get_mpz_t(), twos);
  const auto fives = mpz_remove(rest.get_mpz_t(), rest.get_mpz_t(), mpz_class(5).get_mpz_t());
  if (rest != 1) return;
  const unsigned long k = twos > fives ? twos : fives;
  const mpz_class n = p * (power_of_ten(k) / q);
  const std::string sign = n < 0 ? "-" : "";
  std::string digits = mpz_class(abs(n)).get_str();

  // Positional: 0.00125, 12.5, 300.
  std::string positional = digits;
  if (k > 0) {
    if (positional.size() <= k) positional.insert(0, k + 1 - positional.size(), '0');
    positional.insert(positional.size() - k, ".");
  }
  check_round_trip("positional decimal", sign + positional, value);
  if (n > 0) check_round_trip("signed positional decimal", "+" + positional, value);
  // Scientific with an integer mantissa: 125e-5.
  check_round_trip("integer-mantissa decimal", sign + digits + "e-" + std::to_string(k), value);
  // Normalised scientific: 1.25E-3.
  const long leading = static_cast<long>(digits.size()) - 1 - static_cast<long>(k);
  const std::string mantissa = digits.size() == 1 ? digits : digits.substr(0, 1) + "." + digits.substr(1);
  check_round_trip("normalised decimal", sign + mantissa + "E" + (leading >= 0 ? "+" : "") + std::to_string(leading),
                   value);
}

// ---- Checked lattice arithmetic ----------------------------------------------------------------------

bool fits_64_bits(const mpz_class& x) {
  return x >= mpz_class(static_cast<long>(std::numeric_limits<metree::Lattice_coordinate>::min())) &&
         x <= mpz_class(static_cast<long>(std::numeric_limits<metree::Lattice_coordinate>::max()));
}

mpz_class wide(metree::Lattice_coordinate c) { return mpz_class(static_cast<long>(c)); }

void check_midpoint(const metree::Lattice_point& a, const metree::Lattice_point& b) {
  bool representable = true;
  for (int axis = 0; axis < 3; ++axis) {
    // The midpoint of two 64-bit points always fits 64 bits; it is on the lattice iff the sum is even.
    const mpz_class sum = wide(a[axis]) + wide(b[axis]);
    representable = representable && mpz_even_p(sum.get_mpz_t());
  }
  const std::string context = "midpoint of " + metree::to_string(a) + " and " + metree::to_string(b);
  try {
    const metree::Lattice_point m = metree::midpoint(a, b);
    METREE_FUZZ_CHECK(representable, "midpoint throws Limit_error when a coordinate sum is odd",
                      context + " returned " + metree::to_string(m));
    for (int axis = 0; axis < 3; ++axis)
      METREE_FUZZ_CHECK(2 * wide(m[axis]) == wide(a[axis]) + wide(b[axis]), "midpoint m satisfies 2m = a + b",
                        context + " returned " + metree::to_string(m));
    METREE_FUZZ_CHECK(metree::midpoint(b, a) == m, "midpoint is symmetric", context);
  } catch (const metree::Limit_error& error) {
    METREE_FUZZ_CHECK(!representable, "midpoint returns m when 2m = a + b has a 64-bit solution",
                      context + " threw: " + error.what());
  }
}

void check_checked_arithmetic(metree::Lattice_coordinate a, metree::Lattice_coordinate b) {
  const std::string context = std::to_string(a) + " and " + std::to_string(b);
  const mpz_class sum = wide(a) + wide(b), product = wide(a) * wide(b);
  try {
    const auto s = metree::checked_add(a, b, "kernel fuzzer");
    METREE_FUZZ_CHECK(wide(s) == sum, "checked_add is exact or throws", context + " gave " + std::to_string(s));
  } catch (const metree::Limit_error&) {
    METREE_FUZZ_CHECK(!fits_64_bits(sum), "checked_add throws only on overflow", context);
  }
  try {
    const auto m = metree::checked_mul(a, b, "kernel fuzzer");
    METREE_FUZZ_CHECK(wide(m) == product, "checked_mul is exact or throws", context + " gave " + std::to_string(m));
  } catch (const metree::Limit_error&) {
    METREE_FUZZ_CHECK(!fits_64_bits(product), "checked_mul throws only on overflow", context);
  }
}

int run(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (const auto value = check_parse(text, "input")) check_renderings(*value);

  metree::fuzz::Byte_decoder in(data, size);
  const metree::Lattice_point a = metree::fuzz::decode_lattice_point(in);
  const metree::Lattice_point b = metree::fuzz::decode_lattice_point(in);
  check_midpoint(a, b);
  for (int axis = 0; axis < 3; ++axis) check_checked_arithmetic(a[axis], b[axis]);

  // Beyond the length limit every text is refused the same way: nothing more to learn.
  return size > metree::max_number_length + 1 ? -1 : 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return metree::fuzz::run_guarded(run, data, size);
}
