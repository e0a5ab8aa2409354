#pragma once
// Box data of a mesh of axis-parallel bricks in closed form, independent of the voronoi stage: in a
// brick hx x hy x hz the Voronoi faces are the three mid-planes, so each x-edge gets the quarter
// (hy/2)(hz/2) of a face over its length hx, i.e. hy hz / (4 hx), and each corner the eighth of the
// volume. Summed over the bricks this is the tensor-grid box method: interior x-edge coupling
// hy hz / hx, halved on a boundary face, quartered on a boundary edge.
//
//        7-------6          x-edges 0-1 3-2 4-5 7-6
//       /|      /|          y-edges 0-3 1-2 4-7 5-6
//      4-------5 |          z-edges 0-4 1-5 2-6 3-7
//      | 3-----|-2
//      |/      |/   y
//      0-------1    |/_x  (z up)
#include <algorithm>
#include <map>
#include <tuple>

#include "metree/kernel/box_data.hpp"
#include "metree/kernel/mesh.hpp"

namespace metree::testing {


inline Box_data brick_box_data(const Mesh& mesh) {
  static constexpr std::array<std::array<int, 3>, 12> edges{{{0, 1, 0}, {3, 2, 0}, {4, 5, 0}, {7, 6, 0},
                                                             {0, 3, 1}, {1, 2, 1}, {4, 7, 1}, {5, 6, 1},
                                                             {0, 4, 2}, {1, 5, 2}, {2, 6, 2}, {3, 7, 2}}};
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>, Rational> couplings;
  std::map<std::pair<std::uint32_t, std::uint32_t>, Rational> volumes;
  for (const Cell& cell : mesh.cells) {
    const Rational_point& lo = mesh.points[cell.vertices[0]];
    const Rational_point& hi = mesh.points[cell.vertices[6]];
    const std::array<Rational, 3> h{hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
    for (const auto& [a, b, axis] : edges) {
      const auto u = static_cast<std::size_t>(axis);
      const Rational lambda = h[(u + 1) % 3] * h[(u + 2) % 3] / (4 * h[u]);
      const std::uint32_t i = cell.vertices[static_cast<std::size_t>(a)], j = cell.vertices[static_cast<std::size_t>(b)];
      couplings[{std::min(i, j), std::max(i, j), cell.region}] += lambda;
    }
    for (const auto v : cell.vertices) volumes[{v, cell.region}] += h[0] * h[1] * h[2] / 8;
  }
  Box_data data;
  for (const auto& [key, lambda] : couplings)
    data.couplings.push_back({std::get<0>(key), std::get<1>(key), std::get<2>(key), lambda});
  for (const auto& [key, volume] : volumes) data.volumes.push_back({key.first, key.second, volume});
  return data;
}

}  // namespace metree::testing
