// [[contact]] in the device file (docs/geometry.md, "Contacts"): read exactly, errors at their lines.
#include <gtest/gtest.h>

#include "metree/geometry/device_reader.hpp"

using namespace metree::geometry;

namespace metree {
namespace {

constexpr const char* brick = R"(name = "resistor"
[[region]]
name = "bar"
material = "Silicon"
box = { min = [0, 0, 0], max = [4, 1, 1] }
)";

// The brick with `contacts` after it. Appended to a named string: gcc 12 warns (-Warray-bounds, a false
// positive) on std::string(brick) + "..." once the precompiled header inlines differently.
std::string with_contacts(const std::string& contacts) {
  std::string text(brick);
  text.append(contacts);
  return text;
}

std::string errors_of(const std::string& contacts) {
  try {
    read_device_toml(with_contacts(contacts), "d.toml");
  } catch (const Device_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(ContactReader, ReadsNamesAndExactBoxes) {
  const Device d = read_device_toml(with_contacts(R"([[contact]]
name = "anode"
box = { min = [0, 0, 0], max = [0, 1, 1] }
[[contact]]
name = "cathode"
box = { min = [4, "1/3", 0.1], max = [4, 1, 1] }
)"),
                                    "d.toml");
  ASSERT_EQ(d.contacts.size(), 2u);
  EXPECT_EQ(d.contacts[0].name, "anode");
  EXPECT_EQ(d.contacts[0].location.line, 6);
  EXPECT_EQ(d.contacts[1].min[1], make_rational(1, 3));
  EXPECT_EQ(d.contacts[1].min[2], make_rational(1, 10));  // 0.1 exactly, never a double
  EXPECT_EQ(d.contacts[1].max[0], 4);
}

TEST(ContactReader, DuplicateNameNamesTheFirstLine) {
  const std::string what = errors_of("[[contact]]\nname = \"a\"\nbox = { min = [0,0,0], max = [0,1,1] }\n"
                                     "[[contact]]\nname = \"a\"\nbox = { min = [4,0,0], max = [4,1,1] }\n");
  EXPECT_NE(what.find("d.toml:9:1: error[E1102]: duplicate contact name, first defined at line 6 (contact 'a')"),
            std::string::npos)
      << what;
}

TEST(ContactReader, EmptyOrInvalidNameIsRefused) {
  EXPECT_NE(errors_of("[[contact]]\nname = \"\"\nbox = { min = [0,0,0], max = [0,1,1] }\n").find("error[E1101]"), std::string::npos);
  EXPECT_NE(errors_of("[[contact]]\nname = \"a b\"\nbox = { min = [0,0,0], max = [0,1,1] }\n").find("d.toml:7:8: error[E1101]"),
            std::string::npos);
}

TEST(ContactReader, EmptyBoxNamesTheAxis) {
  const std::string what = errors_of("[[contact]]\nname = \"a\"\nbox = { min = [0,0,2], max = [0,1,1] }\n");
  EXPECT_NE(what.find("d.toml:6:1: error[E1103]: contact box is empty: min > max along z (contact 'a', min 2, max 1)"),
            std::string::npos)
      << what;
}

TEST(ContactReader, MissingAndUnknownKeys) {
  EXPECT_NE(errors_of("[[contact]]\nname = \"a\"\n").find("error[E0103]: missing key 'box' in contact 'a'"), std::string::npos);
  EXPECT_NE(errors_of("[[contact]]\nbox = { min = [0,0,0], max = [0,1,1] }\n").find("error[E0103]: missing key 'name' in contact 0"),
            std::string::npos);
  EXPECT_NE(errors_of("[[contact]]\nname = \"a\"\nvoltage = 1\nbox = { min = [0,0,0], max = [0,1,1] }\n")
                .find("d.toml:8:1: error[E0102]: unknown key 'voltage' in contact 'a' (known: name, box)"),
            std::string::npos);
  EXPECT_NE(errors_of("[[contact]]\nname = \"a\"\nbox = { min = [0,0], max = [0,1,1] }\n").find("error[E0108]"), std::string::npos);
}

}  // namespace
}  // namespace metree
