#pragma once
// A stable counting sort by a small integer bucket, then a sort within each bucket: what the face
// groupings use to order about six faces per cell by their smallest vertex in linear time.
#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace metree {

/// The items that for_each_item(visit) passes to visit, ordered by bucket(item) (keeping their order
/// within a bucket), then each bucket sorted by `less`. for_each_item runs twice, to count and then to
/// place, so that the items are held in one array only. `buckets` is the expected number of buckets;
/// a larger bucket number grows them.
template <class Item, class For_each_item, class Bucket, class Less>
std::vector<Item> bucket_sorted(std::size_t buckets, const For_each_item& for_each_item, const Bucket& bucket, const Less& less) {
  std::vector<std::size_t> start(buckets + 1, 0);
  for_each_item([&](const Item& item) {
    const std::size_t b = bucket(item);
    if (b + 1 >= start.size()) start.resize(b + 2, 0);
    ++start[b + 1];
  });
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<Item> items(start.back());
  std::vector<std::size_t> next(start.begin(), start.end() - 1);
  for_each_item([&](const Item& item) { items[next[bucket(item)]++] = item; });
  for (std::size_t b = 0; b + 1 < start.size(); ++b)
    if (start[b + 1] - start[b] > 1)
      std::sort(items.begin() + static_cast<std::ptrdiff_t>(start[b]), items.begin() + static_cast<std::ptrdiff_t>(start[b + 1]), less);
  return items;
}

}  // namespace metree
