#pragma once
// The forest's point table (Section 4.1.2): lattice points numbered in insertion order, with O(1)
// membership. docs/forest.md ("The point hash table") gives the layout and its measured size.
//
// Open addressing in the manner of a Swiss table, insert-only: a power-of-two array of 16-bit control
// words, in aligned groups of four read as one 64-bit word, and beside it an array of 32-bit point
// numbers. A control word is 0x8000 for an empty slot or 15 bits of the point's hash; the key itself
// lives only in the point list. A look-up reads the group where the hash points, compares its four tags
// at once (SWAR: no vector instructions, so any 64-bit target) and moves to the next group, usually in
// the same cache line, only when the group is full. An absent point, balance's usual question, costs one
// read of a 2-byte-per-slot array; a tag matches an absent point's in about 1 of 16,000 look-ups, so the
// point number and the key (two more cache misses) are read almost only for points that are there.
// (With 7-bit tags the false matches would be a third of balance's leaf check.) Points are never removed.
#include <bit>
#include <cstddef>
#include <cstring>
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
  // Moves the mixed high bits down, where the tag is taken (the low 15 bits); the top bits (the group)
  // then depend on every coordinate bit.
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
    const std::size_t slot = find_slot(p, point_table_hash(p));
    if (slot == absent) return std::nullopt;
    return numbers_[slot];
  }
  bool contains(const Lattice_point& p) const { return contains(p, point_table_hash(p)); }
  /// contains(p) for hash = point_table_hash(p), computed beforehand.
  bool contains(const Lattice_point& p, std::uint64_t hash) const { return find_slot(p, hash) != absent; }
  /// False only when no point with this hash is in the table: the tags alone, no key is compared. A
  /// filter for callers that need the exact answer only when another look-up succeeds as well.
  bool may_contain(std::uint64_t hash) const {
    const std::uint16_t tag = tag_of(hash);
    for (std::size_t g = group_of(hash);; g = next_group(g)) {
      const std::uint64_t word = group_word(g);
      if (matching(word, tag) != 0) return true;
      if ((word & highs) != 0) return false;
    }
  }
  /// Starts loading the group where a look-up with this hash begins, so that the cache misses of many
  /// independent look-ups (balance asks about dozens of points per leaf) overlap.
  void prefetch(std::uint64_t hash) const { __builtin_prefetch(&control_[group_of(hash)]); }

  /// Enters p with the next number, unless it is there. Returns whether it was new.
  /// \throws Limit_error (table unchanged) when the 32-bit point numbers are exhausted.
  bool insert(const Lattice_point& p) { return insert(p, point_table_hash(p)); }
  /// insert(p) for hash = point_table_hash(p), computed beforehand.
  bool insert(const Lattice_point& p, std::uint64_t hash);

  std::size_t size() const { return points_.size(); }
  /// The points in order of their numbers.
  const std::vector<Lattice_point>& points() const { return points_; }
  /// Bytes held: the control words, the slots' numbers and the point list (capacities).
  std::size_t bytes() const;

 private:
  static constexpr std::size_t absent = ~std::size_t{0};
  static constexpr std::uint64_t ones = 0x0001000100010001ULL, highs = 0x8000800080008000ULL;
  static constexpr std::uint16_t empty = 0x8000;
  static constexpr std::size_t group_size = 4;

  static std::uint16_t tag_of(std::uint64_t hash) { return static_cast<std::uint16_t>(hash & 0x7fff); }
  // The first slot of the group where the probe for this hash starts: the hash's top bits, rounded
  // down to a multiple of the group size.
  std::size_t group_of(std::uint64_t hash) const { return static_cast<std::size_t>(hash >> shift_) & ~(group_size - 1); }
  std::size_t next_group(std::size_t g) const { return (g + group_size) & (control_.size() - 1); }
  // The control words of the group starting at slot g, bits 16 k to 16 k + 15 of the word being slot g + k.
  std::uint64_t group_word(std::size_t g) const {
    std::uint64_t word;
    std::memcpy(&word, &control_[g], sizeof word);
    if constexpr (std::endian::native == std::endian::big)  // slot g + k to bits 16 k .. 16 k + 15
      word = ((word & 0xffff) << 48) | ((word & 0xffff0000) << 16) | ((word >> 16) & 0xffff0000) | (word >> 48);
    return word;
  }
  // Bit 16 k + 15 set for every control word k of the group equal to the tag, and possibly for one above
  // a word that is (the borrow of the SWAR zero test): candidates, each confirmed by its key. An empty
  // slot is never a candidate (its top bit is set, a tag's is not).
  static std::uint64_t matching(std::uint64_t word, std::uint16_t tag) {
    const std::uint64_t x = word ^ (ones * tag);
    return (x - ones) & ~x & highs;
  }
  static std::size_t slot_of(std::uint64_t bits) { return static_cast<std::size_t>(std::countr_zero(bits)) / 16; }

  // The slot holding p, or `absent`.
  std::size_t find_slot(const Lattice_point& p, std::uint64_t hash) const {
    const std::uint16_t tag = tag_of(hash);
    for (std::size_t g = group_of(hash);; g = next_group(g)) {
      const std::uint64_t word = group_word(g);
      for (std::uint64_t m = matching(word, tag); m != 0; m &= m - 1) {
        const std::size_t slot = g + slot_of(m);
        if (points_[numbers_[slot]] == p) return slot;
      }
      if ((word & highs) != 0) return absent;  // an empty slot ends the probe: p would have been put there
    }
  }
  // The first empty slot on the probe sequence of this hash (where a new point goes).
  std::size_t empty_slot(std::uint64_t hash) const {
    for (std::size_t g = group_of(hash);; g = next_group(g)) {
      const std::uint64_t empties = group_word(g) & highs;
      if (empties != 0) return g + slot_of(empties);
    }
  }
  void place(std::size_t number, std::uint64_t hash);
  void grow();

  std::vector<std::uint16_t> control_;
  std::vector<Point_number> numbers_;
  std::vector<Lattice_point> points_;
  int shift_;  // 64 - log2(slot count): the group is the hash's top bits
};

}  // namespace metree::forest
