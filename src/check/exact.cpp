// Exact helpers of the checkers: spanning vertices, convexity and orientation of a cell, face planes,
// grouping of faces by vertex set.
#include "exact.hpp"

#include <CGAL/Sphere_3.h>

#include <algorithm>
#include <limits>

#include "metree/kernel/bucket_sort.hpp"
#include "metree/kernel/errors.hpp"

namespace metree::check::detail {

std::optional<std::array<std::size_t, 4>> spanning_vertices(const Mesh& mesh, std::uint32_t cell) {
  const std::size_t n = mesh.cells[cell].vertices.size();
  std::array<std::size_t, 4> chosen{0, 0, 0, 0};
  std::size_t found = 1;
  for (std::size_t i = 1; i < n && found < 4; ++i) {
    const Point_3 p = to_point_3(vertex(mesh, cell, i));
    const Point_3 a = to_point_3(vertex(mesh, cell, chosen[0]));
    bool independent = false;
    if (found == 1) independent = p != a;
    else if (found == 2) independent = !CGAL::collinear(a, to_point_3(vertex(mesh, cell, chosen[1])), p);
    else independent = !CGAL::coplanar(a, to_point_3(vertex(mesh, cell, chosen[1])), to_point_3(vertex(mesh, cell, chosen[2])), p);
    if (independent) chosen[found++] = i;
  }
  if (found < 4) return std::nullopt;
  return chosen;
}

std::vector<Plane_3> outward_planes(const Mesh& mesh, std::uint32_t cell) {
  std::vector<Plane_3> planes;
  for (const Local_face& face : cell_faces(mesh.cells[cell].type))
    planes.emplace_back(to_point_3(vertex(mesh, cell, face.vertices[0])), to_point_3(vertex(mesh, cell, face.vertices[1])),
                        to_point_3(vertex(mesh, cell, face.vertices[2])));
  return planes;
}

bool is_convex_positive(const Mesh& mesh, std::uint32_t cell) {
  const Cell& c = mesh.cells[cell];
  for (const Local_face& face : cell_faces(c.type)) {
    const auto on_face = [&](std::size_t local) {
      return std::find(face.vertices.begin(), face.vertices.begin() + face.size, local) != face.vertices.begin() + face.size;
    };
    for (std::size_t k = 0; k < face.size; ++k) {
      // Every consecutive triple of the face: a reflex or collinear corner of a quadrilateral, or a
      // non-planar one, turns some triple's plane so that a vertex is no longer strictly inside.
      // The plane's positive side is where orientation(a, b, d, p) is positive: outside.
      const Plane_3 plane(to_point_3(vertex(mesh, cell, face.vertices[k])), to_point_3(vertex(mesh, cell, face.vertices[(k + 1) % face.size])),
                          to_point_3(vertex(mesh, cell, face.vertices[(k + 2) % face.size])));
      if (plane.is_degenerate()) return false;  // collinear corner or repeated vertex
      for (std::size_t v = 0; v < c.vertices.size(); ++v) {
        const CGAL::Oriented_side side = plane.oriented_side(to_point_3(vertex(mesh, cell, v)));
        if (on_face(v)) {
          if (side != CGAL::ON_ORIENTED_BOUNDARY) return false;
        } else if (side != CGAL::ON_NEGATIVE_SIDE) {
          return false;
        }
      }
    }
  }
  return true;
}

int side_of_convex(const std::vector<Plane_3>& planes, const Point_3& p) {
  int side = -1;
  for (const Plane_3& plane : planes) {
    const CGAL::Oriented_side s = plane.oriented_side(p);
    if (s == CGAL::ON_POSITIVE_SIDE) return 1;
    if (s == CGAL::ON_ORIENTED_BOUNDARY) side = 0;
  }
  return side;
}

std::array<std::uint32_t, 4> face_key(std::span<const std::uint32_t> vertices) {
  std::array<std::uint32_t, 4> key;
  key.fill(std::numeric_limits<std::uint32_t>::max());
  std::copy(vertices.begin(), vertices.end(), key.begin());
  // Insertion sort of three or four vertices (std::sort here trips gcc's -Warray-bounds).
  for (std::size_t i = 1; i < vertices.size(); ++i)
    for (std::size_t j = i; j > 0 && key[j - 1] > key[j]; --j) std::swap(key[j - 1], key[j]);
  return key;
}

Face_cycle face_cycle(const Mesh& mesh, Face_ref face) {
  const Cell& cell = mesh.cells[face.cell];
  const Local_face& local = cell_faces(cell.type)[face.local_face];
  Face_cycle cycle;
  for (std::size_t i = 0; i < local.size; ++i) cycle.push_back(cell.vertices[local.vertices[i]]);
  return cycle;
}

std::vector<Face_group> group_faces(const Mesh& mesh) {
  struct Entry {
    std::array<std::uint32_t, 4> key;  // sorted vertices, padded with the largest index
    Face_ref face;
  };
  const auto each_face = [&mesh](const auto& visit) {
    for (std::uint32_t c = 0; c < mesh.cells.size(); ++c) {
      const auto faces = cell_faces(mesh.cells[c].type);
      for (std::size_t f = 0; f < faces.size(); ++f) {
        std::array<std::uint32_t, 4> vertices{};
        for (std::size_t i = 0; i < faces[f].size; ++i) vertices[i] = mesh.cells[c].vertices[faces[f].vertices[i]];
        visit(Entry{face_key(std::span(vertices.data(), faces[f].size)), Face_ref{c, static_cast<std::uint8_t>(f)}});
      }
    }
  };
  // Sorted by key, then cell and local face: by the smallest vertex (key[0]) first, in linear time.
  const std::vector<Entry> entries = bucket_sorted<Entry>(mesh.points.size(), each_face, [](const Entry& e) { return std::size_t{e.key[0]}; },
                                                          [](const Entry& x, const Entry& y) {
                                                            return x.key != y.key ? x.key < y.key
                                                                                  : (x.face.cell != y.face.cell ? x.face.cell < y.face.cell
                                                                                                                : x.face.local_face < y.face.local_face);
                                                          });
  std::size_t distinct = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) distinct += i == 0 || entries[i].key != entries[i - 1].key;
  std::vector<Face_group> groups;
  groups.reserve(distinct);  // Face_group copies when it moves: no reallocation
  for (std::size_t i = 0; i < entries.size();) {
    Face_group group;
    group.key = entries[i].key;
    for (std::uint32_t v : entries[i].key)
      if (v != std::numeric_limits<std::uint32_t>::max()) group.sorted_vertices.push_back(v);
    std::size_t j = i;
    for (; j < entries.size() && entries[j].key == entries[i].key; ++j) group.faces.push_back(entries[j].face);
    groups.push_back(std::move(group));
    i = j;
  }
  return groups;
}

Cell_sphere cell_sphere(const Mesh& mesh, std::uint32_t cell) {
  const auto span = spanning_vertices(mesh, cell);
  if (!span) return {std::nullopt, Delaunay_violation{Delaunay_problem::flat_cell, cell, std::nullopt, Rational(0)}};
  const Kernel::Sphere_3 sphere(to_point_3(vertex(mesh, cell, (*span)[0])), to_point_3(vertex(mesh, cell, (*span)[1])),
                                to_point_3(vertex(mesh, cell, (*span)[2])), to_point_3(vertex(mesh, cell, (*span)[3])));
  const Rational_point centre = to_rational_point(sphere.center());
  for (std::size_t v = 0; v < mesh.cells[cell].vertices.size(); ++v) {
    const Point_3 p = to_point_3(vertex(mesh, cell, v));
    if (sphere.bounded_side(p) != CGAL::ON_BOUNDARY)
      return {std::nullopt, Delaunay_violation{Delaunay_problem::not_cospherical, cell, mesh.cells[cell].vertices[v],
                                               relative_size(squared_distance(centre, vertex(mesh, cell, v)),
                                                                     sphere.squared_radius())}};
  }
  return {Sphere{centre, sphere.squared_radius()}, std::nullopt};
}


Face_sphere face_sphere(const Mesh& mesh, Face_ref face) {
  const std::vector<std::uint32_t> vertices = face_vertices(mesh, face);
  const Point_3 a = to_point_3(mesh.points[vertices[0]]);
  const Point_3 b = to_point_3(mesh.points[vertices[1]]);
  const Point_3 c = to_point_3(mesh.points[vertices[2]]);
  if (CGAL::collinear(a, b, c)) {
    Face_sphere result;
    result.problem = vertices.size() == 3 ? Theorem_4_problem::flat_face : Theorem_4_problem::not_concyclic;
    return result;
  }
  const Rational_point centre = to_rational_point(CGAL::circumcenter(a, b, c));
  const Rational squared_radius = squared_distance(centre, mesh.points[vertices[0]]);
  if (vertices.size() == 4) {
    const Point_3 d = to_point_3(mesh.points[vertices[3]]);
    const Rational d2 = squared_distance(centre, mesh.points[vertices[3]]);
    if (!CGAL::coplanar(a, b, c, d) || d2 != squared_radius) {
      Face_sphere result;
      result.problem = Theorem_4_problem::not_concyclic;
      result.point = vertices[3];
      result.relative_size = detail::relative_size(d2, squared_radius);
      return result;
    }
  }
  Face_sphere result;
  result.sphere = Sphere{centre, squared_radius};
  return result;
}

bool has_repeated_vertex(const Cell& cell) {
  std::vector<std::uint32_t> sorted = cell.vertices;
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

bool has_non_planar_face(const Mesh& mesh, std::uint32_t cell) {
  for (const Local_face& face : cell_faces(mesh.cells[cell].type))
    if (face.size == 4 &&
        !CGAL::coplanar(to_point_3(detail::vertex(mesh, cell, face.vertices[0])), to_point_3(detail::vertex(mesh, cell, face.vertices[1])),
                        to_point_3(detail::vertex(mesh, cell, face.vertices[2])), to_point_3(detail::vertex(mesh, cell, face.vertices[3]))))
      return true;
  return false;
}

std::string point_text(const Mesh& mesh, std::uint32_t point) {
  return "point " + std::to_string(point) + " " + to_exact_string(mesh.points[point]);
}

}  // namespace metree::check::detail

namespace metree::check {

Rational detail::signed_volume_of_valid(const Mesh& mesh, std::uint32_t cell) {
  const Rational_point& o = detail::vertex(mesh, cell, 0);
  Rational six_volume = 0;
  for (const Local_face& face : cell_faces(mesh.cells[cell].type)) {
    const Rational_point& a = detail::vertex(mesh, cell, face.vertices[0]);
    for (std::size_t k = 1; k + 1 < face.size; ++k) {
      const Rational_point& b = detail::vertex(mesh, cell, face.vertices[k]);
      const Rational_point& c = detail::vertex(mesh, cell, face.vertices[k + 1]);
      const Rational ax = a[0] - o[0], ay = a[1] - o[1], az = a[2] - o[2];
      const Rational bx = b[0] - o[0], by = b[1] - o[1], bz = b[2] - o[2];
      const Rational cx = c[0] - o[0], cy = c[1] - o[1], cz = c[2] - o[2];
      six_volume += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
    }
  }
  return six_volume / 6;
}

Rational signed_volume(const Mesh& mesh, std::uint32_t cell) {
  validate_mesh(mesh);
  if (cell >= mesh.cells.size()) throw Input_error("cell " + std::to_string(cell) + " out of range");
  return detail::signed_volume_of_valid(mesh, cell);
}

std::optional<Sphere> circumsphere(const Mesh& mesh, std::uint32_t cell) {
  validate_mesh(mesh);
  if (cell >= mesh.cells.size()) throw Input_error("cell " + std::to_string(cell) + " out of range");
  return detail::cell_sphere(mesh, cell).sphere;
}

std::optional<Sphere> diametral_sphere(const Mesh& mesh, Face_ref face) {
  validate_mesh(mesh);
  if (face.cell >= mesh.cells.size() || face.local_face >= cell_faces(mesh.cells[face.cell].type).size())
    throw Input_error("face " + std::to_string(face.local_face) + " of cell " + std::to_string(face.cell) + " does not exist");
  return detail::face_sphere(mesh, face).sphere;
}

}  // namespace metree::check
