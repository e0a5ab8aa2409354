// The TOML device reader: exact numbers, keys, types, locations, files; and the round trip of random
// boxes written with random exact decimals (GEO-READ-1).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <string>

#include "metree/geometry/device_reader.hpp"
#include "metree/kernel/decimal.hpp"

using namespace metree::geometry;

namespace metree {
namespace {

std::string box_device(const std::string& min, const std::string& max) {
  return "name = \"d\"\n[[region]]\nname = \"r\"\nmaterial = \"Silicon\"\nbox = { min = " + min + ", max = " + max + " }\n";
}

const Box_shape& only_box(const Device& d) {
  EXPECT_EQ(d.regions.size(), 1u);
  return std::get<Box_shape>(d.regions.at(0).shape);
}

// The diagnostics of a text that must be refused.
std::vector<Diagnostic> refusal(const std::string& text) {
  try {
    read_device_toml(text, "test.toml");
  } catch (const Device_error& e) {
    EXPECT_FALSE(e.diagnostics().empty());
    return e.diagnostics();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return {};
}

bool has_code(const std::vector<Diagnostic>& ds, const std::string& code) {
  return std::any_of(ds.begin(), ds.end(), [&](const Diagnostic& d) { return d.code == code; });
}

TEST(Reader, FloatLiteralsAreExactNotDoubles) {
  const auto d = read_device_toml(box_device("[0.01, 1_000.5, -2.5e-3]", "[0.1, 2000, 1e-2]"), "t.toml");
  const auto& box = only_box(d);
  EXPECT_EQ(box.min[0], make_rational(1, 100));  // as a double, 0.01 is not 1/100
  EXPECT_EQ(box.min[1], make_rational(2001, 2));
  EXPECT_EQ(box.min[2], make_rational(-1, 400));
  EXPECT_EQ(box.max[0], make_rational(1, 10));
  EXPECT_EQ(box.max[2], make_rational(1, 100));
}

TEST(Reader, StringsAreExactFractionsAndDecimals) {
  const auto d = read_device_toml(box_device("[\"1/3\", \"-7/2\", \"0.1\"]", "[\"2/3\", 0, \"1e3\"]"), "t.toml");
  const auto& box = only_box(d);
  EXPECT_EQ(box.min[0], make_rational(1, 3));
  EXPECT_EQ(box.min[1], make_rational(-7, 2));
  EXPECT_EQ(box.min[2], make_rational(1, 10));
  EXPECT_EQ(box.max[2], Rational(1000));
}

TEST(Reader, IntegersInEveryTomlBaseAreExact) {
  const auto d = read_device_toml(box_device("[0x10, 0o10, 0b10]", "[9_223_372_036_854_775_807, 100, 3]"), "t.toml");
  const auto& box = only_box(d);
  EXPECT_EQ(box.min[0], Rational(16));
  EXPECT_EQ(box.min[1], Rational(8));
  EXPECT_EQ(box.min[2], Rational(2));
  EXPECT_EQ(box.max[0], Rational(mpz_class("9223372036854775807")));
}

TEST(Reader, InfinityAndNanAreRefusedWithTheirLocation) {
  for (const std::string literal : {"inf", "+inf", "-inf", "nan", "-nan"}) {
    const auto ds = refusal(box_device("[" + literal + ", 0, 0]", "[1, 1, 1]"));
    ASSERT_TRUE(has_code(ds, "E0202")) << literal;
    EXPECT_EQ(ds.front().location.line, 5);
    EXPECT_EQ(ds.front().location.column, 16);  // "box = { min = [" is 15 characters
  }
}

TEST(Reader, NumbersBeyondTheRangeAreRefused) {
  EXPECT_TRUE(has_code(refusal(box_device("[\"1e999999\", 0, 0]", "[1, 1, 1]")), "E0201"));
  // toml++ itself refuses a float literal beyond the range of a double: a syntax error at the number.
  const auto ds = refusal(box_device("[1e999999, 0, 0]", "[1, 1, 1]"));
  EXPECT_EQ(ds.at(0).code, "E0101");
  EXPECT_EQ(ds.at(0).location.line, 5);
  // A float below the range of a double is no problem: it is re-read exactly from its text.
  const auto d = read_device_toml(box_device("[1e-400, 0, 0]", "[1, 1, 1]"), "t.toml");
  EXPECT_EQ(only_box(d).min[0], parse_rational("1e-400"));
  EXPECT_TRUE(has_code(refusal(box_device("[\"1/0\", 0, 0]", "[1, 1, 1]")), "E0201"));
  EXPECT_TRUE(has_code(refusal(box_device("[\"0x1p3\", 0, 0]", "[1, 1, 1]")), "E0201"));
}

TEST(Reader, FloatAfterNonAsciiTextOnTheSameLineIsSlicedCorrectly) {
  // toml++ counts columns in code points; the reader walks them in UTF-8. The only refusal must be
  // the invalid name, not a misread number.
  const auto ds = refusal("name = \"d\"\nregion = [{ name = \"äöü\", material = \"m\", box = { min = [0.25, 0, 0], max = [1.5, 1, 1] } }]\n");
  ASSERT_EQ(ds.size(), 1u) << to_string(ds.front());
  EXPECT_EQ(ds.front().code, "E0106");
}

TEST(Reader, FloatsAreSlicedCorrectlyAfterAByteOrderMarkTabsAndCarriageReturns) {
  const std::string region = "region = [{ name = \"r\", material = \"m\", box = { min = [\t0.5, 0, 0], max = [1.5, 1, 1] } }]";
  for (const std::string& text : {"\xEF\xBB\xBF" + region + "\nname = \"d\"\n", region + "\r\nname = \"d\"\r\n"}) {
    const auto d = read_device_toml(text, "t.toml");
    EXPECT_EQ(only_box(d).min[0], make_rational(1, 2));
    EXPECT_EQ(only_box(d).max[0], make_rational(3, 2));
  }
}

// TOML allows non-ASCII text only in strings and comments; the reader refuses it elsewhere before
// toml++ (which would take U+00A0 for white space) sees it, and keeps it in strings and comments.
TEST(Reader, NonAsciiOutsideStringsAndCommentsIsASyntaxError) {
  const std::string ok = "# lengths in \xC2\xB5m\nname = \"d\" # \xC3\xA9\n[[region]]\nname = 'r'\nmaterial = \"m\"\n"
                         "box = { min = [0, 0, 0], max = [1, 1, 1] }\n[[doping]]\nnote = \"\"\"\xC3\xA9\\\n  x \xC3\xA9 \\\" \xC3\xA9\"\"\"\n";
  EXPECT_EQ(read_device_toml(ok, "t.toml").regions.size(), 1u);
  for (const std::string& text : {std::string("name = \"d\"\n[[re\xD1\x8A]]\n"), std::string("name = \"d\" \xC3\xA9\n"),
                                  std::string("name = \"\"\"x\\ \xC3\xA9\"\"\"\n"),
                                  std::string("name = \"\"\"x\\\n\n \xC3\xA9\"\"\"\n")}) {
    const auto ds = refusal(text);
    ASSERT_EQ(ds.size(), 1u);
    EXPECT_EQ(ds[0].code, "E0101");
    EXPECT_GT(ds[0].location.column, 0);
  }
}

// Texts on which toml++ 3.3.0 itself has undefined behaviour (src/geometry/toml.hpp): a non-ASCII
// character where the parser scans ahead to the end of a value, which the reader's scan takes for the
// inside of a literal string (found by fuzz/geometry_fuzzer.cpp), and a table header that does not start
// with a key (an assertion in toml++). Each is a syntax error with a line and a column. Under the
// sanitizers of the fuzz build (fuzz.geometry.replay on fuzz/corpus/geometry/toml-*) the unpatched toml++
// stops at the first.
TEST(Reader, TextsOnWhichTomlPlusPlusHadUndefinedBehaviourAreSyntaxErrors) {
  for (const std::string& text : {std::string("name = \"d\"\na = 1'\xC3\xA9-true\xC3\xA9\t\n"),
                                  std::string("''=1'\xC3\xA9-true\xC3\xA9\t"), std::string("[,]\n"),
                                  std::string("name = \"d\"\n[ ,x]\n")}) {
    const auto ds = refusal(text);
    ASSERT_EQ(ds.size(), 1u);
    EXPECT_EQ(ds[0].code, "E0101") << to_string(ds[0]);
    EXPECT_GT(ds[0].location.line, 0);
  }
}

TEST(Reader, SyntaxErrorsHaveLineAndColumn) {
  const auto ds = refusal("name = \"d\"\n[[region]]\nname = \"r\"\nmaterial = = 3\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].code, "E0101");
  EXPECT_EQ(ds[0].location.line, 4);
  EXPECT_GT(ds[0].location.column, 0);
  EXPECT_EQ(to_string(ds[0]).rfind("test.toml:4:", 0), 0u) << to_string(ds[0]);
}

TEST(Reader, ReservedTablesOfLaterStagesAreAccepted) {
  const auto d = read_device_toml(box_device("[0, 0, 0]", "[1, 1, 1]") +
                                      "[refinement]\nmax_depth = 12\n[[doping]]\nkind = \"gauss\"\n[[contact]]\nname = \"gate\"\n"
                                      "box = { min = [0, 0, 1], max = [1, 1, 1] }\n",
                                  "t.toml");
  EXPECT_EQ(d.regions.size(), 1u);
  EXPECT_EQ(d.contacts.size(), 1u);  // contacts are read (docs/geometry.md), the other tables by later stages
  // Top-level keys must come before the first [[region]] header (TOML).
  EXPECT_TRUE(has_code(refusal("refinement = 3\n" + box_device("[0, 0, 0]", "[1, 1, 1]")), "E0104"));
  EXPECT_TRUE(has_code(refusal("doping = 3\n" + box_device("[0, 0, 0]", "[1, 1, 1]")), "E0104"));
}

TEST(Reader, UnknownKeysAreRefusedWithTheirLocation) {
  const auto ds = refusal(box_device("[0, 0, 0]", "[1, 1, 1]") + "colour = \"red\"\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].code, "E0102");
  EXPECT_EQ(ds[0].location.line, 6);
  EXPECT_NE(ds[0].message.find("colour"), std::string::npos);
}

TEST(Reader, EveryProblemIsReportedNotOnlyTheFirst) {
  const std::string text =
      "name = \"d\"\n"
      "[[region]]\nname = \"a\"\nmaterial = \"m\"\nbox = { min = [0, 0, 0], max = [1, 1, 1] }\nshade = 1\n"
      "[[region]]\nname = \"a\"\nmaterial = \"m\"\nbox = { min = [2, 0, 0], max = [1, 1, 1] }\n"
      "[[region]]\nname = \"c\"\nmaterial = \"m\"\nextrude = { axis = \"w\", from = 0, to = 1, polygon = [[0, 0], [1, 0], [0, 1]] }\n";
  const auto ds = refusal(text);
  for (const std::string code : {"E0102", "E0107", "E0301", "E0302"}) EXPECT_TRUE(has_code(ds, code)) << code;
  EXPECT_TRUE(std::is_sorted(ds.begin(), ds.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return a.location.line < b.location.line;
  }));
}

TEST(Reader, RegionLocationIsItsTableHeader) {
  const auto d = read_device_toml("name = \"d\"\n\n[[region]]\nname = \"r\"\nmaterial = \"m\"\nbox = { min = [0, 0, 0], max = [1, 1, 1] }\n", "x.toml");
  EXPECT_EQ(d.regions.at(0).location.line, 3);
  EXPECT_EQ(d.regions.at(0).location.file, "x.toml");
}

TEST(Reader, ExtrusionAndPolyhedronAreReadAsWritten) {
  const auto d = read_device_toml(
      "name = \"d\"\n[[region]]\nname = \"e\"\nmaterial = \"m\"\n"
      "extrude = { axis = \"x\", from = \"1/3\", to = 1, polygon = [[0, 0], [1, 0], [0, 1]] }\n"
      "[[region]]\nname = \"t\"\nmaterial = \"m\"\n"
      "polyhedron = { vertices = [[2,0,0], [3,0,0], [3,1,0], [3,1,1]], faces = [[0,2,1], [1,2,3], [0,1,3], [0,3,2]] }\n",
      "t.toml");
  const auto& e = std::get<Extrusion_shape>(d.regions.at(0).shape);
  EXPECT_EQ(e.axis, 0);
  EXPECT_EQ(e.from, make_rational(1, 3));
  EXPECT_EQ(e.polygon.size(), 3u);
  const auto& p = std::get<Polyhedron_shape>(d.regions.at(1).shape);
  EXPECT_EQ(p.vertices.size(), 4u);
  EXPECT_EQ(p.faces.at(3), (std::vector<int>{0, 3, 2}));
}

TEST(Reader, FilesOtherThanReadableTomlAreRefused) {
  try {
    read_device_file("/nonexistent/device.toml");
    FAIL();
  } catch (const Device_error& e) {
    EXPECT_EQ(e.diagnostics().at(0).code, "E0110");
  }
  try {
    read_device_file("device.poly");
    FAIL();
  } catch (const Device_error& e) {
    EXPECT_EQ(e.diagnostics().at(0).code, "E0110");
  }
}

TEST(Reader, DiagnosticMessageShape) {
  const Diagnostic d{{"dev.toml", 7, 0}, "E0301", "box has min >= max along x (region 'r')"};
  EXPECT_EQ(to_string(d), "dev.toml:7: error[E0301]: box has min >= max along x (region 'r')");
}

// digits / 10^scale as a TOML float in one of three forms: plain (123.45), with an exponent
// (12345e-2), or with underscores between integer digits (1_234.5).
std::string decimal_text(const mpz_class& digits, int scale, int form) {
  std::string s = mpz_class(abs(digits)).get_str();
  if (static_cast<int>(s.size()) <= scale) s.insert(0, static_cast<std::size_t>(scale + 1) - s.size(), '0');
  std::string integer = s.substr(0, s.size() - static_cast<std::size_t>(scale));
  std::string fraction = s.substr(s.size() - static_cast<std::size_t>(scale));
  if (fraction.empty()) fraction = "0";
  std::string text;
  if (form == 0) text = integer + "." + fraction;
  if (form == 1) text = mpz_class(abs(digits)).get_str() + "e-" + std::to_string(scale);  // 12345e-2 is 123.45
  if (form == 2) {
    std::string grouped;
    for (std::size_t i = 0; i < integer.size(); ++i) grouped += (i > 0 && (integer.size() - i) % 3 == 0 ? "_" : "") + std::string(1, integer[i]);
    text = grouped + "." + fraction;
  }
  return (digits < 0 ? "-" : "") + text;
}

// GEO-READ-1: a box written with random exact decimals reads back to exactly the same rationals.
RC_GTEST_PROP(Reader, RandomDecimalBoxesReadBackExactly, ()) {
  std::array<std::string, 6> texts;
  std::array<Rational, 6> values;
  for (std::size_t i = 0; i < 6; ++i) {
    const long digits = *rc::gen::inRange(-100000000L, 100000000L);
    const int scale = *rc::gen::inRange(0, 12);
    const int form = *rc::gen::inRange(0, 3);
    texts[i] = decimal_text(mpz_class(digits), scale, form);
    mpz_class ten;
    mpz_ui_pow_ui(ten.get_mpz_t(), 10, static_cast<unsigned long>(scale));
    values[i] = Rational(mpz_class(digits), ten);
    values[i].canonicalize();
  }
  // Order each axis so that the box is valid: min < max.
  for (std::size_t k = 0; k < 3; ++k) {
    RC_PRE(values[k] != values[k + 3]);
    if (values[k] > values[k + 3]) {
      std::swap(values[k], values[k + 3]);
      std::swap(texts[k], texts[k + 3]);
    }
  }
  const auto d = read_device_toml(box_device("[" + texts[0] + ", " + texts[1] + ", " + texts[2] + "]",
                                             "[" + texts[3] + ", " + texts[4] + ", " + texts[5] + "]"),
                                  "t.toml");
  const auto& box = only_box(d);
  for (std::size_t k = 0; k < 3; ++k) {
    RC_ASSERT(box.min[k] == values[k]);
    RC_ASSERT(box.max[k] == values[k + 3]);
  }
}

}  // namespace
}  // namespace metree
