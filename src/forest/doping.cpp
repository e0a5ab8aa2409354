// Certified evaluation of doping profiles with MPFR (doping.hpp says why): every quantity is an
// interval [lo, hi] whose ends are rounded outwards, and every function used is monotone on the
// arguments it gets, so the image of an interval is the interval of the images of its ends.
#include "metree/forest/doping.hpp"

#include <mpfr.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <tuple>
#include <stdexcept>
#include <string>
#include <optional>

#include "metree/kernel/errors.hpp"
#include "metree/kernel/parallel.hpp"

namespace metree::forest {
using geometry::Dopant_type;
using geometry::Doping_profile;
using geometry::Profile_shape;

namespace {

class Real {
 public:
  explicit Real(int bits) { mpfr_init2(value_, bits); }
  ~Real() { mpfr_clear(value_); }
  Real(const Real&) = delete;
  Real& operator=(const Real&) = delete;
  mpfr_ptr get() { return value_; }
  mpfr_srcptr get() const { return value_; }

 private:
  mpfr_t value_;
};

struct Interval {
  explicit Interval(int bits) : lo(bits), hi(bits) {}
  Real lo, hi;
};

void set(Interval& out, const Rational& q) {
  mpfr_set_q(out.lo.get(), q.get_mpq_t(), MPFR_RNDD);
  mpfr_set_q(out.hi.get(), q.get_mpq_t(), MPFR_RNDU);
}

// out = exp(-t) for t >= 0 (decreasing in t).
void exp_of_negative(Interval& out, const Interval& t, int bits) {
  Real minus(bits);
  mpfr_neg(minus.get(), t.hi.get(), MPFR_RNDD);  // exact: negation only flips the sign
  mpfr_exp(out.lo.get(), minus.get(), MPFR_RNDD);
  mpfr_neg(minus.get(), t.lo.get(), MPFR_RNDU);
  mpfr_exp(out.hi.get(), minus.get(), MPFR_RNDU);
}

// factor *= other, both non-negative.
void multiply_non_negative(Interval& factor, const Interval& other) {
  mpfr_mul(factor.lo.get(), factor.lo.get(), other.lo.get(), MPFR_RNDD);
  mpfr_mul(factor.hi.get(), factor.hi.get(), other.hi.get(), MPFR_RNDU);
}

// exp(-d^2 / (2 s^2)) for the distance d outside a window; nullopt-like zero handled by the caller.
void gaussian_of(Interval& out, const Rational& d, const Rational& s, int bits) {
  Interval t(bits);
  set(t, d * d / (2 * s * s));
  exp_of_negative(out, t, bits);
}

// The distance from x to [lo, hi] (absent ends unbounded).
Rational distance_outside(const Rational& x, const std::optional<Rational_point>& lo, const std::optional<Rational_point>& hi,
                          int axis) {
  const auto k = static_cast<std::size_t>(axis);
  if (lo && x < (*lo)[k]) return (*lo)[k] - x;
  if (hi && x > (*hi)[k]) return x - (*hi)[k];
  return Rational(0);
}

// A factor of one profile's contribution that depends on one coordinate x along one axis: along a
// lateral axis (every axis of a constant profile) the decay outside the window (1 inside it, 0 outside
// an abrupt one), along the profile's own axis its shape.
struct Factor {
  enum class Kind { one, zero, interval } kind = Kind::one;
  std::unique_ptr<Interval> value;
};

Factor profile_factor(const Doping_profile& profile, int axis, const Rational& x, int bits) {
  if (axis != profile.axis || profile.shape == Profile_shape::constant) {
    const Rational d = distance_outside(x, profile.window_min, profile.window_max, axis);
    if (sgn(d) == 0) return {};
    if (sgn(profile.lateral_std_dev) == 0) return {Factor::Kind::zero, nullptr};
    auto decay = std::make_unique<Interval>(bits);
    gaussian_of(*decay, d, profile.lateral_std_dev, bits);
    return {Factor::Kind::interval, std::move(decay)};
  }
  const Rational s = abs(x - profile.position);
  auto shape = std::make_unique<Interval>(bits);
  if (profile.shape == Profile_shape::gaussian) {
    if (profile.std_dev) {
      gaussian_of(*shape, s, *profile.std_dev, bits);
    } else {
      // value = c exp(-depth^2 / (2 sigma^2)) gives s^2 / (2 sigma^2) = (s / depth)^2 ln(c / value).
      Interval log_ratio(bits);
      set(log_ratio, profile.concentration / *profile.value);
      mpfr_log(log_ratio.lo.get(), log_ratio.lo.get(), MPFR_RNDD);
      mpfr_log(log_ratio.hi.get(), log_ratio.hi.get(), MPFR_RNDU);
      const Rational r = s * s / (*profile.depth * *profile.depth);
      Interval t(bits);
      mpfr_mul_q(t.lo.get(), log_ratio.lo.get(), r.get_mpq_t(), MPFR_RNDD);
      mpfr_mul_q(t.hi.get(), log_ratio.hi.get(), r.get_mpq_t(), MPFR_RNDU);
      exp_of_negative(*shape, t, bits);
    }
  } else {  // erfc
    Interval u(bits);
    set(u, s / *profile.length);
    mpfr_erfc(shape->lo.get(), u.hi.get(), MPFR_RNDD);  // erfc decreases
    mpfr_erfc(shape->hi.get(), u.lo.get(), MPFR_RNDU);
  }
  return {Factor::Kind::interval, std::move(shape)};
}

// One profile's contribution at p (non-negative), or false when it is exactly zero there: the product
// of its factors along the lateral axes, then along its own, then the concentration. `factor_of(axis,
// x)` gives profile_factor's value (computed or cached: the same product either way).
template <class Factor_of>
bool profile_value(Interval& out, const Doping_profile& profile, const Rational_point& p, const Factor_of& factor_of) {
  mpfr_set_ui(out.lo.get(), 1, MPFR_RNDN);
  mpfr_set_ui(out.hi.get(), 1, MPFR_RNDN);
  const auto multiply = [&](int axis) {
    const Factor& f = factor_of(axis, p[static_cast<std::size_t>(axis)]);
    if (f.kind == Factor::Kind::interval) multiply_non_negative(out, *f.value);
    return f.kind != Factor::Kind::zero;
  };
  for (int axis = 0; axis < 3; ++axis)
    if ((axis != profile.axis || profile.shape == Profile_shape::constant) && !multiply(axis)) return false;
  if (profile.shape != Profile_shape::constant) multiply(profile.axis);
  mpfr_mul_q(out.lo.get(), out.lo.get(), profile.concentration.get_mpq_t(), MPFR_RNDD);
  mpfr_mul_q(out.hi.get(), out.hi.get(), profile.concentration.get_mpq_t(), MPFR_RNDU);
  return true;
}

bool profile_value(Interval& out, const Doping_profile& profile, const Rational_point& p, int bits) {
  Factor f;
  return profile_value(out, profile, p, [&](int axis, const Rational& x) -> const Factor& {
    f = profile_factor(profile, axis, x, bits);
    return f;
  });
}

// The sum of the profiles' contributions, donors minus acceptors; `value(term, profile)` is
// profile_value at p.
template <class Value>
void net_doping_of(Interval& n, const std::vector<const Doping_profile*>& profiles, int bits, const Value& value) {
  mpfr_set_zero(n.lo.get(), 1);
  mpfr_set_zero(n.hi.get(), 1);
  Interval term(bits);
  for (const auto* profile : profiles) {
    if (!value(term, *profile)) continue;
    if (profile->type == Dopant_type::donor) {
      mpfr_add(n.lo.get(), n.lo.get(), term.lo.get(), MPFR_RNDD);
      mpfr_add(n.hi.get(), n.hi.get(), term.hi.get(), MPFR_RNDU);
    } else {
      mpfr_sub(n.lo.get(), n.lo.get(), term.hi.get(), MPFR_RNDD);
      mpfr_sub(n.hi.get(), n.hi.get(), term.lo.get(), MPFR_RNDU);
    }
  }
}

void net_doping_of(Interval& n, const std::vector<const Doping_profile*>& profiles, const Rational_point& p, int bits) {
  net_doping_of(n, profiles, bits, [&](Interval& term, const Doping_profile& profile) { return profile_value(term, profile, p, bits); });
}

// The reported double of a 128-bit enclosure: its midpoint, rounded once more (reports only).
double midpoint(const Interval& n) {
  Real mid(128);
  mpfr_add(mid.get(), n.lo.get(), n.hi.get(), MPFR_RNDN);
  mpfr_div_2ui(mid.get(), mid.get(), 1, MPFR_RNDN);
  return mpfr_get_d(mid.get(), MPFR_RNDN);
}

void asinh_of(Interval& a, const std::vector<const Doping_profile*>& profiles, const Rational& n_i, const Rational_point& p, int bits) {
  net_doping_of(a, profiles, p, bits);
  const Rational twice_n_i = 2 * n_i;
  mpfr_div_q(a.lo.get(), a.lo.get(), twice_n_i.get_mpq_t(), MPFR_RNDD);
  mpfr_div_q(a.hi.get(), a.hi.get(), twice_n_i.get_mpq_t(), MPFR_RNDU);
  mpfr_asinh(a.lo.get(), a.lo.get(), MPFR_RNDD);
  mpfr_asinh(a.hi.get(), a.hi.get(), MPFR_RNDU);
}

// Whether |ap - aq| > limit: true, false, or nullopt when the intervals do not decide.
std::optional<bool> decide(const Interval& ap, const Interval& aq, const Rational& limit, int bits) {
  Interval d(bits), l(bits);
  mpfr_sub(d.lo.get(), ap.lo.get(), aq.hi.get(), MPFR_RNDD);
  mpfr_sub(d.hi.get(), ap.hi.get(), aq.lo.get(), MPFR_RNDU);
  set(l, limit);
  Real minus(bits);
  mpfr_neg(minus.get(), l.hi.get(), MPFR_RNDN);
  if (mpfr_greater_p(d.lo.get(), l.hi.get()) || mpfr_less_p(d.hi.get(), minus.get())) return true;
  mpfr_neg(minus.get(), l.lo.get(), MPFR_RNDN);
  if (mpfr_lessequal_p(d.hi.get(), l.lo.get()) && mpfr_greaterequal_p(d.lo.get(), minus.get())) return false;
  return std::nullopt;
}

Enclosure to_doubles(const Interval& x) {
  return {mpfr_get_d(x.lo.get(), MPFR_RNDD), mpfr_get_d(x.hi.get(), MPFR_RNDU)};
}

}  // namespace

Doping_field::Doping_field(std::vector<Doping_profile> profiles, Rational intrinsic_density,
                           const std::vector<std::string>& region_names)
    : profiles_(std::move(profiles)), intrinsic_density_(std::move(intrinsic_density)) {
  if (sgn(intrinsic_density_) <= 0) throw Input_error("the intrinsic density must be positive");
  for (const auto& p : profiles_) {
    const bool valid = sgn(p.concentration) > 0 && p.axis >= 0 && p.axis < 3 && sgn(p.lateral_std_dev) >= 0 &&
                       (p.shape != Profile_shape::gaussian || (p.std_dev && sgn(*p.std_dev) > 0) ||
                        (p.depth && p.value && sgn(*p.depth) > 0 && sgn(*p.value) > 0 && *p.value < p.concentration)) &&
                       (p.shape != Profile_shape::erfc || (p.length && sgn(*p.length) > 0)) &&
                       (!p.window_min || !p.window_max || (*p.window_min)[0] < (*p.window_max)[0]) &&
                       (!p.window_min || !p.window_max || (*p.window_min)[1] < (*p.window_max)[1]) &&
                       (!p.window_min || !p.window_max || (*p.window_min)[2] < (*p.window_max)[2]);
    if (!valid) throw Input_error("invalid doping profile '" + p.name + "'");
    for (const auto& r : p.regions)
      if (std::find(region_names.begin(), region_names.end(), r) == region_names.end())
        throw Input_error("doping profile '" + p.name + "' names an unknown region '" + r + "'");
  }
  profiles_of_class_.emplace_back();  // class 0: no profile
  for (const auto& name : region_names) {
    std::vector<const Doping_profile*> applying;
    for (const auto& p : profiles_)
      if (p.regions.empty() || std::find(p.regions.begin(), p.regions.end(), name) != p.regions.end()) applying.push_back(&p);
    const auto it = std::find(profiles_of_class_.begin(), profiles_of_class_.end(), applying);
    class_of_region_.push_back(static_cast<std::uint32_t>(it - profiles_of_class_.begin()));
    if (it == profiles_of_class_.end()) profiles_of_class_.push_back(std::move(applying));
  }
  for (const auto& applying : profiles_of_class_) {
    std::vector<Profile_in_doubles> doubles;
    for (const auto* p : applying)
      if (const auto d = in_doubles(*p)) doubles.push_back(*d);
    doubles_of_class_.push_back(doubles.size() == applying.size() ? std::optional(std::move(doubles)) : std::nullopt);
  }
  twice_intrinsic_density_ = enclosure_in_doubles(2 * intrinsic_density_);
}

std::uint32_t Doping_field::doping_class(std::uint32_t region) const {
  if (region >= class_of_region_.size()) throw std::out_of_range("Doping_field: no region " + std::to_string(region));
  return class_of_region_[region];
}

const std::vector<const Doping_profile*>& Doping_field::profiles_of(std::uint32_t region) const {
  return profiles_of_class_[doping_class(region)];
}

Enclosure Doping_field::net_doping_enclosure(const Rational_point& p, std::uint32_t region, int bits) const {
  Interval n(bits);
  net_doping_of(n, profiles_of(region), p, bits);
  return to_doubles(n);
}

std::optional<double> Doping_field::net_doping_in_doubles(const Rational_point& p, std::uint32_t region) const {
  Enclosed_point box;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto e = enclosure_in_doubles(p[k]);
    if (!e) return std::nullopt;
    box[k] = *e;
  }
  // The midpoint is within half the enclosure's width of the value: used where that is at most 2^-49
  // of the value, that is, not where donors and acceptors nearly cancel.
  if (const auto e = net_doping_enclosure_in_doubles(box, region))
    if (e->hi - e->lo <= 0x1p-48 * std::max(std::fabs(e->lo), std::fabs(e->hi))) return e->lo / 2 + e->hi / 2;
  return std::nullopt;
}

double Doping_field::net_doping(const Rational_point& p, std::uint32_t region) const {
  if (const auto d = net_doping_in_doubles(p, region)) return *d;
  Interval n(128);
  net_doping_of(n, profiles_of(region), p, 128);
  return midpoint(n);
}

std::vector<double> Doping_field::net_doping(std::span<const Rational_point> points, std::span<const std::uint32_t> regions,
                                             unsigned threads) const {
  if (points.size() != regions.size()) throw std::invalid_argument("Doping_field::net_doping: one region per point");
  const auto chunks = parallel::parallel_chunks<std::vector<double>>(points.size(), threads, [&](std::size_t begin, std::size_t end) {
    // The 128-bit factors of this chunk's points, by profile, axis and coordinate.
    std::map<std::tuple<const Doping_profile*, int, Rational>, Factor> factors;
    std::vector<double> values;
    for (std::size_t i = begin; i < end; ++i) {
      if (regions[i] == no_region) {
        values.push_back(0);
        continue;
      }
      if (const auto d = net_doping_in_doubles(points[i], regions[i])) {
        values.push_back(*d);
        continue;
      }
      Interval n(128);
      net_doping_of(n, profiles_of(regions[i]), 128, [&](Interval& term, const Doping_profile& profile) {
        return profile_value(term, profile, points[i], [&](int axis, const Rational& x) -> const Factor& {
          auto [it, added] = factors.try_emplace(std::tuple(&profile, axis, x));
          if (added) it->second = profile_factor(profile, axis, x, 128);
          return it->second;
        });
      });
      values.push_back(midpoint(n));
    }
    return values;
  });
  std::vector<double> values;
  values.reserve(points.size());
  for (const auto& chunk : chunks) values.insert(values.end(), chunk.begin(), chunk.end());
  return values;
}

Enclosure Doping_field::asinh_enclosure(const Rational_point& p, std::uint32_t region, int bits) const {
  Interval a(bits);
  asinh_of(a, profiles_of(region), intrinsic_density_, p, bits);
  return to_doubles(a);
}

std::optional<bool> Doping_field::asinh_difference_decided(Enclosure ap, Enclosure aq, const Rational& limit) {
  {
    // In doubles first: a difference rounded to nearest is within half an ulp, so one ulp outwards
    // bounds it (the enclosures are finite: asinh of a finite doping is below 2^10 in magnitude);
    // mpq's get_d truncates, so one ulp on both sides bounds the limit.
    constexpr double inf = std::numeric_limits<double>::infinity();
    const double d_lo = std::nextafter(ap.lo - aq.hi, -inf), d_hi = std::nextafter(ap.hi - aq.lo, inf);
    const double approximate_limit = limit.get_d();
    const double l_lo = std::nextafter(approximate_limit, -inf), l_hi = std::nextafter(approximate_limit, inf);
    if (d_lo > l_hi || d_hi < -l_hi) return true;
    if (d_hi <= l_lo && d_lo >= -l_lo) return false;
  }
  {
    Interval a(64), b(64);  // doubles convert exactly at 64 bits
    mpfr_set_d(a.lo.get(), ap.lo, MPFR_RNDD);
    mpfr_set_d(a.hi.get(), ap.hi, MPFR_RNDU);
    mpfr_set_d(b.lo.get(), aq.lo, MPFR_RNDD);
    mpfr_set_d(b.hi.get(), aq.hi, MPFR_RNDU);
    return decide(a, b, limit, 64);
  }
}

bool Doping_field::asinh_difference_exceeds(const Rational_point& p, const Rational_point& q, std::uint32_t region,
                                            Enclosure ap, Enclosure aq, const Rational& limit, std::size_t* ties) const {
  if (const auto answer = asinh_difference_decided(ap, aq, limit)) return *answer;
  const auto& profiles = profiles_of(region);
  for (const int bits : {256, 1024, 4096}) {
    Interval a(bits), b(bits);
    asinh_of(a, profiles, intrinsic_density_, p, bits);
    asinh_of(b, profiles, intrinsic_density_, q, bits);
    if (const auto answer = decide(a, b, limit, bits)) return *answer;
  }
  if (ties != nullptr) ++*ties;
  return false;
}

}  // namespace metree::forest
