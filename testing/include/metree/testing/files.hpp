#pragma once
// Reading a test's data files whole.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace metree::testing {

/// The bytes of a file; empty when it cannot be read (the test's own comparison then fails).
inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace metree::testing
