// The forest's point table: open addressing on flat arrays (include/metree/forest/point_table.hpp).
#include "metree/forest/point_table.hpp"

#include <limits>
#include <string>

#include "metree/kernel/errors.hpp"

namespace metree::forest {
namespace {

constexpr std::size_t max_points = std::numeric_limits<std::uint32_t>::max() - 1;
constexpr int initial_log2_slots = 6;

}  // namespace

Point_table::Point_table() : slots_(std::size_t{1} << initial_log2_slots, 0), shift_(64 - initial_log2_slots) {}

bool Point_table::insert(const Lattice_point& p) {
  const std::uint64_t hash = point_table_hash(p);
  std::size_t i = find_slot(p, hash);
  if (slots_[i] != 0) return false;
  if (points_.size() >= max_points)
    throw Limit_error("forest: more than " + std::to_string(max_points) + " points exceed the 32-bit point numbers");
  points_.push_back(p);
  if (2 * points_.size() > slots_.size()) {  // keep the load at most 1/2: short probes for absent points
    grow();
    return true;
  }
  slots_[i] = (hash << 32) | points_.size();
  return true;
}

void Point_table::grow() {
  std::vector<std::uint64_t> slots(2 * slots_.size(), 0);
  slots_.swap(slots);
  --shift_;
  for (std::size_t n = 0; n < points_.size(); ++n) {
    const std::uint64_t hash = point_table_hash(points_[n]);
    std::size_t i = hash >> shift_;
    while (slots_[i] != 0) i = (i + 1) & (slots_.size() - 1);
    slots_[i] = (hash << 32) | (n + 1);
  }
}

std::size_t Point_table::bytes() const {
  return slots_.capacity() * sizeof(std::uint64_t) + points_.capacity() * sizeof(Lattice_point);
}

}  // namespace metree::forest
