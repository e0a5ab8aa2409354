#pragma once
// Generators and mesh builders for the checker properties: random point sets and their exact Delaunay
// triangulations (CGAL's Delaunay_triangulation_3 over metree's exact kernel), and tensor grids of
// bricks. Kept here, not in tests/support/generators.hpp, because they build Mesh values that only the
// checker tests need.
#include <CGAL/Delaunay_triangulation_3.h>
#include <rapidcheck.h>

#include <algorithm>
#include <set>
#include <vector>

#include "metree/testing/meshes.hpp"
#include "metree/kernel/mesh.hpp"
#include "metree/kernel/polytope.hpp"

namespace metree::testing {

/// Distinct points with coordinates p / q, |p| <= bound, q in 1..max_denominator, spanning 3-D space.
/// Small bounds make many cospherical and coplanar subsets: the degenerate cases the checkers must get
/// right.
inline rc::Gen<std::vector<Rational_point>> spanning_point_set(int min_count, int max_count, long bound, long max_denominator) {
  return rc::gen::exec([=] {
    const auto count = static_cast<std::size_t>(*rc::gen::inRange(min_count, max_count + 1));
    const long denominator = *rc::gen::inRange(1L, max_denominator + 1);
    // Coordinates at full size: inRange shrinks towards its lower bound with the size, and at size 0
    // there would be only one point to choose.
    const auto coordinate = rc::gen::resize(100, rc::gen::inRange(-bound, bound + 1));
    // A bounded number of draws: while RapidCheck shrinks a failing case, the draws can repeat one point
    // for ever, and an unbounded loop would hang the test instead of reporting it.
    std::set<Rational_point> points;
    for (std::size_t draw = 0; draw < 20 * count && points.size() < count; ++draw) {
      const long x = *coordinate, y = *coordinate, z = *coordinate;
      points.insert({make_rational(x, denominator), make_rational(y, denominator), make_rational(z, denominator)});
    }
    std::vector<Rational_point> result(points.begin(), points.end());
    RC_PRE(result.size() == count && affine_dimension(result) == 3);
    // Shuffled, so that the triangulation's insertion order (and its choice among degenerate
    // triangulations) varies too.
    auto state = static_cast<std::uint32_t>(*rc::gen::arbitrary<int>());
    for (std::size_t i = result.size(); i > 1; --i) {
      state = state * 1664525u + 1013904223u;
      std::swap(result[i - 1], result[state % i]);
    }
    return result;
  });
}

/// The point set of a 1-irregular brick leaf (Definition 6): the corners of [0,2a] x [0,2b] x [0,2c] and a
/// random subset of its edge midpoints, face centres and centre (the 3 x 3 x 3 lattice). Both outcomes of
/// Theorem 4 are common here, unlike for scattered points.
inline rc::Gen<std::vector<Rational_point>> brick_leaf_point_set() {
  return rc::gen::exec([] {
    const auto extent = rc::gen::resize(100, rc::gen::inRange(3L, 6L));  // eccentricity at most 5/3
    const std::array<long, 3> half{*extent, *extent, *extent};
    std::vector<Rational_point> points;
    for (long i = 0; i < 3; ++i)
      for (long j = 0; j < 3; ++j)
        for (long k = 0; k < 3; ++k) {
          const bool corner = i != 1 && j != 1 && k != 1;
          if (corner || *rc::gen::arbitrary<bool>()) points.push_back(point(i * half[0], j * half[1], k * half[2]));
        }
    return points;
  });
}

using Triangulation = CGAL::Delaunay_triangulation_3<Kernel>;

/// The finite cells of CGAL's exact Delaunay triangulation as a mesh of positively oriented tetrahedra
/// (CGAL orients its cells positively, like Gmsh's reference tetrahedron). Points keep their order.
inline Mesh delaunay_mesh(const std::vector<Rational_point>& points) {
  Triangulation triangulation;
  std::map<Triangulation::Vertex_handle, std::uint32_t> index;
  for (std::uint32_t i = 0; i < points.size(); ++i) index[triangulation.insert(cgal(points[i]))] = i;
  Mesh mesh;
  mesh.points = points;
  for (auto cell = triangulation.finite_cells_begin(); cell != triangulation.finite_cells_end(); ++cell) {
    Cell c{Cell_type::tetrahedron, {}, 0};
    for (int i = 0; i < 4; ++i) c.vertices.push_back(index.at(cell->vertex(i)));
    mesh.cells.push_back(c);
  }
  return mesh;
}

/// A tensor grid: per axis 2..max_lines strictly increasing rational lines.
inline rc::Gen<std::array<std::vector<Rational>, 3>> grid_lines(int min_cells, int max_cells) {
  return rc::gen::exec([=] {
    std::array<std::vector<Rational>, 3> lines;
    for (auto& axis : lines) {
      const int cells = *rc::gen::inRange(min_cells, max_cells + 1);
      axis.push_back(make_rational(*rc::gen::inRange(-5L, 6L), *rc::gen::inRange(1L, 4L)));
      for (int i = 0; i < cells; ++i)
        axis.push_back(axis.back() + make_rational(*rc::gen::inRange(1L, 20L), *rc::gen::inRange(1L, 8L)));
    }
    return lines;
  });
}

/// The grid as bricks (hexahedra); the region of brick (i, j, k) is regions[(i * ny + j) * nz + k] (or 0).
inline Mesh brick_mesh(const std::array<std::vector<Rational>, 3>& lines, const std::vector<std::uint32_t>& regions = {}) {
  Mesh mesh;
  std::size_t n = 0;
  for (std::size_t i = 0; i + 1 < lines[0].size(); ++i)
    for (std::size_t j = 0; j + 1 < lines[1].size(); ++j)
      for (std::size_t k = 0; k + 1 < lines[2].size(); ++k, ++n)
        add_box(mesh, {lines[0][i], lines[1][j], lines[2][k]}, {lines[0][i + 1], lines[1][j + 1], lines[2][k + 1]},
                n < regions.size() ? regions[n] : 0);
  return mesh;
}

/// Each brick as Kuhn's six tetrahedra around its diagonal lo-hi: the same diagonal direction in every
/// brick, so neighbours cut their shared rectangles the same way.
inline Mesh kuhn_mesh(const Mesh& bricks) {
  Mesh mesh;
  mesh.region_names = bricks.region_names;
  const std::array<std::array<int, 3>, 6> orders{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const Cell& brick : bricks.cells) {
    const Rational_point& lo = bricks.points[brick.vertices[0]];
    const Rational_point& hi = bricks.points[brick.vertices[6]];
    for (const auto& order : orders) {
      Rational_point p = lo;
      std::vector<Rational_point> path{p};
      for (int axis : order) {
        p[static_cast<std::size_t>(axis)] = hi[static_cast<std::size_t>(axis)];
        path.push_back(p);
      }
      add_tetrahedron(mesh, path[0], path[1], path[2], path[3], brick.region);
    }
  }
  return mesh;
}

}  // namespace metree::testing
