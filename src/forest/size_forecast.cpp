// The size forecast of refine.hpp: what the global max_size alone forces on each brick macro-element,
// known before the first split, so that a device asking for more than the limits allow is refused at
// once instead of after minutes of refinement.
#include <algorithm>
#include <string>

#include "metree/forest/refine.hpp"
#include "metree/kernel/decimal.hpp"
#include "metree/kernel/errors.hpp"

namespace metree::forest {
using geometry::Size_limits;

namespace {

/// Halvings of `extent` until it is at most `max`, stopping where a half would be shorter than `min`
/// (split_axes_for's rule); at most `give_up_after`, which is enough to know a limit is passed.
int halvings_needed(Rational extent, const Rational& max, const std::optional<Rational>& min, int give_up_after) {
  int halvings = 0;
  while (extent > max && halvings < give_up_after) {
    if (min && extent < 2 * *min) break;
    extent /= 2;
    ++halvings;
  }
  return halvings;
}

/// (2^d0 + 1)(2^d1 + 1)(2^d2 + 1), the corners of the uniform level, saturated at 2^64 - 1.
std::uint64_t lattice_corners(const std::array<int, 3>& halvings) {
  constexpr std::uint64_t saturated = ~std::uint64_t{0};
  std::uint64_t product = 1;
  for (const int d : halvings) {
    const std::uint64_t along = d >= 63 ? saturated : (std::uint64_t{1} << d) + 1;
    if (__builtin_mul_overflow(product, along, &product)) return saturated;
  }
  return product;
}


}  // namespace

void forecast_size_refinement(const Forest& forest, const Refinement_criteria& criteria, const Refine_options& options) {
  const Size_limits& global = criteria.input().limits;
  const bool any_min_size = global.min_size[0] || global.min_size[1] || global.min_size[2];
  // Isotropic splits block all axes when one is at min_size; then one axis' halvings are not its own.
  if (options.isotropic && any_min_size) return;
  for (const Node_index leaf : forest.leaves()) {
    const Forest_node& node = forest.node(leaf);
    if (node.element.type != element::Element_type::brick) continue;  // only a brick's axes split independently
    const Leaf_view view = criteria.view(node);
    std::array<int, 3> halvings{};
    for (std::size_t k = 0; k < 3; ++k) {
      if (!global.max_size[k]) continue;
      const int room = std::max(options.max_depth - node.level[k], 0);
      halvings[k] = halvings_needed(view.extent[k], *global.max_size[k], global.min_size[k], room + 1);
      if (halvings[k] > room)
        throw Limit_error("max_depth " + std::to_string(options.max_depth) + " is too small for max_size " +
                          to_exact_string(*global.max_size[k]) + " along " + std::string(1, "xyz"[k]) + ": the " + describe_leaf(view, "brick macro-element") +
                          " needs more than " + std::to_string(options.max_depth) +
                          " halvings (raise max_depth, or set a min_size that stops the refinement earlier)");
    }
    const std::uint64_t corners = lattice_corners(halvings);
    if (corners > options.max_points)
      throw Limit_error("max_points " + std::to_string(options.max_points) + " is too small for max_size: the " + describe_leaf(view, "brick macro-element") +
                        " alone needs at least " + std::to_string(corners) + " points (raise max_points or coarsen max_size)");
  }
}

}  // namespace metree::forest
