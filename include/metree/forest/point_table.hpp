#pragma once
// The forest's point table (Section 4.1.2): lattice points numbered in insertion order, with O(1)
// membership. docs/forest.md ("The point hash table") gives the layout and its measured size.
//
// Open addressing with linear probing in a power-of-two array of 64-bit slots. A slot holds the point
// number plus one (0 marks an empty slot) and 32 bits of the point's hash; the key itself lives only in
// the point list, so a slot costs 8 bytes and a look-up of an absent point (balance asks mostly about
// absent points) usually reads one cache line and never the point list. Points are never removed.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "metree/kernel/lattice.hpp"

namespace metree::forest {

using Point_number = std::uint32_t;

/// point_table_hash in two steps, for callers that hash many points sharing coordinates (a leaf check
/// asks about up to 84 points on a 5 x 5 x 5 grid of 15 coordinates): the contribution of one coordinate,
/// and the finaliser applied to the xor of the three contributions.
inline std::uint64_t point_table_hash_term(int axis, Lattice_coordinate c) {
  // Odd multipliers from splitmix64 and xxHash.
  constexpr std::uint64_t multipliers[3] = {0x9e3779b97f4a7c15ULL, 0xc2b2ae3d27d4eb4fULL, 0x165667b19e3779f9ULL};
  return static_cast<std::uint64_t>(c) * multipliers[axis];
}
inline std::uint64_t point_table_hash_finish(std::uint64_t h) {
  // Moves the mixed high bits down, where the 32-bit tag is taken; the top bits (the slot index) then
  // depend on every coordinate bit.
  h ^= h >> 29;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 32;
  return h;
}

/// A cheap, well-mixed 64-bit hash of a lattice point (a multiply per coordinate, then a xorshift-
/// multiply finaliser, so that coordinates that are multiples of large powers of two still spread).
/// Inline: balance computes one for every point it asks about.
inline std::uint64_t point_table_hash(const Lattice_point& p) {
  return point_table_hash_finish(point_table_hash_term(0, p[0]) ^ point_table_hash_term(1, p[1]) ^
                                 point_table_hash_term(2, p[2]));
}

class Point_table {
 public:
  Point_table();

  /// The number of p, if p is in the table.
  std::optional<Point_number> find(const Lattice_point& p) const {
    const std::uint64_t slot = slots_[find_slot(p, point_table_hash(p))];
    if (slot == 0) return std::nullopt;
    return static_cast<Point_number>((slot & number_mask) - 1);
  }
  bool contains(const Lattice_point& p) const { return contains(p, point_table_hash(p)); }
  /// contains(p) for hash = point_table_hash(p), computed beforehand.
  bool contains(const Lattice_point& p, std::uint64_t hash) const { return slots_[find_slot(p, hash)] != 0; }
  /// Starts loading the slot where a look-up with this hash begins, so that the cache misses of many
  /// independent look-ups (balance asks about dozens of points per leaf) overlap.
  void prefetch(std::uint64_t hash) const { __builtin_prefetch(&slots_[hash >> shift_]); }

  /// Enters p with the next number, unless it is there. Returns whether it was new.
  /// \throws Limit_error (table unchanged) when the 32-bit point numbers are exhausted.
  bool insert(const Lattice_point& p);

  std::size_t size() const { return points_.size(); }
  /// The points in order of their numbers.
  const std::vector<Lattice_point>& points() const { return points_; }
  /// Bytes held: the slot array and the point list (capacities).
  std::size_t bytes() const;

 private:
  static constexpr std::uint64_t number_mask = 0xffffffffULL;

  // Three comparisons; the defaulted operator== goes through a memcmp call.
  static bool is_same_point(const Lattice_point& a, const Lattice_point& b) {
    return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
  }

  // The slot holding p, or the empty slot where the probe for p ends.
  std::size_t find_slot(const Lattice_point& p, std::uint64_t hash) const {
    const std::uint64_t tag = hash << 32;
    for (std::size_t i = hash >> shift_;; i = (i + 1) & (slots_.size() - 1)) {
      const std::uint64_t slot = slots_[i];
      if (slot == 0) return i;
      if ((slot & ~number_mask) == tag && is_same_point(points_[(slot & number_mask) - 1], p)) return i;
    }
  }
  void grow();

  std::vector<std::uint64_t> slots_;
  std::vector<Lattice_point> points_;
  int shift_;  // 64 - log2(slot count): the slot index is the hash's top bits
};

}  // namespace metree::forest
