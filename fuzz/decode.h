#pragma once
// The one byte decoder shared by every fuzz harness (docs: fuzz/README.md; style: "Fuzz harnesses").
//
// A small portable stand-in for clang's FuzzedDataProvider, because gcc builds the replay executables
// too and has no <fuzzer/FuzzedDataProvider.h>. Unlike FuzzedDataProvider, every value is read front to
// back, so a seed file reads in the order of the decisions it drives (fuzz/README.md lists the
// layouts). Once the bytes run out every value decodes as its lower bound: any input, the empty one
// included, decodes to something, and the same bytes always decode to the same values.
//
// Besides the decoder this header holds the one way a harness reports a failed oracle:
// METREE_FUZZ_CHECK prints what failed to stderr and calls std::abort(), never exit().
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>
#include <exception>

#include "metree/element/element.hpp"
#include "metree/element/symmetry.hpp"
#include "metree/kernel/lattice.hpp"

namespace metree::fuzz {
using namespace metree::element;


/// Prints "metree fuzz: oracle failed: <oracle>" and the details, then aborts (a crash to libFuzzer,
/// a non-zero exit to ctest).
[[noreturn]] inline void fail(const char* oracle, const std::string& details) {
  std::fprintf(stderr, "\nmetree fuzz: oracle failed: %s\n%s\n", oracle, details.c_str());
  std::fflush(stderr);
  std::abort();
}

/// The body of a harness's LLVMFuzzerTestOneInput: runs `run(data, size)`; an exception that escapes
/// it is a finding (library code must end every input in a result or a documented error).
template <class Run>
int run_guarded(Run&& run, const std::uint8_t* data, std::size_t size) {
  try {
    return run(data, size);
  } catch (const std::exception& error) {
    fail("no unexpected exception", std::string(typeid(error).name()) + ": " + error.what());
  } catch (...) {
    fail("no unexpected exception", "an exception not derived from std::exception");
  }
}

/// Checks `condition`; the details are only built when it fails.
#define METREE_FUZZ_CHECK(condition, oracle, details)                \
  do {                                                               \
    if (!(condition)) ::metree::fuzz::fail((oracle), (details));     \
  } while (false)

class Byte_decoder {
 public:
  Byte_decoder(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::size_t remaining_bytes() const { return size_ - position_; }
  bool is_exhausted() const { return position_ == size_; }

  /// The next byte, 0 once the input is exhausted.
  std::uint8_t consume_byte() { return position_ < size_ ? data_[position_++] : std::uint8_t{0}; }

  bool consume_bool() { return (consume_byte() & 1u) != 0; }

  /// A value in [lo, hi], reading as few bytes as the width of the range needs (big-endian, like
  /// FuzzedDataProvider::ConsumeIntegralInRange): a range of 256 values or fewer takes one byte.
  template <class T>
  T consume_integral_in_range(T lo, T hi) {
    static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>);
    if (lo > hi) fail("decoder precondition", "consume_integral_in_range with lo > hi");
    // Modular arithmetic in 64 unsigned bits is exact for every integral T (C++20 conversions).
    const std::uint64_t range = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
    std::uint64_t value = 0;
    for (int shift = 0; shift < 64 && (range >> shift) != 0; shift += 8) value = (value << 8) | consume_byte();
    if (range != std::numeric_limits<std::uint64_t>::max()) value %= range + 1;
    return static_cast<T>(static_cast<std::uint64_t>(lo) + value);
  }

  template <class T>
  T consume_integral() {
    return consume_integral_in_range<T>(std::numeric_limits<T>::min(), std::numeric_limits<T>::max());
  }

  /// Everything not read yet, as text.
  std::string_view consume_remaining_as_text() {
    const std::string_view rest(reinterpret_cast<const char*>(data_) + position_, size_ - position_);
    position_ = size_;
    return rest;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t position_ = 0;
};

// ---- The shapes of the decoded values -------------------------------------------------------------

/// Box minima lie in [-min_coordinate_bound, min_coordinate_bound] (3 bytes each).
inline constexpr Lattice_coordinate min_coordinate_bound = Lattice_coordinate{1} << 20;
/// Box extents are m * 2^k with 1 <= m <= max_extent_mantissa (2 bytes) and 0 <= k <=
/// max_extent_exponent (1 byte): up to 2^50 lattice units, aspect ratios up to about 2^50, and as
/// many halvings along an axis as k plus the factors 2 of m.
inline constexpr Lattice_coordinate max_extent_mantissa = 1023;
inline constexpr int max_extent_exponent = 40;

inline Element_type decode_element_type(Byte_decoder& in) {
  return static_cast<Element_type>(in.consume_integral_in_range<int>(0, 2));
}

inline Axis_set decode_axis_set(Byte_decoder& in, bool allow_empty) {
  return Axis_set(in.consume_integral_in_range<unsigned>(allow_empty ? 0u : 1u, 7u));
}

inline Cube_symmetry decode_symmetry(Byte_decoder& in) {
  return Cube_symmetry::from_index(in.consume_integral_in_range<int>(0, cube_symmetry_count - 1));
}

inline Lattice_coordinate decode_extent(Byte_decoder& in) {
  const auto mantissa = in.consume_integral_in_range<Lattice_coordinate>(1, max_extent_mantissa);
  const int exponent = in.consume_integral_in_range<int>(0, max_extent_exponent);
  return mantissa << exponent;
}

/// A valid element of the given type: orientation in range, box min < max.
/// Layout: orientation (1 byte), then per axis x, y, z: min (3 bytes), extent mantissa (2), exponent (1).
inline Element decode_element(Byte_decoder& in, Element_type type) {
  Element e;
  e.type = type;
  e.orientation = static_cast<std::uint8_t>(in.consume_integral_in_range<int>(0, orientation_count(type) - 1));
  for (int axis = 0; axis < 3; ++axis) {
    e.box.min[axis] = in.consume_integral_in_range<Lattice_coordinate>(-min_coordinate_bound, min_coordinate_bound);
    e.box.max[axis] = e.box.min[axis] + decode_extent(in);
  }
  return e;
}

/// Any element the struct can hold, valid or not: type byte 0..3 (3 is no type), any orientation byte,
/// box corners with small coordinates (so empty and inverted boxes are frequent).
/// Layout: type (1 byte), orientation (1), then per axis: min (1 byte, -8..8), max (1 byte, -8..8).
inline Element decode_raw_element(Byte_decoder& in) {
  Element e;
  e.type = static_cast<Element_type>(in.consume_integral_in_range<int>(0, 3));
  e.orientation = in.consume_byte();
  for (int axis = 0; axis < 3; ++axis) {
    e.box.min[axis] = in.consume_integral_in_range<Lattice_coordinate>(-8, 8);
    e.box.max[axis] = in.consume_integral_in_range<Lattice_coordinate>(-8, 8);
  }
  return e;
}

/// A lattice coordinate from all of int64: a mode byte picks small values (-16..16), values near the
/// largest or the smallest coordinate (within 255), or any 64-bit value (8 more bytes).
inline Lattice_coordinate decode_lattice_coordinate(Byte_decoder& in) {
  using Limits = std::numeric_limits<Lattice_coordinate>;
  switch (in.consume_integral_in_range<int>(0, 3)) {
    case 0: return in.consume_integral_in_range<Lattice_coordinate>(-16, 16);
    case 1: return Limits::max() - in.consume_integral_in_range<Lattice_coordinate>(0, 255);
    case 2: return Limits::min() + in.consume_integral_in_range<Lattice_coordinate>(0, 255);
    default: return in.consume_integral<Lattice_coordinate>();
  }
}

inline Lattice_point decode_lattice_point(Byte_decoder& in) {
  Lattice_point p;
  for (int axis = 0; axis < 3; ++axis) p[axis] = decode_lattice_coordinate(in);
  return p;
}

}  // namespace metree::fuzz
