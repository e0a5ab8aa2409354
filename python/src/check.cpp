// metree.check_file and metree.check (docs/python.md): pipeline::check_mesh_file, the library call of
// `metree check`, on a file; pipeline::check_mesh_data on a mesh given as arrays. Both return the same
// plain report, whose "json" is the command line's `--json` text (pipeline::check_json).
#include <cmath>
#include <optional>

#include "bindings.hpp"
#include "io/vtk_order.hpp"
#include "metree/kernel/decimal.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/pipeline.hpp"

namespace metree::python {
namespace {

/// A C-contiguous two-dimensional buffer of `columns` columns (any when 0) of 8-byte items of kind
/// `kind` ('d' for doubles, 'i' for signed integers); what the package's numpy.ascontiguousarray gives.
/// \throws Input_error naming `what` for anything else.
py::buffer_info table(const py::buffer& buffer, const std::string& what, char kind, std::size_t columns) {
  py::buffer_info info = buffer.request();
  std::string format = info.format;
  if (!format.empty() && (format[0] == '@' || format[0] == '=' || format[0] == '<')) format.erase(0, 1);
  const bool right_kind = kind == 'd' ? format == "d" : format == "l" || format == "q";
  if (!right_kind || info.itemsize != 8)
    throw Input_error(what + ": expected " + (kind == 'd' ? "float64" : "int64") + " values, not the buffer format '" + info.format + "'");
  const std::size_t ndim = kind == 'd' || columns > 0 ? 2 : 1;
  if (static_cast<std::size_t>(info.ndim) != ndim || (columns > 0 && static_cast<std::size_t>(info.shape[1]) != columns))
    throw Input_error(what + ": expected an array of shape " + (ndim == 1 ? std::string("(n,)") : "(n, " + std::to_string(columns) + ")") +
                      ", not one of " + std::to_string(info.ndim) + " dimensions" +
                      (info.ndim == 2 ? " with " + std::to_string(info.shape[1]) + " columns" : std::string()));
  py::ssize_t stride = info.itemsize;
  for (py::ssize_t k = info.ndim - 1; k >= 0; --k) {
    if (info.shape[k] > 1 && info.strides[k] != stride) throw Input_error(what + ": the array is not C-contiguous");
    stride *= info.shape[k];
  }
  return info;
}

std::vector<Rational_point> points_of_doubles(const py::buffer& buffer) {
  const py::buffer_info info = table(buffer, "points", 'd', 3);
  const double* values = static_cast<const double*>(info.ptr);
  std::vector<Rational_point> points(static_cast<std::size_t>(info.shape[0]));
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      const double x = values[3 * i + k];
      if (!std::isfinite(x)) throw Input_error("points[" + std::to_string(i) + "][" + std::to_string(k) + "] is not finite: " + std::to_string(x));
      points[i][k] = Rational(x);  // exactly: mpq_set_d
    }
  return points;
}

std::vector<Rational_point> points_of_strings(const std::vector<std::vector<std::string>>& rows) {
  std::vector<Rational_point> points(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string where = "points[" + std::to_string(i) + "]";
    if (rows[i].size() != 3) throw Input_error(where + ": expected 3 coordinates, not " + std::to_string(rows[i].size()));
    for (std::size_t k = 0; k < 3; ++k) {
      try {
        points[i][k] = parse_rational(rows[i][k]);
      } catch (const Input_error& e) {
        throw Input_error(where + "[" + std::to_string(k) + "]: " + e.what());
      }
    }
  }
  return points;
}

Cell_type cell_type_of_name(const std::string& name) {
  for (const Cell_type type : all_cell_types)
    if (name == meshio_name(type)) return type;
  throw Input_error("cells: '" + name + "' is not a cell type metree judges (tetra, pyramid, wedge, hexahedron)");
}

/// Appends a block of cells of one type: rows of vertex indices (meshio's order, which is Gmsh's, or
/// VTK's when `vtk`), with a region per row or region 0.
void add_block(Mesh& mesh, const std::string& name, const py::buffer& vertices, const py::object& regions, bool vtk) {
  const Cell_type type = cell_type_of_name(name);
  const std::size_t k = vertex_count(type);
  const std::string what = "cells['" + name + "']";
  const py::buffer_info rows = table(vertices, what, 'i', k);
  const std::int64_t* v = static_cast<const std::int64_t*>(rows.ptr);
  const std::size_t m = static_cast<std::size_t>(rows.shape[0]);
  std::optional<py::buffer_info> region_rows;
  if (!regions.is_none()) {
    region_rows = table(regions.cast<py::buffer>(), "cell_regions['" + name + "']", 'i', 0);
    if (static_cast<std::size_t>(region_rows->shape[0]) != m)
      throw Input_error("cell_regions['" + name + "']: " + std::to_string(region_rows->shape[0]) + " regions for " + std::to_string(m) + " cells");
  }
  const auto order = io::vtk_order(type);
  const std::int64_t points = static_cast<std::int64_t>(mesh.points.size());
  for (std::size_t c = 0; c < m; ++c) {
    Cell cell{type, std::vector<std::uint32_t>(k), 0};
    for (std::size_t i = 0; i < k; ++i) {
      const std::int64_t index = v[k * c + i];
      if (index < 0 || index >= points)
        throw Input_error(what + "[" + std::to_string(c) + "]: vertex " + std::to_string(index) + " is not one of the " +
                          std::to_string(points) + " points (0 to " + std::to_string(points - 1) + ")");
      cell.vertices[vtk ? order[i] : i] = static_cast<std::uint32_t>(index);
    }
    if (region_rows) {
      const std::int64_t region = static_cast<const std::int64_t*>(region_rows->ptr)[c];
      if (region < 0 || region >= std::int64_t{0xffffffff})
        throw Input_error("cell_regions['" + name + "'][" + std::to_string(c) + "]: " + std::to_string(region) + " is not a region number (0 or more)");
      cell.region = static_cast<std::uint32_t>(region);
    }
    mesh.cells.push_back(std::move(cell));
  }
}

std::optional<Rational> tolerance_of(const std::optional<std::string>& text) {
  if (!text) return std::nullopt;
  Rational value;
  try {
    value = parse_rational(*text);
  } catch (const Input_error& e) {
    throw Input_error(std::string("tolerance: ") + e.what());
  }
  if (value < 0) throw Input_error("tolerance must not be negative, not '" + *text + "'");
  return value;
}

py::object optional_rational(const std::optional<Rational>& value) {
  return value ? py::object(py::str(to_exact_string(*value))) : py::object(py::none());
}

pipeline::Check_file_options check_options(const std::string& mesh, const std::optional<std::string>& tolerance,
                                           const std::optional<std::string>& edges, const std::optional<std::string>& volumes,
                                           unsigned threads, bool reference) {
  pipeline::Check_file_options options;
  options.mesh = mesh;
  options.tolerance = tolerance_of(tolerance);
  options.edges = edges;
  options.volumes = volumes;
  options.threads = threads;
  options.reference = reference;
  return options;
}

py::dict check_file(const std::string& path, const std::optional<std::string>& tolerance, const std::optional<std::string>& edges,
                    const std::optional<std::string>& volumes, unsigned threads, bool reference) {
  const pipeline::Check_file_options options = check_options(path, tolerance, edges, volumes, threads, reference);
  std::optional<pipeline::Check_file_result> result;
  {
    py::gil_scoped_release unlocked;
    result = pipeline::check_mesh_file(options);
  }
  return report_dict(path, *result);
}

py::dict check_arrays(const py::object& points, const py::object& points_exact, const py::list& blocks,
                      const std::vector<std::string>& region_names, const std::optional<std::string>& tolerance,
                      const std::optional<std::string>& edges, const std::optional<std::string>& volumes, unsigned threads,
                      bool reference, const std::string& name) {
  Mesh mesh;
  mesh.points = points_exact.is_none() ? points_of_doubles(points.cast<py::buffer>())
                                       : points_of_strings(points_exact.cast<std::vector<std::vector<std::string>>>());
  for (const py::handle block : blocks) {
    const auto [type, vertices, regions, vtk] = block.cast<std::tuple<std::string, py::buffer, py::object, bool>>();
    add_block(mesh, type, vertices, regions, vtk);
  }
  mesh.region_names = region_names;
  validate_mesh(mesh);
  const pipeline::Check_file_options options = check_options(name, tolerance, edges, volumes, threads, reference);
  std::optional<pipeline::Check_file_result> result;
  {
    py::gil_scoped_release unlocked;
    result = pipeline::check_mesh_data(std::move(mesh), options);
  }
  return report_dict(name, *result);
}

}  // namespace

const char* meshio_name(Cell_type type) {
  switch (type) {
    case Cell_type::tetrahedron: return "tetra";
    case Cell_type::pyramid: return "pyramid";
    case Cell_type::prism: return "wedge";
    case Cell_type::hexahedron: return "hexahedron";
  }
  return "?";
}

py::dict report_dict(const std::string& name, const pipeline::Check_file_result& result) {
  const check::Findings& f = result.findings;
  const check::Check_report& report = result.report;
  py::list findings;
  for (const check::Finding& item : f.items) {
    py::dict entry;
    entry["kind"] = item.kind;
    entry["region"] = item.region ? py::object(py::int_(*item.region)) : py::object(py::none());
    entry["text"] = item.text;
    entry["relative_size"] = optional_rational(item.relative_size);
    entry["round_off"] = item.round_off;
    findings.append(entry);
  }
  py::list regions;
  for (std::uint32_t r = 0; r < f.regions.size(); ++r) {
    const check::Region_summary& s = f.regions[r];
    py::dict entry;
    entry["name"] = region_name(result.mesh, r);
    entry["cells"] = s.cells;
    set_rational(entry, "volume", s.volume);
    entry["box_volume"] = optional_rational(s.box_volume);
    entry["largest_coupling_difference"] = optional_rational(s.largest_coupling_difference);
    entry["largest_volume_difference"] = optional_rational(s.largest_volume_difference);
    regions.append(entry);
  }
  py::dict counts;
  counts["conformity"] = report.conformity.violations.size();
  counts["delaunay"] = report.delaunay.violations.size();
  counts["theorem_4"] = report.theorem_4.violations.size();
  counts["voronoi"] = report.voronoi.violations.size();
  py::dict out;
  out["mesh"] = name;
  out["points"] = result.mesh.points.size();
  out["cells"] = result.mesh.cells.size();
  out["boundary_faces"] = report.theorem_4.boundary_faces;
  out["interface_faces"] = report.theorem_4.interface_faces;
  out["tolerance"] = optional_rational(f.tolerance);
  out["admissible"] = f.admissible();
  out["violations"] = f.violations();
  out["round_off"] = f.round_off();
  out["box_data_compared"] = f.box_data_compared;
  out["cells_without_circumsphere"] = f.cells_without_circumsphere;
  out["checker_violations"] = counts;
  out["findings"] = findings;
  out["regions"] = regions;
  out["json"] = pipeline::check_json(name, result);
  return out;
}

void bind_check(py::module_& module) {
  using py::arg;
  module.def("check_file", &check_file, arg("path"), arg("tolerance"), arg("edges"), arg("volumes"), arg("threads"), arg("reference"),
             "pipeline::check_mesh_file: `metree check PATH` as a report dict");
  module.def("check_arrays", &check_arrays, arg("points"), arg("points_exact"), arg("blocks"), arg("region_names"), arg("tolerance"),
             arg("edges"), arg("volumes"), arg("threads"), arg("reference"), arg("name"),
             "pipeline::check_mesh_data on a mesh of arrays: blocks are (meshio type, int64 (M, k) vertices, int64 (M,) regions "
             "or None, VTK order)");
  py::list names;
  for (const Cell_type type : all_cell_types) names.append(py::make_tuple(meshio_name(type), vertex_count(type)));
  module.attr("cell_types") = names;
}

}  // namespace metree::python
