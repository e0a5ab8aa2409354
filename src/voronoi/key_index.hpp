#pragma once
// Distinct keys of point indices (an edge with its region, a point with its region), sorted, and found
// again by a short search among the keys that start with the same point: flat vectors instead of the
// reference's ordered maps, built by one counting pass over the first index.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace metree::voronoi::detail {

template <std::size_t N>
class Key_index {
 public:
  using Key = std::array<std::uint32_t, N>;

  /// \pre every key[0] < points
  Key_index(const std::vector<Key>& keys, std::size_t points) : first_(points + 1, 0) {
    for (const Key& key : keys) ++first_[key[0] + 1];
    for (std::size_t p = 0; p < points; ++p) first_[p + 1] += first_[p];
    std::vector<Key> by_first(keys.size());
    std::vector<std::size_t> next(first_.begin(), first_.end() - 1);
    for (const Key& key : keys) by_first[next[key[0]]++] = key;
    keys_.reserve(keys.size());
    for (std::size_t p = 0; p < points; ++p) {
      const auto begin = by_first.begin() + static_cast<std::ptrdiff_t>(first_[p]);
      const auto end = by_first.begin() + static_cast<std::ptrdiff_t>(first_[p + 1]);
      std::sort(begin, end);
      first_[p] = keys_.size();
      keys_.insert(keys_.end(), begin, std::unique(begin, end));
    }
    first_[points] = keys_.size();
  }

  const std::vector<Key>& keys() const { return keys_; }

  /// The position of `key` in keys(). \pre key is one of them
  std::size_t position(const Key& key) const {
    const auto begin = keys_.begin() + static_cast<std::ptrdiff_t>(first_[key[0]]);
    const auto end = keys_.begin() + static_cast<std::ptrdiff_t>(first_[key[0] + 1]);
    return static_cast<std::size_t>(std::lower_bound(begin, end, key) - keys_.begin());
  }

 private:
  std::vector<Key> keys_;
  std::vector<std::size_t> first_;  ///< keys_[first_[p], first_[p + 1]) are the keys that start with p
};

}  // namespace metree::voronoi::detail
