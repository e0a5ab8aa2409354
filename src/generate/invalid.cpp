// make_invalid: one class of bad input in a generated device (metree/generate.hpp).
#include <algorithm>
#include <stdexcept>

#include "metree/generate.hpp"
#include "metree/kernel/errors.hpp"
#include "splitmix64.hpp"

namespace metree::generate {
namespace {

struct Class_entry {
  Invalid_class value;
  const char* name;
  const char* code;
};

constexpr Class_entry invalid_classes[] = {
    {Invalid_class::overlap, "overlap", "E0501"},
    {Invalid_class::open, "open", "E0406"},
    {Invalid_class::non_planar, "non-planar", "E0404"},
    {Invalid_class::flipped_face, "flipped-face", "E0409"},
    {Invalid_class::repeated_vertex, "repeated-vertex", "E0403"},
};

const Class_entry& entry_of(Invalid_class c) {
  for (const Class_entry& e : invalid_classes)
    if (e.value == c) return e;
  throw std::invalid_argument("generate: unknown invalid class");
}

/// The region the fault goes into: the same for the same seed, any region of the device.
std::size_t region_for(std::uint64_t seed, std::size_t regions) {
  return static_cast<std::size_t>(detail::Splitmix64(seed).next() % regions);
}

geometry::Polyhedron_shape as_polyhedron(const geometry::Region_shape& shape) {
  geometry::Region_polyhedron p = geometry::boundary(shape);
  return geometry::Polyhedron_shape{std::move(p.vertices), std::move(p.faces)};
}

/// A copy of the region moved by half its extent along x, so that it overlaps the region in a volume.
geometry::Region overlapping_copy(const geometry::Region& region, const geometry::Polyhedron_shape& p) {
  Rational low = p.vertices.front()[0], high = low;
  for (const Rational_point& v : p.vertices) {
    low = std::min(low, v[0]);
    high = std::max(high, v[0]);
  }
  geometry::Polyhedron_shape moved = p;
  const Rational shift = (high - low) / 2;
  for (Rational_point& v : moved.vertices) v[0] += shift;
  return geometry::Region{region.name + "_overlap", region.material, std::move(moved), region.location};
}

/// Moves the first vertex of the first face with four or more corners off that face's plane, along the
/// plane's normal scaled so that no coordinate moves by more than 1/4 (a multiple of 1/4 stays exact).
void move_off_plane(geometry::Polyhedron_shape& p) {
  const auto face = std::find_if(p.faces.begin(), p.faces.end(), [](const std::vector<int>& f) { return f.size() >= 4; });
  if (face == p.faces.end()) throw std::logic_error("generate: a region without a face of four corners");
  const Rational_point& a = p.vertices[static_cast<std::size_t>((*face)[0])];
  const Rational_point& b = p.vertices[static_cast<std::size_t>((*face)[1])];
  const Rational_point& c = p.vertices[static_cast<std::size_t>((*face)[2])];
  const std::array<Rational, 3> u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const std::array<Rational, 3> normal{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  Rational largest = 0;
  for (const Rational& n : normal) largest = std::max(largest, Rational(abs(n)));
  Rational_point& moved = p.vertices[static_cast<std::size_t>((*face)[0])];
  for (std::size_t k = 0; k < 3; ++k) {
    // Rounded to quarters, so that the coordinates stay short decimals for every writer.
    const Rational step = normal[k] / (4 * largest);
    moved[k] += step == 0 ? Rational(0) : Rational(sgn(step), 4);
  }
}

}  // namespace

std::string to_string(Invalid_class c) { return entry_of(c).name; }

std::string expected_code(Invalid_class c) { return entry_of(c).code; }

Invalid_class parse_invalid_class(std::string_view name) {
  std::string names;
  for (const Class_entry& e : invalid_classes) {
    if (name == e.name) return e.value;
    names += std::string(names.empty() ? "" : ", ") + e.name;
  }
  throw Input_error("unknown invalid class '" + std::string(name) + "': expected one of " + names);
}

geometry::Device make_invalid(geometry::Device device, Invalid_class c, std::uint64_t seed) {
  const std::size_t r = region_for(seed, device.regions.size());
  geometry::Region& region = device.regions[r];
  geometry::Polyhedron_shape p = as_polyhedron(region.shape);
  switch (c) {
    case Invalid_class::overlap:
      device.regions.push_back(overlapping_copy(region, p));
      return device;
    case Invalid_class::open:
      p.faces.pop_back();
      break;
    case Invalid_class::non_planar:
      move_off_plane(p);
      break;
    case Invalid_class::flipped_face:
      std::reverse(p.faces.front().begin(), p.faces.front().end());
      break;
    case Invalid_class::repeated_vertex:
      p.faces.front()[1] = p.faces.front()[0];
      break;
  }
  region.shape = std::move(p);
  return device;
}

}  // namespace metree::generate
