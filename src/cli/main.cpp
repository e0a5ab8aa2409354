// The metree command line. For now: --version and `explain refinement`; exit statuses follow
// docs/cli.md (0 success, 2 usage error, 6 internal error).
#include <exception>
#include <iostream>
#include <string>
#include <string_view>

#include "metree/element.hpp"
#include "metree/version.hpp"

namespace {

constexpr int exit_usage = 2;
constexpr int exit_internal = 6;

const char* usage =
    "usage: metree --version\n"
    "       metree explain refinement   print the split table of the three macro-element types\n";

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string_view first = argc > 1 ? argv[1] : "";
    if (argc == 2 && (first == "--version" || first == "-V")) {
      std::cout << "metree " << metree::version_string << "\n";
      return 0;
    }
    if (argc == 2 && (first == "--help" || first == "-h")) {
      std::cout << usage;
      return 0;
    }
    if (argc == 3 && first == "explain" && std::string_view(argv[2]) == "refinement") {
      std::cout << metree::explain_refinement();
      return 0;
    }
    std::cerr << "metree: error: " << (argc == 1 ? "no command given" : "unknown command or arguments") << "\n" << usage;
    return exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "metree: internal error: " << e.what() << "\n";
    return exit_internal;
  }
}
