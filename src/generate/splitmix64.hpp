#pragma once
// The generator of generated devices (generate.cpp) and of the fault's region (invalid.cpp).
#include <cstdint>

namespace metree::generate::detail {

/// splitmix64 (Steele, Lea, Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014):
/// the same sequence everywhere, unlike the standard library's distributions.
class Splitmix64 {
 public:
  explicit Splitmix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// 0 .. n - 1 (the modulo's bias is irrelevant here, its determinism is not).
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  bool chance(int in, int of) { return below(of) < in; }

 private:
  std::uint64_t state_;
};

}  // namespace metree::generate::detail
