// Transparent huge pages for the heap (huge_pages.hpp).
#include "huge_pages.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace metree::cli {
namespace {

// "always" or "madvise" selected in the kernel's setting: malloc's madvise is then heeded.
bool kernel_offers_huge_pages() {
  std::ifstream setting("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  return std::getline(setting, line) && line.find("[never]") == std::string::npos && line.find('[') != std::string::npos;
}

}  // namespace

void use_transparent_huge_pages(char** argv) {
  // The guard stops a second execution even where glibc drops the tunables (secure-execution mode).
  constexpr const char* guard = "METREE_HUGE_PAGES_ASKED";
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const std::string given = tunables != nullptr ? tunables : "";
  if (std::getenv(guard) != nullptr || given.find("glibc.malloc.hugetlb") != std::string::npos ||
      !kernel_offers_huge_pages())
    return;
  const std::string asked = given.empty() ? "glibc.malloc.hugetlb=1" : given + ":glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", asked.c_str(), 1) != 0 || setenv(guard, "1", 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Not executed again (no /proc, say): go on as before, with the environment as it was.
  if (tunables != nullptr) setenv("GLIBC_TUNABLES", given.c_str(), 1);
  else unsetenv("GLIBC_TUNABLES");
  unsetenv(guard);
}

std::string malloc_tunables() {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  return tunables != nullptr ? tunables : "";
}

}  // namespace metree::cli
