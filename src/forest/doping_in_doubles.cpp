// The doping's first, cheap enclosure (doping.hpp): the profiles of doping.cpp evaluated in double
// interval arithmetic, each quantity an Interval_nt that holds the exact one, exp and asinh from
// kernel/elementary_enclosures.hpp. Where doubles cannot decide a case distinction that the MPFR
// evaluation makes exactly (is the point outside an abrupt window?), the answer is nothing and the
// caller evaluates with MPFR.
#include <cmath>

#include "metree/forest/doping.hpp"
#include "metree/kernel/elementary_enclosures.hpp"

namespace metree::forest {
using enclosures::Interval;
using geometry::Dopant_type;
using geometry::Doping_profile;
using geometry::Profile_shape;

namespace {

using Upward_rounding = CGAL::Protect_FPU_rounding<true>;

Interval interval(const Enclosure& e) { return Interval(e.lo, e.hi); }
Enclosure enclosure(const Interval& i) { return {i.inf(), i.sup()}; }

// The distance from x to [lo, hi] (absent ends unbounded): at most one of the two terms is positive.
Interval distance_outside(const Interval& x, const std::optional<Enclosure>& lo, const std::optional<Enclosure>& hi) {
  Interval d(0);
  const auto positive_part = [](const Interval& v) { return Interval(std::max(0.0, v.inf()), std::max(0.0, v.sup())); };
  if (lo) d += positive_part(interval(*lo) - x);
  if (hi) d += positive_part(x - interval(*hi));
  return d;
}

// exp(-rate d^2) for d >= 0, rate > 0.
std::optional<Interval> decay(const Interval& d, const Enclosure& rate) {
  return enclosures::exp_enclosure(-(CGAL::square(d) * interval(rate)));
}

}  // namespace

std::optional<Enclosure> enclosure_in_doubles(const Rational& q) {
  const auto e = enclosures::enclosure(q);
  if (!e) return std::nullopt;
  return enclosure(*e);
}

std::optional<Doping_field::Profile_in_doubles> Doping_field::in_doubles(const Doping_profile& profile) {
  if (profile.shape == Profile_shape::erfc) return std::nullopt;  // no erfc in doubles: MPFR
  Profile_in_doubles d;
  d.acceptor = profile.type == Dopant_type::acceptor;
  d.shape = profile.shape;
  d.axis = profile.axis;
  const auto concentration = enclosure_in_doubles(profile.concentration), position = enclosure_in_doubles(profile.position);
  if (!concentration || !position) return std::nullopt;
  d.concentration = *concentration;
  d.position = *position;
  if (profile.shape == Profile_shape::gaussian) {
    std::optional<Enclosure> rate;
    if (profile.std_dev) {
      rate = enclosure_in_doubles(1 / (2 * *profile.std_dev * *profile.std_dev));
    } else {
      const auto ratio = enclosure_in_doubles(profile.concentration / *profile.value);
      const auto inverse_depth_squared = enclosure_in_doubles(1 / (*profile.depth * *profile.depth));
      if (!ratio || !inverse_depth_squared) return std::nullopt;
      const auto log_ratio = enclosures::log_enclosure(interval(*ratio));
      if (!log_ratio) return std::nullopt;
      const Upward_rounding upward;
      rate = enclosure(*log_ratio * interval(*inverse_depth_squared));
    }
    if (!rate) return std::nullopt;
    d.shape_rate = *rate;
  }
  d.abrupt = sgn(profile.lateral_std_dev) == 0;
  if (!d.abrupt) {
    const auto rate = enclosure_in_doubles(1 / (2 * profile.lateral_std_dev * profile.lateral_std_dev));
    if (!rate) return std::nullopt;
    d.lateral_rate = *rate;
  }
  for (std::size_t k = 0; k < 3; ++k) {
    if (profile.window_min && !(d.window_min[k] = enclosure_in_doubles((*profile.window_min)[k]))) return std::nullopt;
    if (profile.window_max && !(d.window_max[k] = enclosure_in_doubles((*profile.window_max)[k]))) return std::nullopt;
  }
  return d;
}

std::optional<Enclosure> Doping_field::net_doping_enclosure_in_doubles(const Enclosed_point& p, std::uint32_t region) const {
  const auto& profiles = doubles_of_class_[doping_class(region)];
  if (!profiles) return std::nullopt;
  const Upward_rounding upward;
  Interval net(0);
  for (const Profile_in_doubles& profile : *profiles) {
    Interval value(1);
    bool zero = false;  // outside an abrupt window: exactly no contribution
    for (int axis = 0; axis < 3 && !zero; ++axis) {
      if (axis == profile.axis && profile.shape != Profile_shape::constant) continue;
      const auto k = static_cast<std::size_t>(axis);
      const Interval d = distance_outside(interval(p[k]), profile.window_min[k], profile.window_max[k]);
      if (d.sup() == 0) continue;  // inside the window along this axis
      if (profile.abrupt) {
        if (d.inf() > 0) zero = true;
        else return std::nullopt;  // on the window's edge, as far as doubles can tell
        continue;
      }
      const auto factor = decay(d, profile.lateral_rate);
      if (!factor) return std::nullopt;
      value *= *factor;
    }
    if (zero) continue;
    if (profile.shape == Profile_shape::gaussian) {
      const auto factor = decay(CGAL::abs(interval(p[static_cast<std::size_t>(profile.axis)]) - interval(profile.position)),
                                profile.shape_rate);
      if (!factor) return std::nullopt;
      value *= *factor;
    }
    value *= interval(profile.concentration);
    if (profile.acceptor) net -= value;
    else net += value;
  }
  return enclosure(net);
}

std::optional<Enclosure> Doping_field::asinh_enclosure_in_doubles(const Enclosed_point& p, std::uint32_t region) const {
  if (!twice_intrinsic_density_) return std::nullopt;
  const auto net = net_doping_enclosure_in_doubles(p, region);
  if (!net) return std::nullopt;
  const Upward_rounding upward;
  const auto a = enclosures::asinh_enclosure(interval(*net) / interval(*twice_intrinsic_density_));
  if (!a) return std::nullopt;
  return enclosure(*a);
}

}  // namespace metree::forest
