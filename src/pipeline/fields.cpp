// The per-point fields of the mesh files: each point's box volume and its net doping.
#include <sys/resource.h>

#include <algorithm>

#include "detail.hpp"

namespace metree::pipeline::detail {
namespace {

/// The net doping at each point: in the lowest-numbered region with a doping profile among the regions
/// of the cells at the point (an interface point between silicon and oxide takes silicon's), 0 where
/// no such region touches the point.
std::vector<double> net_doping_at_points(const Mesh& mesh, const forest::Doping_field& doping, unsigned threads) {
  std::vector<std::uint32_t> region(mesh.points.size(), forest::Doping_field::no_region);
  for (const Cell& cell : mesh.cells)
    if (doping.doping_class(cell.region) != 0)
      for (const std::uint32_t v : cell.vertices) region[v] = std::min(region[v], cell.region);
  return doping.net_doping(mesh.points, region, threads);
}

/// Each point's whole Voronoi box: the sum over its regions, exactly, then the nearest double. The
/// volumes come sorted by point, and most points lie in one region: their part is the whole box.
std::vector<double> box_volume_at_points(const Mesh& mesh, const Box_data& data) {
  std::vector<double> values(mesh.points.size(), 0.0);
  const std::vector<Box_volume>& volumes = data.volumes;
  for (std::size_t k = 0; k < volumes.size();) {
    const std::uint32_t point = volumes[k].point;
    std::size_t end = k + 1;
    while (end < volumes.size() && volumes[end].point == point) ++end;
    if (end == k + 1) {
      values.at(point) = volumes[k].volume.get_d();
    } else {
      Rational sum = 0;
      for (; k < end; ++k) sum += volumes[k].volume;
      values.at(point) = sum.get_d();
    }
    k = end;
  }
  return values;
}

}  // namespace

std::vector<Point_field> point_fields(const Pipeline_result& result) {
  const Mesh& mesh = *result.meshed.mesh;
  std::vector<Point_field> fields{{"box_volume", box_volume_at_points(mesh, *result.meshed.box_data)}};
  const auto& refinement = result.input.refinement;
  if (!refinement.doping.empty()) {
    const forest::Doping_field doping(refinement.doping, refinement.refinement.intrinsic_density, result.region_names);
    fields.push_back({"net_doping", net_doping_at_points(mesh, doping, result.options.mesh.threads)});
  }
  return fields;
}

std::uint64_t peak_memory_bytes() {
  rusage usage{};
  if (::getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<std::uint64_t>(usage.ru_maxrss) * 1024;  // Linux reports kibibytes
}

}  // namespace metree::pipeline::detail
