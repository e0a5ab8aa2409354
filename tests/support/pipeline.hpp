#pragma once
// The whole pipeline on random small devices, for the tests of the stages after refinement (tessellate,
// voronoi): a forest case of tests/forest with random refinements on a frame with random exact spacings,
// balanced, smoothed by Algorithm 3 within small limits, and assembled into a mesh.
#include <rapidcheck.h>

#include "../forest/forest_generators.hpp"
#include "metree/balance.hpp"
#include "metree/check.hpp"
#include "metree/geometry/fit.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/tessellate.hpp"

namespace metree::testing {

// Grid lines 0, s1, s1 + s2 per axis (the forest cases use at most two cells per axis), each spacing a
// random rational, shifted by `shift`: the leaves get random exact edge-length ratios.
inline Lattice_frame random_frame(const std::array<std::array<int, 2>, 3>& spacing, const Rational& shift) {
  std::array<std::vector<Rational>, 3> lines;
  for (std::size_t a = 0; a < 3; ++a) {
    const Rational s1 = make_rational(spacing[a][0], 4), s2 = make_rational(spacing[a][1], 3);
    lines[a] = {shift, shift + s1, shift + s1 + s2};
  }
  return Lattice_frame(lines, 20);
}

struct Pipeline_case {
  Forest_case shape;
  std::vector<std::pair<std::uint32_t, unsigned>> steps;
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

struct Pipeline_result {
  Mesh mesh;
  Smoothing_statistics smoothing;
  check::Conformity_options volumes;
  bool limit_reached = false;  // Algorithm 3 stopped at its limits (a documented outcome, exit 4)
  /// The number of cells of each leaf, in the order of assemble_mesh (the forest's leaves): the mesh's
  /// cells are the leaves' cells one leaf after the other.
  std::vector<std::size_t> leaf_cell_counts;
};

/// Balance, Algorithm 3 and the mesh on a refined forest over `roots` (small limits: Algorithm 3 can
/// grow a forest far, docs/tessellate.md, "Limits").
inline Pipeline_result tessellate(Forest& forest, const Lattice_frame& frame, const std::vector<Forest::Root>& roots,
                                  std::vector<std::string> region_names = {"r0", "r1"}) {
  balance_synchronous(forest);
  Tessellation_cache cache;
  Pipeline_result r;
  Smoothing_options limits;
  limits.max_loops = 40;
  limits.max_points = 20'000;
  try {
    r.smoothing = make_leaves_splittable(forest, frame, cache, limits);
  } catch (const Limit_error&) {
    r.limit_reached = true;
    return r;
  }
  r.mesh = assemble_mesh(forest, frame, cache, std::move(region_names));
  for (const Node_index leaf : forest.leaves()) r.leaf_cell_counts.push_back(cache.get(leaf_key(forest, frame, leaf)).cells.size());
  Rational total = 0;
  for (const auto& root : roots) {
    const Rational v = physical_volume(root.element, frame);
    r.volumes.region_volumes[root.region] += v;
    total += v;
  }
  r.volumes.domain_volume = total;
  return r;
}

inline Pipeline_result run_pipeline(const Pipeline_case& c, const Rational& shift = 0) {
  Forest forest(c.shape.roots);
  apply_steps(forest, c.steps, 3);
  return tessellate(forest, random_frame(c.spacing, shift), c.shape.roots);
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
