#pragma once
// Random valid devices from a seed, for fuzzing other mesh generators (docs/generate.md), and the same
// device written as metree's TOML, a TetGen .poly and a Gmsh .geo.
//
// A generated device is a row of slots along x, all with the same y and z extent, so that two
// neighbouring slots meet in one whole rectangle. Each slot holds one piece of one feature: a box, a
// block cut by a vertical diagonal plane into two triangular prisms (extrusions), a block cut by a
// slanted plane into a trapezoid and a triangle extruded along y (slanted), or a box with a pyramid on
// its top face (pyramids); or one region of such a piece, or nothing (a gap). Every region is convex and
// every face shared by two regions is a face of both, with the same corners: the facets conform.
// Last the device is turned by a permutation of the axes and moved by a translation. Coordinates are
// multiples of 1/4. Determinism: the only source of randomness is splitmix64 on the
// seed, used through integer arithmetic alone.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "metree/geometry/device.hpp"
#include "metree/geometry/refinement_input.hpp"

namespace metree::generate {

enum class Feature { boxes, extrusions, slanted, pyramids };

/// Every feature, in the order of the enum: the default of Generate_options::features.
inline const std::vector<Feature> all_features{Feature::boxes, Feature::extrusions, Feature::slanted, Feature::pyramids};

/// The most regions a generated device has (validation takes at most geometry::max_device_regions).
inline constexpr int max_generated_regions = 200;

struct Generate_options {
  std::uint64_t seed = 0;
  int regions = 3;  // 1 .. max_generated_regions
  std::vector<Feature> features = all_features;  // not empty; repetitions do not matter
};

/// "boxes", "extrusions", "slanted", "pyramids".
std::string to_string(Feature feature);
/// The feature of that name. \throws Input_error naming the text and the four names.
Feature parse_feature(std::string_view name);

/// A device of exactly options.regions regions named r0, r1, ..., that passes geometry::validate_device
/// and geometry::fit_device; the same for the same options on every platform.
/// \throws Input_error when regions is out of range or features is empty.
geometry::Device generate_device(const Generate_options& options);

/// The command line that makes this device: "metree generate --seed N --regions K --features ...".
std::string command_line(const Generate_options& options);

/// A whole device file: the device (regions and contacts) and what its [refinement] and [[doping]]
/// tables say.
struct Device_file {
  geometry::Device device;
  geometry::Refinement_and_doping refinement;
  friend bool operator==(const Device_file&, const Device_file&) = default;
};

/// The whole file as metree's TOML (docs/geometry.md, docs/refinement.md); `comment` (one line) is
/// written as its first line. Every number is exact: a short decimal where it has one, "p/q" otherwise.
/// Read back (read_device_toml, read_refinement_toml) it gives the same device, refinement and doping.
/// \throws std::logic_error for size limits given for some axes only, which no reader returns.
std::string write_device_file_toml(const Device_file& file, std::string_view comment);

/// write_device_file_toml of the device alone (no refinement, no doping).
std::string write_device_toml(const geometry::Device& device, std::string_view comment);

/// The device as a TetGen .poly: every region face once (facet marker 1 on the boundary, 2 between two
/// regions), one region point per region with attribute index + 1. Faces shared by two regions must have
/// the same corners in both and every region must be convex (the region point is its vertex centroid,
/// rounded to 1/1000), as in generated devices.
/// \throws std::logic_error when a coordinate is no finite decimal or a rounded region point is not
///         strictly inside its region. Faces that do not conform are written as they are (that is how
///         `--invalid overlap` makes its input); detail::require_conforming_faces checks them.
std::string write_device_poly(const geometry::Device& device, std::string_view comment);

/// The device as a Gmsh .geo for the built-in kernel: Point, Line, Curve Loop, Plane Surface (each shared
/// face once), one Surface Loop and Volume per region and Physical Volume("NAME", index + 1).
/// The same preconditions as write_device_poly.
std::string write_device_geo(const geometry::Device& device, std::string_view comment);

/// The device as `format`: "toml" (write_device_toml), "poly" (write_device_poly) or "geo"
/// (write_device_geo), with their preconditions. \throws std::invalid_argument for another format.
std::string write_device(const geometry::Device& device, std::string_view format, std::string_view comment);
/// The exact text of a rational with a finite decimal expansion ("3.25", "-0.5", "2").
/// \throws std::logic_error for another rational (1/3).
std::string exact_decimal(const Rational& value);

// --- Invalid devices (metree generate --invalid) ------------------------------------------------------

/// The classes of bad input that metree refuses and `--invalid` makes: a region that overlaps another
/// in a volume (E0501), a polyhedron with a face missing (E0406), a face whose corners are not in one
/// plane (E0404), a face turned inward (E0409), a face that uses a vertex twice (E0403).
enum class Invalid_class { overlap, open, non_planar, flipped_face, repeated_vertex };

inline const std::vector<Invalid_class> all_invalid_classes{Invalid_class::overlap, Invalid_class::open, Invalid_class::non_planar,
                                                            Invalid_class::flipped_face, Invalid_class::repeated_vertex};

/// "overlap", "open", "non-planar", "flipped-face", "repeated-vertex".
std::string to_string(Invalid_class c);
/// The class of that name. \throws Input_error naming the text and the five names.
Invalid_class parse_invalid_class(std::string_view name);
/// The error code validate_device gives for the class ("E0501", ...).
std::string expected_code(Invalid_class c);

/// The device with one fault of class `c` in one region (chosen by `seed`), which is rewritten as a
/// polyhedron; for an overlap, a copy of that region moved by half its x extent is added. The result
/// fails geometry::validate_device with expected_code(c) among its diagnostics. Coordinates stay
/// multiples of 1/4.
geometry::Device make_invalid(geometry::Device device, Invalid_class c, std::uint64_t seed);

// --- Shrinking (metree shrink) -------------------------------------------------------------------------

/// What shrinking removed, and how often it asked.
struct Shrink_counts {
  int runs = 0;                  // calls of still_fails
  int regions_removed = 0;
  int entries_removed = 0;       // contacts, refinement boxes, interfaces, fields and doping profiles
  int vertices_removed = 0;
  int coordinates_rounded = 0;   // distinct (axis, value) pairs of the regions' shapes replaced by rounder ones
};

/// The entries of a file other than its regions: contacts, refinement boxes, interfaces, fields and
/// doping profiles (what step 2 of shrink_device_file drops).
std::size_t entry_count(const Device_file& file);

/// The smallest device file found on which `still_fails` holds, by four steps repeated until none
/// changes anything (docs/generate.md, "Shrinking"):
///   1. regions, by delta debugging (Zeller's ddmin: drop halves, then quarters, ..., then single
///      regions); what names a dropped region goes with it (a refinement box in it, an interface of
///      it, its name in a doping profile's list, and the profile when no region of its list is left);
///   2. the other entries (contacts, refinement boxes, interfaces, fields, doping profiles), by ddmin;
///   3. vertices: one corner of an extruded polygon, or of a polyhedron (which becomes the convex
///      hull of the others), at a time;
///   4. coordinates: each distinct value of one axis in the regions' shapes, everywhere at once, by
///      the roundest value with fewer decimals (an integer, then one decimal, ...) that still fails.
/// Only candidates that metree accepts (written as TOML, they read back through read_device_toml and
/// read_refinement_toml) are offered to `still_fails`; regions and entries keep their order.
/// \pre still_fails(file)
Device_file shrink_device_file(const Device_file& file, const std::function<bool(const Device_file&)>& still_fails,
                               Shrink_counts* counts = nullptr);

/// shrink_device_file of a device without refinement and doping. `tries` counts the calls of
/// `still_fails`. \pre still_fails(device)
geometry::Device shrink_device(const geometry::Device& device, const std::function<bool(const geometry::Device&)>& still_fails,
                               int* tries = nullptr);

}  // namespace metree::generate
