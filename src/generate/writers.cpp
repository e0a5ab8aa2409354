// The device as TetGen .poly and Gmsh .geo text (metree/generate.hpp); TOML is toml_writer.cpp's.
#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "metree/generate.hpp"
#include "metree/geometry/fit.hpp"

namespace metree::generate {
namespace {

using geometry::Device;
using geometry::Region_polyhedron;

std::string point_text(const Rational_point& p, const char* separator) {
  return exact_decimal(p[0]) + separator + exact_decimal(p[1]) + separator + exact_decimal(p[2]);
}

/// The device's boundary complex: every vertex and every face once, each face with the regions it bounds.
struct Complex {
  std::vector<Rational_point> vertices;          // numbered from 0
  std::vector<std::vector<int>> faces;           // the first region's cycle, outward from that region
  std::vector<int> face_regions;                 // how many regions a face bounds: 1 or 2
  std::vector<std::vector<int>> region_faces;    // per region: +(f + 1) when its cycle is the face's, -(f + 1) reversed
  std::vector<Rational_point> region_points;     // strictly inside each region
};

bool has_same_orientation(const std::vector<int>& stored, const std::vector<int>& cycle) {
  const auto at = std::find(cycle.begin(), cycle.end(), stored[0]);
  const std::size_t i = static_cast<std::size_t>(at - cycle.begin());
  return cycle[(i + 1) % cycle.size()] == stored[1];
}

/// The vertex centroid of a convex region rounded down to 1/1000, checked to lie strictly inside.
Rational_point region_point(const Region_polyhedron& polyhedron, const std::string& name) {
  Rational_point centre{0, 0, 0};
  for (const auto& v : polyhedron.vertices)
    for (int a = 0; a < 3; ++a) centre[a] += v[a];
  for (int a = 0; a < 3; ++a) {
    const Rational scaled = centre[a] * 1000 / static_cast<long>(polyhedron.vertices.size());
    mpz_class floor;
    mpz_fdiv_q(floor.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
    centre[a] = Rational(floor, 1000);
    centre[a].canonicalize();
  }
  if (geometry::side_of(polyhedron, centre) != -1)
    throw std::logic_error("the region point of region '" + name + "' is not inside it: is the region convex?");
  return centre;
}

Complex boundary_complex(const Device& device) {
  Complex c;
  std::map<Rational_point, int> vertex_numbers;
  std::map<std::vector<int>, int> face_numbers;  // by sorted corners
  for (const auto& region : device.regions) {
    const Region_polyhedron polyhedron = geometry::boundary(region.shape);
    std::vector<int> numbers;
    for (const auto& v : polyhedron.vertices) {
      const auto [it, inserted] = vertex_numbers.emplace(v, static_cast<int>(c.vertices.size()));
      if (inserted) c.vertices.push_back(v);
      numbers.push_back(it->second);
    }
    auto& faces = c.region_faces.emplace_back();
    for (const auto& face : polyhedron.faces) {
      std::vector<int> cycle;
      for (const int i : face) cycle.push_back(numbers[static_cast<std::size_t>(i)]);
      std::vector<int> key = cycle;
      std::sort(key.begin(), key.end());
      const auto [it, inserted] = face_numbers.emplace(key, static_cast<int>(c.faces.size()));
      const int f = it->second;
      if (inserted) {
        c.faces.push_back(cycle);
        c.face_regions.push_back(1);
        faces.push_back(f + 1);
      } else {
        ++c.face_regions[static_cast<std::size_t>(f)];
        faces.push_back(has_same_orientation(c.faces[static_cast<std::size_t>(f)], cycle) ? f + 1 : -(f + 1));
      }
    }
    c.region_points.push_back(region_point(polyhedron, region.name));
  }
  return c;
}

}  // namespace

std::string write_device(const Device& device, std::string_view format, std::string_view comment) {
  if (format == "toml") return write_device_toml(device, comment);
  if (format == "poly") return write_device_poly(device, comment);
  if (format == "geo") return write_device_geo(device, comment);
  throw std::invalid_argument("write_device: unknown format '" + std::string(format) + "'");
}

std::string exact_decimal(const Rational& value) {
  const Rational magnitude = abs(value);
  const mpz_class integer = magnitude.get_num() / magnitude.get_den();
  Rational fraction = magnitude - integer;
  std::string text = (value < 0 ? "-" : "") + integer.get_str();
  if (fraction != 0) text += '.';
  for (int digits = 0; fraction != 0; ++digits) {
    if (digits == 40) throw std::logic_error("no short decimal: " + value.get_str());
    fraction *= 10;
    const mpz_class digit = fraction.get_num() / fraction.get_den();
    text += digit.get_str();
    fraction -= digit;
  }
  return text;
}

std::string write_device_poly(const Device& device, std::string_view comment) {
  const Complex c = boundary_complex(device);
  std::ostringstream out;
  out << "# " << comment << "\n# Facet markers: 1 on the boundary, 2 between two regions. Region attribute: index + 1.\n";
  out << "# Part 1 - nodes\n" << c.vertices.size() << " 3 0 0\n";
  for (std::size_t i = 0; i < c.vertices.size(); ++i) out << i + 1 << " " << point_text(c.vertices[i], " ") << "\n";
  out << "# Part 2 - facets\n" << c.faces.size() << " 1\n";
  for (std::size_t f = 0; f < c.faces.size(); ++f) {
    out << "1 0 " << c.face_regions[f] << "\n" << c.faces[f].size();
    for (const int v : c.faces[f]) out << " " << v + 1;
    out << "\n";
  }
  out << "# Part 3 - volume holes\n0\n# Part 4 - regions\n" << device.regions.size() << "\n";
  for (std::size_t r = 0; r < device.regions.size(); ++r)
    out << r + 1 << " " << point_text(c.region_points[r], " ") << " " << r + 1 << "\n";
  return out.str();
}

std::string write_device_geo(const Device& device, std::string_view comment) {
  const Complex c = boundary_complex(device);
  std::ostringstream out;
  out << "// " << comment << "\n// Gmsh built-in kernel; each shared face is one Plane Surface.\n";
  for (std::size_t i = 0; i < c.vertices.size(); ++i) out << "Point(" << i + 1 << ") = {" << point_text(c.vertices[i], ", ") << "};\n";
  std::map<std::pair<int, int>, int> lines;  // by (smaller, larger) corner
  std::ostringstream loops;
  for (std::size_t f = 0; f < c.faces.size(); ++f) {
    const auto& cycle = c.faces[f];
    loops << "Curve Loop(" << f + 1 << ") = {";
    for (std::size_t i = 0; i < cycle.size(); ++i) {
      const int a = cycle[i], b = cycle[(i + 1) % cycle.size()];
      const auto [it, inserted] = lines.emplace(std::minmax(a, b), static_cast<int>(lines.size()) + 1);
      if (inserted) out << "Line(" << it->second << ") = {" << std::min(a, b) + 1 << ", " << std::max(a, b) + 1 << "};\n";
      loops << (i ? ", " : "") << (a < b ? it->second : -it->second);
    }
    loops << "};\nPlane Surface(" << f + 1 << ") = {" << f + 1 << "};\n";
  }
  out << loops.str();
  for (std::size_t r = 0; r < device.regions.size(); ++r) {
    out << "Surface Loop(" << r + 1 << ") = {";
    for (std::size_t i = 0; i < c.region_faces[r].size(); ++i) out << (i ? ", " : "") << c.region_faces[r][i];
    out << "};\nVolume(" << r + 1 << ") = {" << r + 1 << "};\nPhysical Volume(\"" << device.regions[r].name << "\", " << r + 1
        << ") = {" << r + 1 << "};\n";
  }
  return out.str();
}

}  // namespace metree::generate
