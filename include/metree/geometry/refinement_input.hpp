#pragma once
// Algorithm 1's Read_Refinement_and_Doping_Data: the [refinement] and [[doping]] tables of a device file
// as plain, exact data (docs/refinement.md lists every key). The forest stage evaluates them
// (forest/criteria.hpp); this header only says what the user wrote.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "metree/geometry/device.hpp"
#include "metree/kernel/number.hpp"

namespace metree::geometry {

/// Per-axis lengths in micrometres; an axis left out is unlimited.
using Axis_lengths = std::array<std::optional<Rational>, 3>;

/// Size limits: split across axis k while longer than max_size[k], never into halves shorter than
/// min_size[k].
struct Size_limits {
  Axis_lengths max_size;
  Axis_lengths min_size;
  friend bool operator==(const Size_limits&, const Size_limits&) = default;
};

/// [[refinement.box]]: limits that apply to the leaves overlapping a box (in a volume) and/or lying in a
/// region. At least one of the box and the region is given.
struct Refinement_box {
  Source_location location;
  std::optional<Rational_point> min, max;
  std::optional<std::string> region;
  Size_limits limits;
  friend bool operator==(const Refinement_box&, const Refinement_box&) = default;
};

/// [[refinement.interface]]: near the interface of two regions, a size limit along the interface's
/// normal (the axes in which its normal has a non-zero component).
struct Interface_refinement {
  Source_location location;
  std::array<std::string, 2> regions;
  Rational distance;  // leaves within this distance (max-norm) of the interface
  Rational max_size;  // along the normal
  friend bool operator==(const Interface_refinement&, const Interface_refinement&) = default;
};

/// [[refinement.field]]: an a-posteriori field sampled at points (a CSV file `x,y,z,value`), refined like
/// doping: split across k where the values at the ends of an element edge along k differ by more than
/// max_difference (exactly; transform the values before writing them when a logarithmic scale is wanted).
struct Field_refinement {
  Source_location location;
  std::string csv_path;  // relative paths are relative to the device file's directory
  Rational max_difference;
  friend bool operator==(const Field_refinement&, const Field_refinement&) = default;
};

struct Refinement_input {
  Size_limits limits;
  /// The deepest refinement per axis (levels below a macro-element); reaching it while a criterion still
  /// asks for a split is an error (Limit_error).
  std::optional<int> max_depth;
  /// The most points of the forest (Limit_error beyond).
  std::optional<std::uint64_t> max_points;
  /// Refine across k where |asinh(N(p) / (2 n_i)) - asinh(N(q) / (2 n_i))| exceeds this over an element
  /// edge pq along k (MaxTransDiff); N the net doping. No doping criterion when absent.
  std::optional<Rational> max_asinh_difference;
  /// n_i in cm^-3 for the asinh transform.
  Rational intrinsic_density = Rational(10'000'000'000);
  std::vector<Refinement_box> boxes;
  std::vector<Interface_refinement> interfaces;
  std::vector<Field_refinement> fields;
  friend bool operator==(const Refinement_input&, const Refinement_input&) = default;
};

enum class Dopant_type { donor, acceptor };
enum class Profile_shape { constant, gaussian, erfc };

/// One [[doping]] profile. Along `axis` the profile is, with s = |x_axis - position|:
///   constant  concentration
///   gaussian  concentration * exp(-s^2 / (2 std_dev^2)), std_dev given, or derived from `depth` and
///             `value`: the profile equals `value` at s = depth
///   erfc      concentration * erfc(s / length)
/// inside the window's lateral extent (the two other axes) and for x_axis within the window's extent
/// along the axis; outside the window, in each lateral axis and (for constant profiles) along the
/// axis, it decays as exp(-d^2 / (2 lateral_std_dev^2)) with d the distance to the window (abruptly when
/// lateral_std_dev is 0). Gaussian and erfc profiles are not cut along their axis.
struct Doping_profile {
  Source_location location;
  std::string name;  // optional, for messages
  Dopant_type type = Dopant_type::donor;
  Profile_shape shape = Profile_shape::constant;
  Rational concentration;  // cm^-3, > 0
  int axis = 2;
  Rational position;
  std::optional<Rational> std_dev;  // gaussian
  std::optional<Rational> depth;    // gaussian: with value instead of std_dev
  std::optional<Rational> value;
  std::optional<Rational> length;   // erfc
  /// The window; absent coordinates are unbounded (the whole device).
  std::optional<Rational_point> window_min, window_max;
  Rational lateral_std_dev;  // 0: abrupt
  /// The regions in which the profile applies (names); all regions when empty. Doping in an oxide is
  /// usually left out this way, and the net doping may then jump at an interface.
  std::vector<std::string> regions;
  friend bool operator==(const Doping_profile&, const Doping_profile&) = default;
};

/// What a device file says about refinement and doping.
struct Refinement_and_doping {
  Refinement_input refinement;
  std::vector<Doping_profile> doping;
  friend bool operator==(const Refinement_and_doping&, const Refinement_and_doping&) = default;
};

/// Reads the [refinement] and [[doping]] tables of a device file's TOML text (the rest of the file is
/// read_device_toml's); `device` is that file's device, whose region names the tables may use.
/// \throws Device_error with every diagnostic found (codes E08xx for refinement, E09xx for doping).
Refinement_and_doping read_refinement_toml(std::string_view text, const std::string& file_name, const Device& device);

/// The same for the text of any device file: a `.toml` file as above; a TetGen `.poly` file has neither
/// table (the result is empty).
Refinement_and_doping read_refinement(std::string_view text, const std::string& file_name, const Device& device);

/// read_refinement on the contents of a file. \throws Device_error (E0110) when it cannot be read.
Refinement_and_doping read_refinement_file(const std::string& path, const Device& device);

}  // namespace metree::geometry
