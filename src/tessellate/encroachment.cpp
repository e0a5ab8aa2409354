// Spheres of boundary leaves against every point of the mesh (encroachment.hpp).
#include "encroachment.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "metree/kernel/vector.hpp"

namespace metree::tessellate::detail {
using forest::Node_index;

namespace {

struct Ball {
  Rational_point centre;
  Rational squared_radius;
};

Ball face_ball(const Mesh& mesh, const std::vector<std::uint32_t>& face) {
  const Point_3 centre = CGAL::circumcenter(to_point_3(mesh.points[face[0]]), to_point_3(mesh.points[face[1]]),
                                            to_point_3(mesh.points[face[2]]));
  return {to_rational_point(centre), squared_distance(to_rational_point(centre), mesh.points[face[0]])};
}

// Every cell metree makes is cospherical: its sphere is the one through its first three vertices and
// the first vertex off their plane.
std::optional<Ball> cell_ball(const Mesh& mesh, const Cell& cell) {
  std::vector<Point_3> p;
  for (const std::uint32_t v : cell.vertices) p.push_back(to_point_3(mesh.points[v]));
  for (std::size_t k = 3; k < p.size(); ++k)
    if (!CGAL::coplanar(p[0], p[1], p[2], p[k])) {
      const Rational_point centre = to_rational_point(CGAL::circumcenter(p[0], p[1], p[2], p[k]));
      return Ball{centre, squared_distance(centre, mesh.points[cell.vertices[0]])};
    }
  return std::nullopt;
}

// The mesh points in a uniform grid of buckets (about one point per bucket), by their doubles, to
// preselect the points near a ball; the decision is exact.
class Point_index {
 public:
  explicit Point_index(const Mesh& mesh) : mesh_(mesh) {
    std::vector<std::array<double, 3>> at;
    for (const Rational_point& p : mesh.points) at.push_back({p[0].get_d(), p[1].get_d(), p[2].get_d()});
    lo_ = hi_ = at.empty() ? std::array<double, 3>{} : at.front();
    for (const auto& q : at)
      for (std::size_t k = 0; k < 3; ++k) lo_[k] = std::min(lo_[k], q[k]), hi_[k] = std::max(hi_[k], q[k]);
    const double cells_per_axis = std::max(1.0, std::ceil(std::cbrt(static_cast<double>(at.size()))));
    for (std::size_t k = 0; k < 3; ++k) {
      size_[k] = std::max((hi_[k] - lo_[k]) / cells_per_axis, 1e-300);
      count_[k] = static_cast<std::int64_t>(cells_per_axis);
    }
    buckets_.resize(static_cast<std::size_t>(count_[0] * count_[1] * count_[2]));
    for (std::uint32_t i = 0; i < at.size(); ++i) {
      std::array<std::int64_t, 3> b{};
      for (std::size_t k = 0; k < 3; ++k) b[k] = bucket(k, at[i][k]);
      buckets_[flat(b)].push_back(i);
    }
  }

  bool holds_a_point_strictly_inside(const Ball& ball) const {
    std::array<double, 3> c{};
    for (std::size_t k = 0; k < 3; ++k) c[k] = ball.centre[k].get_d();
    const double r = std::sqrt(ball.squared_radius.get_d());
    // The doubles are off by a relative 1e-15 at most; the margin only widens the preselection.
    const double reach = r + 1e-9 * (1.0 + std::abs(c[0]) + std::abs(c[1]) + std::abs(c[2]) + r);
    std::array<std::int64_t, 3> first{}, last{};
    for (std::size_t k = 0; k < 3; ++k) first[k] = bucket(k, c[k] - reach), last[k] = bucket(k, c[k] + reach);
    for (std::int64_t i = first[0]; i <= last[0]; ++i)
      for (std::int64_t j = first[1]; j <= last[1]; ++j)
        for (std::int64_t k = first[2]; k <= last[2]; ++k)
          for (const std::uint32_t p : buckets_[flat({i, j, k})])
            if (squared_distance(ball.centre, mesh_.points[p]) < ball.squared_radius) return true;
    return false;
  }

 private:
  std::int64_t bucket(std::size_t axis, double x) const {
    const double b = std::floor((x - lo_[axis]) / size_[axis]);
    return static_cast<std::int64_t>(std::clamp(b, 0.0, static_cast<double>(count_[axis] - 1)));
  }
  std::size_t flat(const std::array<std::int64_t, 3>& b) const {
    return static_cast<std::size_t>((b[2] * count_[1] + b[1]) * count_[0] + b[0]);
  }

  const Mesh& mesh_;
  std::array<double, 3> lo_{}, hi_{}, size_{};
  std::array<std::int64_t, 3> count_{};
  std::vector<std::vector<std::uint32_t>> buckets_;
};

// The faces of exactly one cell.
std::vector<Face_ref> boundary_faces(const Mesh& mesh) {
  std::map<std::vector<std::uint32_t>, std::pair<Face_ref, int>> seen;
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c)
    for (std::uint8_t f = 0; f < cell_faces(mesh.cells[c].type).size(); ++f) {
      std::vector<std::uint32_t> key = face_vertices(mesh, Face_ref{c, f});
      std::sort(key.begin(), key.end());
      auto [it, inserted] = seen.try_emplace(std::move(key), Face_ref{c, f}, 0);
      ++it->second.second;
    }
  std::vector<Face_ref> faces;
  for (const auto& [key, entry] : seen)
    if (entry.second == 1) faces.push_back(entry.first);
  return faces;
}

}  // namespace

std::vector<Node_index> leaves_encroached_across_the_boundary(const Mesh& mesh, const std::vector<Node_index>& cell_leaf) {
  const Point_index points(mesh);
  std::vector<Node_index> encroached, boundary_leaves;
  for (const Face_ref& face : boundary_faces(mesh)) {
    boundary_leaves.push_back(cell_leaf[face.cell]);
    if (points.holds_a_point_strictly_inside(face_ball(mesh, face_vertices(mesh, face))))
      encroached.push_back(cell_leaf[face.cell]);
  }
  std::sort(boundary_leaves.begin(), boundary_leaves.end());
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c) {
    if (!std::binary_search(boundary_leaves.begin(), boundary_leaves.end(), cell_leaf[c])) continue;
    const std::optional<Ball> ball = cell_ball(mesh, mesh.cells[c]);
    if (ball && points.holds_a_point_strictly_inside(*ball)) encroached.push_back(cell_leaf[c]);
  }
  std::sort(encroached.begin(), encroached.end());
  encroached.erase(std::unique(encroached.begin(), encroached.end()), encroached.end());
  return encroached;
}

}  // namespace metree::tessellate::detail
