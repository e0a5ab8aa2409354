// Properties of Refine_Grid (docs/refinement.md, "Claims and their tests"), each checked against an
// independent oracle: size limits recomputed from the input, doping recomputed in long double.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "metree/testing/generators.hpp"
#include "metree/balance.hpp"
#include "refinement_support.hpp"

using namespace metree::element;
using namespace metree::geometry;
using namespace metree::forest;
using namespace metree::balance;

namespace metree::testing {
namespace {

constexpr int test_max_depth = 14;

// The limits of docs/refinement.md for a node, from the input alone: the global ones and those of
// every box overlapping the node in a volume (and naming its region, if it names one).
Size_limits expected_limits(const Refinement_input& input, const Physical_box& b, std::uint32_t region, const Device& device) {
  Size_limits l = input.limits;
  for (const auto& box : input.boxes) {
    if (box.region && device.regions[region].name != *box.region) continue;
    bool overlaps = true;
    for (std::size_t k = 0; k < 3 && box.min; ++k) overlaps = overlaps && b.min[k] < (*box.max)[k] && (*box.min)[k] < b.max[k];
    if (!overlaps) continue;
    for (std::size_t k = 0; k < 3; ++k) {
      if (box.limits.max_size[k] && (!l.max_size[k] || *box.limits.max_size[k] < *l.max_size[k])) l.max_size[k] = box.limits.max_size[k];
      if (box.limits.min_size[k] && (!l.min_size[k] || *box.limits.min_size[k] < *l.min_size[k])) l.min_size[k] = box.limits.min_size[k];
    }
  }
  return l;
}

bool too_short(const Size_limits& l, const Physical_box& b, int k) {
  const auto& min = l.min_size[static_cast<std::size_t>(k)];
  return min && b.extent(static_cast<std::size_t>(k)) < 2 * *min;
}

// Whether min_size forbids splitting across the closed set of axis k.
bool blocked(const Element& e, const Size_limits& l, const Physical_box& b, int k) {
  const Axis_set closed = smallest_closed_superset(e, Axis_set::of(k));
  for (int j = 0; j < 3; ++j)
    if (closed.contains(j) && too_short(l, b, j)) return true;
  return false;
}

rc::Gen<Refinement_box> refinement_box_gen() {
  return rc::gen::apply(
      [](Rational x, Rational y, Rational z, Rational w, Axis_lengths max, Axis_lengths min) {
        Refinement_box b;
        b.min = Rational_point{x, y, z};
        b.max = Rational_point{x + w, y + w, z + w};
        b.limits.max_size = max;
        for (std::size_t k = 0; k < 3; ++k)
          if (min[k] && max[k] && *min[k] > *max[k]) min[k] = max[k];
        b.limits.min_size = min;
        return b;
      },
      small_length(), small_length(), small_length(), small_length(), optional_lengths(), optional_lengths());
}

// Size limits with a global min_size of 1/2 (boxes may allow 1/4) so that forests stay small, and up
// to two boxes.
rc::Gen<Refinement_input> size_input() {
  return rc::gen::apply(
      [](Axis_lengths max, std::vector<Refinement_box> boxes) {
        Refinement_input input;
        input.limits.max_size = max;
        for (std::size_t k = 0; k < 3; ++k) input.limits.min_size[k] = make_rational(1, 2);
        for (auto& b : boxes)
          for (std::size_t k = 0; k < 3; ++k) {
            if (b.limits.min_size[k] && *b.limits.min_size[k] < make_rational(1, 4)) b.limits.min_size[k] = make_rational(1, 4);
            if (b.limits.max_size[k] && b.limits.min_size[k] && *b.limits.max_size[k] < *b.limits.min_size[k])
              b.limits.max_size[k] = b.limits.min_size[k];
          }
        input.boxes = std::move(boxes);
        return input;
      },
      optional_lengths(), rc::gen::container<std::vector<Refinement_box>>(2, refinement_box_gen()));
}

RC_GTEST_PROP(Refinement, SizeLimitsHoldWithNoUnneededSplitAndNothingBelowMinSize, ()) {
  const auto c = *refinement_case();
  auto input = *size_input();
  if (*rc::gen::arbitrary<bool>()) input.boxes.back().region = "r0";
  const Refinement_criteria criteria(c.device, c.grid, input, Doping_field(), {});
  Forest forest = forest_of(c);
  refine_forest(forest, criteria, {false, test_max_depth, 1'000'000, {}});
  for (Node_index n = 0; n < forest.node_count(); ++n) {
    const auto& node = forest.node(n);
    const Physical_box b = physical_box(c.grid.frame, node.element);
    const Size_limits l = expected_limits(input, b, node.region, c.device);
    Axis_set asked;
    for (int k = 0; k < 3; ++k) {
      const auto& max = l.max_size[static_cast<std::size_t>(k)];
      if (max && b.extent(static_cast<std::size_t>(k)) > *max && !blocked(node.element, l, b, k))
        asked = asked | smallest_closed_superset(node.element, Axis_set::of(k));
    }
    if (node.is_leaf()) {
      // REF-SIZE: a leaf longer than max_size along k could not be split across k's closed set.
      RC_ASSERT(asked.is_empty());
    } else {
      // REF-MIN: no split into halves below min_size; REF-NEEDED: no axis split that nothing asked for.
      for (int k = 0; k < 3; ++k) RC_ASSERT(!(node.split_axes.contains(k) && too_short(l, b, k)));
      RC_ASSERT(asked.includes(node.split_axes));
      RC_ASSERT(node.split_axes == asked);
    }
  }
}

void refine_recursively(Forest& forest, Node_index n, const Refinement_criteria& criteria, Criteria_cache& cache) {
  const Axis_request request = criteria.requested(forest, n, cache);
  const Forest_node node = forest.node(n);
  const Leaf_view view = criteria.view(node);
  bool blocked_split = false;
  const Axis_set axes = split_axes_for(node, view, request.all(), criteria.limits(view), false, blocked_split);
  if (axes.is_empty()) return;
  const Node_index first = forest.refine(n, axes);
  const int count = forest.node(n).child_count;
  for (int i = count - 1; i >= 0; --i) refine_recursively(forest, first + static_cast<Node_index>(i), criteria, cache);
}


// REF-ORDER: the refined forest does not depend on the order of the work (depth-first recursion,
// last child first, against the generations of refine_forest).
RC_GTEST_PROP(Refinement, ResultDoesNotDependOnTheOrderOfWork, ()) {
  const auto c = *refinement_case();
  const auto input = *size_input();
  const Refinement_criteria criteria(c.device, c.grid, input, Doping_field(), {});
  Forest by_generations = forest_of(c);
  refine_forest(by_generations, criteria, {false, test_max_depth, 1'000'000, {}});
  Forest by_recursion = forest_of(c);
  Criteria_cache cache;
  for (std::size_t r = 0; r < c.forest_case.roots.size(); ++r) refine_recursively(by_recursion, static_cast<Node_index>(r), criteria, cache);
  RC_ASSERT(sorted_leaves(by_generations) == sorted_leaves(by_recursion));
}

// ---- Doping --------------------------------------------------------------------------------------

long double profile_value(const Doping_profile& p, const Rational_point& x) {
  long double v = p.concentration.get_d();
  for (int k = 0; k < 3; ++k) {
    if (k == p.axis && p.shape != Profile_shape::constant) continue;
    const auto kk = static_cast<std::size_t>(k);
    long double d = 0;
    if (p.window_min && x[kk] < (*p.window_min)[kk]) d = Rational((*p.window_min)[kk] - x[kk]).get_d();
    if (p.window_max && x[kk] > (*p.window_max)[kk]) d = Rational(x[kk] - (*p.window_max)[kk]).get_d();
    if (d == 0) continue;
    if (sgn(p.lateral_std_dev) == 0) return 0;
    const long double s = p.lateral_std_dev.get_d();
    v *= std::exp(-d * d / (2 * s * s));
  }
  const long double s = std::fabs(Rational(x[static_cast<std::size_t>(p.axis)] - p.position).get_d());
  switch (p.shape) {
    case Profile_shape::constant: return v;
    case Profile_shape::gaussian: {
      if (p.std_dev.has_value()) {
        const long double sd = p.std_dev->get_d();
        return v * std::exp(-s * s / (2 * sd * sd));
      }
      const long double depth = p.depth->get_d();
      return v * std::exp(-(s / depth) * (s / depth) * std::log(Rational(p.concentration / *p.value).get_d()));
    }
    case Profile_shape::erfc: return v * std::erfc(s / p.length->get_d());
  }
  return v;
}

long double net_doping_oracle(const std::vector<Doping_profile>& profiles, const Rational_point& x) {
  long double n = 0;
  for (const auto& p : profiles) n += (p.type == Dopant_type::donor ? 1 : -1) * profile_value(p, x);
  return n;
}

rc::Gen<Doping_profile> doping_profile_gen() {
  return rc::gen::apply(
      [](int shape, bool acceptor, int exponent, int axis, Rational position, Rational width, bool windowed,
         Rational lateral, bool by_depth) {
        Doping_profile p;
        p.name = "p";
        p.shape = static_cast<Profile_shape>(shape);
        p.type = acceptor ? Dopant_type::acceptor : Dopant_type::donor;
        p.concentration = 1;
        for (int i = 0; i < exponent; ++i) p.concentration *= 10;
        p.axis = axis;
        p.position = position;
        if (p.shape == Profile_shape::gaussian) {
          if (by_depth) {
            p.depth = width;
            p.value = p.concentration / 1000;
          } else {
            p.std_dev = width / 4;
          }
        }
        if (p.shape == Profile_shape::erfc) p.length = width / 4;
        if (windowed) {
          p.window_min = Rational_point{position / 2, position / 2, position / 2};
          p.window_max = Rational_point{position + 1, position + 1, position + 1};
          p.lateral_std_dev = lateral / 8;
        }
        return p;
      },
      rc::gen::inRange(0, 3), rc::gen::arbitrary<bool>(), rc::gen::inRange(14, 21), rc::gen::inRange(0, 3), small_length(),
      small_length(), rc::gen::arbitrary<bool>(), rc::gen::map(rc::gen::inRange(0, 3), [](int i) { return Rational(i); }),
      rc::gen::arbitrary<bool>());
}

// DOP-ENCLOSURE: the certified enclosure holds the value (compared with a long double evaluation up to
// its rounding error) and is tight.
RC_GTEST_PROP(Doping, EnclosureHoldsTheValueAndIsTight, ()) {
  const auto profiles = *rc::gen::container<std::vector<Doping_profile>>(*rc::gen::inRange<std::size_t>(1, 4), doping_profile_gen());
  const Rational_point x{*small_length() * 3, *small_length() * 3, *small_length() * 3};
  const Doping_field field(profiles, Rational(10'000'000'000), {"r0"});
  const Enclosure n = field.net_doping_enclosure(x, 0);
  const long double expected = net_doping_oracle(profiles, x);
  long double scale = 0;
  for (const auto& p : profiles) scale += p.concentration.get_d();
  const long double tolerance = 1e-15L * scale + 1e-300L;
  RC_ASSERT(n.lo <= n.hi);
  RC_ASSERT(static_cast<long double>(n.lo) <= expected + tolerance);
  RC_ASSERT(static_cast<long double>(n.hi) >= expected - tolerance);
  RC_ASSERT(static_cast<long double>(n.hi) - static_cast<long double>(n.lo) <= tolerance);
  const Enclosure a = field.asinh_enclosure(x, 0);
  const long double expected_asinh = std::asinh(expected / 2e10L);
  RC_ASSERT(a.lo <= a.hi);
  RC_ASSERT(std::fabs(static_cast<long double>(a.lo + a.hi) / 2 - expected_asinh) <= 1e-9L + 1e-12L * std::fabs(expected_asinh));
}

// DOP-BATCH: the net doping of many points at once (the 128-bit factors cached per coordinate) is,
// double for double, net_doping one point at a time, on one thread and on three; on a grid, whose
// points share their coordinates, and with points in no region (0).
RC_GTEST_PROP(Doping, TheNetDopingOfManyPointsIsThatOfEachPoint, ()) {
  const auto profiles = *rc::gen::container<std::vector<Doping_profile>>(*rc::gen::inRange<std::size_t>(1, 4), doping_profile_gen());
  const Doping_field field(profiles, Rational(10'000'000'000), {"r0", "r1"});
  std::array<std::vector<Rational>, 3> lines;
  for (auto& line : lines)
    for (int k = 0; k < 3; ++k) line.push_back(*small_length() * 3);
  std::vector<Rational_point> points;
  std::vector<std::uint32_t> regions;
  for (const Rational& x : lines[0])
    for (const Rational& y : lines[1])
      for (const Rational& z : lines[2]) {
        points.push_back({x, y, z});
        regions.push_back(*rc::gen::element(0u, 1u, Doping_field::no_region));
      }
  const bool mpfr = std::any_of(profiles.begin(), profiles.end(), [](const Doping_profile& p) { return p.shape == Profile_shape::erfc; });
  RC_CLASSIFY(mpfr, "an erfc profile: MPFR");
  for (const unsigned threads : {1u, 3u}) {
    const std::vector<double> values = field.net_doping(points, regions, threads);
    RC_ASSERT(values.size() == points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double expected = regions[i] == Doping_field::no_region ? 0.0 : field.net_doping(points[i], regions[i]);
      RC_ASSERT(std::memcmp(&values[i], &expected, sizeof expected) == 0);
    }
  }
}

// DOP-DOUBLES: the enclosure in doubles, where there is one, holds the 256-bit MPFR enclosure and is
// at most 1e-12 (1 + |A|) wide, plus what cancelling profiles leave; there is one unless a profile is
// erfc or abrupt at a window. The reported net doping is within 2^-48 of the value's magnitude, or of
// the 128-bit MPFR enclosure where profiles cancel.
RC_GTEST_PROP(Doping, TheEnclosureInDoublesHoldsTheValueAndIsTight, ()) {
  const auto profiles = *rc::gen::container<std::vector<Doping_profile>>(*rc::gen::inRange<std::size_t>(1, 4), doping_profile_gen());
  const Rational_point x{*small_length() * 3, *small_length() * 3, *small_length() * 3};
  const Doping_field field(profiles, Rational(10'000'000'000), {"r0"});
  Enclosed_point box;
  for (std::size_t k = 0; k < 3; ++k) box[k] = *enclosure_in_doubles(x[k]);
  // The reported net doping: within 2^-48 of the value's magnitude, or, where profiles cancel, within
  // the 128-bit enclosure's width (2^-120 of the profiles' sum).
  double scale = 0;
  for (const auto& p : profiles) scale += p.concentration.get_d();
  const Enclosure n = field.net_doping_enclosure(x, 0, 256);
  const double reported = field.net_doping(x, 0);
  RC_ASSERT(std::fabs(reported - (n.lo / 2 + n.hi / 2)) <= 0x1p-48 * std::max(std::fabs(n.lo), std::fabs(n.hi)) + 0x1p-120 * scale);
  const auto a = field.asinh_enclosure_in_doubles(box, 0);
  const bool expected = std::all_of(profiles.begin(), profiles.end(), [](const Doping_profile& p) {
    return p.shape != Profile_shape::erfc && (!p.window_min || sgn(p.lateral_std_dev) > 0);
  });
  if (expected) RC_ASSERT(a.has_value());
  RC_TAG(a ? "in doubles" : "MPFR only");
  if (!a) return;
  const Enclosure exact = field.asinh_enclosure(x, 0, 256);
  RC_ASSERT(a->lo <= exact.lo);
  RC_ASSERT(exact.hi <= a->hi);
  // Donors and acceptors may cancel: the net doping is then known to a few ulps of the profiles' sum,
  // and asinh's slope is at most 1.
  RC_ASSERT(a->hi - a->lo <= 1e-12 * (1 + std::fabs(a->lo)) + 1e-14 * scale / 2e10);
}

// DOP-AXIS and DOP-LIMIT: a profile that varies along one axis only never splits across another (on
// bricks), and after refinement every edge meets the limit unless min_size stopped it.
RC_GTEST_PROP(Refinement, DopingAlongOneAxisSplitsOnlyAcrossItAndMeetsTheLimit, ()) {
  auto forest_case_value = *forest_case();
  if (forest_case_value.roots.front().element.type != Element_type::brick) forest_case_value.roots.resize(0);
  RC_PRE(!forest_case_value.roots.empty());
  const auto c = make_refinement_case(forest_case_value, *grid_lines());
  auto profile = *doping_profile_gen();
  profile.window_min.reset();
  profile.window_max.reset();
  if (profile.shape == Profile_shape::constant) profile.shape = Profile_shape::erfc, profile.length = Rational(1, 2);
  Refinement_input input;
  input.max_asinh_difference = make_rational(*rc::gen::inRange(1, 9), 2);
  for (std::size_t k = 0; k < 3; ++k) input.limits.min_size[k] = make_rational(1, 64);
  const Refinement_criteria criteria(c.device, c.grid, input, Doping_field({profile}, input.intrinsic_density, {"r0", "r1"}), {});
  Forest forest = forest_of(c);
  refine_forest(forest, criteria, {false, test_max_depth, 1'000'000, {}});
  const Axis_set along = Axis_set::of(profile.axis);
  std::size_t splits = 0;
  for (Node_index n = 0; n < forest.node_count(); ++n) {
    const auto& node = forest.node(n);
    const Physical_box b = physical_box(c.grid.frame, node.element);
    if (!node.is_leaf()) {
      ++splits;
      RC_ASSERT(node.split_axes == along);
      continue;
    }
    if (too_short(input.limits, b, profile.axis)) continue;
    Rational_point lo = b.min, hi = b.min;
    hi[static_cast<std::size_t>(profile.axis)] = b.max[static_cast<std::size_t>(profile.axis)];
    const long double d = std::asinh(net_doping_oracle({profile}, lo) / 2e10L) - std::asinh(net_doping_oracle({profile}, hi) / 2e10L);
    RC_ASSERT(std::fabs(d) <= input.max_asinh_difference->get_d() * (1 + 1e-9L));
  }
  RC_TAG(splits > 0 ? "refined" : "not refined");
}

// REF-THREADS: the criteria of a generation run in parallel (doping enclosures first, then the
// leaves); the forest and every count are those of one thread, with doping and an indicator (which
// runs on the calling thread). The size criterion reads nothing shared.
RC_GTEST_PROP(Refinement, TheForestDoesNotDependOnTheThreadCount, ()) {
  const auto c = *refinement_case();
  Refinement_input input;
  auto profile = *doping_profile_gen();
  if (profile.shape == Profile_shape::constant) profile.shape = Profile_shape::erfc, profile.length = Rational(1, 2);
  input.max_asinh_difference = make_rational(*rc::gen::inRange(1, 9), 2);
  for (std::size_t k = 0; k < 3; ++k) input.limits.min_size[k] = make_rational(1, 16);
  Refinement_criteria criteria(c.device, c.grid, input, Doping_field({profile}, input.intrinsic_density, {"r0", "r1"}), {});
  if (*rc::gen::arbitrary<bool>())  // split across x what lies left of x = 1/2
    criteria.add_indicator([](const Leaf_view& v) { return v.max[0] <= Rational(1, 2) ? Axis_set::of(0) : Axis_set{}; });
  Forest one = forest_of(c), several = forest_of(c);
  const auto a = refine_forest(one, criteria, {false, test_max_depth, 1'000'000, {}, 1});
  const auto b = refine_forest(several, criteria, {false, test_max_depth, 1'000'000, {}, *rc::gen::inRange(2u, 5u)});
  RC_ASSERT(sorted_leaves(one) == sorted_leaves(several));
  RC_ASSERT(one.point_count() == several.point_count());
  RC_ASSERT(a.splits == b.splits && a.leaf_checks == b.leaf_checks && a.by_doping == b.by_doping &&
            a.by_size == b.by_size && a.by_custom == b.by_custom && a.doping_ties == b.doping_ties &&
            a.blocked_by_min_size == b.blocked_by_min_size);
  RC_TAG(a.by_doping > 0 ? "doping split" : "no doping split");
}

}  // namespace
}  // namespace metree::testing

namespace metree::testing {
namespace {

// The image of an element under s, translated back onto the lattice of the image grid: a flipped axis
// maps [0, n] to [-n, 0], so it is shifted by the grid's extent along it.
Element image_of(const Element& e, Cube_symmetry s, const std::array<Lattice_coordinate, 3>& extent) {
  Element image = transformed(e, s);
  for (int i = 0; i < 3; ++i)
    if (s.flips(i)) {
      image.box.min[i] += extent[static_cast<std::size_t>(s.source_axis(i))];
      image.box.max[i] += extent[static_cast<std::size_t>(s.source_axis(i))];
    }
  return image;
}

// REF-SYMMETRY: refinement by size limits and doping, then balance_synchronous, commute with the 48 cube
// symmetries applied to the geometry (grid lines and macro-elements) and to the criteria (the limits'
// axes, the profile's axis and peak).
RC_GTEST_PROP(Refinement, RefinementAndBalanceCommuteWithTheCubeSymmetries, ()) {
  const auto fc = *forest_case();
  const Cube_symmetry s = *cube_symmetry();
  const std::array<Rational, 3> h{*small_length() * 4, *small_length() * 4, *small_length() * 4};
  std::array<std::vector<Rational>, 3> lines, image_lines;
  for (std::size_t k = 0; k < 3; ++k) lines[k] = {Rational(0), h[k], 2 * h[k]};  // uniform: a flip maps them to themselves
  for (int i = 0; i < 3; ++i) image_lines[static_cast<std::size_t>(i)] = lines[static_cast<std::size_t>(s.source_axis(i))];
  const auto input = *size_input();
  Refinement_input image_input;
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(s.source_axis(i));
    image_input.limits.max_size[static_cast<std::size_t>(i)] = input.limits.max_size[k];
    image_input.limits.min_size[static_cast<std::size_t>(i)] = input.limits.min_size[k];
  }
  const std::array<Lattice_coordinate, 3> extent{2 * forest_cube_side, 2 * forest_cube_side, 2 * forest_cube_side};
  Forest_case image_case = fc;
  for (auto& root : image_case.roots) root.element = image_of(root.element, s, extent);

  const auto c = make_refinement_case(fc, lines);
  const auto image = make_refinement_case(image_case, image_lines);
  Refinement_input plain = input;
  plain.boxes.clear();  // boxes would need their own image; the global limits suffice here
  // Half of the cases add a doping profile without a window along a random axis; its image runs along
  // the image of that axis, its peak mirrored where the axis is flipped.
  std::vector<Doping_profile> profiles, image_profiles;
  if (*rc::gen::arbitrary<bool>()) {
    auto profile = *doping_profile_gen();
    profile.window_min.reset();
    profile.window_max.reset();
    profiles.push_back(profile);
    for (int i = 0; i < 3; ++i)
      if (s.source_axis(i) == profile.axis) {
        profile.axis = i;
        if (s.flips(i)) profile.position = 2 * h[static_cast<std::size_t>(s.source_axis(i))] - profile.position;
        break;
      }
    image_profiles.push_back(profile);
    plain.max_asinh_difference = image_input.max_asinh_difference = Rational(2);
  }
  RC_TAG(profiles.empty() ? "size only" : "size and doping");
  const std::vector<std::string> names{"r0", "r1", "r2", "r3"};
  const std::vector<std::string> region_names(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(c.device.regions.size()));
  const Refinement_criteria criteria(c.device, c.grid, plain, Doping_field(profiles, plain.intrinsic_density, region_names), {});
  const Refinement_criteria image_criteria(image.device, image.grid, image_input,
                                           Doping_field(image_profiles, image_input.intrinsic_density, region_names), {});
  Forest forest = forest_of(c), image_forest = forest_of(image);
  refine_forest(forest, criteria, {false, test_max_depth, 1'000'000, {}});
  refine_forest(image_forest, image_criteria, {false, test_max_depth, 1'000'000, {}});
  balance_synchronous(forest);
  balance_synchronous(image_forest);
  std::vector<std::pair<Element, std::uint32_t>> mapped;
  for (const Node_index n : forest.leaves()) mapped.emplace_back(image_of(forest.node(n).element, s, extent), forest.node(n).region);
  std::sort(mapped.begin(), mapped.end());
  RC_ASSERT(sorted_leaves(image_forest) == mapped);
}

}  // namespace
}  // namespace metree::testing
