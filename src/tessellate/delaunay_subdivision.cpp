// The Delaunay subdivision of a leaf's points: CGAL's Delaunay triangulation (any of the triangulations
// that symbolic perturbation picks among cospherical points), whose tetrahedra are then merged across
// every facet where the neighbour's far vertex lies on the sphere. The merged groups are the maximal
// cospherical cells, which do not depend on the triangulation picked.
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "leaf_geometry.hpp"
#include "metree/kernel/errors.hpp"

namespace metree::tessellate::detail {
namespace {

using Vertex_base = CGAL::Triangulation_vertex_base_with_info_3<int, Epick>;
using Cell_base = CGAL::Delaunay_triangulation_cell_base_3<Epick>;
using Cell_with_info = CGAL::Triangulation_cell_base_with_info_3<int, Epick, Cell_base>;
using Data_structure = CGAL::Triangulation_data_structure_3<Vertex_base, Cell_with_info>;
using Delaunay = CGAL::Delaunay_triangulation_3<Epick, Data_structure>;

int find(std::vector<int>& parent, int x) {
  while (parent[static_cast<std::size_t>(x)] != x) {
    parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    x = parent[static_cast<std::size_t>(x)];
  }
  return x;
}

}  // namespace

std::vector<std::vector<int>> delaunay_subdivision(const std::vector<Point>& points) {
  std::vector<std::pair<Point, int>> input;
  for (std::size_t i = 0; i < points.size(); ++i) input.emplace_back(points[i], static_cast<int>(i));
  Delaunay dt(input.begin(), input.end());
  if (dt.dimension() != 3 || dt.number_of_vertices() != points.size())
    throw Internal_error("tessellate: a leaf's points do not span 3-D space or repeat");

  int count = 0;
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) c->info() = count++;
  std::vector<int> parent(static_cast<std::size_t>(count));
  std::iota(parent.begin(), parent.end(), 0);
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    for (int i = 0; i < 4; ++i) {
      const auto n = c->neighbor(i);
      if (dt.is_infinite(n) || n->info() < c->info()) continue;
      const Point& far = n->vertex(n->index(c))->point();
      const auto side = CGAL::side_of_oriented_sphere(c->vertex(0)->point(), c->vertex(1)->point(),
                                                      c->vertex(2)->point(), c->vertex(3)->point(), far);
      if (side == CGAL::ON_ORIENTED_BOUNDARY) parent[static_cast<std::size_t>(find(parent, n->info()))] = find(parent, c->info());
    }
  }
  std::vector<std::set<int>> groups(static_cast<std::size_t>(count));
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    auto& g = groups[static_cast<std::size_t>(find(parent, c->info()))];
    for (int i = 0; i < 4; ++i) g.insert(c->vertex(i)->info());
  }
  std::vector<std::vector<int>> cells;
  for (const auto& g : groups)
    if (!g.empty()) cells.emplace_back(g.begin(), g.end());
  std::sort(cells.begin(), cells.end());
  return cells;
}

std::vector<std::vector<int>> hull_faces(const std::vector<Point>& points, const std::vector<int>& cell) {
  const auto n = cell.size();
  std::set<std::vector<int>> seen;
  std::vector<std::vector<int>> faces;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c) {
        const Point &pa = points[static_cast<std::size_t>(cell[a])], &pb = points[static_cast<std::size_t>(cell[b])],
                    &pc = points[static_cast<std::size_t>(cell[c])];
        if (CGAL::collinear(pa, pb, pc)) continue;
        std::vector<int> on;
        int positive = 0, negative = 0, inside = -1;
        for (const int v : cell) {
          const auto o = CGAL::orientation(pa, pb, pc, points[static_cast<std::size_t>(v)]);
          if (o == CGAL::COPLANAR) on.push_back(v);
          else if (o == CGAL::POSITIVE) ++positive, inside = v;
          else ++negative, inside = v;
        }
        if ((positive != 0 && negative != 0) || inside < 0 || !seen.insert(on).second) continue;
        // Gift-wrap the face counter-clockwise seen from outside: the next vertex w after u leaves every
        // other face vertex x on its left, i.e. orientation(u, w, x, inside) is negative.
        const Point& q = points[static_cast<std::size_t>(inside)];
        std::vector<int> cycle{on.front()};
        while (cycle.size() < on.size()) {
          const Point& u = points[static_cast<std::size_t>(cycle.back())];
          int next = -1;
          for (const int w : on) {
            if (std::find(cycle.begin(), cycle.end(), w) != cycle.end()) continue;
            bool all_left = true;
            for (const int x : on)
              if (x != w && x != cycle.back() &&
                  CGAL::orientation(u, points[static_cast<std::size_t>(w)], points[static_cast<std::size_t>(x)], q) !=
                      CGAL::NEGATIVE)
                all_left = false;
            if (all_left) {
              next = w;
              break;
            }
          }
          if (next < 0) throw Internal_error("tessellate: a hull face is not in convex position");
          cycle.push_back(next);
        }
        faces.push_back(std::move(cycle));
      }
  std::sort(faces.begin(), faces.end());
  return faces;
}

}  // namespace metree::tessellate::detail
