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

Point_table::Point_table()
    : control_(std::size_t{1} << initial_log2_slots, empty), numbers_(std::size_t{1} << initial_log2_slots, 0),
      shift_(64 - initial_log2_slots) {}

bool Point_table::insert(const Lattice_point& p, std::uint64_t hash) {
  if (find_slot(p, hash) != absent) return false;
  if (points_.size() >= max_points)
    throw Limit_error("forest: more than " + std::to_string(max_points) + " points exceed the 32-bit point numbers");
  points_.push_back(p);
  // At most half full: an absent point's probe then usually ends in its first group.
  if (2 * points_.size() > control_.size())
    grow();
  else
    place(points_.size() - 1, hash);
  return true;
}

void Point_table::place(std::size_t number, std::uint64_t hash) {
  const std::size_t slot = empty_slot(hash);
  control_[slot] = tag_of(hash);
  numbers_[slot] = static_cast<Point_number>(number);
}

void Point_table::grow() {
  control_.assign(2 * control_.size(), empty);
  numbers_.assign(control_.size(), 0);
  --shift_;
  for (std::size_t n = 0; n < points_.size(); ++n) place(n, point_table_hash(points_[n]));
}

std::size_t Point_table::bytes() const {
  return control_.capacity() * sizeof(std::uint16_t) + numbers_.capacity() * sizeof(Point_number) + points_.capacity() * sizeof(Lattice_point);
}

}  // namespace metree::forest
