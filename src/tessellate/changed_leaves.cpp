// Which leaves a pass of Algorithm 3 decides again (changed_leaves.hpp).
#include "changed_leaves.hpp"

namespace metree::tessellate::detail {
using forest::Forest;
using forest::Node_index;

namespace {

template <class F>
void for_each_point(const Forest& forest, Node_index leaf, const Leaf_key& key, const F& f) {
  const auto& box = forest.node(leaf).element.box;
  for (Leaf_position p = 0; p < leaf_position_count; ++p)
    if ((key.points >> p & 1u) != 0) f(*forest.find_point(*position_point(box, p)));
}

}  // namespace

void Changed_leaves::resize(const Forest& forest) {
  last_points_.resize(forest.node_count(), never_decided);
  asked_.resize(forest.node_count(), 0);
  index_.resize(forest.node_count());
}

std::vector<char> Changed_leaves::to_decide(const Forest& forest, const std::vector<Node_index>& leaves,
                                            const std::vector<Leaf_key>& keys) {
  resize(forest);
  std::vector<char> decide(leaves.size());
  std::vector<std::size_t> changed;
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    index_[leaves[i]] = i;
    const bool key_changed = last_points_[leaves[i]] != keys[i].points;
    if (key_changed) changed.push_back(i);
    decide[i] = key_changed || asked_[leaves[i]];
  }
  if (changed.size() == leaves.size()) return decide;
  std::vector<char> touched(forest.point_count());
  std::vector<Node_index> meeting;
  for (const std::size_t i : changed) {
    for_each_point(forest, leaves[i], keys[i], [&](forest::Point_number n) { touched[n] = 1; });
    forest.leaves_meeting(forest.node(leaves[i]).element.box, meeting);
  }
  for (const Node_index leaf : meeting) {
    const std::size_t i = index_[leaf];
    if (!decide[i]) for_each_point(forest, leaf, keys[i], [&](forest::Point_number n) { decide[i] |= touched[n]; });
  }
  return decide;
}

std::vector<char> Changed_leaves::to_decide_reference(const Forest& forest, const std::vector<Node_index>& leaves,
                                                      const std::vector<Leaf_key>& keys) {
  resize(forest);
  std::vector<char> changed(leaves.size()), touched(forest.point_count()), decide(leaves.size());
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    changed[i] = last_points_[leaves[i]] != keys[i].points;
    if (changed[i]) for_each_point(forest, leaves[i], keys[i], [&](forest::Point_number n) { touched[n] = 1; });
  }
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    decide[i] = changed[i] || asked_[leaves[i]];
    if (!decide[i]) for_each_point(forest, leaves[i], keys[i], [&](forest::Point_number n) { decide[i] |= touched[n]; });
  }
  return decide;
}

}  // namespace metree::tessellate::detail
