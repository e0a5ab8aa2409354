// The box-method data of issue 6 (docs/formats.md, "edges.csv", "volumes.csv"), read for metree check.
#include "metree/io.hpp"
#include "text.hpp"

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

}  // namespace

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
