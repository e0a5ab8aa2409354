#include "metree/geometry/device.hpp"

#include <algorithm>

namespace metree::geometry {

std::string to_string(const Diagnostic& d) {
  std::string where = d.location.file.empty() ? "<input>" : d.location.file;
  if (d.location.line > 0) where += ":" + std::to_string(d.location.line);
  if (d.location.column > 0) where += ":" + std::to_string(d.location.column);
  return where + ": error[" + d.code + "]: " + d.message;
}

namespace {
std::string join(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const auto& d : diagnostics) text += (text.empty() ? "" : "\n") + to_string(d);
  return text;
}

}  // namespace

Device_error::Device_error(std::vector<Diagnostic> diagnostics)
    : Input_error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

Region_polyhedron boundary(const Region_shape& shape) {
  Region_polyhedron p;
  if (const auto* box = std::get_if<Box_shape>(&shape)) {
    for (int c = 0; c < 8; ++c) {
      Rational_point v;
      for (std::size_t k = 0; k < 3; ++k) v[k] = ((c >> k) & 1) ? box->max[k] : box->min[k];
      p.vertices.push_back(v);
    }
    // Corner c = x + 2y + 4z; the cycles of docs/element.md (brick faces), outward.
    p.faces = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    return p;
  }
  if (const auto* extrusion = std::get_if<Extrusion_shape>(&shape)) {
    // The polygon's two coordinates are the other axes in increasing order (a, b); (a, b, axis) is a
    // right-handed frame for axis x (y, z, x) and z (x, y, z) but left-handed for y (x, z, y).
    const int axis = extrusion->axis;
    const int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
    auto polygon = extrusion->polygon;
    const bool right_handed = axis != 1;
    // Make the polygon counter-clockwise seen from the +axis side in the right-handed sense.
    if ((twice_signed_area(polygon) > 0) != right_handed) std::reverse(polygon.begin(), polygon.end());
    const int n = static_cast<int>(polygon.size());
    for (const Rational& level : {extrusion->from, extrusion->to})
      for (const auto& q : polygon) {
        Rational_point v;
        v[static_cast<std::size_t>(a)] = q[0];
        v[static_cast<std::size_t>(b)] = q[1];
        v[static_cast<std::size_t>(axis)] = level;
        p.vertices.push_back(v);
      }
    std::vector<int> bottom, top;
    for (int i = 0; i < n; ++i) {
      bottom.push_back(n - 1 - i);  // seen from below: reversed
      top.push_back(n + i);
      p.faces.push_back({i, (i + 1) % n, n + (i + 1) % n, n + i});
    }
    p.faces.push_back(bottom);
    p.faces.push_back(top);
    return p;
  }
  const auto& polyhedron = std::get<Polyhedron_shape>(shape);
  p.vertices = polyhedron.vertices;
  p.faces = polyhedron.faces;
  return p;
}

}  // namespace metree::geometry
