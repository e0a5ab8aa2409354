#pragma once
// The oracle of VOR-6 (docs/voronoi.md, "Against the global diagram"): the Voronoi diagram of all mesh
// points, from CGAL's Delaunay_triangulation_3 on the exact kernel (rational predicates and
// constructions), cut to each region by clipping every Voronoi face against every convex cell of the
// region. Independent of src/voronoi: no cell circumcentres, no face pieces, no signs.
#include <CGAL/Delaunay_triangulation_3.h>

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "metree/testing/box_data_oracles.hpp"
#include "metree/kernel/box_data.hpp"
#include "metree/kernel/mesh.hpp"

namespace metree::testing {

/// (i < j, region) -> |the part in the region of the Voronoi face of ij| / |p_j - p_i|, non-zero only.
using Coupling_map = std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>, Rational>;

namespace global_detail {

struct Plane {  // n . x > offset outside
  std::array<Rational, 3> normal;
  Rational offset;
  Rational value(const Rational_point& x) const { return dot(normal, x) - offset; }
};

/// A convex cell's face planes, oriented outward whatever the cell's vertex order.
inline std::vector<Plane> outward_planes(const Mesh& mesh, const Cell& cell) {
  std::vector<Plane> planes;
  for (const Local_face& f : cell_faces(cell.type)) {
    const Rational_point& a = mesh.points[cell.vertices[f.vertices[0]]];
    Plane plane{cross(edge_vector(mesh, cell.vertices[f.vertices[0]], cell.vertices[f.vertices[1]]),
                      edge_vector(mesh, cell.vertices[f.vertices[0]], cell.vertices[f.vertices[2]])),
                0};
    plane.offset = dot(plane.normal, a);
    for (const std::uint32_t v : cell.vertices)
      if (plane.value(mesh.points[v]) > 0) {  // inward: flip
        for (auto& c : plane.normal) c = -c;
        plane.offset = -plane.offset;
        break;
      }
    planes.push_back(plane);
  }
  return planes;
}

/// Sutherland-Hodgman: the part of a convex planar polygon on the side value <= 0 of the plane.
inline std::vector<Rational_point> clip(const std::vector<Rational_point>& polygon, const Plane& plane) {
  std::vector<Rational_point> result;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Rational_point &a = polygon[k], &b = polygon[(k + 1) % polygon.size()];
    const Rational fa = plane.value(a), fb = plane.value(b);
    if (fa <= 0) result.push_back(a);
    if ((fa < 0 && fb > 0) || (fa > 0 && fb < 0)) {
      const Rational t = fa / (fa - fb);
      result.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])});
    }
  }
  return result;
}

struct Double_box {
  std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  void add(const Rational_point& p) {
    for (std::size_t a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a].get_d());
      hi[a] = std::max(hi[a], p[a].get_d());
    }
  }
  /// A conservative overlap test: the boxes are widened by far more than the rounding of get_d, so a
  /// false answer is certain and only decides what is clipped, never a value.
  bool may_overlap(const Double_box& other, double slack) const {
    for (std::size_t a = 0; a < 3; ++a)
      if (lo[a] > other.hi[a] + slack || other.lo[a] > hi[a] + slack) return false;
    return true;
  }
};

}  // namespace global_detail

/// The couplings of the global Voronoi diagram of all of mesh.points, cut to each region (cells are
/// convex). A piece of a face that lies in a face plane of a cell is counted half for that cell: the
/// neighbour across the plane has the other half (it never happens in the tests' meshes: CHECK below).
/// `global_edges`, when given, receives every Delaunay edge (i < j) whose face has positive area in some
/// region.
inline Coupling_map global_couplings(const Mesh& mesh, std::vector<std::pair<std::uint32_t, std::uint32_t>>* global_edges = nullptr) {
  using namespace global_detail;
  using Triangulation = CGAL::Delaunay_triangulation_3<Kernel>;
  // Eight far points around the device close every Voronoi face that meets it without changing its part
  // there: every point of the device is within the diameter d of a mesh point and beyond 9 d of them.
  std::array<Rational, 3> lo = mesh.points.at(0), hi = mesh.points.at(0);
  for (const auto& p : mesh.points)
    for (std::size_t a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  Rational d = 0;
  for (std::size_t a = 0; a < 3; ++a) d = std::max(d, Rational(hi[a] - lo[a]));
  std::vector<std::pair<Point_3, std::uint32_t>> input;
  for (std::uint32_t i = 0; i < mesh.points.size(); ++i) input.push_back({Point_3(mesh.points[i][0], mesh.points[i][1], mesh.points[i][2]), i});
  const auto far_index = static_cast<std::uint32_t>(mesh.points.size());
  for (int corner = 0; corner < 8; ++corner) {
    std::array<Rational, 3> q;
    for (std::size_t a = 0; a < 3; ++a) q[a] = (corner >> a & 1) != 0 ? Rational(hi[a] + 10 * d) : Rational(lo[a] - 10 * d);
    input.push_back({Point_3(q[0], q[1], q[2]), far_index});
  }
  Triangulation triangulation;
  std::map<Triangulation::Vertex_handle, std::uint32_t> index;
  for (const auto& [p, i] : input) index[triangulation.insert(p)] = i;

  std::vector<std::vector<Plane>> planes;
  std::vector<Double_box> boxes(mesh.cells.size());
  for (std::size_t k = 0; k < mesh.cells.size(); ++k) {
    planes.push_back(outward_planes(mesh, mesh.cells[k]));
    for (const std::uint32_t v : mesh.cells[k].vertices) boxes[k].add(mesh.points[v]);
  }
  const double slack = 1e-6 * (d.get_d() + 1);

  Coupling_map result;
  for (auto edge = triangulation.finite_edges_begin(); edge != triangulation.finite_edges_end(); ++edge) {
    std::uint32_t i = index.at(edge->first->vertex(edge->second)), j = index.at(edge->first->vertex(edge->third));
    if (i == far_index || j == far_index) continue;
    if (i > j) std::swap(i, j);
    // The Voronoi face: the circumcentres of the cells around the edge, in order (all finite).
    std::vector<Rational_point> face;
    auto cell = triangulation.incident_cells(*edge), end = cell;
    do {
      const Point_3 c = triangulation.dual(cell);
      const Rational_point q{c.x(), c.y(), c.z()};
      if (face.empty() || (face.back() != q && face.front() != q)) face.push_back(q);
    } while (++cell != end);
    if (face.size() < 3) continue;  // a degenerate face: cospherical cells around the edge
    Double_box face_box;
    for (const auto& q : face) face_box.add(q);
    const auto e = edge_vector(mesh, i, j);
    const Rational e2 = dot(e, e);
    bool positive = false;
    for (std::size_t k = 0; k < mesh.cells.size(); ++k) {
      if (!face_box.may_overlap(boxes[k], slack)) continue;
      std::vector<Rational_point> part = face;
      for (const Plane& plane : planes[k]) {
        part = clip(part, plane);
        if (part.empty()) break;
      }
      if (part.size() < 3) continue;
      Rational lambda = dot(polygon_normal(part), e) / (2 * e2);
      if (lambda < 0) lambda = -lambda;
      if (lambda == 0) continue;
      for (const Plane& plane : planes[k])
        if (std::all_of(part.begin(), part.end(), [&](const Rational_point& x) { return plane.value(x) == 0; })) lambda /= 2;
      result[{i, j, mesh.cells[k].region}] += lambda;
      positive = true;
    }
    if (positive && global_edges != nullptr) global_edges->push_back({i, j});
  }
  return result;
}

/// VOR-6: the stage's couplings equal the global diagram's, region by region, exactly; so every global
/// Delaunay edge whose face has positive area in the device is a mesh edge with that coupling.
inline std::optional<std::string> global_voronoi_failure(const Mesh& mesh, const Box_data& data) {
  Coupling_map ours;
  for (const Edge_coupling& c : data.couplings) ours[{c.i, c.j, c.region}] = c.coupling;
  const Coupling_map global = global_couplings(mesh);
  for (const auto& [key, lambda] : global) {
    const auto it = ours.find(key);
    const auto& [i, j, region] = key;
    const std::string name = "edge " + std::to_string(i) + "-" + std::to_string(j) + " in region " + std::to_string(region);
    if (it == ours.end()) return "the global Voronoi face of " + name + " has coupling " + to_exact_string(lambda) + ", the stage none";
    if (it->second != lambda)
      return name + ": the global Voronoi diagram says " + to_exact_string(lambda) + ", the stage " + to_exact_string(it->second);
  }
  for (const auto& [key, lambda] : ours)
    if (!global.contains(key))
      return "edge " + std::to_string(std::get<0>(key)) + "-" + std::to_string(std::get<1>(key)) + " in region " +
             std::to_string(std::get<2>(key)) + ": the stage says " + to_exact_string(lambda) + ", the global diagram has no face there";
  return std::nullopt;
}

}  // namespace metree::testing
