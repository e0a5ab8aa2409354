// One leaf's tessellation from its key: the Delaunay subdivision of S, Theorem 4 on its hull polygons,
// the final cells. Positions are listed in increasing order, which is the global lexicographic order
// (z, then y, then x) because a leaf's box maps to physical space by a positive scaling per axis.
#include <algorithm>
#include <set>

#include "leaf_geometry.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/kernel/number.hpp"
#include "metree/tessellate.hpp"

namespace metree::tessellate {
using element::Corner_mask;
using element::Cube_symmetry;
using element::element_of_corners;

namespace {

using namespace detail;

// A face of a cell lies on the hull of S when no point of S is strictly on the far side of its plane.
bool on_hull(const std::vector<Point>& points, const std::vector<int>& face) {
  const Point &a = points[static_cast<std::size_t>(face[0])], &b = points[static_cast<std::size_t>(face[1])],
              &c = points[static_cast<std::size_t>(face[2])];
  int positive = 0, negative = 0;
  for (const auto& p : points) {
    const auto o = CGAL::orientation(a, b, c, p);
    positive += o == CGAL::POSITIVE;
    negative += o == CGAL::NEGATIVE;
  }
  return positive == 0 || negative == 0;
}

// Four vertices of a cell that span a tetrahedron (the cell's sphere is theirs).
std::array<std::size_t, 4> spanning_vertices(const std::vector<Point>& points, const std::vector<int>& cell) {
  const auto at = [&](std::size_t i) -> const Point& { return points[static_cast<std::size_t>(cell[i])]; };
  std::size_t c = 2;
  while (CGAL::collinear(at(0), at(1), at(c))) ++c;
  std::size_t d = 2;
  while (d == c || CGAL::coplanar(at(0), at(1), at(c), at(d))) ++d;
  return {static_cast<std::size_t>(cell[0]), static_cast<std::size_t>(cell[1]), static_cast<std::size_t>(cell[c]),
          static_cast<std::size_t>(cell[d])};
}

// For each of the 48 cube symmetries, the numbers of the leaf's positions in the image leaf: the order
// that the cut rule of final_cells follows there.
std::vector<std::vector<int>> numberings_of_images(const std::vector<Leaf_position>& positions) {
  std::vector<std::vector<int>> ranks;
  for (int index = 0; index < 48; ++index) {
    const Cube_symmetry s = Cube_symmetry::from_index(index);
    std::vector<int> rank;
    for (const auto p : positions) rank.push_back(image_position(p, s));
    ranks.push_back(std::move(rank));
  }
  return ranks;
}

/// The points of S with their positions, in increasing position order (the global lexicographic order).
struct Leaf_points {
  std::vector<Leaf_position> positions;
  std::vector<Point> points;

  std::vector<Leaf_position> to_positions(const std::vector<int>& indices) const {
    std::vector<Leaf_position> out;
    for (const int i : indices) out.push_back(positions[static_cast<std::size_t>(i)]);
    return out;
  }
};

Leaf_points leaf_points(const Leaf_key& key) {
  for (const auto h : key.half_extents) {
    if (h <= 0) throw Input_error("tessellate: a leaf key's half-extents must be positive");
    if (h >= (std::int64_t{1} << 50)) throw Limit_error("tessellate: a leaf key's half-extents must be below 2^50");
  }
  Leaf_points s;
  for (Leaf_position p = 0; p < leaf_position_count; ++p) {
    if ((key.points >> p & 1u) == 0) continue;
    const auto o = leaf_position_offsets(p);
    s.positions.push_back(p);
    s.points.emplace_back(static_cast<double>(o[0] * key.half_extents[0]), static_cast<double>(o[1] * key.half_extents[1]),
                          static_cast<double>(o[2] * key.half_extents[2]));
  }
  if (s.points.size() < 4) throw Input_error("tessellate: a leaf key needs at least four points");
  // The corners say which element this is (every type and orientation has its own corner set).
  Corner_mask corners = 0;
  for (const auto p : s.positions) {
    const auto o = leaf_position_offsets(p);
    if (o[0] != 1 && o[1] != 1 && o[2] != 1) corners |= static_cast<Corner_mask>(1u << (o[0] / 2 + 2 * (o[1] / 2) + 4 * (o[2] / 2)));
  }
  if (!element_of_corners(corners)) throw Input_error("tessellate: a leaf key's corners are no macro-element");
  return s;
}

/// A hull polygon of the subdivision: its edges, and Theorem 4's test of its diametral sphere against S.
void add_hull_face(const Leaf_points& s, const std::vector<int>& face, std::set<std::array<Leaf_position, 2>>& hull_edges,
                   Leaf_tessellation& result) {
  for (std::size_t i = 0; i < face.size(); ++i) {
    const Leaf_position a = s.positions[static_cast<std::size_t>(face[i])];
    const Leaf_position b = s.positions[static_cast<std::size_t>(face[(i + 1) % face.size()])];
    hull_edges.insert({std::min(a, b), std::max(a, b)});
  }
  const auto& points = s.points;
  const Point &a = points[static_cast<std::size_t>(face[0])], &b = points[static_cast<std::size_t>(face[1])],
              &c = points[static_cast<std::size_t>(face[2])];
  for (std::size_t p = 0; p < points.size(); ++p)
    if (CGAL::side_of_bounded_sphere(a, b, c, points[p]) == CGAL::ON_BOUNDED_SIDE) {
      auto polygon = s.to_positions(face);
      std::sort(polygon.begin(), polygon.end());
      result.violations.push_back({polygon, s.positions[p]});
    }
}

/// Definition 6 directly: the Delaunay cells whose circumcentre, exact, lies strictly outside the leaf.
/// The leaf is the hull of S: its facets are the hull polygons, so the test is against their planes.
std::vector<std::size_t> centres_outside(const std::vector<Point>& points, const std::vector<std::vector<int>>& subdivision) {
  std::vector<Point_3> exact;
  for (const auto& p : points) exact.emplace_back(Rational(p.x()), Rational(p.y()), Rational(p.z()));
  std::vector<Plane_3> facets;  // counter-clockwise from outside: the positive side is outside
  for (const auto& cell : subdivision)
    for (const auto& face : hull_faces(points, cell))
      if (on_hull(points, face))
        facets.emplace_back(exact[static_cast<std::size_t>(face[0])], exact[static_cast<std::size_t>(face[1])],
                            exact[static_cast<std::size_t>(face[2])]);
  std::vector<std::size_t> outside;
  for (std::size_t index = 0; index < subdivision.size(); ++index) {
    const auto v = spanning_vertices(points, subdivision[index]);
    const Point_3 centre = CGAL::circumcenter(exact[v[0]], exact[v[1]], exact[v[2]], exact[v[3]]);
    if (std::any_of(facets.begin(), facets.end(), [&](const Plane_3& f) { return f.has_on_positive_side(centre); }))
      outside.push_back(index);
  }
  return outside;
}

}  // namespace

Leaf_tessellation tessellate_leaf(const Leaf_key& key) {
  const Leaf_points s = leaf_points(key);
  Leaf_tessellation result;
  std::set<std::array<Leaf_position, 2>> hull_edges;
  const auto subdivision = delaunay_subdivision(s.points);
  const auto numberings = numberings_of_images(s.positions);
  for (const auto& cell : subdivision) {
    result.delaunay_cells.push_back(s.to_positions(cell));
    const auto pieces = final_cells(s.points, cell);
    if (pieces.empty() || !cut_in_every_numbering(s.points, cell, numberings)) result.uncut_cells.push_back(s.to_positions(cell));
    for (const auto& final_cell : pieces) result.cells.push_back({final_cell.type, s.to_positions(final_cell.vertices)});
    for (const auto& face : hull_faces(s.points, cell))
      if (on_hull(s.points, face)) add_hull_face(s, face, hull_edges, result);
  }
  if (result.violations.empty()) result.centres_outside = centres_outside(s.points, subdivision);
  result.hull_edges.assign(hull_edges.begin(), hull_edges.end());
  std::sort(result.cells.begin(), result.cells.end(), [](const Leaf_cell& x, const Leaf_cell& y) {
    return std::tie(x.type, x.vertices) < std::tie(y.type, y.vertices);
  });
  std::sort(result.violations.begin(), result.violations.end(), [](const auto& x, const auto& y) {
    return std::tie(x.polygon, x.point) < std::tie(y.polygon, y.point);
  });
  return result;
}

const Leaf_tessellation& Tessellation_cache::get(const Leaf_key& key) {
  const auto found = table_.find(key);
  if (found != table_.end()) {
    ++hits_;
    return found->second;
  }
  return table_.emplace(key, tessellate_leaf(key)).first->second;
}

}  // namespace metree::tessellate
