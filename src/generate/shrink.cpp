// Delta debugging over a device's regions (generate.hpp, docs/generate.md "Shrinking").
#include <map>

#include "metree/generate.hpp"
#include "metree/geometry/validation.hpp"

namespace metree::generate {
namespace {

using Subset = std::vector<std::size_t>;  // indices of the regions kept, increasing

geometry::Device restricted(const geometry::Device& device, const Subset& keep) {
  geometry::Device d = device;
  d.regions.clear();
  for (std::size_t i : keep) d.regions.push_back(device.regions[i]);
  return d;
}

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

}  // namespace

geometry::Device shrink_device(const geometry::Device& device, const std::function<bool(const geometry::Device&)>& still_fails, int* tries) {
  std::map<Subset, bool> known;  // each subset is tried once
  auto fails = [&](const Subset& keep) {
    if (keep.empty()) return false;
    const auto [it, fresh] = known.emplace(keep, false);
    if (!fresh) return it->second;
    const geometry::Device candidate = restricted(device, keep);
    if (!geometry::validate_device(candidate).empty()) return false;  // never offer an invalid device
    if (tries) ++*tries;
    return it->second = still_fails(candidate);
  };
  Subset keep;
  for (std::size_t i = 0; i < device.regions.size(); ++i) keep.push_back(i);
  std::size_t parts = 2;
  while (keep.size() >= 2) {
    bool reduced = false;
    for (std::size_t p = 0; p < parts && !reduced; ++p)
      if (const Subset only = only_part(keep, p, parts); fails(only)) keep = only, parts = 2, reduced = true;
    for (std::size_t p = 0; p < parts && !reduced; ++p)
      if (const Subset rest = without_part(keep, p, parts); fails(rest)) keep = rest, parts = std::max<std::size_t>(parts - 1, 2), reduced = true;
    if (reduced) continue;
    if (parts >= keep.size()) break;  // single regions tried: 1-minimal
    parts = std::min(parts * 2, keep.size());
  }
  return restricted(device, keep);
}

}  // namespace metree::generate
