// Exact decimal parsing: accepted texts and their exact values (worked out by hand), refused texts
// and the reason given, and round trips as properties.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "metree/kernel.hpp"
#include "metree/testing/generators.hpp"

namespace metree {
namespace {

struct Accepted {
  const char* text;
  long numerator;
  long denominator;
  friend void PrintTo(const Accepted& a, std::ostream* os) { *os << '"' << a.text << '"'; }
};

class Decimal_accepted : public ::testing::TestWithParam<Accepted> {};

TEST_P(Decimal_accepted, ParsesExactly) {
  const auto& c = GetParam();
  EXPECT_EQ(parse_rational(c.text), make_rational(c.numerator, c.denominator)) << c.text;
}

INSTANTIATE_TEST_SUITE_P(
    Kernel, Decimal_accepted,
    ::testing::Values(Accepted{"0.01", 1, 100}, Accepted{"-2.5e-3", -1, 400}, Accepted{"1/3", 1, 3},
                      Accepted{"-6/4", -3, 2}, Accepted{"+7", 7, 1}, Accepted{"0", 0, 1}, Accepted{"-0.0", 0, 1},
                      Accepted{"1e3", 1000, 1}, Accepted{"1E+3", 1000, 1}, Accepted{"12.50", 25, 2},
                      Accepted{"0.1", 1, 10}, Accepted{"3.0e-1", 3, 10}, Accepted{"000.5", 1, 2},
                      Accepted{"1e-6", 1, 1000000}, Accepted{"0/5", 0, 1}, Accepted{"1000e-3", 1, 1},
                      Accepted{"0e999999", 0, 1}, Accepted{"1e0001", 10, 1}, Accepted{"25e-0000002", 1, 4}));

TEST(Kernel, LimitsHoldForTheValueWhicheverWayItIsWritten) {
  const std::string zeros(1001, '0');
  EXPECT_THROW(parse_rational("1" + zeros + "/1"), Input_error);      // 10^1001 as a fraction
  EXPECT_THROW(parse_rational("1/1" + zeros), Input_error);           // 10^-1001 as a fraction
  EXPECT_NO_THROW(parse_rational("9.99e1000"));                       // below 10^1001
  EXPECT_NO_THROW(parse_rational("1e-1000"));
  // 1.000...0001e-1000 has a 2550-digit denominator in lowest terms: more than max_value_digits.
  EXPECT_THROW(parse_rational("1." + std::string(1548, '0') + "1e-1000"), Input_error);
}

struct Refused {
  const char* text;
  const char* reason;  // a part of the message
  friend void PrintTo(const Refused& r, std::ostream* os) { *os << '"' << r.text << '"'; }
};

class Decimal_refused : public ::testing::TestWithParam<Refused> {};

TEST_P(Decimal_refused, QuotesTextAndReason) {
  const auto& c = GetParam();
  try {
    parse_rational(c.text);
    FAIL() << "accepted \"" << c.text << "\"";
  } catch (const Input_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find('"' + std::string(c.text) + '"'), std::string::npos) << message;
    EXPECT_NE(message.find(c.reason), std::string::npos) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Kernel, Decimal_refused,
    ::testing::Values(Refused{"nan", "only finite"}, Refused{"inf", "only finite"}, Refused{"-inf", "only finite"},
                      Refused{"1e999999", "supported range"}, Refused{"1e-999999", "supported range"},
                      Refused{"0x10", "hexadecimal"}, Refused{"1,5", "decimal comma"}, Refused{"", "empty"},
                      Refused{"1.5abc", "after the number"}, Refused{"1/0", "denominator is zero"},
                      Refused{"1.", "digits after the decimal point"}, Refused{".5", "expected a digit"},
                      Refused{"1e", "exponent"}, Refused{" 1", "expected a digit"}, Refused{"1 ", "after the number"},
                      Refused{"--1", "expected a digit"}, Refused{"1/-3", "denominator"},
                      Refused{"1.5/3", "after the number"}, Refused{"1e1001", "supported range"}));

// KER-PARSE-1: the exact text of any rational parses back to it.
RC_GTEST_PROP(Kernel, ExactStringRoundTrips, ()) {
  const Rational r = *testing::rational();
  RC_ASSERT(parse_rational(to_exact_string(r)) == r);
}

// KER-PARSE-2: a terminating decimal, written digit by digit from r = n / (2^a 5^b), parses to r.
RC_GTEST_PROP(Kernel, DecimalExpansionParsesExactly, ()) {
  const long n = *rc::gen::inRange(-1000000000L, 1000000000L);
  const int a = *rc::gen::inRange(0, 30);
  const int b = *rc::gen::inRange(0, 30);
  const int places = std::max(a, b);
  // n / (2^a 5^b) = n * 2^(places-a) * 5^(places-b) / 10^places.
  mpz_class scaled = n;
  for (int i = a; i < places; ++i) scaled *= 2;
  for (int i = b; i < places; ++i) scaled *= 5;
  std::string digits = mpz_class(abs(scaled)).get_str();
  if (static_cast<int>(digits.size()) <= places) digits.insert(0, static_cast<std::size_t>(places + 1) - digits.size(), '0');
  std::string text = (scaled < 0 ? "-" : "") + digits.substr(0, digits.size() - static_cast<std::size_t>(places));
  if (places > 0) text += "." + digits.substr(digits.size() - static_cast<std::size_t>(places));
  const long exponent = *rc::gen::inRange(-5L, 6L);  // shift the point: d.ddd e k
  Rational expected = make_rational(n, 1);
  for (int i = 0; i < a; ++i) expected /= 2;
  for (int i = 0; i < b; ++i) expected /= 5;
  for (long i = 0; i < exponent; ++i) expected *= 10;
  for (long i = 0; i > exponent; --i) expected /= 10;
  RC_ASSERT(parse_rational(text + "e" + std::to_string(exponent)) == expected);
}

}  // namespace
}  // namespace metree
