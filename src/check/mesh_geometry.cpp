// The shared per-mesh data of the fast checkers. Per-cell shapes are computed in parallel; the spatial
// queries fall back on the exact rational sphere when the interval filter cannot bound it.
#include "mesh_geometry.hpp"

#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "parallel.hpp"

namespace metree::check::detail {

namespace {

using predicates::Box;
using Interval = CGAL::Interval_nt<false>;

std::uint32_t global(const Mesh& mesh, std::uint32_t cell, std::size_t local) { return mesh.cells[cell].vertices[local]; }

/// The first four vertices of the cell that span a tetrahedron, as spanning_vertices finds them.
std::optional<std::array<std::uint32_t, 4>> spanning(const Mesh& mesh, const predicates::Point_set& points, std::uint32_t cell) {
  const std::vector<std::uint32_t>& v = mesh.cells[cell].vertices;
  std::array<std::uint32_t, 4> chosen{v[0], 0, 0, 0};
  std::size_t found = 1;
  for (std::size_t i = 1; i < v.size() && found < 4; ++i) {
    bool independent = false;
    if (found == 1) independent = !points.equal(v[i], chosen[0]);
    else if (found == 2) independent = !points.collinear(chosen[0], chosen[1], v[i]);
    else independent = points.orientation(chosen[0], chosen[1], chosen[2], v[i]) != CGAL::COPLANAR;
    if (independent) chosen[found++] = v[i];
  }
  if (found < 4) return std::nullopt;
  return chosen;
}

/// is_convex_positive with the filtered predicates: for every consecutive vertex triple of every face,
/// the face's vertices in its plane and every other vertex strictly inside. Once the first triple has
/// passed, the face lies in one plane with every other vertex strictly on one side of it; a later triple
/// of the face spans the same plane, so one vertex off the face has the sign that all of them have, and
/// only that vertex is tested (with the triple's collinearity).
bool convex_positive(const Mesh& mesh, const predicates::Point_set& points, std::uint32_t cell) {
  const Cell& c = mesh.cells[cell];
  for (const Local_face& face : cell_faces(c.type)) {
    const auto on_face = [&](std::size_t local) {
      return std::find(face.vertices.begin(), face.vertices.begin() + face.size, local) != face.vertices.begin() + face.size;
    };
    std::size_t off_face = 0;
    while (on_face(off_face)) ++off_face;  // every cell type has a vertex off each face
    // The rotations of a triangle are one plane: its first triple decides for all three.
    for (std::size_t k = 0; k < (face.size == 3 ? 1 : face.size); ++k) {
      const std::uint32_t a = global(mesh, cell, face.vertices[k]), b = global(mesh, cell, face.vertices[(k + 1) % face.size]),
                          d = global(mesh, cell, face.vertices[(k + 2) % face.size]);
      if (points.collinear(a, b, d)) return false;
      const auto passes = [&](std::size_t v) {
        const CGAL::Orientation side = points.orientation(a, b, d, c.vertices[v]);
        return on_face(v) ? side == CGAL::COPLANAR : side == CGAL::NEGATIVE;
      };
      if (k == 0) {
        for (std::size_t v = 0; v < c.vertices.size(); ++v)
          if (!passes(v)) return false;
      } else if (!passes(off_face)) {
        return false;
      }
    }
  }
  return true;
}

Cell_shape cell_shape(const Mesh& mesh, const predicates::Point_set& points, std::uint32_t cell) {
  Cell_shape shape;
  shape.convex = convex_positive(mesh, points, cell);
  const auto span = spanning(mesh, points, cell);
  if (!span) return shape;
  shape.spans = true;
  shape.span = *span;
  shape.orientation = points.orientation((*span)[0], (*span)[1], (*span)[2], (*span)[3]);
  shape.cospherical = std::all_of(mesh.cells[cell].vertices.begin(), mesh.cells[cell].vertices.end(), [&](std::uint32_t v) {
    return std::find(span->begin(), span->end(), v) != span->end() ||
           points.side_of_oriented_sphere((*span)[0], (*span)[1], (*span)[2], (*span)[3], v) == CGAL::ON_ORIENTED_BOUNDARY;
  });
  return shape;
}

std::vector<Cell_shape> cell_shapes(const Mesh& mesh, const predicates::Point_set& points, unsigned threads) {
  return concatenated(parallel_chunks<std::vector<Cell_shape>>(mesh.cells.size(), threads, [&](std::size_t begin, std::size_t end) {
    std::vector<Cell_shape> shapes;
    for (std::size_t c = begin; c < end; ++c) shapes.push_back(cell_shape(mesh, points, static_cast<std::uint32_t>(c)));
    return shapes;
  }));
}

std::vector<Box> point_boxes(const predicates::Point_set& points) {
  std::vector<Box> boxes;
  boxes.reserve(points.size());
  for (std::uint32_t p = 0; p < points.size(); ++p) boxes.push_back(points.enclosure(p));
  return boxes;
}

/// A box holding the exact ball (centre, r^2): the slow way, for what the filter could not bound. An
/// axis whose bounds are not numbers (coordinates beyond the doubles) becomes the whole axis.
Box box_of_sphere(const Sphere& sphere, bool centre_only) {
  std::array<std::pair<double, double>, 3> centre;
  for (std::size_t i = 0; i < 3; ++i) centre[i] = CGAL::to_interval(sphere.centre[i]);
  const std::pair<double, double> r2 = CGAL::to_interval(sphere.squared_radius);
  Box box;
  {
    const CGAL::Protect_FPU_rounding<true> upward;
    const Interval radius = centre_only ? Interval(0) : CGAL::sqrt(Interval(r2));
    for (std::size_t i = 0; i < 3; ++i) {
      box.lo[i] = (Interval(centre[i]) - radius).inf();
      box.hi[i] = (Interval(centre[i]) + radius).sup();
    }
  }
  for (std::size_t i = 0; i < 3; ++i)
    if (std::isnan(box.lo[i]) || std::isnan(box.hi[i])) {
      box.lo[i] = -std::numeric_limits<double>::infinity();
      box.hi[i] = std::numeric_limits<double>::infinity();
    }
  return box;
}

/// The face groups need only the cells' vertex lists: with more than one thread they are sorted while
/// the cell shapes and the index are computed.
std::future<std::vector<Face_group>> start_grouping(const Mesh& mesh, unsigned threads) {
  const auto policy = thread_count(threads) > 1 ? std::launch::async : std::launch::deferred;
  return std::async(policy, [&mesh] { return group_faces(mesh); });
}

}  // namespace

Mesh_geometry::Mesh_geometry(const Mesh& mesh_, unsigned threads_) : Mesh_geometry(mesh_, threads_, start_grouping(mesh_, threads_)) {}

Mesh_geometry::Mesh_geometry(const Mesh& mesh_, unsigned threads_, std::future<std::vector<Face_group>> grouping)
    : mesh(mesh_),
      threads(threads_),
      points(mesh_.points, threads_),
      cells(cell_shapes(mesh_, points, threads_)),
      point_tree(point_boxes(points)),
      faces(grouping.get()) {}

Sphere Mesh_geometry::exact_circumsphere(std::uint32_t c) const {
  Sphere sphere{points.circumcentre(cells[c].span), 0};
  sphere.squared_radius = squared_distance(sphere.centre, mesh.points[cells[c].span[0]]);
  return sphere;
}

Box Mesh_geometry::circumsphere_box(std::uint32_t c) const {
  if (const auto box = points.circumsphere_box(cells[c].span)) return *box;
  return box_of_sphere(exact_circumsphere(c), false);
}

Box Mesh_geometry::circumcentre_box(std::uint32_t c, const predicates::Circumcentre& centre) const {
  if (centre.box()) return *centre.box();
  return box_of_sphere(exact_circumsphere(c), true);
}

Box Mesh_geometry::diametral_sphere_box(const std::vector<std::uint32_t>& face) const {
  if (const auto box = points.diametral_sphere_box(face[0], face[1], face[2])) return *box;
  const Point_3 a = to_point_3(mesh.points[face[0]]);
  const Rational_point centre = to_rational_point(CGAL::circumcenter(a, to_point_3(mesh.points[face[1]]), to_point_3(mesh.points[face[2]])));
  return box_of_sphere(Sphere{centre, squared_distance(centre, mesh.points[face[0]])}, false);
}

Box Mesh_geometry::cell_box(std::uint32_t c) const {
  Box box = points.enclosure(mesh.cells[c].vertices[0]);
  for (std::uint32_t v : mesh.cells[c].vertices)
    for (std::size_t i = 0; i < 3; ++i) {
      box.lo[i] = std::min(box.lo[i], points.enclosure(v).lo[i]);
      box.hi[i] = std::max(box.hi[i], points.enclosure(v).hi[i]);
    }
  return box;
}

bool Mesh_geometry::holds_point(std::uint32_t c, std::uint32_t p) const {
  for (const Local_face& face : cell_faces(mesh.cells[c].type))
    if (points.orientation(global(mesh, c, face.vertices[0]), global(mesh, c, face.vertices[1]), global(mesh, c, face.vertices[2]), p) ==
        CGAL::POSITIVE)
      return false;
  return true;
}

bool Mesh_geometry::holds_circumcentre(std::uint32_t c, const predicates::Circumcentre& centre) const {
  for (const Local_face& face : cell_faces(mesh.cells[c].type))
    if (centre.orientation(global(mesh, c, face.vertices[0]), global(mesh, c, face.vertices[1]), global(mesh, c, face.vertices[2])) ==
        CGAL::POSITIVE)
      return false;
  return true;
}

}  // namespace metree::check::detail
