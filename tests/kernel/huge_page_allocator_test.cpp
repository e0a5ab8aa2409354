// Huge_page_allocator: blocks of 2 MiB or more are aligned to 2 MiB and hold what was written through any
// growth of a vector; small blocks are ordinary. Whether the kernel grants huge pages is not asserted: it
// may refuse the advice, and nothing but the speed depends on it.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "metree/kernel/huge_page_allocator.hpp"

namespace metree {
namespace {

using kernel::Huge_page_allocator;
using kernel::huge_page_bytes;

TEST(HugePageAllocator, BigBlocksAreAlignedToTheHugePage) {
  Huge_page_allocator<std::uint64_t> allocator;
  const std::size_t n = 3 * huge_page_bytes / sizeof(std::uint64_t) + 5;  // not a multiple of the page
  std::uint64_t* p = allocator.allocate(n);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % huge_page_bytes, 0u);
  for (std::size_t k = 0; k < n; ++k) p[k] = k * 0x9e3779b97f4a7c15ULL;
  for (std::size_t k = 0; k < n; k += 4099) EXPECT_EQ(p[k], k * 0x9e3779b97f4a7c15ULL);
  allocator.deallocate(p, n);
}

TEST(HugePageAllocator, SmallBlocksAreOrdinary) {
  Huge_page_allocator<char> allocator;
  char* p = allocator.allocate(100);
  for (int k = 0; k < 100; ++k) p[k] = static_cast<char>(k);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(p[k], static_cast<char>(k));
  allocator.deallocate(p, 100);
}

// A vector grows from small blocks into big ones and back (shrink_to_fit), keeping its values.
TEST(HugePageAllocator, AVectorKeepsItsValuesThroughGrowthAcrossTheThreshold) {
  std::vector<std::uint32_t, Huge_page_allocator<std::uint32_t>> v;
  const std::size_t n = 2 * huge_page_bytes / sizeof(std::uint32_t);
  for (std::size_t k = 0; k < n; ++k) v.push_back(static_cast<std::uint32_t>(k ^ 0x5a5a5a5aU));
  ASSERT_GE(v.capacity() * sizeof(std::uint32_t), huge_page_bytes);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % huge_page_bytes, 0u);
  for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(v[k], static_cast<std::uint32_t>(k ^ 0x5a5a5a5aU));
  v.resize(10);
  v.shrink_to_fit();
  for (std::size_t k = 0; k < 10; ++k) EXPECT_EQ(v[k], static_cast<std::uint32_t>(k ^ 0x5a5a5a5aU));
  const auto copy = v;
  EXPECT_EQ(copy, v);
}

}  // namespace
}  // namespace metree
