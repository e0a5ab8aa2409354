// The box-method data of issue 6 (docs/formats.md, "edges.csv", "volumes.csv"): written for the
// voronoi stage's output, read for metree check.
#include "metree/io.hpp"
#include "metree/kernel/errors.hpp"
#include "text.hpp"
#include "text_buffer.hpp"

namespace metree::io {
namespace {

constexpr std::string_view volumes_header = "i,region,volume,volume_exact";
constexpr std::string_view edges_header = "i,j,region,coupling,coupling_exact";

std::uint32_t point_field(std::string_view field, const Mesh& mesh, const std::string& file, int line) {
  std::uint64_t index = 0;
  if (!detail::parse_unsigned(field, index) || index >= mesh.points.size())
    detail::fail(file, line, "E1031", "point " + detail::quoted_token(field) + " is not a point of the mesh (0.." + std::to_string(mesh.points.size()) + ")");
  return static_cast<std::uint32_t>(index);
}

std::uint32_t region_field(std::string_view field, const Mesh& mesh, const std::string& file, int line) {
  for (std::uint32_t r = 0; r < mesh.region_names.size(); ++r)
    if (mesh.region_names[r] == field) return r;
  detail::fail(file, line, "E1031", "region " + detail::quoted_token(field) + " is not a region of the mesh");
}

void require_fields(const std::vector<std::string_view>& fields, std::size_t count, const std::string& file, int line) {
  if (fields.size() != count)
    detail::fail(file, line, "E1031", "a row has " + std::to_string(count) + " fields, this one " + std::to_string(fields.size()));
}

/// The name written for a region: the mesh's name (the readers look regions up by name), which must be
/// writable and hold no comma (the CSV fields are not quoted).
const std::string& csv_region(const Mesh& mesh, std::uint32_t region) {
  if (region >= mesh.region_names.size())
    throw Input_error("region " + std::to_string(region) + " has no name in the mesh (" + std::to_string(mesh.region_names.size()) +
                      " names): edges.csv and volumes.csv name regions");
  const std::string& name = mesh.region_names[region];
  if (!detail::is_writable_name(name) || name.find(',') != std::string::npos)
    throw Input_error("region name " + detail::quoted_token(name) + " cannot be written to a CSV file: it is empty or holds a ',', a '\"' or a control character");
  return name;
}

void require_point(const Mesh& mesh, std::uint32_t point) {
  if (point >= mesh.points.size())
    throw Input_error("point " + std::to_string(point) + " is not a point of the mesh (" + std::to_string(mesh.points.size()) + " points)");
}

}  // namespace

std::string write_volumes_csv(const Mesh& mesh, const Box_data& data) {
  detail::Text_buffer out(64 * data.volumes.size());
  out << volumes_header << "\n";
  for (const Box_volume& v : data.volumes) {
    require_point(mesh, v.point);
    out << v.point << "," << csv_region(mesh, v.region) << "," << detail::as_double(v.volume) << "," << detail::as_exact(v.volume) << "\n";
  }
  return std::move(out).str();
}

std::string write_edges_csv(const Mesh& mesh, const Box_data& data) {
  detail::Text_buffer out(64 * data.couplings.size());
  out << edges_header << "\n";
  for (const Edge_coupling& c : data.couplings) {
    if (c.coupling == 0) continue;  // degenerate faces have no row (docs/formats.md)
    require_point(mesh, c.j);
    if (c.i >= c.j) throw Input_error("edge " + std::to_string(c.i) + "," + std::to_string(c.j) + " is not written with i < j");
    out << c.i << "," << c.j << "," << csv_region(mesh, c.region) << "," << detail::as_double(c.coupling) << ","
        << detail::as_exact(c.coupling) << "\n";
  }
  return std::move(out).str();
}

std::vector<Box_volume> read_volumes_csv(std::string_view text, const std::string& file, const Mesh& mesh) {
  std::vector<Box_volume> rows;
  detail::for_each_csv_row(text, file, volumes_header, "E1030", [&](const std::vector<std::string_view>& fields, int line) {
    require_fields(fields, 4, file, line);
    rows.push_back({point_field(fields[0], mesh, file, line), region_field(fields[1], mesh, file, line), detail::exact_field(fields[3], file, line)});
  });
  return rows;
}

std::vector<Edge_coupling> read_edges_csv(std::string_view text, const std::string& file, const Mesh& mesh) {
  std::vector<Edge_coupling> rows;
  detail::for_each_csv_row(text, file, edges_header, "E1030", [&](const std::vector<std::string_view>& fields, int line) {
    require_fields(fields, 5, file, line);
    const std::uint32_t i = point_field(fields[0], mesh, file, line), j = point_field(fields[1], mesh, file, line);
    if (i >= j) detail::fail(file, line, "E1031", "an edge is written with i < j, this one " + std::to_string(i) + "," + std::to_string(j));
    rows.push_back({i, j, region_field(fields[2], mesh, file, line), detail::exact_field(fields[4], file, line)});
  });
  return rows;
}

}  // namespace metree::io
