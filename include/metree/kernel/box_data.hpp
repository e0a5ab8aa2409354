#pragma once
// Plain box-method data (Section 4.5, issue 6): what the voronoi stage computes from a Delaunay mesh,
// what io writes to and reads from edges.csv and volumes.csv, and what the checkers and the box-method
// solver consume. Exact rationals; points and regions are indices into the Mesh they belong to.
#include <cstdint>
#include <vector>

#include "metree/kernel/number.hpp"

namespace metree {

/// The part in one region of point `point`'s Voronoi box (a row of volumes.csv).
struct Box_volume {
  std::uint32_t point = 0;
  std::uint32_t region = 0;
  Rational volume;

  friend bool operator==(const Box_volume&, const Box_volume&) = default;
};

/// Edge ij (i < j) in one region: |the part in the region of the Voronoi face of ij| / |p_i - p_j|
/// (a row of edges.csv).
struct Edge_coupling {
  std::uint32_t i = 0, j = 0;
  std::uint32_t region = 0;
  Rational coupling;

  friend bool operator==(const Edge_coupling&, const Edge_coupling&) = default;
};

/// Edge ij (i < j) of a cell of `region` whose coupling there is exactly zero: its Voronoi face has no
/// area in the region (a degenerate face, e.g. cospherical cells around the edge). Not a row of edges.csv.
struct Degenerate_edge {
  std::uint32_t i = 0, j = 0;
  std::uint32_t region = 0;

  friend bool operator==(const Degenerate_edge&, const Degenerate_edge&) = default;
};

/// All of a mesh's box data, each list sorted: couplings by (i, j, region), volumes by (point, region).
struct Box_data {
  std::vector<Edge_coupling> couplings;
  std::vector<Box_volume> volumes;
  /// Sorted by (i, j, region); empty when the data were read from edges.csv, which omits them.
  std::vector<Degenerate_edge> degenerate_edges;

  friend bool operator==(const Box_data&, const Box_data&) = default;
};

}  // namespace metree
