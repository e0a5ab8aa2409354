// Shrinking a failing device file: regions, entries, vertices, coordinates (generate.hpp,
// docs/generate.md "Shrinking").
#include <algorithm>
#include <map>
#include <set>

#include "metree/generate.hpp"
#include "metree/geometry/device_reader.hpp"
#include "metree/generate/polyhedra.hpp"

namespace metree::generate {
namespace {

using geometry::Region_shape;
using Subset = std::vector<std::size_t>;  // indices of the items kept, increasing

/// `keep` without its part number `part` of `parts` (parts of nearly equal size, in order).
Subset without_part(const Subset& keep, std::size_t part, std::size_t parts) {
  Subset rest;
  for (std::size_t i = 0; i < keep.size(); ++i)
    if (i * parts / keep.size() != part) rest.push_back(keep[i]);
  return rest;
}

Subset only_part(const Subset& keep, std::size_t part, std::size_t parts) {
  Subset only;
  for (std::size_t i = 0; i < keep.size(); ++i)
    if (i * parts / keep.size() == part) only.push_back(keep[i]);
  return only;
}

/// Zeller's ddmin over the items 0 .. count - 1, all of which fail together: a 1-minimal failing
/// subset (dropping any one more item passes). `fails` is asked once per subset; the empty subset is
/// tried last of all, when one item is left.
Subset ddmin(std::size_t count, const std::function<bool(const Subset&)>& fails_once) {
  std::map<Subset, bool> known;
  auto fails = [&](const Subset& keep) {
    const auto [it, fresh] = known.emplace(keep, false);
    return fresh ? (it->second = fails_once(keep)) : it->second;
  };
  Subset keep(count);
  for (std::size_t i = 0; i < count; ++i) keep[i] = i;
  std::size_t parts = 2;
  while (keep.size() >= 2) {
    bool reduced = false;
    for (std::size_t p = 0; p < parts && !reduced; ++p)
      if (const Subset only = only_part(keep, p, parts); fails(only)) keep = only, parts = 2, reduced = true;
    for (std::size_t p = 0; p < parts && !reduced; ++p)
      if (const Subset rest = without_part(keep, p, parts); fails(rest)) keep = rest, parts = std::max<std::size_t>(parts - 1, 2), reduced = true;
    if (reduced) continue;
    if (parts >= keep.size()) break;  // single items tried: 1-minimal
    parts = std::min(parts * 2, keep.size());
  }
  if (keep.size() == 1 && fails({})) keep.clear();
  return keep;
}

/// Whether metree takes the file: written as TOML, it reads back as a valid device with valid
/// refinement and doping.
bool is_accepted(const Device_file& file) {
  try {
    const std::string text = write_device_file_toml(file, "a shrinking candidate");
    const geometry::Device device = geometry::read_device_toml(text, "candidate.toml");
    geometry::read_refinement_toml(text, "candidate.toml", device);
    return true;
  } catch (const Internal_error&) {
    throw;  // a bug, not a property of the candidate
  } catch (const Input_error&) {
    return false;
  } catch (const Limit_error&) {
    return false;
  } catch (const std::logic_error&) {  // the writer: size limits for some axes only
    return false;
  }
}

/// The file with the regions `keep` only, and without what names one of the others.
Device_file with_regions(const Device_file& file, const Subset& keep) {
  Device_file d = file;
  d.device.regions.clear();
  std::set<std::string> names;
  for (const std::size_t i : keep) d.device.regions.push_back(file.device.regions[i]), names.insert(file.device.regions[i].name);
  auto gone = [&](const std::string& name) { return names.count(name) == 0; };
  auto& r = d.refinement.refinement;
  std::erase_if(r.boxes, [&](const geometry::Refinement_box& b) { return b.region && gone(*b.region); });
  std::erase_if(r.interfaces, [&](const geometry::Interface_refinement& i) { return gone(i.regions[0]) || gone(i.regions[1]); });
  std::erase_if(d.refinement.doping, [&](geometry::Doping_profile& p) {
    if (p.regions.empty()) return false;  // all regions
    std::erase_if(p.regions, gone);
    return p.regions.empty();
  });
  return d;
}

template <class T>
std::vector<T> kept(const std::vector<T>& items, const Subset& keep, std::size_t& first) {
  std::vector<T> result;
  for (const std::size_t i : keep)
    if (i >= first && i < first + items.size()) result.push_back(items[i - first]);
  first += items.size();
  return result;
}

Device_file with_entries(const Device_file& file, const Subset& keep) {
  Device_file d = file;
  std::size_t first = 0;
  auto& r = d.refinement.refinement;
  const auto& original = file.refinement.refinement;
  d.device.contacts = kept(file.device.contacts, keep, first);
  r.boxes = kept(original.boxes, keep, first);
  r.interfaces = kept(original.interfaces, keep, first);
  r.fields = kept(original.fields, keep, first);
  d.refinement.doping = kept(file.refinement.doping, keep, first);
  return d;
}

std::size_t vertex_count(const Region_shape& shape) {
  if (const auto* e = std::get_if<geometry::Extrusion_shape>(&shape)) return e->polygon.size();
  if (const auto* p = std::get_if<geometry::Polyhedron_shape>(&shape)) return p->vertices.size();
  return 0;  // a box has no vertex to remove
}

/// The shape without its vertex v: an extruded polygon without that corner (while it keeps three), a
/// polyhedron as the convex hull of its other vertices (while they span a solid).
std::optional<Region_shape> without_vertex(const Region_shape& shape, std::size_t v) {
  if (const auto* e = std::get_if<geometry::Extrusion_shape>(&shape)) {
    if (e->polygon.size() <= 3) return std::nullopt;
    geometry::Extrusion_shape smaller = *e;
    smaller.polygon.erase(smaller.polygon.begin() + static_cast<std::ptrdiff_t>(v));
    return smaller;
  }
  const auto& p = std::get<geometry::Polyhedron_shape>(shape);
  if (p.vertices.size() <= 4) return std::nullopt;
  std::vector<Rational_point> others = p.vertices;
  others.erase(others.begin() + static_cast<std::ptrdiff_t>(v));
  if (auto hull = detail::convex_hull(others)) return *hull;
  return std::nullopt;
}

/// Calls f(axis, coordinate) on every coordinate of every region's shape.
void for_each_coordinate(geometry::Device& device, const std::function<void(std::size_t, Rational&)>& f) {
  for (auto& region : device.regions) {
    if (auto* b = std::get_if<geometry::Box_shape>(&region.shape)) {
      for (std::size_t a = 0; a < 3; ++a) f(a, b->min[a]), f(a, b->max[a]);
    } else if (auto* e = std::get_if<geometry::Extrusion_shape>(&region.shape)) {
      const auto axis = static_cast<std::size_t>(e->axis);
      const std::size_t first = axis == 0 ? 1 : 0, second = axis == 2 ? 1 : 2;  // the polygon's axes, in order
      f(axis, e->from), f(axis, e->to);
      for (auto& corner : e->polygon) f(first, corner[0]), f(second, corner[1]);
    } else {
      for (auto& vertex : std::get<geometry::Polyhedron_shape>(region.shape).vertices)
        for (std::size_t a = 0; a < 3; ++a) f(a, vertex[a]);
    }
  }
}

/// value rounded to `digits` decimals, halves away from zero.
Rational rounded(const Rational& value, int digits) {
  mpz_class scale = 1;
  for (int i = 0; i < digits; ++i) scale *= 10;
  const Rational shifted = abs(value) * scale + Rational(1, 2);
  mpz_class whole;
  mpz_fdiv_q(whole.get_mpz_t(), shifted.get_num_mpz_t(), shifted.get_den_mpz_t());
  Rational result(value < 0 ? mpz_class(-whole) : whole, scale);
  result.canonicalize();
  return result;
}

/// The most decimals tried for a value with no finite decimal expansion (1/3).
constexpr int most_rounding_digits = 12;

class Shrinker {
 public:
  Shrinker(const std::function<bool(const Device_file&)>& still_fails, Shrink_counts& counts) : still_fails_(still_fails), counts_(counts) {}

  Device_file run(Device_file file) {
    for (bool changed = true; changed;) {
      changed = false;
      changed |= shrink_regions(file);
      changed |= shrink_entries(file);
      changed |= shrink_vertices(file);
      changed |= round_coordinates(file);
    }
    return file;
  }

 private:
  bool fails(const Device_file& candidate) {
    if (!is_accepted(candidate)) return false;  // never offer a device metree refuses
    ++counts_.runs;
    return still_fails_(candidate);
  }

  bool shrink_regions(Device_file& file) {
    const Subset keep = ddmin(file.device.regions.size(), [&](const Subset& k) { return !k.empty() && fails(with_regions(file, k)); });
    if (keep.size() == file.device.regions.size()) return false;
    counts_.regions_removed += static_cast<int>(file.device.regions.size() - keep.size());
    file = with_regions(file, keep);
    return true;
  }

  bool shrink_entries(Device_file& file) {
    const std::size_t count = entry_count(file);
    if (count == 0) return false;
    const Subset keep = ddmin(count, [&](const Subset& k) { return fails(with_entries(file, k)); });
    if (keep.size() == count) return false;
    counts_.entries_removed += static_cast<int>(count - keep.size());
    file = with_entries(file, keep);
    return true;
  }

  bool shrink_vertices(Device_file& file) {
    bool changed = false;
    for (std::size_t r = 0; r < file.device.regions.size(); ++r)
      for (std::size_t v = 0; v < vertex_count(file.device.regions[r].shape);) {
        const auto smaller = without_vertex(file.device.regions[r].shape, v);
        Device_file candidate = file;
        if (smaller) candidate.device.regions[r].shape = *smaller;
        if (smaller && fails(candidate)) {
          file = std::move(candidate);  // the next vertex now has index v
          ++counts_.vertices_removed;
          changed = true;
        } else {
          ++v;
        }
      }
    return changed;
  }

  bool round_coordinates(Device_file& file) {
    std::set<std::pair<std::size_t, Rational>> values;
    for_each_coordinate(file.device, [&](std::size_t axis, Rational& x) { values.emplace(axis, x); });
    bool changed = false;
    for (const auto& [axis, value] : values)
      for (int digits = 0; digits <= most_rounding_digits; ++digits) {
        const Rational rounder = rounded(value, digits);
        if (rounder == value) break;  // as round as it gets
        Device_file candidate = file;
        for_each_coordinate(candidate.device, [&, a = axis, v = value](std::size_t k, Rational& x) {
          if (k == a && x == v) x = rounder;
        });
        if (fails(candidate)) {
          file = std::move(candidate);
          ++counts_.coordinates_rounded;
          changed = true;
          break;
        }
      }
    return changed;
  }

  const std::function<bool(const Device_file&)>& still_fails_;
  Shrink_counts& counts_;
};

}  // namespace

std::size_t entry_count(const Device_file& f) {
  const auto& r = f.refinement.refinement;
  return f.device.contacts.size() + r.boxes.size() + r.interfaces.size() + r.fields.size() + f.refinement.doping.size();
}

Device_file shrink_device_file(const Device_file& file, const std::function<bool(const Device_file&)>& still_fails, Shrink_counts* counts) {
  Shrink_counts local;
  Shrink_counts& c = counts ? *counts : local;
  return Shrinker(still_fails, c).run(file);
}

geometry::Device shrink_device(const geometry::Device& device, const std::function<bool(const geometry::Device&)>& still_fails, int* tries) {
  Shrink_counts counts;
  const Device_file smallest =
      shrink_device_file(Device_file{device, {}}, [&](const Device_file& f) { return still_fails(f.device); }, &counts);
  if (tries) *tries += counts.runs;
  return smallest.device;
}

}  // namespace metree::generate
