#pragma once
// Refine_Grid (Algorithm 1, Section 4.3): split every leaf the criteria ask to split, across the
// smallest closed axis set containing the request (Section 3.3), until no leaf asks any more.
//
// Rules (docs/refinement.md): a leaf asked to split across axis k is split across the smallest closed
// set containing k (a prism across both triangle axes, a pyramid across all three), unless some axis of
// that set would get halves shorter than the leaf's min_size along it; the request is then dropped. The
// leaf is split across the union of the closed sets of the requests that remain. With `isotropic` the
// closed set of every request is {x, y, z} (the modified octree Omega_oct of Table 1). A leaf that still asks for
// a split at `max_depth` levels along an axis, or a forest with more than `max_points` points, is a
// Limit_error that names the limit.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "metree/forest/criteria.hpp"

namespace metree::forest {

/// The default of the most points of a forest ([refinement] max_points, --max-points), here and in
/// Algorithm 3 (tessellate::Smoothing_options).
inline constexpr std::uint64_t default_max_points = 50'000'000;

struct Refine_options {
  bool isotropic = false;
  /// The most levels below a macro-element along any axis.
  int max_depth = default_max_depth;
  std::uint64_t max_points = default_max_points;
  /// Called now and then with the statistics so far (progress on a terminal); may be empty.
  std::function<void(const struct Refine_statistics&)> progress;
  /// Threads of the criteria (0: one per core); the forest does not depend on it.
  unsigned threads = 0;
};

struct Refine_statistics {
  std::size_t rounds = 0;       // generations of the work list (a leaf, then its children, ...)
  std::size_t leaf_checks = 0;  // leaves whose criteria were evaluated
  std::size_t splits = 0;
  /// Splits by the criterion that asked for them (a split asked for by several counts for each).
  std::size_t by_size = 0, by_doping = 0, by_interface = 0, by_field = 0, by_custom = 0;
  /// Leaves that asked for a split that min_size prevented entirely.
  std::size_t blocked_by_min_size = 0;
  std::size_t doping_ties = 0;  // doping.hpp: comparisons 4096 bits could not decide
};

/// The axes a leaf is split across under these rules, or the empty set when it is not split.
/// `blocked` is set when min_size prevented a requested split.
element::Axis_set split_axes_for(const Forest_node& node, const Leaf_view& leaf, element::Axis_set requested, const geometry::Size_limits& limits,
                        bool isotropic, bool& blocked);

/// "KIND in region R at [x0, x1] x [y0, y1] x [z0, z1]": a leaf in the messages of the limits.
std::string describe_leaf(const Leaf_view& leaf, std::string_view kind);

/// Refuses at once (Limit_error) what the global max_size alone would make refine_forest refuse later:
/// on a brick macro-element, whose axes split independently, the halvings that max_size needs (with
/// min_size's stop) beyond max_depth, or the corners of that uniform level beyond max_points. Every
/// corner of the uniform level is a corner of a leaf, so the count is a lower bound of the points.
void forecast_size_refinement(const Forest& forest, const Refinement_criteria& criteria, const Refine_options& options = {});

/// Refines the forest until no leaf asks for a split. Leaves are processed in generations, each in
/// depth-first order, so the work is deterministic; the final forest does not depend on that order.
/// \throws Limit_error as described above (the forest is then partly refined).
Refine_statistics refine_forest(Forest& forest, const Refinement_criteria& criteria, const Refine_options& options = {});

}  // namespace metree::forest
