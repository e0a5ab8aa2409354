#pragma once
// Private to the tessellate stage: the position tables of leaf_key.cpp that the edge table needs too.
#include <array>
#include <vector>

#include "metree/tessellate.hpp"

namespace metree::tessellate::detail {

/// The position pairs on a common face of the element and on no common edge of it, each (smaller,
/// larger), sorted: the segments that run across a face (a neighbour's subdivision may have them as edges).
const std::vector<std::array<Leaf_position, 2>>& across_face_pairs(element::Element_type type, int orientation);

}  // namespace metree::tessellate::detail
