// Fuzz harness for the checkers (docs/check.md): their verdicts against brute-force oracles.
//
// The input decodes (fuzz/decode.h) to a small point set, which CGAL's exact Delaunay triangulation
// turns into a mesh of tetrahedra with decoded regions. The checkers must accept it (Delaunay,
// conforming; Theorem 4 on its faces agreeing with Theorem 4 on the point set's hull and with its
// Voronoi vertices when it has one region). Then up to four decoded mutations change it, and every
// verdict of the checkers must equal the one of an O(n^2) oracle written here from the definitions
// alone - all pairs, CGAL's raw predicates (side_of_bounded_sphere on five and on four points,
// orientation), no spatial index, no shared helper:
//   - Delaunay: the (cell, point) pairs with the point strictly inside the cell's circumsphere, and the
//     flat cells;
//   - Theorem 4: the (face, point) pairs with the point strictly inside the diametral sphere of a face of
//     exactly one cell or of two cells of different regions, and the flat such faces;
//   - conformity: inverted and flat cells, faces of three or more cells, faces of two cells run through
//     in the same direction, hanging points (a point in a closed positive cell, not its vertex), the
//     total volume;
//   - Voronoi: the positive cells whose circumcentre is in no closed positive cell of their region.
// Last, a decoded similarity moves the mutated mesh to another representation of its coordinates (the
// predicates' 256-bit and 512-bit lattices, or rationals beyond any lattice), and the fast checkers'
// report must equal the all-rational reference's (metree/check/reference.hpp) field for field, with one
// thread and with two.
//
// Input layout (fuzz/README.md):
//   byte 0   point count, 5..16
//   byte 1   coordinate bound, 1..8;  byte 2  denominator, 1..4
//   then 3 bytes per point: coordinates in [-bound, bound] / denominator (duplicates are dropped)
//   byte     region count, 1..3; then one byte per Delaunay cell (in CGAL's order): its region
//   then up to 4 mutations, each a selector byte (0 stop, 1 move a point, 2 swap two vertices of a cell,
//   3 remove a cell, 4 duplicate a cell, 5 add a point, 6 set a cell's region) and its operand bytes.
//   The last byte of the input (whatever else read it) also chooses the similarity, modulo 5: 0 none,
//   1 decimals, 2 and 3 near the 256-bit and 512-bit bounds, 4 beyond any lattice.
#include <CGAL/Delaunay_triangulation_3.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "decode.h"
#include "metree/check.hpp"
#include "metree/check/reference.hpp"
#include "metree/kernel/mesh.hpp"
#include "metree/kernel/number.hpp"
#include "metree/kernel/vector.hpp"


namespace {

using metree::Cell;
using metree::Cell_type;
using metree::Kernel;
using metree::Mesh;
using metree::Point_3;
using metree::Rational;
using metree::Rational_point;
using metree::fuzz::fail;
namespace check = metree::check;

constexpr std::size_t max_input_size = 256;
constexpr int max_mutations = 4;

Point_3 at(const Mesh& mesh, std::uint32_t i) { return metree::to_point_3(mesh.points[i]); }

std::string mesh_text(const Mesh& mesh) {
  std::string s = "points:";
  for (std::size_t i = 0; i < mesh.points.size(); ++i) s += " " + std::to_string(i) + metree::to_exact_string(mesh.points[i]);
  s += "\ncells:";
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
    s += " " + std::to_string(c) + "[";
    for (std::uint32_t v : mesh.cells[c].vertices) s += std::to_string(v) + " ";
    s += "r" + std::to_string(mesh.cells[c].region) + "]";
  }
  return s;
}

// --- Decoding -------------------------------------------------------------------------------------------

Mesh decode_mesh(metree::fuzz::Byte_decoder& in) {
  const int count = in.consume_integral_in_range<int>(5, 16);
  const long bound = in.consume_integral_in_range<long>(1, 8);
  const long denominator = in.consume_integral_in_range<long>(1, 4);
  std::set<Rational_point> seen;
  std::vector<Rational_point> points;
  for (int i = 0; i < count; ++i) {
    Rational_point p;
    for (auto& x : p) x = metree::make_rational(in.consume_integral_in_range<long>(-bound, bound), denominator);
    if (seen.insert(p).second) points.push_back(p);
  }
  using Triangulation = CGAL::Delaunay_triangulation_3<Kernel>;
  Triangulation triangulation;
  std::map<Triangulation::Vertex_handle, std::uint32_t> index;
  for (std::uint32_t i = 0; i < points.size(); ++i)
    index[triangulation.insert(Point_3(points[i][0], points[i][1], points[i][2]))] = i;
  Mesh mesh;
  mesh.points = points;
  if (triangulation.dimension() < 3) return mesh;
  const auto regions = in.consume_integral_in_range<std::uint32_t>(1, 3);
  for (std::size_t r = 0; r < regions; ++r) mesh.region_names.push_back("r" + std::to_string(r));
  for (auto cell = triangulation.finite_cells_begin(); cell != triangulation.finite_cells_end(); ++cell) {
    Cell c{Cell_type::tetrahedron, {}, in.consume_integral_in_range<std::uint32_t>(0, regions - 1)};
    for (int i = 0; i < 4; ++i) c.vertices.push_back(index.at(cell->vertex(i)));
    mesh.cells.push_back(c);
  }
  return mesh;
}

/// Applies one decoded mutation; false when the selector says stop.
bool mutate(metree::fuzz::Byte_decoder& in, Mesh& mesh) {
  const int selector = in.consume_integral_in_range<int>(0, 6);
  if (selector == 0 || mesh.cells.empty()) return false;
  const auto any_cell = [&] { return in.consume_integral_in_range<std::size_t>(0, mesh.cells.size() - 1); };
  const auto small = [&] { return metree::make_rational(in.consume_integral_in_range<long>(-8, 8), in.consume_integral_in_range<long>(1, 4)); };
  switch (selector) {
    case 1: {  // move a point
      auto& p = mesh.points[in.consume_integral_in_range<std::size_t>(0, mesh.points.size() - 1)];
      p[in.consume_integral_in_range<std::size_t>(0, 2)] += small();
      break;
    }
    case 2: {  // swap two vertices of a cell (it turns inverted)
      auto& vertices = mesh.cells[any_cell()].vertices;
      std::swap(vertices[in.consume_integral_in_range<std::size_t>(0, 3)], vertices[in.consume_integral_in_range<std::size_t>(0, 3)]);
      break;
    }
    case 3: mesh.cells.erase(mesh.cells.begin() + static_cast<std::ptrdiff_t>(any_cell())); break;
    case 4: mesh.cells.push_back(mesh.cells[any_cell()]); break;
    case 5: mesh.points.push_back({small(), small(), small()}); break;
    case 6: mesh.cells[any_cell()].region = in.consume_integral_in_range<std::uint32_t>(0, 2) % static_cast<std::uint32_t>(mesh.region_names.size()); break;
    default: break;
  }
  return true;
}

// --- Oracles: all pairs, CGAL's raw predicates ------------------------------------------------------------

using Pairs = std::set<std::pair<std::vector<std::uint32_t>, std::uint32_t>>;  // (cell or sorted face, point)

bool flat(const Mesh& mesh, const Cell& c) {
  return CGAL::orientation(at(mesh, c.vertices[0]), at(mesh, c.vertices[1]), at(mesh, c.vertices[2]), at(mesh, c.vertices[3])) ==
         CGAL::COPLANAR;
}

bool positive(const Mesh& mesh, const Cell& c) {
  return CGAL::orientation(at(mesh, c.vertices[0]), at(mesh, c.vertices[1]), at(mesh, c.vertices[2]), at(mesh, c.vertices[3])) ==
         CGAL::POSITIVE;
}

/// Closed containment in a positive tetrahedron: p is on no face's outer side.
bool in_closed_tetrahedron(const Mesh& mesh, const Cell& c, const Point_3& p) {
  const std::array<Point_3, 4> v{at(mesh, c.vertices[0]), at(mesh, c.vertices[1]), at(mesh, c.vertices[2]), at(mesh, c.vertices[3])};
  for (int i = 0; i < 4; ++i) {
    std::array<Point_3, 4> w = v;
    w[static_cast<std::size_t>(i)] = p;  // replacing a vertex by p: still positive or flat iff p is inside that face
    if (CGAL::orientation(w[0], w[1], w[2], w[3]) == CGAL::NEGATIVE) return false;
  }
  return true;
}

std::vector<std::uint32_t> sorted(std::vector<std::uint32_t> v) {
  std::sort(v.begin(), v.end());
  return v;
}

struct Oracle_faces {
  std::vector<std::pair<std::uint32_t, std::array<std::uint32_t, 3>>> faces;  // (cell, outward face vertices)
};

Oracle_faces all_faces(const Mesh& mesh) {
  Oracle_faces result;
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c)
    for (const metree::Local_face& f : metree::cell_faces(Cell_type::tetrahedron))
      result.faces.push_back({c, {mesh.cells[c].vertices[f.vertices[0]], mesh.cells[c].vertices[f.vertices[1]], mesh.cells[c].vertices[f.vertices[2]]}});
  return result;
}

std::vector<std::uint32_t> sorted_face(const std::array<std::uint32_t, 3>& f) { return sorted({f[0], f[1], f[2]}); }

void check_delaunay(const Mesh& mesh) {
  Pairs expected, actual;
  std::set<std::uint32_t> expected_flat, actual_flat;
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c) {
    const Cell& cell = mesh.cells[c];
    if (flat(mesh, cell)) {
      expected_flat.insert(c);
      continue;
    }
    for (std::uint32_t p = 0; p < mesh.points.size(); ++p)
      if (CGAL::side_of_bounded_sphere(at(mesh, cell.vertices[0]), at(mesh, cell.vertices[1]), at(mesh, cell.vertices[2]),
                                       at(mesh, cell.vertices[3]), at(mesh, p)) == CGAL::ON_BOUNDED_SIDE)
        expected.insert({{c}, p});
  }
  for (const check::Delaunay_violation& v : check::delaunay_violations(mesh).violations) {
    if (v.problem == check::Delaunay_problem::flat_cell) actual_flat.insert(v.cell);
    else if (v.problem == check::Delaunay_problem::point_inside) actual.insert({{v.cell}, *v.point});
    else fail("Delaunay: tetrahedra are always cospherical", mesh_text(mesh) + "\n" + check::describe(mesh, v));
  }
  METREE_FUZZ_CHECK(expected == actual && expected_flat == actual_flat, "Delaunay verdicts equal the all-pairs oracle",
                    mesh_text(mesh) + "\noracle " + std::to_string(expected.size()) + " inside, " + std::to_string(expected_flat.size()) +
                        " flat; checker " + std::to_string(actual.size()) + " inside, " + std::to_string(actual_flat.size()) + " flat");
}

void check_theorem_4(const Mesh& mesh) {
  const Oracle_faces all = all_faces(mesh);
  Pairs expected, actual;
  std::set<std::vector<std::uint32_t>> expected_flat, actual_flat;
  std::vector<std::vector<std::uint32_t>> keys;
  for (const auto& face : all.faces) keys.push_back(sorted_face(face.second));
  for (std::size_t i = 0; i < all.faces.size(); ++i) {
    const auto& key = keys[i];
    std::vector<std::uint32_t> sharing;  // the cells that have this face, by comparing with every face
    for (std::size_t j = 0; j < all.faces.size(); ++j)
      if (keys[j] == key) sharing.push_back(all.faces[j].first);
    if (sharing.front() != all.faces[i].first) continue;  // judge each vertex set once
    const bool boundary = sharing.size() == 1;
    const bool interface = sharing.size() == 2 && mesh.cells[sharing[0]].region != mesh.cells[sharing[1]].region;
    if (!boundary && !interface) continue;
    const Point_3 a = at(mesh, key[0]), b = at(mesh, key[1]), c = at(mesh, key[2]);
    if (CGAL::collinear(a, b, c)) {
      expected_flat.insert(key);
      continue;
    }
    for (std::uint32_t p = 0; p < mesh.points.size(); ++p)
      if (CGAL::side_of_bounded_sphere(a, b, c, at(mesh, p)) == CGAL::ON_BOUNDED_SIDE) expected.insert({key, p});
  }
  for (const check::Theorem_4_violation& v : check::theorem_4_violations(mesh).violations) {
    const auto key = sorted(face_vertices(mesh, v.face));
    if (v.problem == check::Theorem_4_problem::flat_face) actual_flat.insert(key);
    else if (v.problem == check::Theorem_4_problem::point_inside) actual.insert({key, *v.point});
    else fail("Theorem 4: triangles are always concyclic", mesh_text(mesh) + "\n" + check::describe(mesh, v));
  }
  METREE_FUZZ_CHECK(expected == actual && expected_flat == actual_flat, "Theorem 4 verdicts equal the all-pairs oracle",
                    mesh_text(mesh) + "\noracle " + std::to_string(expected.size()) + " inside, " + std::to_string(expected_flat.size()) +
                        " flat; checker " + std::to_string(actual.size()) + " inside, " + std::to_string(actual_flat.size()) + " flat");
}

void check_conformity(const Mesh& mesh) {
  using Kind = check::Conformity_problem;
  std::set<std::tuple<Kind, std::vector<std::uint32_t>, std::uint32_t>> expected, actual;  // (problem, cells, point)
  constexpr std::uint32_t none = 0xffffffffu;
  Rational volume = 0;
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c) {
    const Cell& cell = mesh.cells[c];
    const auto& v = cell.vertices;
    const Rational_point& o = mesh.points[v[0]];
    Rational d[3][3];
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t k = 0; k < 3; ++k) d[i][k] = mesh.points[v[i + 1]][k] - o[k];
    volume += (d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) - d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
               d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0])) / 6;
    if (flat(mesh, cell)) expected.insert({Kind::flat_cell, {c}, none});  // a repeated vertex is flat too
    else if (!positive(mesh, cell)) expected.insert({Kind::inverted_cell, {c}, none});
    else
      for (std::uint32_t p = 0; p < mesh.points.size(); ++p)
        if (std::find(v.begin(), v.end(), p) == v.end() && in_closed_tetrahedron(mesh, cell, at(mesh, p)))
          expected.insert({Kind::hanging_point, {c}, p});
  }
  // Faces: the cells with one vertex set; two must run through it in opposite directions.
  const Oracle_faces all = all_faces(mesh);
  std::map<std::vector<std::uint32_t>, std::vector<std::size_t>> by_key;
  for (std::size_t i = 0; i < all.faces.size(); ++i) by_key[sorted_face(all.faces[i].second)].push_back(i);
  for (const auto& [key, faces] : by_key) {
    std::vector<std::uint32_t> cells;
    for (std::size_t i : faces) cells.push_back(all.faces[i].first);
    if (faces.size() >= 3) expected.insert({Kind::face_shared_by_many, cells, none});
    if (faces.size() == 2) {
      const auto& f = all.faces[faces[0]].second;
      const auto& g = all.faces[faces[1]].second;
      // g must be f reversed: some rotation of g equals (f0, f2, f1).
      bool opposite = false;
      for (int r = 0; r < 3; ++r)
        opposite = opposite || (g[static_cast<std::size_t>(r)] == f[0] && g[static_cast<std::size_t>((r + 1) % 3)] == f[2] &&
                                g[static_cast<std::size_t>((r + 2) % 3)] == f[1]);
      if (!opposite) expected.insert({Kind::face_orientation_mismatch, cells, none});
    }
  }
  const check::Conformity_report report = check::conformity_violations(mesh);
  for (const check::Conformity_violation& v : report.violations)
    if (v.problem == Kind::flat_cell || v.problem == Kind::inverted_cell || v.problem == Kind::hanging_point ||
        v.problem == Kind::face_shared_by_many || v.problem == Kind::face_orientation_mismatch)
      actual.insert({v.problem, v.cells, v.point.value_or(none)});
    else if (v.problem == Kind::non_convex_cell || v.problem == Kind::non_planar_face)
      fail("conformity: a tetrahedron is convex when positive", mesh_text(mesh) + "\n" + check::describe(mesh, v));
  std::string details = mesh_text(mesh) + "\noracle:";
  for (const auto& [kind, cells, point] : expected) details += " " + check::to_string(kind) + " c" + std::to_string(cells[0]) + " p" + std::to_string(point);
  details += "\nchecker:";
  for (const auto& [kind, cells, point] : actual) details += " " + check::to_string(kind) + " c" + std::to_string(cells[0]) + " p" + std::to_string(point);
  METREE_FUZZ_CHECK(expected == actual, "conformity verdicts equal the all-pairs oracle", details);
  METREE_FUZZ_CHECK(report.total_volume == volume, "total volume is the sum of the tetrahedra's determinants / 6",
                    mesh_text(mesh) + "\nchecker " + metree::to_exact_string(report.total_volume) + ", oracle " + metree::to_exact_string(volume));
}

void check_voronoi(const Mesh& mesh) {
  std::set<std::uint32_t> expected, actual;
  std::size_t without_sphere = 0;
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c) {
    const Cell& cell = mesh.cells[c];
    if (flat(mesh, cell)) {
      ++without_sphere;
      continue;
    }
    const Point_3 centre = CGAL::circumcenter(at(mesh, cell.vertices[0]), at(mesh, cell.vertices[1]), at(mesh, cell.vertices[2]),
                                              at(mesh, cell.vertices[3]));
    bool inside = false;
    for (const Cell& other : mesh.cells)
      inside = inside || (other.region == cell.region && positive(mesh, other) && in_closed_tetrahedron(mesh, other, centre));
    if (!inside) expected.insert(c);
  }
  const check::Voronoi_report report = check::voronoi_vertices_outside(mesh);
  for (const check::Voronoi_violation& v : report.violations) actual.insert(v.cell);
  METREE_FUZZ_CHECK(expected == actual && without_sphere == report.cells_without_circumsphere,
                    "Voronoi vertices outside their region equal the all-pairs oracle",
                    mesh_text(mesh) + "\noracle " + std::to_string(expected.size()) + ", checker " + std::to_string(actual.size()));
}

/// x -> s x + t keeps every sphere, plane and orientation while changing how the coordinates are stored.
void move_to_representation(std::uint8_t choice, Mesh& mesh) {
  const auto power = [](int e) {
    Rational r = 1;
    if (e >= 0) mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(e));
    else mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(-e));
    return r;
  };
  Rational scale = 1, shift = 0;
  switch (choice % 5) {
    case 1: scale = metree::make_rational(1, 1000), shift = metree::make_rational(12345, 100); break;
    case 2: scale = power(33) + 7, shift = power(38) + 11; break;
    case 3: scale = power(74) + Rational(mpz_class("6764664837495617895")), shift = power(80); break;
    case 4: scale = power(-170) * 3, shift = 1; break;
    default: return;
  }
  for (Rational_point& p : mesh.points)
    for (Rational& x : p) x = x * scale + shift;
}

void check_fast_equals_reference(const Mesh& mesh) {
  const check::Check_report reference = check::reference::check_mesh(mesh);
  METREE_FUZZ_CHECK(check::check_mesh(mesh, {}, 1) == reference, "the fast checkers' report equals the reference's (one thread)",
                    mesh_text(mesh));
  METREE_FUZZ_CHECK(check::check_mesh(mesh, {}, 2) == reference, "the fast checkers' report equals the reference's (two threads)",
                    mesh_text(mesh));
}

int run(const std::uint8_t* data, std::size_t size) {
  if (size > max_input_size) return -1;
  metree::fuzz::Byte_decoder in(data, size);
  Mesh mesh = decode_mesh(in);
  if (mesh.cells.empty()) return -1;  // fewer than four points or a flat set: nothing to triangulate

  // The exact Delaunay triangulation passes.
  METREE_FUZZ_CHECK(check::is_delaunay(mesh), "an exact Delaunay triangulation is Delaunay", mesh_text(mesh));
  METREE_FUZZ_CHECK(check::is_conforming(mesh), "an exact Delaunay triangulation is conforming", mesh_text(mesh));
  if (mesh.region_names.size() == 1) {
    const bool hull = check::violates_theorem_4(mesh.points);
    METREE_FUZZ_CHECK(hull == !check::theorem_4_violations(mesh).ok(), "Theorem 4 on the hull equals Theorem 4 on the boundary faces",
                      mesh_text(mesh));
    // Only this direction holds in 3-D (ERRATUM-THM4-3D in docs/theorems.md).
    METREE_FUZZ_CHECK(!hull || !check::voronoi_vertices_outside(mesh).ok(), "Theorem 4: a bad hull face puts a Voronoi vertex outside",
                      mesh_text(mesh));
  }
  check_theorem_4(mesh);
  check_voronoi(mesh);

  for (int i = 0; i < max_mutations && mutate(in, mesh); ++i) {
  }
  check_delaunay(mesh);
  check_theorem_4(mesh);
  check_conformity(mesh);
  check_voronoi(mesh);
  move_to_representation(data[size - 1], mesh);
  check_fast_equals_reference(mesh);
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return metree::fuzz::run_guarded(run, data, size);
}
