#pragma once
// An allocator for the big flat arrays that are read at random (the forest's nodes and its point table):
// blocks of 2 MiB or more are aligned to 2 MiB and, on Linux, advised to be backed by transparent huge
// pages (madvise MADV_HUGEPAGE), which the kernel grants only on request where THP is set to "madvise",
// as on Debian. A random read into a 16 MB array then needs no page walk: with 4 KiB pages balance's leaf
// check missed the TLB on most of its look-ups (docs/performance.md). Smaller blocks, and every block
// elsewhere, come from operator new. The advice changes no value, only the page size.
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace metree::kernel {

inline constexpr std::size_t huge_page_bytes = std::size_t{2} << 20;

template <class T>
struct Huge_page_allocator {
  using value_type = T;

  Huge_page_allocator() = default;
  template <class U>
  Huge_page_allocator(const Huge_page_allocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < huge_page_bytes) return static_cast<T*>(::operator new(bytes));
    const std::size_t rounded = (bytes + huge_page_bytes - 1) / huge_page_bytes * huge_page_bytes;
    void* p = std::aligned_alloc(huge_page_bytes, rounded);
    if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    ::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: refused or unsupported, the block stays as it is
#endif
    return static_cast<T*>(p);
  }

  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < huge_page_bytes)
      ::operator delete(p);
    else
      std::free(p);
  }

  template <class U>
  friend bool operator==(const Huge_page_allocator&, const Huge_page_allocator<U>&) noexcept { return true; }
};

}  // namespace metree::kernel
