// The checkers' report as findings per region (metree/check/findings.hpp).
#include "metree/check/findings.hpp"

#include <algorithm>

namespace metree::check {
namespace {

/// Sphere tests with a relative size may be round-off; flat cells and faces never are.
bool may_be_round_off(const Delaunay_violation& v) { return v.problem != Delaunay_problem::flat_cell; }
bool may_be_round_off(const Theorem_4_violation& v) { return v.problem != Theorem_4_problem::flat_face; }

bool within(const std::optional<Rational>& tolerance, const std::optional<Rational>& relative_size) {
  return tolerance && relative_size && *relative_size <= *tolerance;
}

std::string exact_text(const Rational& r) { return std::to_string(r.get_d()) + " (" + to_exact_string(r) + ")"; }

class Collector {
 public:
  Collector(const Mesh& mesh, Findings& findings) : mesh_(mesh), findings_(findings) {}

  void add(Finding f, bool sphere_test) {
    f.round_off = sphere_test && within(findings_.tolerance, f.relative_size);
    findings_.items.push_back(std::move(f));
  }
  std::optional<std::uint32_t> region_of_cell(std::uint32_t cell) const { return mesh_.cells[cell].region; }

  void add_report(const Check_report& report) {
    for (const auto& v : report.conformity.violations) {
      std::optional<std::uint32_t> region = v.region;
      if (!region && !v.cells.empty()) region = region_of_cell(v.cells.front());
      if (!region && !v.faces.empty()) region = region_of_cell(v.faces.front().cell);
      add({"conformity: " + to_string(v.problem), region, describe(mesh_, v), std::nullopt}, false);
    }
    for (const auto& v : report.delaunay.violations)
      add({"delaunay: " + to_string(v.problem), region_of_cell(v.cell), describe(mesh_, v), v.relative_size}, may_be_round_off(v));
    for (const auto& v : report.theorem_4.violations)
      add({std::string("theorem 4 (") + (v.kind == Face_kind::boundary ? "boundary" : "interface") + "): " + to_string(v.problem),
           region_of_cell(v.face.cell), describe(mesh_, v), v.relative_size},
          may_be_round_off(v));
    for (const auto& v : report.voronoi.violations)
      add({"voronoi: vertex outside its region", region_of_cell(v.cell), describe(mesh_, v), std::nullopt}, false);
  }

  /// Negative box volumes, and each region's boxes against its cells' volume.
  void add_volumes(const std::vector<Box_volume>& volumes) {
    auto& regions = findings_.regions;
    for (auto& r : regions) r.box_volume = Rational(0);
    for (const Box_volume& box : volumes) {
      *regions.at(box.region).box_volume += box.volume;
      if (box.volume < 0)
        add({"box data: negative box volume", box.region, "point " + std::to_string(box.point) + ": box volume " + exact_text(box.volume),
             std::nullopt},
            false);
    }
    for (std::uint32_t r = 0; r < regions.size(); ++r) {
      const Rational delta = *regions[r].box_volume - regions[r].volume;
      if (delta == 0) continue;
      Finding f{"box data: box volumes differ from the cells' volume", r,
                "DeltaVolume = " + exact_text(delta) + ": the boxes sum to " + exact_text(*regions[r].box_volume) + ", the cells to " +
                    exact_text(regions[r].volume),
                std::nullopt};
      if (regions[r].volume != 0) f.relative_size = Rational(abs(delta) / regions[r].volume);
      add(std::move(f), true);
    }
  }

  void add_couplings(const std::vector<Edge_coupling>& couplings) {
    for (const Edge_coupling& edge : couplings)
      if (edge.coupling < 0)
        add({"box data: negative coupling", edge.region,
             "edge " + std::to_string(edge.i) + "-" + std::to_string(edge.j) + ": coupling " + exact_text(edge.coupling), std::nullopt},
            false);
  }

  /// Every supplied value against the checker's own box data of the mesh, largest disagreement first.
  void add_differences(const Supplied_box_data& supplied) {
    const Reference_box_data reference = reference_box_data(mesh_);
    findings_.cells_without_circumsphere = reference.cells_without_circumsphere.size();
    if (!reference.cells_without_circumsphere.empty()) return;  // nothing to compare with (Delaunay lists those cells)
    findings_.box_data_compared = true;
    const std::vector<Edge_coupling> no_couplings;
    const std::vector<Box_volume> no_volumes;
    std::vector<Box_data_difference> differences =
        box_data_differences(reference.data, supplied.couplings ? *supplied.couplings : no_couplings,
                             supplied.volumes ? *supplied.volumes : no_volumes, supplied.couplings.has_value(), supplied.volumes.has_value());
    std::stable_sort(differences.begin(), differences.end(), [](const auto& a, const auto& b) { return a.relative_size > b.relative_size; });
    for (const Box_data_difference& d : differences) add_difference(d);
  }

 private:
  void add_difference(const Box_data_difference& d) {
    const bool coupling = d.kind == Box_data_difference::Kind::coupling;
    Region_summary& region = findings_.regions.at(d.region);
    auto& largest = coupling ? region.largest_coupling_difference : region.largest_volume_difference;
    if (!largest) largest = d.relative_size;
    const std::string what = coupling ? "edge " + std::to_string(d.i) + "-" + std::to_string(d.j) + ": coupling "
                                      : "point " + std::to_string(d.i) + ": box volume ";
    add({coupling ? "box data: coupling differs from the mesh's own" : "box data: box volume differs from the mesh's own", d.region,
         what + exact_text(d.supplied) + ", the mesh's own " + exact_text(d.reference), d.relative_size},
        true);
  }

  const Mesh& mesh_;
  Findings& findings_;
};

std::vector<Region_summary> region_summaries(const Mesh& mesh, const Check_report& report) {
  std::vector<Region_summary> regions(mesh.region_names.size());
  for (const Cell& cell : mesh.cells) {
    if (cell.region >= regions.size()) regions.resize(cell.region + 1);
    ++regions[cell.region].cells;
  }
  for (const auto& [region, volume] : report.conformity.region_volumes) regions.at(region).volume = volume;
  return regions;
}

}  // namespace

std::size_t Findings::violations() const {
  return static_cast<std::size_t>(std::count_if(items.begin(), items.end(), [](const Finding& f) { return !f.round_off; }));
}

Findings classify_findings(const Mesh& mesh, const Check_report& report, const std::optional<Rational>& tolerance,
                           const Supplied_box_data& supplied) {
  Findings findings;
  findings.tolerance = tolerance;
  findings.regions = region_summaries(mesh, report);
  Collector collector(mesh, findings);
  collector.add_report(report);
  if (!supplied.volumes && !supplied.couplings) return findings;
  if (supplied.volumes) collector.add_volumes(*supplied.volumes);
  if (supplied.couplings) collector.add_couplings(*supplied.couplings);
  collector.add_differences(supplied);
  return findings;
}

}  // namespace metree::check
