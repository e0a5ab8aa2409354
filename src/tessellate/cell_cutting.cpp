// Delaunay cells as final cells (tetrahedra, pyramids, prisms, hexahedra) in Gmsh order.
//
// A cell is kept whole when its faces say it is one of the four types. Any other cell (an octahedron,
// a cell with a pentagon, ...) is cut by coning from one of its vertices v into each face that does not
// contain v: a triangle gives a tetrahedron, a quadrilateral a pyramid (so quadrilaterals stay whole and
// match a neighbour that keeps them), a larger polygon is fanned from its smallest vertex. The faces
// through v are cut by the cone into triangles from v; v is therefore chosen on no quadrilateral, and
// as the smallest vertex of every larger polygon through it, so that every face is cut by a rule that
// depends only on the face's own vertices, the same rule the neighbour across it applies.
// Whether such a v exists depends on the numbering, and so on the leaf's orientation:
// cut_in_every_numbering asks it of the numberings of all the leaf's images under the cube symmetries.
#include <algorithm>
#include <optional>
#include <string>

#include "leaf_geometry.hpp"
#include "metree/kernel/errors.hpp"

namespace metree::tessellate::detail {
namespace {

const Point& at(const std::vector<Point>& points, int i) { return points[static_cast<std::size_t>(i)]; }

bool positive(const std::vector<Point>& points, int a, int b, int c, int d) {
  return CGAL::orientation(at(points, a), at(points, b), at(points, c), at(points, d)) == CGAL::POSITIVE;
}

Final_cell tetrahedron(const std::vector<Point>& points, int a, int b, int c, int d) {
  if (!positive(points, a, b, c, d)) std::swap(b, c);
  return {Cell_type::tetrahedron, {a, b, c, d}};
}

// `outward` is a face of the cell counter-clockwise seen from outside; the apex lies inside.
Final_cell pyramid(const std::vector<int>& outward, int apex) {
  std::vector<int> v(outward.rbegin(), outward.rend());
  v.push_back(apex);
  return {Cell_type::pyramid, v};
}

bool contains(const std::vector<int>& face, int v) { return std::find(face.begin(), face.end(), v) != face.end(); }

// Whether a and b are joined by an edge of some face.
bool adjacent(const std::vector<std::vector<int>>& faces, int a, int b) {
  for (const auto& f : faces)
    for (std::size_t i = 0; i < f.size(); ++i) {
      const int x = f[i], y = f[(i + 1) % f.size()];
      if ((x == a && y == b) || (x == b && y == a)) return true;
    }
  return false;
}

// Vertices 0 .. k-1 from the reversed first face, then for each its neighbour off that face.
std::vector<int> extruded(const std::vector<int>& cell, const std::vector<std::vector<int>>& faces,
                          const std::vector<int>& bottom_outward) {
  std::vector<int> v(bottom_outward.rbegin(), bottom_outward.rend());
  const std::size_t k = v.size();
  for (std::size_t i = 0; i < k; ++i)
    for (const int w : cell)
      if (!contains(bottom_outward, w) && adjacent(faces, v[i], w)) {
        v.push_back(w);
        break;
      }
  if (v.size() != 2 * k) throw Internal_error("tessellate: a prism or hexahedron cell has an unexpected edge graph");
  return v;
}

std::string cell_text(const std::vector<Point>& points, const std::vector<int>& cell) {
  std::string s;
  for (const int v : cell) {
    const Point& p = at(points, v);
    s += (s.empty() ? "(" : " (") + std::to_string(static_cast<long long>(p.x())) + "," +
         std::to_string(static_cast<long long>(p.y())) + "," + std::to_string(static_cast<long long>(p.z())) + ")";
  }
  return "{" + s + "}";
}  // for the messages of failed invariants

// Whether `apex` may cone the cell when the points are numbered by `rank`: it lies on no quadrilateral,
// and is the first vertex of every larger polygon through it (which the cone fans from the apex, and
// the face rule fans from its first vertex).
template <class Rank>
bool admissible_apex(const std::vector<std::vector<int>>& faces, int apex, const Rank& rank) {
  return std::all_of(faces.begin(), faces.end(), [&](const std::vector<int>& f) {
    if (!contains(f, apex) || f.size() == 3) return true;
    return f.size() >= 5 && std::all_of(f.begin(), f.end(), [&](int v) { return rank(apex) <= rank(v); });
  });
}

// The cell as one final cell, if its faces say it is a tetrahedron, pyramid, prism or hexahedron.
std::optional<Final_cell> whole_cell(const std::vector<Point>& points, const std::vector<int>& cell,
                                     const std::vector<std::vector<int>>& faces) {
  std::array<int, 3> by_size{};  // triangles, quadrilaterals, larger
  for (const auto& f : faces) ++by_size[std::min<std::size_t>(f.size(), 5) - 3];
  const auto n = cell.size();
  if (n == 4) return tetrahedron(points, cell[0], cell[1], cell[2], cell[3]);
  if (n == 5 && by_size[1] == 1 && by_size[0] == 4 && by_size[2] == 0) {
    for (const auto& f : faces)
      if (f.size() == 4)
        for (const int v : cell)
          if (!contains(f, v)) return pyramid(f, v);
  }
  const std::vector<int>* first_triangle = nullptr;
  const std::vector<int>* first_quad = nullptr;
  for (const auto& f : faces) {
    if (f.size() == 3 && first_triangle == nullptr) first_triangle = &f;
    if (f.size() == 4 && first_quad == nullptr) first_quad = &f;
  }
  Final_cell whole{Cell_type::tetrahedron, {}};
  if (n == 6 && by_size[0] == 2 && by_size[1] == 3 && by_size[2] == 0)
    whole = {Cell_type::prism, extruded(cell, faces, *first_triangle)};
  else if (n == 8 && by_size[1] == 6 && by_size[0] == 0 && by_size[2] == 0)
    whole = {Cell_type::hexahedron, extruded(cell, faces, *first_quad)};
  if (whole.vertices.empty()) return std::nullopt;
  const auto& v = whole.vertices;
  const bool ok = whole.type == Cell_type::prism ? positive(points, v[0], v[1], v[2], v[3])
                                                 : positive(points, v[0], v[1], v[3], v[4]);
  if (!ok) throw Internal_error("tessellate: a whole cell " + cell_text(points, cell) + " came out inverted");
  return whole;
}

}  // namespace

std::vector<Final_cell> final_cells(const std::vector<Point>& points, const std::vector<int>& cell) {
  const auto faces = hull_faces(points, cell);
  if (auto whole = whole_cell(points, cell, faces)) return {*std::move(whole)};
  const auto index = [](int v) { return v; };
  for (const int apex : cell) {  // cell is sorted: the smallest admissible vertex wins
    if (!admissible_apex(faces, apex, index)) continue;
    std::vector<Final_cell> result;
    for (const auto& f : faces) {
      if (contains(f, apex)) continue;
      if (f.size() == 3) {
        result.push_back(tetrahedron(points, apex, f[0], f[1], f[2]));
      } else if (f.size() == 4) {
        result.push_back(pyramid(f, apex));
      } else {
        const auto start = std::min_element(f.begin(), f.end()) - f.begin();
        std::vector<int> g(f.size());
        for (std::size_t i = 0; i < f.size(); ++i) g[i] = f[(static_cast<std::size_t>(start) + i) % f.size()];
        for (std::size_t i = 1; i + 1 < g.size(); ++i) result.push_back(tetrahedron(points, apex, g[0], g[i], g[i + 1]));
      }
    }
    return result;
  }
  return {};  // every vertex lies on a quadrilateral: no cut keeps the quadrilaterals whole
}

bool cut_in_every_numbering(const std::vector<Point>& points, const std::vector<int>& cell,
                            const std::vector<std::vector<int>>& ranks) {
  const auto faces = hull_faces(points, cell);
  if (whole_cell(points, cell, faces)) return true;
  return std::all_of(ranks.begin(), ranks.end(), [&](const std::vector<int>& rank) {
    const auto by_rank = [&](int v) { return rank[static_cast<std::size_t>(v)]; };
    return std::any_of(cell.begin(), cell.end(), [&](int apex) { return admissible_apex(faces, apex, by_rank); });
  });
}

}  // namespace metree::tessellate::detail
