#pragma once
// Random small forests for the tests of the forest and the stages after it: the shapes of
// forest_shapes.hpp and random refinement sequences on them.
#include <rapidcheck.h>

#include <cstdint>
#include <string>
#include <vector>

#include "metree/element.hpp"
#include "metree/forest.hpp"
#include "metree/testing/forest_shapes.hpp"
#include "metree/testing/generators.hpp"

namespace metree::testing {
using namespace metree::element;
using namespace metree::forest;


/// One of the shapes of forest_shapes.hpp, any orientation and apex.
inline rc::Gen<Forest_case> forest_case() {
  return rc::gen::apply([](int shape, int orientation, int apex) { return forest_shape(shape, orientation, apex); },
                        uniform_in_range(0, forest_shape_count), uniform_in_range(0, 24), uniform_in_range(0, 8));
}

/// Random steps as (leaf choice, axis bits 1..7), at most `max_steps` of them.
inline rc::Gen<std::vector<Refinement_step>> random_steps(int max_steps = 16) {
  return rc::gen::mapcat(rc::gen::inRange(0, max_steps + 1), [](int count) {
    return rc::gen::container<std::vector<Refinement_step>>(
        static_cast<std::size_t>(count), rc::gen::pair(uniform_in_range<std::uint32_t>(0, 64), uniform_in_range(1u, 8u)));
  });
}

}  // namespace metree::testing
