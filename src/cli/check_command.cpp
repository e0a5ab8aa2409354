// `metree check MESH`: the exact checkers (docs/check.md) on any mesh file, reported per region.
// A violation whose exact relative size is at most --tolerance is decimal round-off: listed apart, and
// it does not make the mesh inadmissible (docs/cli.md, "metree check").
#include <nlohmann/json.hpp>

#include <iostream>
#include <map>

#include "commands.hpp"
#include "metree/check.hpp"
#include "metree/io.hpp"
#include "metree/kernel/decimal.hpp"
#include "metree/kernel/errors.hpp"
#include "usage_error.hpp"

namespace metree::cli {
namespace {

constexpr int exit_not_admissible = 1;
constexpr std::size_t listed_per_class = 20;

/// One violation, classified: `kind` is "<checker>: <problem>".
struct Finding {
  std::string kind;
  std::optional<std::uint32_t> region;  // none: it concerns the mesh, not one region (a duplicate point)
  std::string text;
  std::optional<Rational> relative_size;
  bool round_off = false;
};

struct Region_summary {
  std::size_t cells = 0;
  Rational volume;
  std::optional<Rational> box_volume;  // the sum of volumes.csv's boxes in the region, when given
  // The largest relative disagreement of the supplied couplings / box volumes with the checker's own.
  std::optional<Rational> largest_coupling_difference, largest_volume_difference;
};

/// Whether supplied box data could be compared with the checker's own: not when a cell has no sphere.
struct Box_data_summary {
  bool compared = false;
  std::size_t cells_without_circumsphere = 0;
};

/// Sphere tests with a relative size may be round-off; flat cells and faces never are.
bool may_be_round_off(const check::Delaunay_violation& v) { return v.problem != check::Delaunay_problem::flat_cell; }
bool may_be_round_off(const check::Theorem_4_violation& v) { return v.problem != check::Theorem_4_problem::flat_face; }

std::vector<Finding> findings(const Mesh& mesh, const check::Check_report& report, const std::optional<Rational>& tolerance) {
  std::vector<Finding> all;
  auto classify = [&](Finding f, bool sphere_test) {
    f.round_off = sphere_test && tolerance && f.relative_size && *f.relative_size <= *tolerance;
    all.push_back(std::move(f));
  };
  auto region_of_cell = [&](std::uint32_t cell) { return std::optional<std::uint32_t>(mesh.cells[cell].region); };
  for (const auto& v : report.conformity.violations) {
    std::optional<std::uint32_t> region = v.region;
    if (!region && !v.cells.empty()) region = region_of_cell(v.cells.front());
    if (!region && !v.faces.empty()) region = region_of_cell(v.faces.front().cell);
    classify({"conformity: " + check::to_string(v.problem), region, check::describe(mesh, v), std::nullopt}, false);
  }
  for (const auto& v : report.delaunay.violations)
    classify({"delaunay: " + check::to_string(v.problem), region_of_cell(v.cell), check::describe(mesh, v), v.relative_size}, may_be_round_off(v));
  for (const auto& v : report.theorem_4.violations)
    classify({std::string("theorem 4 (") + (v.kind == check::Face_kind::boundary ? "boundary" : "interface") + "): " + check::to_string(v.problem),
              region_of_cell(v.face.cell), check::describe(mesh, v), v.relative_size},
             may_be_round_off(v));
  for (const auto& v : report.voronoi.violations)
    classify({"voronoi: vertex outside its region", region_of_cell(v.cell), check::describe(mesh, v), std::nullopt}, false);
  return all;
}

std::string exact_text(const Rational& r) { return std::to_string(r.get_d()) + " (" + to_exact_string(r) + ")"; }

/// volumes.csv and edges.csv (issue 6): the boxes of a region must sum to its cells' volume (the
/// "DeltaVolume" of device simulators; its relative size is |delta| / volume, so --tolerance applies), no
/// box volume and no coupling may be negative, and every value must equal the checker's own box data of
/// the mesh (check::reference_box_data), largest disagreement first.
void add_box_data_findings(const Mesh& mesh, const Check_options& options, std::vector<Region_summary>& regions, std::vector<Finding>& all,
                           const std::optional<Rational>& tolerance, Box_data_summary& summary) {
  if (!options.volumes && !options.edges) return;
  std::vector<Box_volume> volumes;
  std::vector<Edge_coupling> couplings;
  if (options.volumes) {
    volumes = io::read_volumes_csv(io::read_file(*options.volumes), *options.volumes, mesh);
    for (auto& r : regions) r.box_volume = Rational(0);
    for (const Box_volume& box : volumes) {
      *regions.at(box.region).box_volume += box.volume;
      if (box.volume < 0)
        all.push_back({"box data: negative box volume", box.region, "point " + std::to_string(box.point) + ": box volume " + exact_text(box.volume), std::nullopt});
    }
    for (std::uint32_t r = 0; r < regions.size(); ++r) {
      const Rational delta = *regions[r].box_volume - regions[r].volume;
      if (delta == 0) continue;
      Finding f{"box data: box volumes differ from the cells' volume", r,
                "DeltaVolume = " + exact_text(delta) + ": the boxes sum to " + exact_text(*regions[r].box_volume) + ", the cells to " + exact_text(regions[r].volume),
                std::nullopt};
      if (regions[r].volume != 0) f.relative_size = Rational(abs(delta) / regions[r].volume);
      f.round_off = tolerance && f.relative_size && *f.relative_size <= *tolerance;
      all.push_back(std::move(f));
    }
  }
  if (options.edges) {
    couplings = io::read_edges_csv(io::read_file(*options.edges), *options.edges, mesh);
    for (const Edge_coupling& edge : couplings)
      if (edge.coupling < 0)
        all.push_back({"box data: negative coupling", edge.region,
                       "edge " + std::to_string(edge.i) + "-" + std::to_string(edge.j) + ": coupling " + exact_text(edge.coupling), std::nullopt});
  }

  const check::Reference_box_data reference = check::reference_box_data(mesh);
  summary.cells_without_circumsphere = reference.cells_without_circumsphere.size();
  if (!reference.cells_without_circumsphere.empty()) return;  // no box data to compare with (Delaunay lists those cells)
  summary.compared = true;
  std::vector<check::Box_data_difference> differences =
      check::box_data_differences(reference.data, couplings, volumes, options.edges.has_value(), options.volumes.has_value());
  std::stable_sort(differences.begin(), differences.end(), [](const auto& a, const auto& b) { return a.relative_size > b.relative_size; });
  for (const check::Box_data_difference& d : differences) {
    const bool coupling = d.kind == check::Box_data_difference::Kind::coupling;
    auto& largest = coupling ? regions.at(d.region).largest_coupling_difference : regions.at(d.region).largest_volume_difference;
    if (!largest) largest = d.relative_size;
    Finding f{coupling ? "box data: coupling differs from the mesh's own" : "box data: box volume differs from the mesh's own", d.region,
              (coupling ? "edge " + std::to_string(d.i) + "-" + std::to_string(d.j) + ": coupling " : "point " + std::to_string(d.i) + ": box volume ") +
                  exact_text(d.supplied) + ", the mesh's own " + exact_text(d.reference),
              d.relative_size};
    f.round_off = tolerance && *f.relative_size <= *tolerance;
    all.push_back(std::move(f));
  }
}

std::string region_label(const Mesh& mesh, std::optional<std::uint32_t> region) {
  return region ? "region '" + region_name(mesh, *region) + "'" : "the whole mesh";
}

/// The findings of one region (or of the whole mesh), grouped by kind, real ones first.
std::map<std::pair<bool, std::string>, std::vector<const Finding*>> grouped(const std::vector<Finding>& all, std::optional<std::uint32_t> region) {
  std::map<std::pair<bool, std::string>, std::vector<const Finding*>> groups;
  for (const Finding& f : all)
    if (f.region == region) groups[{f.round_off, f.kind}].push_back(&f);
  return groups;
}

void print_text(const std::string& file, const Mesh& mesh, const check::Check_report& report, const std::vector<Finding>& all,
                const std::vector<Region_summary>& regions, const std::optional<Rational>& tolerance, const Box_data_summary& box_data,
                bool quiet) {
  std::size_t real = 0, round_off = 0;
  for (const Finding& f : all) (f.round_off ? round_off : real) += 1;
  if (!quiet) {
    std::map<Cell_type, std::size_t> types;
    for (const Cell& c : mesh.cells) ++types[c.type];
    std::cout << file << ": " << mesh.points.size() << " points, " << mesh.cells.size() << " cells (" << types[Cell_type::tetrahedron]
              << " tetrahedra, " << types[Cell_type::pyramid] << " pyramids, " << types[Cell_type::prism] << " prisms, "
              << types[Cell_type::hexahedron] << " hexahedra), " << regions.size() << " regions, " << report.theorem_4.boundary_faces
              << " boundary and " << report.theorem_4.interface_faces << " interface faces\n";
    if (tolerance) std::cout << "tolerance " << to_exact_string(*tolerance) << ": sphere violations of relative size at most this are round-off\n";
    if (box_data.cells_without_circumsphere > 0)
      std::cout << "box data not compared with the mesh's own: " << box_data.cells_without_circumsphere << " cells have no circumsphere\n";
    auto print_groups = [&](std::optional<std::uint32_t> region) {
      for (const auto& [key, items] : grouped(all, region)) {
        std::cout << "  " << (key.first ? "round-off " : "") << key.second << ": " << items.size() << "\n";
        for (std::size_t i = 0; i < items.size() && i < listed_per_class; ++i) std::cout << "    " << items[i]->text << "\n";
        if (items.size() > listed_per_class) std::cout << "    ... and " << items.size() - listed_per_class << " more\n";
      }
    };
    for (std::uint32_t r = 0; r < regions.size(); ++r) {
      std::cout << region_label(mesh, r) << ": " << regions[r].cells << " cells, volume " << exact_text(regions[r].volume);
      if (regions[r].box_volume) std::cout << ", box volumes " << exact_text(*regions[r].box_volume);
      if (box_data.compared) {
        auto largest = [](const std::optional<Rational>& d) { return d ? exact_text(*d) : std::string("none"); };
        if (regions[r].box_volume) std::cout << ", largest box volume disagreement " << largest(regions[r].largest_volume_difference);
        std::cout << ", largest coupling disagreement " << largest(regions[r].largest_coupling_difference);
      }
      std::cout << "\n";
      print_groups(r);
    }
    if (!grouped(all, std::nullopt).empty()) {
      std::cout << region_label(mesh, std::nullopt) << ":\n";
      print_groups(std::nullopt);
    }
  }
  std::cout << file << ": " << (real == 0 ? "admissible" : "not admissible") << " (" << real << " violations, " << round_off << " round-off)\n";
}

void print_json(const std::string& file, const Mesh& mesh, const check::Check_report& report, const std::vector<Finding>& all,
                const std::vector<Region_summary>& regions, const std::optional<Rational>& tolerance, const Box_data_summary& box_data) {
  using nlohmann::json;
  std::size_t real = 0;
  for (const Finding& f : all) real += f.round_off ? 0 : 1;
  json out{{"mesh", file},
           {"points", mesh.points.size()},
           {"cells", mesh.cells.size()},
           {"boundary_faces", report.theorem_4.boundary_faces},
           {"interface_faces", report.theorem_4.interface_faces},
           {"tolerance", tolerance ? json(to_exact_string(*tolerance)) : json(nullptr)},
           {"admissible", real == 0},
           {"violations", real},
           {"round_off", all.size() - real},
           {"box_data_compared", box_data.compared},
           {"cells_without_circumsphere", box_data.cells_without_circumsphere}};
  auto region_json = [&](std::optional<std::uint32_t> region) {
    json entry{{"name", region ? json(region_name(mesh, *region)) : json(nullptr)}};
    if (region) {
      entry["cells"] = regions[*region].cells;
      entry["volume"] = regions[*region].volume.get_d();
      entry["volume_exact"] = to_exact_string(regions[*region].volume);
      if (regions[*region].box_volume) entry["box_volume_exact"] = to_exact_string(*regions[*region].box_volume);
      // Relative: |supplied - own| / |own| of the worst entry; null when none differs.
      auto largest = [](const std::optional<Rational>& d) { return d ? json(to_exact_string(*d)) : json(nullptr); };
      if (box_data.compared) {
        entry["largest_coupling_difference"] = largest(regions[*region].largest_coupling_difference);
        entry["largest_volume_difference"] = largest(regions[*region].largest_volume_difference);
      }
    }
    json classes = json::array();
    for (const auto& [key, items] : grouped(all, region)) {
      json listed = json::array();
      for (std::size_t i = 0; i < items.size() && i < listed_per_class; ++i) {
        json item{{"text", items[i]->text}};
        if (items[i]->relative_size) item["relative_size"] = to_exact_string(*items[i]->relative_size);
        listed.push_back(item);
      }
      classes.push_back({{"class", key.second}, {"round_off", key.first}, {"count", items.size()}, {"listed", listed}});
    }
    entry["classes"] = classes;
    return entry;
  };
  json list = json::array();
  for (std::uint32_t r = 0; r < regions.size(); ++r) list.push_back(region_json(r));
  if (!grouped(all, std::nullopt).empty()) list.push_back(region_json(std::nullopt));
  out["regions"] = list;
  std::cout << out.dump(2) << "\n";
}

std::optional<Rational> parse_tolerance(const std::optional<std::string>& text) {
  if (!text) return std::nullopt;
  Rational value;
  try {
    value = parse_rational(*text);
  } catch (const Input_error&) {
    throw Usage_error("--tolerance: '" + *text + "' is not an exact decimal or p/q");
  }
  if (value < 0) throw Usage_error("--tolerance must not be negative");
  return value;
}

}  // namespace

int run_check(const Check_options& options) {
  const std::optional<Rational> tolerance = parse_tolerance(options.tolerance);
  const Mesh mesh = io::read_mesh_file(options.mesh);
  const check::Check_report report = check::check_mesh(mesh);
  std::vector<Finding> all = findings(mesh, report, tolerance);

  std::vector<Region_summary> regions(mesh.region_names.size());
  for (const Cell& cell : mesh.cells) {
    if (cell.region >= regions.size()) regions.resize(cell.region + 1);
    ++regions[cell.region].cells;
  }
  for (const auto& [region, volume] : report.conformity.region_volumes) regions.at(region).volume = volume;
  Box_data_summary box_data;
  add_box_data_findings(mesh, options, regions, all, tolerance, box_data);

  if (options.json) print_json(options.mesh, mesh, report, all, regions, tolerance, box_data);
  else print_text(options.mesh, mesh, report, all, regions, tolerance, box_data, options.quiet);
  for (const Finding& f : all)
    if (!f.round_off) return exit_not_admissible;
  return 0;
}

}  // namespace metree::cli
