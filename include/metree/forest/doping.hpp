#pragma once
// Net doping N = N_D - N_A from analytic profiles (geometry/refinement_input.hpp, docs/refinement.md)
// and the doping criterion of Section 4.3: refine across axis k where
// |asinh(N(p) / (2 n_i)) - asinh(N(q) / (2 n_i))| exceeds a limit over an element edge pq along k.
//
// The profiles are transcendental (exp, erfc, asinh), so the criterion cannot be decided with rationals.
// It is decided with certified enclosures instead: every function is evaluated with MPFR, correctly
// rounded downwards and upwards, so the true value lies in the computed interval on every machine, and
// the comparison is repeated with more bits until the interval lies on one side of the limit. Only when
// even 4096 bits do not decide (|A(p) - A(q)| agrees with the limit to some 1200 digits, in practice
// when it equals the limit) is the outcome "not exceeded" by convention, and counted.
// Results are therefore identical on every platform, unlike libm's exp.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "metree/geometry/refinement_input.hpp"

namespace metree::forest {

/// An interval of doubles that certainly contains a real value.
struct Enclosure {
  double lo = 0, hi = 0;
};
/// A box of doubles that certainly contains a point: an enclosure per axis.
using Enclosed_point = std::array<Enclosure, 3>;
/// The doubles next to q on both sides (q itself when it is one); nothing when |q| is beyond them.
std::optional<Enclosure> enclosure_in_doubles(const Rational& q);

class Doping_field {
 public:
  Doping_field() = default;
  /// `region_names` are the device's regions in order; a profile's `regions` name some of them.
  /// \throws Input_error for an invalid profile (what read_refinement_toml refuses) or region name.
  Doping_field(std::vector<geometry::Doping_profile> profiles, Rational intrinsic_density, const std::vector<std::string>& region_names);

  bool empty() const { return profiles_.empty(); }
  const std::vector<geometry::Doping_profile>& profiles() const { return profiles_; }
  const Rational& intrinsic_density() const { return intrinsic_density_; }

  /// Regions in which the same profiles apply share a class: the doping at a point depends only on the
  /// point and the class (callers key caches by both). 0 for a region with no profile.
  std::uint32_t doping_class(std::uint32_t region) const;

  /// The net doping at p in region `region`, in cm^-3, for reports: the midpoint of the enclosure in
  /// doubles where that is at most 2^-48 of the value wide, else (donors and acceptors nearly cancel, or
  /// doubles cannot bound it) of a 128-bit enclosure. The same on every machine.
  double net_doping(const Rational_point& p, std::uint32_t region) const;
  /// The region of a point in no region, for the net_doping of many points: its value is 0.
  static constexpr std::uint32_t no_region = ~std::uint32_t{0};
  /// net_doping at each of `points`, in regions[i] (0 for no_region), on `threads` threads: the same values. Where the
  /// doubles do not suffice, a profile's 128-bit factor along one axis (a decay outside its window, its
  /// shape) is computed once per coordinate for each chunk of points: a grid's points share them.
  /// \throws std::invalid_argument when the spans differ in length
  std::vector<double> net_doping(std::span<const Rational_point> points, std::span<const std::uint32_t> regions, unsigned threads) const;
  /// An enclosure of the net doping at p computed with `bits` bits of precision.
  Enclosure net_doping_enclosure(const Rational_point& p, std::uint32_t region, int bits = 64) const;
  /// An enclosure of A(p) = asinh(N(p) / (2 n_i)) computed with `bits` bits.
  Enclosure asinh_enclosure(const Rational_point& p, std::uint32_t region, int bits = 64) const;
  /// An enclosure of A at every point of the box p, in double interval arithmetic
  /// (kernel/elementary_enclosures.hpp: IEEE operations rounded outwards only, so the same on every
  /// machine), a few ulps wide; nothing where doubles cannot bound it (an erfc profile, a constant or
  /// a value beyond their range, the edge of an abrupt window inside the box): take asinh_enclosure then.
  std::optional<Enclosure> asinh_enclosure_in_doubles(const Enclosed_point& p, std::uint32_t region) const;
  /// The same for the net doping N.
  std::optional<Enclosure> net_doping_enclosure_in_doubles(const Enclosed_point& p, std::uint32_t region) const;

  /// Whether |A(p) - A(q)| > limit (limit > 0), decided from the two enclosures alone (in doubles, then
  /// at 64 bits), or nothing when they do not decide: the usual case needs neither point.
  static std::optional<bool> asinh_difference_decided(Enclosure ap, Enclosure aq, const Rational& limit);
  /// Whether |A(p) - A(q)| > limit (limit > 0) in region `region`, certainly; `ap` and `aq` are
  /// asinh_enclosure(p) and asinh_enclosure(q) (callers cache them). Refines the precision when they
  /// do not decide. Adds 1 to `*ties` when even 4096 bits do not decide (the answer is then false).
  bool asinh_difference_exceeds(const Rational_point& p, const Rational_point& q, std::uint32_t region, Enclosure ap,
                                Enclosure aq, const Rational& limit, std::size_t* ties = nullptr) const;

 private:
  const std::vector<const geometry::Doping_profile*>& profiles_of(std::uint32_t region) const;
  /// net_doping from the enclosure in doubles, where it is narrow enough.
  std::optional<double> net_doping_in_doubles(const Rational_point& p, std::uint32_t region) const;

  std::vector<geometry::Doping_profile> profiles_;
  Rational intrinsic_density_{1};
  std::vector<std::uint32_t> class_of_region_;
  std::vector<std::vector<const geometry::Doping_profile*>> profiles_of_class_;  // class 0: none

  /// A profile's constants as enclosures, for asinh_enclosure_in_doubles (doping_in_doubles.cpp).
  struct Profile_in_doubles {
    bool acceptor = false;
    geometry::Profile_shape shape = geometry::Profile_shape::constant;
    int axis = 2;
    Enclosure concentration, position;
    Enclosure shape_rate;    // exp(-rate s^2): 1 / (2 std_dev^2), or ln(concentration / value) / depth^2
    Enclosure lateral_rate;  // 1 / (2 lateral_std_dev^2); unused when abrupt
    bool abrupt = false;     // lateral_std_dev = 0
    std::array<std::optional<Enclosure>, 3> window_min, window_max;
  };
  static std::optional<Profile_in_doubles> in_doubles(const geometry::Doping_profile& profile);
  /// Per class, its profiles in doubles; nothing when one of them cannot be (then MPFR only).
  std::vector<std::optional<std::vector<Profile_in_doubles>>> doubles_of_class_;
  std::optional<Enclosure> twice_intrinsic_density_;
};

}  // namespace metree::forest
