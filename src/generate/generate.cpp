// generate_device: a row of slots along x, each holding one piece of a feature (metree/generate.hpp).
#include <algorithm>
#include <array>
#include <iterator>
#include <sstream>
#include <utility>

#include "metree/generate.hpp"
#include "splitmix64.hpp"
#include "metree/kernel/errors.hpp"

namespace metree::generate {
namespace {

using detail::Splitmix64;

using geometry::Box_shape;
using geometry::Extrusion_shape;
using geometry::Polyhedron_shape;
using geometry::Region_shape;

const char* const materials[] = {"Silicon", "Oxide", "Nitride", "Polysilicon", "Aluminum"};

/// n / 4 in lowest terms (gmpxx's two-argument constructor does not reduce).
Rational quarters(int n) {
  Rational q(n, 4);
  q.canonicalize();
  return q;
}

/// The slot [x0, x1] x [0, y] x [0, z] and the common pyramid height.
struct Slot {
  Rational x0, x1, y, z, height;
  Rational x_mid() const { return Rational((x0 + x1) / 2); }
};

Region_shape box(const Rational_point& lo, const Rational_point& hi) { return Box_shape{lo, hi}; }

Region_shape extrusion(int axis, const Rational& from, const Rational& to, std::vector<std::array<Rational, 2>> polygon) {
  return Extrusion_shape{axis, from, to, std::move(polygon)};
}

/// The two triangular prisms of the slot cut by the vertical plane through two opposite vertical edges;
/// `other_diagonal` picks the diagonal. The prism first in the list holds the slot's face x = x0 whole,
/// the second its face x = x1.
std::vector<Region_shape> diagonal_prisms(const Slot& s, bool other_diagonal) {
  if (!other_diagonal)
    return {extrusion(2, 0, s.z, {{s.x0, 0}, {s.x1, s.y}, {s.x0, s.y}}), extrusion(2, 0, s.z, {{s.x0, 0}, {s.x1, 0}, {s.x1, s.y}})};
  return {extrusion(2, 0, s.z, {{s.x0, 0}, {s.x1, 0}, {s.x0, s.y}}), extrusion(2, 0, s.z, {{s.x1, 0}, {s.x1, s.y}, {s.x0, s.y}})};
}

/// A trench wall: the slot cut by the plane through its edge (x1, z1) (mirrored: flip_x, flip_z) and the
/// line x = x_mid of the opposite face, a trapezoid and a triangle extruded along y ((x, z) polygons).
std::vector<Region_shape> slanted_pieces(const Slot& s, bool flip_x, bool flip_z) {
  auto point = [&](const Rational& x, const Rational& z) {
    return std::array<Rational, 2>{flip_x ? Rational(s.x0 + s.x1 - x) : x, flip_z ? Rational(s.z - z) : z};
  };
  const Rational m = s.x_mid();
  return {extrusion(1, 0, s.y, {point(s.x0, 0), point(m, 0), point(s.x1, s.z), point(s.x0, s.z)}),
          extrusion(1, 0, s.y, {point(m, 0), point(s.x1, 0), point(s.x1, s.z)})};
}

/// The pyramid on the rectangle [x0, x1] x [0, y] at height `base`, its apex over the centre.
Region_shape pyramid(const Slot& s, const Rational& base) {
  Polyhedron_shape p;
  p.vertices = {{s.x0, 0, base}, {s.x1, 0, base}, {s.x1, s.y, base}, {s.x0, s.y, base},
                {s.x_mid(), Rational(s.y / 2), Rational(base + s.height)}};
  p.faces = {{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  return p;
}

/// One slot's regions: a piece of `feature` with at most `room` regions (at least one), or none.
std::vector<Region_shape> piece(Splitmix64& random, Feature feature, const Slot& s, int room) {
  const bool whole = room >= 2 && random.chance(3, 4);
  switch (feature) {
    case Feature::boxes:
      return {box({s.x0, 0, 0}, {s.x1, s.y, s.z})};
    case Feature::extrusions: {
      auto prisms = diagonal_prisms(s, random.chance(1, 2));
      if (!whole) prisms.erase(prisms.begin() + random.below(2));
      return prisms;
    }
    case Feature::slanted: {
      const bool flip_x = random.chance(1, 2);
      auto pieces = slanted_pieces(s, flip_x, random.chance(1, 2));
      if (!whole) pieces.erase(pieces.begin() + random.below(2));
      return pieces;
    }
    case Feature::pyramids:
      // A lone pyramid floats over an empty slot at the slots' top, where every pyramid's base is.
      if (!whole) return {pyramid(s, s.z)};
      return {box({s.x0, 0, 0}, {s.x1, s.y, s.z}), pyramid(s, s.z)};
  }
  return {};
}

/// The shape with its axis i made axis permutation[i], then moved by `offset`. An odd permutation
/// reverses orientation, so a polyhedron's face cycles are reversed to point outward again.
Region_shape transformed(const Region_shape& shape, const std::array<int, 3>& permutation, const Rational_point& offset) {
  auto move = [&](const Rational_point& p) {
    Rational_point q;
    for (int a = 0; a < 3; ++a) q[static_cast<std::size_t>(permutation[a])] = p[a];
    for (int a = 0; a < 3; ++a) q[a] += offset[a];
    return q;
  };
  if (const auto* b = std::get_if<Box_shape>(&shape)) return Box_shape{move(b->min), move(b->max)};
  if (const auto* e = std::get_if<Extrusion_shape>(&shape)) {
    const int axis = permutation[static_cast<std::size_t>(e->axis)];
    const int u = e->axis == 0 ? 1 : 0, w = e->axis == 2 ? 1 : 2;  // the polygon's two axes
    const int new_u = permutation[static_cast<std::size_t>(u)], new_w = permutation[static_cast<std::size_t>(w)];
    Extrusion_shape m{axis, Rational(e->from + offset[axis]), Rational(e->to + offset[axis]), {}};
    for (const auto& p : e->polygon) {
      std::array<Rational, 2> q{Rational(p[0] + offset[new_u]), Rational(p[1] + offset[new_w])};
      if (new_u > new_w) std::swap(q[0], q[1]);
      m.polygon.push_back(q);
    }
    return m;
  }
  const auto& p = std::get<Polyhedron_shape>(shape);
  Polyhedron_shape m;
  for (const auto& v : p.vertices) m.vertices.push_back(move(v));
  const int inversions = (permutation[0] > permutation[1]) + (permutation[0] > permutation[2]) + (permutation[1] > permutation[2]);
  const bool odd = inversions % 2 == 1;
  for (auto face : p.faces) {
    if (odd) std::reverse(face.begin(), face.end());
    m.faces.push_back(face);
  }
  return m;
}

}  // namespace

std::string to_string(Feature feature) {
  switch (feature) {
    case Feature::boxes: return "boxes";
    case Feature::extrusions: return "extrusions";
    case Feature::slanted: return "slanted";
    case Feature::pyramids: return "pyramids";
  }
  return "?";
}

Feature parse_feature(std::string_view name) {
  for (const Feature f : all_features)
    if (to_string(f) == name) return f;
  throw Input_error("unknown feature '" + std::string(name) + "' (boxes, extrusions, slanted, pyramids)");
}

std::string command_line(const Generate_options& options) {
  std::ostringstream out;
  out << "metree generate --seed " << options.seed << " --regions " << options.regions << " --features ";
  for (std::size_t i = 0; i < options.features.size(); ++i) out << (i ? "," : "") << to_string(options.features[i]);
  return out.str();
}

geometry::Device generate_device(const Generate_options& options) {
  if (options.regions < 1 || options.regions > max_generated_regions)
    throw Input_error("the number of regions must be 1 to " + std::to_string(max_generated_regions) + ", not " +
                      std::to_string(options.regions));
  std::vector<Feature> features = options.features;
  std::sort(features.begin(), features.end());
  features.erase(std::unique(features.begin(), features.end()), features.end());
  if (features.empty()) throw Input_error("at least one feature is needed (boxes, extrusions, slanted, pyramids)");

  Splitmix64 random(options.seed);
  Slot slot;
  slot.y = quarters(4 + 2 * random.below(3));       // 1, 3/2 or 2
  slot.z = quarters(2 + 2 * random.below(3));       // 1/2, 1 or 3/2
  slot.height = quarters(1 + random.below(4));      // 1/4 .. 1, the same for every pyramid
  geometry::Device device;
  device.name = "generated_" + std::to_string(options.seed);
  Rational x = 0;
  while (device.regions.size() < static_cast<std::size_t>(options.regions)) {
    slot.x0 = x;
    slot.x1 = x + quarters(2 + 2 * random.below(4));  // widths 1/2 .. 2
    x = slot.x1;
    if (random.chance(1, 10)) continue;  // a gap
    const int room = options.regions - static_cast<int>(device.regions.size());
    for (auto& shape : piece(random, features[static_cast<std::size_t>(random.below(static_cast<int>(features.size())))], slot, room)) {
      const std::size_t index = device.regions.size();
      device.regions.push_back({"r" + std::to_string(index), materials[random.below(static_cast<int>(std::size(materials)))], std::move(shape), {}});
    }
  }
  // The row along any axis, the pyramids pointing along any axis, anywhere: one of the six axis
  // permutations and a translation by multiples of 1/4 in [-2, 2].
  std::array<int, 3> permutation{0, 1, 2};
  for (int turns = random.below(6); turns > 0; --turns)
    std::next_permutation(permutation.begin(), permutation.end());
  const Rational_point offset{quarters(random.below(17) - 8), quarters(random.below(17) - 8), quarters(random.below(17) - 8)};
  for (auto& region : device.regions) region.shape = transformed(region.shape, permutation, offset);
  return device;
}

}  // namespace metree::generate
