// points.csv (docs/formats.md): the exact coordinates beside the rounded ones.

#include "metree/io.hpp"
#include "text.hpp"
#include "text_buffer.hpp"

namespace metree::io {

namespace {
constexpr std::string_view points_header = "i,x,y,z,x_exact,y_exact,z_exact";

}  // namespace

std::string write_points_csv(const Mesh& mesh) {
  detail::Text_buffer out(64 * mesh.points.size());
  out << points_header << "\n";
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    const Rational_point& p = mesh.points[i];
    out << i << "," << detail::as_double(p[0]) << "," << detail::as_double(p[1]) << "," << detail::as_double(p[2]) << ","
        << detail::as_exact(p[0]) << "," << detail::as_exact(p[1]) << "," << detail::as_exact(p[2]) << "\n";
  }
  return std::move(out).str();
}

std::vector<Rational_point> read_points_csv(std::string_view text, const std::string& file) {
  std::vector<Rational_point> points;
  detail::for_each_csv_row(text, file, points_header, "E1020", [&](const std::vector<std::string_view>& fields, int line) {
    if (fields.size() != 7) detail::fail(file, line, "E1021", "a row has 7 fields, this one " + std::to_string(fields.size()));
    std::uint64_t index = 0;
    if (!detail::parse_unsigned(fields[0], index) || index != points.size())
      detail::fail(file, line, "E1021", "row " + std::to_string(points.size()) + " has i = " + detail::quoted_token(fields[0]));
    Rational_point p;
    for (std::size_t k = 0; k < 3; ++k) p[k] = detail::exact_field(fields[4 + k], file, line);
    points.push_back(p);
  });
  return points;
}

}  // namespace metree::io
