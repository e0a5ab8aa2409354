#pragma once
// Private to the tessellate stage (and its tests): which leaves a pass of Algorithm 3 must decide again.
//
// A leaf's decision is a function of its element, the points at its 27 positions (its key, and the
// corners of the children rule 2 tries) and the hull edges of the leaves that share two of those points
// with it (the face-to-face test); the crossings are found anew each pass. So a leaf that asked for
// nothing last time asks for nothing again unless its key changed or it shares a point with a leaf that
// is new or whose key changed: only those are decided again. A leaf that asked for something is decided
// again too (its request may have changed nothing).
#include <cstdint>
#include <vector>

#include "metree/forest.hpp"
#include "metree/tessellate.hpp"

namespace metree::tessellate::detail {

class Changed_leaves {
 public:
  /// The leaves to decide in this pass (an entry per leaf of `leaves`, keyed by `keys`). A leaf that
  /// shares a point with a changed leaf meets that leaf's closed box there, so only the leaves meeting
  /// a changed leaf's box are looked at for shared points.
  std::vector<char> to_decide(const forest::Forest& forest, const std::vector<forest::Node_index>& leaves,
                              const std::vector<Leaf_key>& keys);
  /// The same, by looking at every leaf's points: the reference that to_decide is tested against.
  std::vector<char> to_decide_reference(const forest::Forest& forest, const std::vector<forest::Node_index>& leaves,
                                        const std::vector<Leaf_key>& keys);
  /// The leaf was decided with this key, and asked for something or not.
  void decided(forest::Node_index leaf, const Leaf_key& key, bool asked) {
    last_points_[leaf] = key.points;
    asked_[leaf] = asked;
  }

 private:
  void resize(const forest::Forest& forest);

  static constexpr std::uint32_t never_decided = ~std::uint32_t{0};  // no key has all 32 bits
  std::vector<std::uint32_t> last_points_;  // by node: the key's points when last decided
  std::vector<char> asked_;                 // by node: whether that decision asked for anything
  std::vector<std::size_t> index_;          // by node: the leaf's index in this pass's leaves
};

}  // namespace metree::tessellate::detail
