// `metree explain leaf`: one leaf's tessellation as JSON (docs/tessellate.md, "One leaf, before and
// after"): its points, its Delaunay cells and final cells, Theorem 4's verdict on its hull polygons with
// each failing polygon's diametral sphere, and what Algorithm 3's insertion rules do with it - decided
// by tessellate::settling_insertion, the function Algorithm 3 itself decides by.
#include <charconv>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numeric>

#include "commands.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/kernel/number.hpp"
#include "metree/tessellate.hpp"

namespace metree::cli {
namespace {

using Json = nlohmann::ordered_json;
using element::Element_type;
using tessellate::Leaf_key;
using tessellate::Leaf_position;
using tessellate::leaf_position_offsets;
using Exact_point = Kernel::Point_3;

// The key's notation (tests/tessellate): '#' at position p = i + 3j + 9k is a point of S.
std::string key_text(std::uint32_t points) {
  std::string text;
  for (int p = 0; p < tessellate::leaf_position_count; ++p) text += (points >> p & 1u) != 0 ? '#' : '.';
  return text;
}

[[noreturn]] void refuse(const std::string& option, const std::string& why) {
  throw Input_error("metree explain leaf: " + option + ": " + why);
}

Element_type parse_type(const std::string& text) {
  for (const auto type : element::all_element_types)
    if (text == element::to_string(type)) return type;
  refuse("--type", "'" + text + "' is no element type (brick, prism or pyramid)");
}

std::array<std::int64_t, 3> parse_half_extents(const std::string& text) {
  std::array<std::int64_t, 3> h{};
  const char* at = text.data();
  const char* end = text.data() + text.size();
  for (std::size_t axis = 0; axis < 3; ++axis) {
    if (axis > 0 && (at == end || *at++ != ',')) refuse("--half-extents", "'" + text + "' is not three integers hx,hy,hz");
    const auto [next, error] = std::from_chars(at, end, h[axis]);
    if (error != std::errc{} || h[axis] <= 0) refuse("--half-extents", "'" + text + "' is not three positive integers hx,hy,hz");
    at = next;
  }
  if (at != end) refuse("--half-extents", "'" + text + "' is not three integers hx,hy,hz");
  // tessellate_leaf's limit, checked before the element's box (twice the half-extents) is made.
  for (const auto extent : h)
    if (extent >= std::int64_t{1} << 50)
      throw Limit_error("metree explain leaf: --half-extents: '" + text + "': a key's half-extents must be below 2^50");
  // A key's half-extents are the leaf's shape in lowest terms: a multiple would be the same leaf.
  if (std::gcd(std::gcd(h[0], h[1]), h[2]) != 1)
    refuse("--half-extents", "'" + text + "' has a common factor; a key's half-extents are coprime");
  return h;
}

std::uint32_t parse_points(const std::string& text) {
  if (text.size() != tessellate::leaf_position_count)
    refuse("--key", "'" + text + "' has " + std::to_string(text.size()) + " characters, not 27 (one per position i + 3j + 9k)");
  std::uint32_t points = 0;
  for (std::size_t p = 0; p < text.size(); ++p) {
    if (text[p] != '#' && text[p] != '.') refuse("--key", "character " + std::to_string(p) + " is '" + text[p] + "', not '#' (a point) or '.'");
    if (text[p] == '#') points |= 1u << p;
  }
  return points;
}

std::string offsets_text(Leaf_position p) {
  const auto o = leaf_position_offsets(p);
  return "(" + std::to_string(o[0]) + ", " + std::to_string(o[1]) + ", " + std::to_string(o[2]) + ")";
}

// The element whose leaf the key is: its corners name the orientation, and every other point must be
// one of its edge midpoints or face centres (Definition 6's S; a brick's centre never is).
element::Element leaf_element(Element_type type, const Leaf_key& key) {
  element::Corner_mask corners = 0;
  std::string corner_list;
  for (Leaf_position p = 0; p < tessellate::leaf_position_count; ++p) {
    const auto o = leaf_position_offsets(p);
    if ((key.points >> p & 1u) == 0 || o[0] == 1 || o[1] == 1 || o[2] == 1) continue;
    corners |= static_cast<element::Corner_mask>(1u << (o[0] / 2 + 2 * (o[1] / 2) + 4 * (o[2] / 2)));
    corner_list += (corner_list.empty() ? "" : ", ") + std::to_string(p);
  }
  const auto orientation = element::orientation_of(type, corners);
  if (!orientation)
    refuse("--key", "its corners (positions " + corner_list + ") are those of no " + element::to_string(type) + " in any orientation");
  const std::uint32_t allowed = tessellate::element_positions(type, *orientation) & ~(type == Element_type::brick ? 1u << 13 : 0u);
  for (Leaf_position p = 0; p < tessellate::leaf_position_count; ++p)
    if ((key.points >> p & 1u) != 0 && (allowed >> p & 1u) == 0)
      refuse("--key", "position " + std::to_string(p) + " " + offsets_text(p) + " is no corner, edge midpoint or face centre of the " +
                          element::to_string(type));
  element::Lattice_box box{{0, 0, 0}, {2 * key.half_extents[0], 2 * key.half_extents[1], 2 * key.half_extents[2]}};
  return {type, static_cast<std::uint8_t>(*orientation), box};
}

Exact_point exact_point(const Leaf_key& key, Leaf_position p) {
  const auto o = leaf_position_offsets(p);
  return {Rational(o[0] * key.half_extents[0]), Rational(o[1] * key.half_extents[1]), Rational(o[2] * key.half_extents[2])};
}

Json exact_json(const Rational& value) { return to_exact_string(value); }
Json exact_json(const Exact_point& p) { return {exact_json(p.x()), exact_json(p.y()), exact_json(p.z())}; }
Json double_json(const Exact_point& p) { return {p.x().get_d(), p.y().get_d(), p.z().get_d()}; }

Json points_json(const Leaf_key& key, std::uint32_t points) {
  Json out = Json::array();
  for (Leaf_position p = 0; p < tessellate::leaf_position_count; ++p)
    if ((points >> p & 1u) != 0) {
      const auto o = leaf_position_offsets(p);
      out.push_back({{"position", p}, {"offsets", o}, {"exact", exact_json(exact_point(key, p))}, {"double", double_json(exact_point(key, p))}});
    }
  return out;
}

// Theorem 4's test, shown: the diametral sphere of the polygon (the smallest sphere through it: centre in
// its plane, at its circumcentre) and the point strictly inside it.
Json violation_json(const Leaf_key& key, const tessellate::Leaf_hull_violation& v) {
  std::vector<Exact_point> polygon;
  for (const auto p : v.polygon) polygon.push_back(exact_point(key, p));
  std::size_t third = 2;
  while (CGAL::collinear(polygon[0], polygon[1], polygon[third])) ++third;  // a polygon has three non-collinear vertices
  const Exact_point centre = CGAL::circumcenter(polygon[0], polygon[1], polygon[third]);
  const Rational radius2 = CGAL::squared_distance(centre, polygon[0]);
  const Rational distance2 = CGAL::squared_distance(centre, exact_point(key, v.point));
  return {{"polygon", v.polygon},
          {"point", v.point},
          {"centre", {{"exact", exact_json(centre)}, {"double", double_json(centre)}}},
          {"squared_radius", {{"exact", exact_json(radius2)}, {"double", radius2.get_d()}}},
          {"squared_distance", {{"exact", exact_json(distance2)}, {"double", distance2.get_d()}}}};
}

Json tessellation_json(const Leaf_key& key, const tessellate::Leaf_tessellation& t) {
  Json cells = Json::array();
  for (const auto& c : t.cells) cells.push_back({{"type", to_string(c.type)}, {"vertices", c.vertices}});
  Json violations = Json::array();
  for (const auto& v : t.violations) violations.push_back(violation_json(key, v));
  return {{"key", key_text(key.points)},
          {"points", points_json(key, key.points)},
          {"delaunay_cells", t.delaunay_cells},
          {"hull_edges", t.hull_edges},
          {"cells", cells},
          {"well_shaped", t.well_shaped()},
          {"splittable", t.splittable()},
          {"theorem_4_violations", violations},
          {"centres_outside", t.centres_outside},
          {"uncut_cells", t.uncut_cells}};
}

Json algorithm3_json(const element::Element& element, const Leaf_key& key, tessellate::Tessellation_cache& cache) {
  static const char* const what[] = {
      "no insertion settles the leaf: Algorithm 3 refines it across its longest axes (rules 5 and 6)",
      "one point settles the leaf: of those, the ones on its longest edges are inserted (rule 1)",
      "refined across one axis whose children are all splittable (rule 2)",
      "no single point settles the leaf: the fewest (two or three) that do together are inserted (rule 3)",
      "all missing edge midpoints (or those and all face centres) are inserted (rule 4)"};
  if (cache.get(key).splittable())
    return {{"rule", nullptr},
            {"what", "splittable: no rule applies (unless a neighbour's edge runs across one of its faces)"},
            {"inserted", Json::array()}};
  // Rule 2 refines by the leaf's neighbours' points and its tree's depth, which a key does not hold.
  const auto insertion = tessellate::settling_insertion(element, key, cache);
  std::string says = what[insertion.rule];
  if (insertion.rule != 0)
    says += insertion.opens_mid_planes ? "; nothing in the leaf's occupied mid-planes does, so these open one"
                                       : "; all in mid-planes that hold points of the leaf already";
  Json out{{"rule", insertion.rule},
           {"what", says},
           {"opens_mid_planes", insertion.opens_mid_planes},
           {"not_tried", "rule 2 (before rule 3: refine across one axis if all children are then splittable) needs the leaf's tree"},
           {"inserted", points_json(key, 0)}};
  if (insertion.points.empty()) return out;
  Leaf_key after = key;
  for (const auto p : insertion.points) after.points |= 1u << p;
  out["inserted"] = points_json(key, after.points & ~key.points);
  out["after"] = tessellation_json(after, cache.get(after));
  return out;
}

}  // namespace

int run_explain_leaf(const Explain_leaf_options& options) {
  const Element_type type = parse_type(options.type);
  const Leaf_key key{parse_half_extents(options.half_extents), parse_points(options.key)};
  const element::Element element = leaf_element(type, key);
  tessellate::Tessellation_cache cache;
  Json out{{"type", options.type},
           {"orientation", element.orientation},
           {"half_extents", key.half_extents},
           {"before", tessellation_json(key, cache.get(key))}};
  out["algorithm3"] = algorithm3_json(element, key, cache);
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace metree::cli
