#include "metree/element/split.hpp"

#include "metree/kernel/errors.hpp"

namespace metree::element {
namespace {

// Octant bits in local axes: bit i set = upper half along local axis i (u = 1, v = 2, w = 4).
constexpr std::uint8_t lo = 0, U = 1, V = 2, W = 4;

constexpr Corner_mask all_corners = 0xFF;
// The corners of a sub-box that a child consists of (corner c = u + 2v + 4w of the sub-box).
constexpr Corner_mask prism_v_below_u = 0xBB;  // v <= u, extruded along w: the parent prism's shape
constexpr Corner_mask pyramid_w_below_uv = 0x8F;  // w <= min(u, v): the parent pyramid's shape
constexpr Corner_mask prism_w_below_v = 0xCF;  // w <= v, extruded along u: corners 0,1,2,3,6,7
constexpr Corner_mask prism_w_below_u = 0xAF;  // w <= u, extruded along v: corners 0,1,2,3,5,7

constexpr Split_child brick_child(std::uint8_t octant) { return {octant, Element_type::brick, all_corners}; }
constexpr Split_child prism_child(std::uint8_t octant, Corner_mask c) { return {octant, Element_type::prism, c}; }
constexpr Split_child pyramid_child(std::uint8_t octant) { return {octant, Element_type::pyramid, pyramid_w_below_uv}; }

constexpr Split_rule refused(unsigned axes, unsigned superset) {
  return {Axis_set(axes), false, Axis_set(superset), 0, {}};
}

// A brick splits across any axis set into the 2^|axes| sub-boxes, all bricks.
constexpr Split_rule brick_rule(unsigned axes) {
  Split_rule rule{Axis_set(axes), true, Axis_set(axes), 0, {}};
  for (unsigned octant = 0; octant < 8; ++octant)
    if ((octant & ~axes) == 0) rule.children[static_cast<std::size_t>(rule.child_count++)] = brick_child(static_cast<std::uint8_t>(octant));
  return rule;
}

// Index: local axis set bits - 1.
constexpr std::array<Split_rule, 7> brick_rules{brick_rule(1), brick_rule(2), brick_rule(3), brick_rule(4),
                                                brick_rule(5), brick_rule(6), brick_rule(7)};

// Prism v <= u, extruded along w (Fig. 6):
//   {w}      two prisms stacked along w
//   {u,v}    the triangle splits into two similar triangles and a square: 2 prisms + 1 brick
//   {u,v,w}  both at once: 4 prisms + 2 bricks
//   Any set with exactly one of u, v would leave a trapezoid: refused, closed superset adds the other.
constexpr std::array<Split_rule, 7> prism_rules{
    refused(U, U | V),
    refused(V, U | V),
    Split_rule{Axis_set(U | V), true, Axis_set(U | V), 3,
               {prism_child(lo, prism_v_below_u), brick_child(U), prism_child(U | V, prism_v_below_u)}},
    Split_rule{Axis_set(W), true, Axis_set(W), 2, {prism_child(lo, prism_v_below_u), prism_child(W, prism_v_below_u)}},
    refused(U | W, U | V | W),
    refused(V | W, U | V | W),
    Split_rule{Axis_set(U | V | W), true, Axis_set(U | V | W), 6,
               {prism_child(lo, prism_v_below_u), brick_child(U), prism_child(U | V, prism_v_below_u),
                prism_child(W, prism_v_below_u), brick_child(U | W), prism_child(U | V | W, prism_v_below_u)}}};

// Pyramid w <= min(u, v) (Fig. 7): only across all three axes. Of the eight octants three are empty
// (w upper half but u or v lower half); the others hold
//   (lo,lo,lo) and (U,V,W)  pyramids similar to the parent
//   (U,V,lo)                a brick under the apex
//   (U,lo,lo)               the prism w <= v (its triangle in the v-w plane, extruded along u)
//   (lo,V,lo)               the prism w <= u (its triangle in the u-w plane, extruded along v)
constexpr std::array<Split_rule, 7> pyramid_rules{
    refused(U, U | V | W),
    refused(V, U | V | W),
    refused(U | V, U | V | W),
    refused(W, U | V | W),
    refused(U | W, U | V | W),
    refused(V | W, U | V | W),
    Split_rule{Axis_set(U | V | W), true, Axis_set(U | V | W), 5,
               {pyramid_child(lo), prism_child(U, prism_w_below_v), prism_child(V, prism_w_below_u),
                brick_child(U | V), pyramid_child(U | V | W)}}};

constexpr const std::array<Split_rule, 7>& rules(Element_type type) {
  return type == Element_type::brick ? brick_rules : type == Element_type::prism ? prism_rules : pyramid_rules;
}

constexpr const char* local_axis_names = "uvw";

}  // namespace

const Split_rule& split_rule(Element_type type, Axis_set local_axes) {
  if (static_cast<unsigned>(type) > 2) throw std::invalid_argument("unknown element type");
  if (local_axes.is_empty()) throw std::invalid_argument("a split needs at least one axis");
  return rules(type)[local_axes.bits() - 1];
}

bool is_closed_split(const Element& e, Axis_set axes) {
  validate(e);
  return split_rule(e.type, orientation_symmetry(e).pull_axes(axes)).is_closed;
}

Axis_set smallest_closed_superset(const Element& e, Axis_set axes) {
  validate(e);
  const Cube_symmetry s = orientation_symmetry(e);
  return s.push_axes(split_rule(e.type, s.pull_axes(axes)).closed_superset);
}

Children split(const Element& e, Axis_set axes) {
  validate(e);
  const Cube_symmetry s = orientation_symmetry(e);
  const Split_rule& rule = split_rule(e.type, s.pull_axes(axes));
  if (!rule.is_closed) {
    const Axis_set superset = s.push_axes(rule.closed_superset);
    throw Unclosed_split_error(std::string("a ") + to_string(e.type) + " (orientation " +
                                   std::to_string(e.orientation) + ") cannot be split across " + axes.to_string() +
                                   " alone: the pieces would not all be bricks, prisms or pyramids (Section 3.3); "
                                   "the smallest closed axis set containing it is " + superset.to_string(),
                               superset);
  }
  Lattice_point mid = e.box.min;
  for (int axis = 0; axis < 3; ++axis)
    if (axes.contains(axis)) {
      if (e.box.extent(axis) % 2 != 0)
        throw Limit_error("maximum depth reached: the box of " + to_string(e) + " has odd extent " +
                          std::to_string(e.box.extent(axis)) + " along axis " + std::to_string(axis) +
                          " and cannot be halved on the lattice (raise --max-depth)");
      mid[axis] = e.box.min[axis] + e.box.extent(axis) / 2;
    }

  Children children;
  for (int k = 0; k < rule.child_count; ++k) {
    const Split_child& c = rule.children[static_cast<std::size_t>(k)];
    Element child;
    child.type = c.type;
    child.box = e.box;
    for (int axis = 0; axis < 3; ++axis) {
      if (!axes.contains(axis)) continue;
      // Global axis i is local axis p(i), read backwards where the symmetry flips it.
      const bool upper = (((c.octant >> s.source_axis(axis)) & 1) != 0) != s.flips(axis);
      (upper ? child.box.min : child.box.max)[axis] = mid[axis];
    }
    const auto o = orientation_of(c.type, s.apply_to_corners(c.corners));
    if (!o) throw Internal_error("split table entry is not a " + std::string(to_string(c.type)));
    child.orientation = static_cast<std::uint8_t>(*o);
    children.push_back(child);
  }
#if METREE_EXPENSIVE_CHECKS
  // Postcondition (Theorem 5 (ii)): the children fill the parent exactly and stay inside it.
  Rational sum = 0;
  for (const auto& child : children) {
    sum += volume(child);
    for (const auto& v : vertices(child))
      if (side_of(e, to_rational(v)) > 0) throw Internal_error("split: a child of " + to_string(e) + " leaves its parent");
  }
  if (sum != volume(e)) throw Internal_error("split: the children of " + to_string(e) + " do not fill it");
#endif
  return children;
}

std::string explain_refinement() {
  std::string out =
      "Regular refinement of macro-elements (Section 3.3). Axes are the element's local axes in its\n"
      "canonical orientation: brick = box; prism = {v <= u} extruded along w; pyramid = {w <= min(u,v)}\n"
      "with base w=0 and apex over the base corner u=v=1. Octants name the sub-box (u,v,w: - low, + high,\n"
      ". not split).\n\n";
  for (auto type : all_element_types) {
    out += std::string(to_string(type)) + " (" + std::to_string(orientation_count(type)) + " orientation" +
           (orientation_count(type) == 1 ? "" : "s") + ")\n";
    for (unsigned bits = 1; bits < 8; ++bits) {
      const Split_rule& rule = split_rule(type, Axis_set(bits));
      out += "  across " + rule.local_axes.to_string(local_axis_names) + ": ";
      if (!rule.is_closed) {
        out += "not closed; splits across " + rule.closed_superset.to_string(local_axis_names) + " instead\n";
        continue;
      }
      int counts[3] = {0, 0, 0};
      for (int k = 0; k < rule.child_count; ++k) ++counts[static_cast<int>(rule.children[static_cast<std::size_t>(k)].type)];
      std::string summary;
      for (auto t : all_element_types)
        if (counts[static_cast<int>(t)] > 0)
          summary += (summary.empty() ? "" : " + ") + std::to_string(counts[static_cast<int>(t)]) + " " + to_string(t) +
                     (counts[static_cast<int>(t)] > 1 ? "s" : "");
      out += std::to_string(rule.child_count) + " children: " + summary + "\n";
      for (int k = 0; k < rule.child_count; ++k) {
        const Split_child& c = rule.children[static_cast<std::size_t>(k)];
        std::string octant;
        for (int axis = 0; axis < 3; ++axis)
          octant += !rule.local_axes.contains(axis) ? '.' : ((c.octant >> axis) & 1) ? '+' : '-';
        std::string corners;
        for (int corner = 0; corner < 8; ++corner)
          if ((c.corners >> corner) & 1) corners += (corners.empty() ? "" : ",") + std::to_string(corner);
        out += "      octant " + octant + "  " + to_string(c.type) + " orientation " +
               std::to_string(*orientation_of(c.type, c.corners)) + " (sub-box corners " + corners + ")\n";
      }
    }
  }
  return out;
}

}  // namespace metree::element
