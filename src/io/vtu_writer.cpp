// VTK XML UnstructuredGrid writer, ASCII (docs/formats.md, "mesh.vtu").

#include "metree/io.hpp"
#include "metree/kernel/errors.hpp"
#include "text.hpp"
#include "text_buffer.hpp"
#include "vtk_order.hpp"

namespace metree::io {
namespace {

void open_array(detail::Text_buffer& out, const char* type, const std::string& name, const std::string& extra = {}) {
  out << "<DataArray type=\"" << type << "\"";
  if (!name.empty()) out << " Name=\"" << name << "\"";
  out << extra << " format=\"ascii\">\n";
}

}  // namespace

std::string write_vtu(const Mesh& mesh, const std::vector<Point_data>& point_data) {
  validate_mesh(mesh);
  detail::require_writable_names(mesh);
  for (const Point_data& data : point_data)
    if (data.values.size() != mesh.points.size())
      throw Internal_error("write_vtu: point data '" + data.name + "' has " + std::to_string(data.values.size()) + " values for " +
                           std::to_string(mesh.points.size()) + " points");
  std::uint32_t region_count = static_cast<std::uint32_t>(mesh.region_names.size());
  for (const Cell& cell : mesh.cells) region_count = std::max(region_count, cell.region + 1);

  detail::Text_buffer out(80 * (mesh.points.size() + mesh.cells.size()));
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n";
  // The names as VTK encodes string arrays in ASCII (each name's bytes, then 0), typed UInt8 so that
  // readers without String arrays (meshio 5) read the file.
  detail::Text_buffer bytes;
  std::size_t byte_count = 0;
  for (std::uint32_t r = 0; r < region_count; ++r) {
    for (const char c : region_name(mesh, r)) bytes << static_cast<unsigned>(static_cast<unsigned char>(c)) << " ", ++byte_count;
    bytes << "0\n", ++byte_count;
  }
  out << "<FieldData>\n";
  open_array(out, "UInt8", "region_names", " NumberOfTuples=\"" + std::to_string(byte_count) + "\"");
  out << std::move(bytes).str() << "</DataArray>\n</FieldData>\n";
  out << "<Piece NumberOfPoints=\"" << mesh.points.size() << "\" NumberOfCells=\"" << mesh.cells.size() << "\">\n";
  if (!point_data.empty()) {
    out << "<PointData>\n";
    for (const Point_data& data : point_data) {
      open_array(out, "Float64", data.name);
      for (double v : data.values) out << detail::as_double(v) << "\n";
      out << "</DataArray>\n";
    }
    out << "</PointData>\n";
  }
  out << "<CellData>\n";
  open_array(out, "Int32", "region");
  for (const Cell& cell : mesh.cells) out << cell.region << "\n";
  out << "</DataArray>\n</CellData>\n<Points>\n";
  open_array(out, "Float64", "", " NumberOfComponents=\"3\"");
  for (const Rational_point& p : mesh.points)
    out << detail::as_double(p[0]) << " " << detail::as_double(p[1]) << " " << detail::as_double(p[2]) << "\n";
  out << "</DataArray>\n</Points>\n<Cells>\n";
  open_array(out, "Int64", "connectivity");
  for (const Cell& cell : mesh.cells) {
    const auto order = vtk_order(cell.type);
    for (std::size_t i = 0; i < cell.vertices.size(); ++i) out << (i ? " " : "") << cell.vertices[order[i]];
    out << "\n";
  }
  out << "</DataArray>\n";
  open_array(out, "Int64", "offsets");
  std::size_t offset = 0;
  for (const Cell& cell : mesh.cells) out << (offset += cell.vertices.size()) << "\n";
  out << "</DataArray>\n";
  open_array(out, "UInt8", "types");
  for (const Cell& cell : mesh.cells) out << vtk_cell_type(cell.type) << "\n";
  out << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return std::move(out).str();
}

}  // namespace metree::io
