// The reference Assemble_Voronoi_Surfaces, cell by cell (docs/voronoi.md): every circumcentre a CGAL
// construction on rationals, every area a vector area dotted with the edge, over |e|^2. Slow and plain,
// it is what the fast path (voronoi.cpp) is tested against.
#include "metree/voronoi/reference.hpp"

#include <CGAL/enum.h>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>

#include "metree/kernel/errors.hpp"
#include "metree/kernel/number.hpp"
#include "metree/kernel/vector.hpp"

namespace metree::voronoi::reference {
namespace {

std::string cell_name(std::size_t cell) { return "cell " + std::to_string(cell); }

/// The centre of the sphere through all of the cell's vertices. \throws Input_error when they span no
/// tetrahedron or are not cospherical (the cell is then no cell of a Delaunay subdivision).
Point_3 cell_circumcentre(const Mesh& mesh, std::size_t index) {
  const Cell& cell = mesh.cells[index];
  std::vector<Point_3> p;
  for (const std::uint32_t v : cell.vertices) p.push_back(to_point_3(mesh.points[v]));
  // The first four vertices that span a tetrahedron, in order of appearance.
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t b = a + 1; b < p.size(); ++b)
      for (std::size_t c = b + 1; c < p.size(); ++c)
        for (std::size_t d = c + 1; d < p.size(); ++d) {
          if (CGAL::orientation(p[a], p[b], p[c], p[d]) == CGAL::COPLANAR) continue;
          const Point_3 centre = CGAL::circumcenter(p[a], p[b], p[c], p[d]);
          const Rational r2 = CGAL::squared_distance(centre, p[a]);
          for (const Point_3& q : p)
            if (CGAL::squared_distance(centre, q) != r2)
              throw Input_error(cell_name(index) + ": its vertices do not lie on one sphere, so it has no circumcentre");
          return centre;
        }
  throw Input_error(cell_name(index) + ": its vertices span no tetrahedron");
}

void validate(const Mesh& mesh) {
  for (std::size_t k = 0; k < mesh.cells.size(); ++k) {
    const Cell& cell = mesh.cells[k];
    if (cell.vertices.size() != vertex_count(cell.type))
      throw Input_error(cell_name(k) + ": a " + std::string(to_string(cell.type)) + " has " +
                        std::to_string(vertex_count(cell.type)) + " vertices, this one " + std::to_string(cell.vertices.size()));
    for (const std::uint32_t v : cell.vertices)
      if (v >= mesh.points.size())
        throw Input_error(cell_name(k) + ": vertex index " + std::to_string(v) + " out of range (the mesh has " +
                          std::to_string(mesh.points.size()) + " points)");
  }
}

int sign(const Rational& x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); }

/// lambda_ab^K's part from face F of K: the signed triangle (m, c_F, c_K) over |e|^2, e = p_b - p_a.
/// `off_edge` is a vertex of F other than a and b; `off_face` a vertex of K not on F.
///
/// The triangle lies in the bisector plane of ab (all three points are equidistant from p_a and p_b), so
/// its vector area (c_F - m) x (c_K - c_F) / 2 is parallel to e and its area over |e| is that vector
/// dotted with e over |e|^2. Orientation: c_F - m runs in F's plane normal to e, c_K - c_F along F's
/// normal; the reference triple (off_edge - m, off_face - m, e) has the orientation that both have when c_F
/// lies on F's side of ab and c_K on K's side of F, which is when the piece is part of the box.
Rational face_piece(const Point_3& a, const Point_3& b, const Point_3& off_edge, const Point_3& off_face,
                    const Point_3& c_K) {
  const Point_3 m = CGAL::midpoint(a, b);
  const Vector_3 e = b - a;
  const Point_3 c_F = CGAL::circumcenter(a, b, off_edge);
  const Rational piece = CGAL::cross_product(c_F - m, c_K - c_F) * e;
  const int orientation = sign(CGAL::cross_product(off_edge - m, off_face - m) * e);
  return orientation * piece / (2 * e.squared_length());
}

using Edge_key = std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>;  // (i < j, region)

}  // namespace

Box_data assemble_voronoi_surfaces(const Mesh& mesh) {
  validate(mesh);
  std::map<Edge_key, Rational> couplings;
  std::set<std::pair<std::uint32_t, std::uint32_t>> touched;  // (point, region)
  for (std::size_t k = 0; k < mesh.cells.size(); ++k) {
    const Cell& cell = mesh.cells[k];
    const Point_3 c_K = cell_circumcentre(mesh, k);
    for (const std::uint32_t v : cell.vertices) touched.insert({v, cell.region});
    // Each edge of the cell is a side of exactly two of its faces: one piece per (face, side).
    for (const Local_face& face : cell_faces(cell.type)) {
      std::uint8_t off_face = 0;  // a local vertex not on the face (convex cells: not on its plane)
      while (std::find(face.vertices.begin(), face.vertices.begin() + face.size, off_face) != face.vertices.begin() + face.size)
        ++off_face;
      const Point_3 r = to_point_3(mesh.points[cell.vertices[off_face]]);
      for (std::size_t s = 0; s < face.size; ++s) {
        const std::uint32_t a = cell.vertices[face.vertices[s]], b = cell.vertices[face.vertices[(s + 1) % face.size]];
        const std::uint32_t q = cell.vertices[face.vertices[(s + 2) % face.size]];
        const Rational piece = face_piece(to_point_3(mesh.points[a]), to_point_3(mesh.points[b]), to_point_3(mesh.points[q]), r, c_K);
        couplings[{std::min(a, b), std::max(a, b), cell.region}] += piece;
      }
    }
  }

  Box_data data;
  std::map<std::pair<std::uint32_t, std::uint32_t>, Rational> volumes;  // (point, region)
  for (const auto& key : touched) volumes[key] = 0;
  for (const auto& [key, lambda] : couplings) {
    const auto& [i, j, region] = key;
    if (lambda == 0) {
      data.degenerate_edges.push_back({i, j, region});
      continue;
    }
    data.couplings.push_back({i, j, region, lambda});
    // The pyramids over the face with apexes p_i and p_j, each of height |e| / 2.
    Rational e2 = 0;
    for (std::size_t c = 0; c < 3; ++c) e2 += (mesh.points[j][c] - mesh.points[i][c]) * (mesh.points[j][c] - mesh.points[i][c]);
    const Rational pyramid = lambda * e2 / 6;
    volumes[{i, region}] += pyramid;
    volumes[{j, region}] += pyramid;
  }
  for (const auto& [key, volume] : volumes) data.volumes.push_back({key.first, key.second, volume});
  return data;
}

}  // namespace metree::voronoi::reference
