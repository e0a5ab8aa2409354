// The toml++ that the readers use (src/geometry/toml.hpp) answers "is this white space?" for every code
// point. toml++ 3.3.0's own function reaches __builtin_unreachable for most code points from U+00A1 to
// U+FEFE, which a constant expression cannot do: without the patch this file does not compile.
#include <gtest/gtest.h>

#include "../../src/geometry/toml.hpp"

namespace {

using toml::impl::is_horizontal_whitespace;

static_assert(!is_horizontal_whitespace(U'\u00E9'));  // é
static_assert(!is_horizontal_whitespace(U'\u00B5'));  // µ, as in "µm"
static_assert(!is_horizontal_whitespace(U'\u032A'));  // the two bytes CC AA of marzer/tomlplusplus#295
static_assert(!is_horizontal_whitespace(U'\u3001'));
static_assert(!is_horizontal_whitespace(U'\uFEFE'));
static_assert(is_horizontal_whitespace(U'\u00A0') && is_horizontal_whitespace(U'\u3000') && is_horizontal_whitespace(U'\uFEFF'));

// The patched function agrees with toml++'s table wherever that one is defined, the ranges where its
// lookup ends in a case of the switch or in one of the three single code points it tests first.
TEST(TomlPatch, WhiteSpaceIsTomlPlusPlusTableAndFalseElsewhere) {
  int white = 0;
  for (char32_t c = 0; c <= U'\U0010FFFF'; ++c) white += is_horizontal_whitespace(c) ? 1 : 0;
  EXPECT_EQ(white, 2 + 20);  // tab and space, and the 20 code units of toml++'s comment
  for (char32_t c : {U'\u1680', U'\u180E', U'\u2000', U'\u200B', U'\u202F', U'\u205F', U'\u2060'})
    EXPECT_TRUE(is_horizontal_whitespace(c)) << static_cast<unsigned>(c);
}

}  // namespace
