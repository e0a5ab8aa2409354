#pragma once
// The refinement indicator of Section 4.3: across which global axes must a leaf be split? Each
// criterion of docs/refinement.md asks for axes; refine_forest (refine.hpp) closes the request
// (Section 3.3) and applies min_size and the limits. Criteria are pure functions of the leaf (its
// element, region and physical box), so the refined forest does not depend on the order of the work.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <unordered_map>
#include <vector>

#include "metree/forest/doping.hpp"
#include "metree/forest/forest.hpp"
#include "metree/forest/sample_field.hpp"
#include "metree/geometry/fit.hpp"
#include "metree/geometry/refinement_input.hpp"

namespace metree::forest {

/// What an indicator sees of a leaf.
struct Leaf_view {
  const Forest_node& node;
  Rational_point min, max;             // the physical bounding box
  std::array<Rational, 3> extent;      // max - min
};

/// An a-posteriori indicator (the C++ hook of Section 4.3): the global axes across which the leaf should
/// be split. It must depend only on the leaf, so that the result does not depend on the order of work.
using Indicator = std::function<element::Axis_set(const Leaf_view&)>;

/// The axes each kind of criterion asked for, for statistics and tests.
struct Axis_request {
  element::Axis_set size, doping, interface, field, custom;
  element::Axis_set all() const { return size | doping | interface | field | custom; }
};

/// Per-point values the doping and field criteria reuse between neighbouring leaves. Not shared between
/// threads; it changes no result. It belongs to one forest, whose points keep their numbers.
struct Criteria_cache {
  /// asinh(N / (2 n_i)) per doping class (Doping_field::doping_class), then per point number of the
  /// forest; empty where not computed. By number, not by point: a leaf's corners are in the forest's
  /// point table already, and a vector index costs less than a second hash table.
  std::vector<std::vector<std::optional<Enclosure>>> asinh_by_class;
  /// The value of each [[refinement.field]] per point.
  std::vector<std::unordered_map<Lattice_point, Rational, Lattice_point_hash>> field_values;
  /// Lattice_frame::physical per axis and lattice coordinate, for the leaves' boxes: a refinement meets
  /// far fewer distinct coordinates than leaves, and each costs rational arithmetic.
  std::array<std::unordered_map<Lattice_coordinate, Rational>, 3> physical_coordinates;
  std::size_t doping_ties = 0;
};

/// An interface face of the macro-grid: a face shared by macro-elements of two regions.
struct Interface_face {
  std::vector<Rational_point> vertices;  // physical, in order around the face
  Rational_point lo, hi;                 // its bounding box
  element::Axis_set normal_axes;                  // the axes in which its normal has a non-zero component
  /// A rectangle normal to an axis, whose four vertices are its bounding box's corners: a closed box meets
  /// the face exactly when it meets the bounding box, so the separating axis test has nothing to add.
  bool is_its_bounding_box = false;
};

class Refinement_criteria {
 public:
  /// `fields` holds one Sample_field per input.fields entry, in order (read by the caller).
  /// \throws Input_error when a box or interface names an unknown region, or fields do not match.
  Refinement_criteria(const geometry::Device& device, const geometry::Macro_grid& grid, geometry::Refinement_input input, Doping_field doping,
                      std::vector<Sample_field> fields = {});

  /// Adds an a-posteriori indicator (asked after the built-in criteria).
  void add_indicator(Indicator indicator) { indicators_.push_back(std::move(indicator)); }

  const geometry::Refinement_input& input() const { return input_; }
  const Doping_field& doping() const { return doping_; }
  const Lattice_frame& frame() const { return frame_; }
  const std::vector<std::vector<Interface_face>>& interface_faces() const { return interface_faces_; }

  Leaf_view view(const Forest_node& node) const;
  /// view() with the box's physical coordinates from `cache` (add_physical_coordinates put them there).
  Leaf_view view(const Forest_node& node, const Criteria_cache& cache) const;

  /// The axes the criteria ask for (before closure and min_size).
  Axis_request requested(const Forest& forest, Node_index leaf, Criteria_cache& cache) const;
  /// requested() for each of `leaves`, in order, on `threads` threads (0: one per core). The doping
  /// enclosures `cache` lacks are computed first, in parallel; then the size, doping and interface
  /// criteria of the leaves run in parallel, reading the cache; the sampled fields and the indicators
  /// (a caller's code, which need not be thread-safe) run on this thread. The same result for every
  /// thread count.
  std::vector<Axis_request> requested(const Forest& forest, const std::vector<Node_index>& leaves,
                                      Criteria_cache& cache, unsigned threads) const;

  /// The limits that apply to a leaf: the global ones and those of every [[refinement.box]] it
  /// overlaps in a volume (and whose region it is in); per axis the smallest max_size and the
  /// smallest min_size given.
  geometry::Size_limits limits(const Leaf_view& leaf) const;

 private:
  element::Axis_set size_request(const Leaf_view& leaf) const;
  /// The doping criterion on enclosures already in `cache` (add_doping_enclosures); counts ties in `ties`.
  element::Axis_set doping_request(const Forest& forest, const Forest_node& node, const Criteria_cache& cache,
                                   std::size_t& ties) const;
  /// The size, doping and interface criteria: they only read `cache`, so leaves may run in parallel.
  Axis_request built_in_request(const Forest& forest, const Forest_node& node, const Criteria_cache& cache,
                                std::size_t& ties) const;
  /// The corners of `leaves` whose doping enclosure `cache` lacks, computed on `threads` threads.
  void add_doping_enclosures(const Forest& forest, const std::vector<Node_index>& leaves, Criteria_cache& cache,
                             unsigned threads) const;
  /// The physical coordinates of the boxes of `leaves` that `cache` lacks, computed on `threads` threads.
  void add_physical_coordinates(const Forest& forest, const std::vector<Node_index>& leaves, Criteria_cache& cache,
                                unsigned threads) const;
  element::Axis_set interface_request(const Leaf_view& leaf) const;
  element::Axis_set field_request(const Forest_node& node, Criteria_cache& cache) const;

  Lattice_frame frame_;
  geometry::Refinement_input input_;
  Doping_field doping_;
  std::vector<Sample_field> fields_;
  std::vector<std::optional<std::uint32_t>> box_regions_;  // per input_.boxes entry
  std::vector<std::vector<Interface_face>> interface_faces_;  // per input_.interfaces entry
  std::vector<Indicator> indicators_;
};

}  // namespace metree::forest
