// metree.mesh (docs/python.md): pipeline::run_pipeline on a device file, as `metree mesh` runs it, and
// the result kept whole on the C++ side: the package asks for the points, cells, box data and fields
// as arrays, exact strings only on request, and for the files of `metree mesh` (Meshed.write).
#include <array>
#include <memory>
#include <optional>

#include "bindings.hpp"
#include "metree/check/findings.hpp"
#include "metree/kernel/errors.hpp"

namespace metree::python {
namespace {

class Meshed {
 public:
  explicit Meshed(pipeline::Pipeline_result result) : result_(std::move(result)) {}

  const Mesh& mesh() const { return *result_.meshed.mesh; }
  const Box_data& box_data() const { return *result_.meshed.box_data; }

  py::bytearray points() const {
    std::vector<double> values;
    values.reserve(3 * mesh().points.size());
    for (const Rational_point& p : mesh().points)
      for (const Rational& x : p) values.push_back(x.get_d());
    return to_bytes(values);
  }

  py::list points_exact() const {
    py::list rows;
    for (const Rational_point& p : mesh().points) rows.append(exact_point(p));
    return rows;
  }

  /// Per cell type present, in metree's order of types: (meshio name, int64 vertices row by row,
  /// int64 regions, int64 indices of the cells in metree's cell order).
  py::list cell_blocks() const {
    py::list blocks;
    for (const Cell_type type : all_cell_types) {
      std::vector<std::int64_t> vertices, regions, indices;
      for (std::size_t c = 0; c < mesh().cells.size(); ++c) {
        const Cell& cell = mesh().cells[c];
        if (cell.type != type) continue;
        vertices.insert(vertices.end(), cell.vertices.begin(), cell.vertices.end());
        regions.push_back(cell.region);
        indices.push_back(static_cast<std::int64_t>(c));
      }
      if (!indices.empty())
        blocks.append(py::make_tuple(meshio_name(type), vertex_count(type), to_bytes(vertices), to_bytes(regions), to_bytes(indices)));
    }
    return blocks;
  }

  std::vector<std::string> region_names() const { return mesh().region_names; }

  py::list point_fields() const {
    py::list fields;
    for (const pipeline::Point_field& field : result_.point_fields) fields.append(py::make_tuple(field.name, to_bytes(field.values)));
    return fields;
  }

  /// Box_data::volumes as (int64 points, int64 regions, float64 volumes, exact texts or None).
  py::tuple box_volumes(bool exact) const {
    std::vector<std::int64_t> points, regions;
    std::vector<double> values;
    py::list texts;
    for (const Box_volume& v : box_data().volumes) {
      points.push_back(v.point);
      regions.push_back(v.region);
      values.push_back(v.volume.get_d());
      if (exact) texts.append(to_exact_string(v.volume));
    }
    return py::make_tuple(to_bytes(points), to_bytes(regions), to_bytes(values), exact ? py::object(texts) : py::object(py::none()));
  }

  /// Box_data::couplings as (int64 i, int64 j, int64 regions, float64 couplings, exact texts or None).
  py::tuple couplings(bool exact) const {
    std::vector<std::int64_t> i, j, regions;
    std::vector<double> values;
    py::list texts;
    for (const Edge_coupling& e : box_data().couplings) {
      i.push_back(e.i);
      j.push_back(e.j);
      regions.push_back(e.region);
      values.push_back(e.coupling.get_d());
      if (exact) texts.append(to_exact_string(e.coupling));
    }
    return py::make_tuple(to_bytes(i), to_bytes(j), to_bytes(regions), to_bytes(values), exact ? py::object(texts) : py::object(py::none()));
  }

  /// The counts of `metree mesh`'s summary (summary.json's "counts" and "check", in part).
  py::dict summary() const {
    const pipeline::Pipeline_result& p = result_;
    py::dict out;
    out["device"] = p.input.device.name;
    out["file"] = p.input.file;
    out["macro_elements"] = p.grid.elements.size();
    out["leaves"] = p.meshed.counts.leaves;
    out["points"] = mesh().points.size();
    out["cells"] = mesh().cells.size();
    out["smoothing_loops"] = p.meshed.smoothed.loops;
    out["points_before_smoothing"] = p.meshed.smoothed.points_before;
    out["added_points"] = p.meshed.smoothed.points_added;
    out["inserted_points"] = p.meshed.smoothed.points_inserted;
    out["smoothing_refinements"] = p.meshed.smoothed.refinements;
    out["tets_only"] = p.options.mesh.tets_only;
    out["isotropic"] = p.options.isotropic;
    out["balance"] = pipeline::to_string(p.options.mesh.balance);
    out["checked"] = p.meshed.report.has_value();
    return out;
  }

  /// The checkers' report of the pipeline's own check, as metree.check gives it; None when the check
  /// policy skipped it.
  py::object report() const {
    if (!result_.meshed.report) return py::none();
    pipeline::Check_file_result checked{mesh(), *result_.meshed.report, {}};
    checked.findings = check::classify_findings(checked.mesh, checked.report, std::nullopt);
    return report_dict(result_.input.file, checked);
  }

  /// The six files of `metree mesh` written into `directory` atomically, as `metree mesh -o` does.
  void write(const std::string& directory, const std::string& msh_version) const {
    pipeline::Mesh_file_options options;
    if (msh_version == "2.2") options.msh_version = io::Msh_version::v2_2;
    else if (msh_version != "4.1") throw Input_error("msh_version must be '4.1' or '2.2', not '" + msh_version + "'");
    py::gil_scoped_release unlocked;
    io::write_directory_atomically(directory, pipeline::mesh_files(result_, options));
  }

 private:
  pipeline::Pipeline_result result_;
};

struct Mesh_arguments {
  std::optional<std::vector<std::string>> max_size, min_size;
  std::optional<int> max_depth;
  std::optional<std::uint64_t> max_points;
  std::optional<std::string> max_asinh_difference;
  bool isotropic = false;
  std::string balance;
  std::optional<std::size_t> max_smoothing_loops, max_grid_lines;
  std::optional<bool> check;
  unsigned threads = 0;
  bool tets_only = false;
};

pipeline::Pipeline_options pipeline_options(const Mesh_arguments& a) {
  pipeline::Pipeline_options options;
  if (a.max_grid_lines) options.grid.max_lines_per_axis = *a.max_grid_lines;
  if (a.max_size) options.refinement.max_size = pipeline::parse_axis_lengths(*a.max_size, "max_size");
  if (a.min_size) options.refinement.min_size = pipeline::parse_axis_lengths(*a.min_size, "min_size");
  options.refinement.max_depth = a.max_depth;
  options.refinement.max_points = a.max_points;
  if (a.max_asinh_difference) options.refinement.max_asinh_difference = pipeline::parse_positive(*a.max_asinh_difference, "max_asinh_difference");
  options.isotropic = a.isotropic;
  const auto balance = pipeline::balance_variant_from_string(a.balance);
  if (!balance) throw Input_error("balance must be 'synchronous' or 'algorithm2', not '" + a.balance + "'");
  options.mesh.balance = *balance;
  if (a.max_smoothing_loops) options.mesh.max_smoothing_loops = *a.max_smoothing_loops;
  options.mesh.check = !a.check ? pipeline::Check_policy::automatic : *a.check ? pipeline::Check_policy::always : pipeline::Check_policy::never;
  options.mesh.threads = a.threads;
  options.mesh.tets_only = a.tets_only;
  return options;
}

std::unique_ptr<Meshed> mesh_device(const std::string& path, const Mesh_arguments& arguments) {
  const pipeline::Pipeline_options options = pipeline_options(arguments);
  py::gil_scoped_release unlocked;
  return std::make_unique<Meshed>(pipeline::run_pipeline(pipeline::read_pipeline_input(path, {options.grid}), options));
}

}  // namespace

void bind_mesh(py::module_& module) {
  using py::arg;
  py::class_<Meshed>(module, "Meshed", "the result of pipeline::run_pipeline, kept whole")
      .def("points", &Meshed::points)
      .def("points_exact", &Meshed::points_exact)
      .def("cell_blocks", &Meshed::cell_blocks)
      .def("region_names", &Meshed::region_names)
      .def("point_fields", &Meshed::point_fields)
      .def("box_volumes", &Meshed::box_volumes, arg("exact"))
      .def("couplings", &Meshed::couplings, arg("exact"))
      .def("summary", &Meshed::summary)
      .def("report", &Meshed::report)
      .def("write", &Meshed::write, arg("directory"), arg("msh_version"));
  module.def(
      "mesh",
      [](const std::string& path, std::optional<std::vector<std::string>> max_size, std::optional<std::vector<std::string>> min_size,
         std::optional<int> max_depth, std::optional<std::uint64_t> max_points, std::optional<std::string> max_asinh_difference,
         bool isotropic, std::string balance, std::optional<std::size_t> max_smoothing_loops, std::optional<std::size_t> max_grid_lines,
         std::optional<bool> check, unsigned threads, bool tets_only) {
        return mesh_device(path, Mesh_arguments{std::move(max_size), std::move(min_size), max_depth, max_points,
                                                std::move(max_asinh_difference), isotropic, std::move(balance), max_smoothing_loops,
                                                max_grid_lines, check, threads, tets_only});
      },
      arg("path"), arg("max_size"), arg("min_size"), arg("max_depth"), arg("max_points"), arg("max_asinh_difference"), arg("isotropic"),
      arg("balance"), arg("max_smoothing_loops"), arg("max_grid_lines"), arg("check"), arg("threads"), arg("tets_only"),
      "pipeline::run_pipeline on a device file, as `metree mesh` runs it (lengths and numbers as exact texts)");
}

}  // namespace metree::python
