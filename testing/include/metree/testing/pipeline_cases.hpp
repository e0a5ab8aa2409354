#pragma once
// The whole pipeline on random small devices, for the tests of the stages after refinement (tessellate,
// voronoi, solve): a shape of forest_shapes.hpp with random refinements on a frame with random exact
// spacings, meshed by pipeline::mesh_forest within small limits.
#include <rapidcheck.h>

#include "metree/testing/forest_generators.hpp"
#include "metree/testing/meshed_forest.hpp"

namespace metree::testing {


struct Pipeline_case {
  Forest_case shape;
  std::vector<Refinement_step> steps;
  std::array<std::array<int, 2>, 3> spacing;
};

/// `max_steps` random refinements before balancing: the pipeline's cost grows fast with them.
inline rc::Gen<Pipeline_case> pipeline_case(int max_steps = 8) {
  return rc::gen::build<Pipeline_case>(
      rc::gen::set(&Pipeline_case::shape, forest_case()), rc::gen::set(&Pipeline_case::steps, random_steps(max_steps)),
      rc::gen::set(&Pipeline_case::spacing,
                   rc::gen::container<std::array<std::array<int, 2>, 3>>(
                       rc::gen::container<std::array<int, 2>>(rc::gen::inRange(1, 13)))));
}

/// The case's roots refined by its steps (at most 3 levels per axis) on its spacing frame shifted by
/// `shift`, through mesh_forest_case.
inline Meshed_case mesh_case(const Pipeline_case& c, const Rational& shift = 0, const Case_limits& limits = {}) {
  forest::Forest forest(c.shape.roots);
  apply_steps(forest, c.steps, 3);
  return mesh_forest_case(std::move(forest), spacing_frame(c.spacing, shift), {"r0", "r1"}, limits);
}

}  // namespace metree::testing

// Readable counterexamples: the roots, the refinement steps and the spacings, enough to replay a case.
namespace metree::testing {
inline void showValue(const Pipeline_case& c, std::ostream& os) {
  os << c.shape.shape << ", roots:";
  for (const auto& root : c.shape.roots) os << " " << to_string(root.element) << " in r" << root.region;
  os << "\n  steps (choice, axes):";
  for (const auto& [choice, bits] : c.steps) os << " (" << choice << ", " << bits << ")";
  os << "\n  spacing (quarters, thirds):";
  for (const auto& s : c.spacing) os << " (" << s[0] << ", " << s[1] << ")";
}
}  // namespace metree::testing
