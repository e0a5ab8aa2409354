#pragma once
// The checkers' report classified for a person validating a mesh (`metree check`, docs/cli.md): every
// violation and every box-data problem as one Finding, per region, with round-off told apart from real
// violations by an exact relative size and a tolerance. Plain data in, plain data out: reading the files
// is io's (pipeline::check_mesh_file joins the two).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "metree/check.hpp"

namespace metree::check {

/// One violation or box-data problem. `kind` is "<checker>: <problem>", e.g. "delaunay: point inside".
struct Finding {
  std::string kind;
  std::optional<std::uint32_t> region;  ///< none: it concerns the whole mesh (a duplicate point)
  std::string text;                     ///< describe()'s sentence, or the box-data values
  std::optional<Rational> relative_size;
  /// A sphere test or a box-volume sum whose exact relative size is at most the tolerance: decimal
  /// round-off of the file's coordinates, not a violation.
  bool round_off = false;
};

struct Region_summary {
  std::size_t cells = 0;
  Rational volume;                     ///< the exact sum of its cells' signed volumes
  std::optional<Rational> box_volume;  ///< the sum of the supplied box volumes in the region
  /// The largest relative disagreement of the supplied couplings / box volumes with the checker's own
  /// (reference_box_data); none when nothing differs or nothing was compared.
  std::optional<Rational> largest_coupling_difference, largest_volume_difference;
};

/// Box data supplied with the mesh (edges.csv, volumes.csv); each may be absent.
struct Supplied_box_data {
  std::optional<std::vector<Box_volume>> volumes;
  std::optional<std::vector<Edge_coupling>> couplings;
};

struct Findings {
  std::vector<Finding> items;
  std::vector<Region_summary> regions;  ///< indexed by region
  std::optional<Rational> tolerance;
  /// Whether supplied box data were compared with the mesh's own: not when a cell has no circumsphere.
  bool box_data_compared = false;
  std::size_t cells_without_circumsphere = 0;

  std::size_t violations() const;
  std::size_t round_off() const { return items.size() - violations(); }
  bool admissible() const { return violations() == 0; }
};

/// Classifies the report of check_mesh(mesh) and judges the supplied box data: the boxes of a region
/// must sum to its cells' volume (the "DeltaVolume" of device simulators, relative to the volume, so the
/// tolerance applies), no box volume and no coupling may be negative, and every value must equal the
/// checker's own box data of the mesh, largest disagreement first.
Findings classify_findings(const Mesh& mesh, const Check_report& report, const std::optional<Rational>& tolerance,
                           const Supplied_box_data& supplied = {});

}  // namespace metree::check
