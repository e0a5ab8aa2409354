// points.csv (docs/formats.md): the exact coordinates beside the rounded ones.
#include <sstream>

#include "metree/io.hpp"
#include "metree/kernel/decimal.hpp"
#include "metree/kernel/errors.hpp"
#include "text.hpp"

namespace metree::io {

namespace {
constexpr std::string_view points_header = "i,x,y,z,x_exact,y_exact,z_exact";

std::vector<std::string_view> split(std::string_view line, char separator) {
  std::vector<std::string_view> fields;
  for (std::size_t begin = 0;;) {
    const std::size_t end = line.find(separator, begin);
    fields.push_back(line.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin));
    if (end == std::string_view::npos) return fields;
    begin = end + 1;
  }
}
}  // namespace

std::string write_points_csv(const Mesh& mesh) {
  std::ostringstream out;
  out << points_header << "\n";
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    const Rational_point& p = mesh.points[i];
    out << i << "," << detail::to_double_text(p[0]) << "," << detail::to_double_text(p[1]) << "," << detail::to_double_text(p[2]) << ","
        << to_exact_string(p[0]) << "," << to_exact_string(p[1]) << "," << to_exact_string(p[2]) << "\n";
  }
  return out.str();
}

std::vector<Rational_point> read_points_csv(std::string_view text, const std::string& file) {
  std::vector<Rational_point> points;
  int line = 0;
  for (std::size_t begin = 0; begin < text.size();) {
    const std::size_t end = text.find('\n', begin);
    std::string_view row = text.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin);
    begin = end == std::string_view::npos ? text.size() : end + 1;
    ++line;
    if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
    if (line == 1) {
      if (row != points_header) detail::fail(file, line, "E1020", "the header must be '" + std::string(points_header) + "', found " + detail::quoted_token(row));
      continue;
    }
    if (row.empty()) continue;
    const auto fields = split(row, ',');
    if (fields.size() != 7) detail::fail(file, line, "E1021", "a row has 7 fields, this one " + std::to_string(fields.size()));
    std::uint64_t index = 0;
    if (!detail::parse_unsigned(fields[0], index) || index != points.size())
      detail::fail(file, line, "E1021", "row " + std::to_string(points.size()) + " has i = " + detail::quoted_token(fields[0]));
    Rational_point p;
    for (std::size_t k = 0; k < 3; ++k) {
      try {
        p[k] = parse_rational(fields[4 + k]);
      } catch (const Input_error&) {
        detail::fail(file, line, "E1003", "an exact coordinate must be p/q or a decimal, found " + detail::quoted_token(fields[4 + k]));
      }
    }
    points.push_back(p);
  }
  if (line == 0) detail::fail(file, 1, "E1020", "the file is empty; the header must be '" + std::string(points_header) + "'");
  return points;
}

}  // namespace metree::io
