#pragma once
#include <string>

namespace metree::cli {

/// Asks glibc's malloc for transparent huge pages (the tunable glibc.malloc.hugetlb=1) by executing the
/// command once more with it added to GLIBC_TUNABLES: glibc reads its tunables only when a process
/// starts. The stages fill large fresh vectors, and on virtual machines a page fault per 4 KiB cost a
/// fifth of `metree mesh` (docs/performance.md). Returns, changing nothing, when GLIBC_TUNABLES names
/// glibc.malloc.hugetlb already (glibc.malloc.hugetlb=0 turns this off), when the kernel offers no
/// transparent huge pages, or when the execution fails; the results never depend on it.
void use_transparent_huge_pages(char** argv);

/// GLIBC_TUNABLES as this process sees it ("" when unset), for the run report of `metree mesh --json`.
std::string malloc_tunables();

}  // namespace metree::cli
