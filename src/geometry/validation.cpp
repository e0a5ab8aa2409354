// Validation of a device (docs/geometry.md, "Validation"; Section 4.2 of the paper).
//
// Everything here is exact: coordinates are GMP rationals, 2-D decisions use exact orientation signs,
// 3-D triangle intersection uses CGAL's predicates on metree::Kernel (exact over rationals), volumes and
// normals are computed without rounding.
#include "metree/geometry/validation.hpp"

#include <CGAL/intersections.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "metree/kernel/decimal.hpp"
#include "metree/kernel/vector.hpp"

namespace metree::geometry {

bool is_valid_name(const std::string& name) {
  if (name.empty()) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
           c == '-';
  });
}

namespace {


// Newell's normal of a face given by vertex indices (polygon_normal of the kernel).
Rational_point newell_normal(const std::vector<Rational_point>& vertices, const std::vector<int>& face) {
  std::vector<Rational_point> polygon;
  for (int i : face) polygon.push_back(vertices[static_cast<std::size_t>(i)]);
  return polygon_normal(polygon);
}

// ---- Polygons -----------------------------------------------------------------------------------

enum class Polygon_problem { too_few, repeated, collinear, self_intersecting, zero_area };

struct Polygon_finding {
  Polygon_problem problem;
  std::string detail;  // "vertex 2 at (0, 1)"
};

// The problems of a polygon, in the order of the checks: fewer than three vertices; repeated
// consecutive vertices; three collinear consecutive vertices; then zero area and self-intersection
// (two edges that are not neighbours share a point), both reported when they hold.
std::vector<Polygon_finding> polygon_problems(const std::vector<Rational_point_2>& polygon) {
  std::vector<Polygon_finding> found;
  const std::size_t n = polygon.size();
  if (n < 3) return {{Polygon_problem::too_few, std::to_string(n) + " vertices"}};
  for (std::size_t i = 0; i < n; ++i)
    if (polygon[i] == polygon[(i + 1) % n])
      found.push_back({Polygon_problem::repeated, "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) +
                                                      " at " + to_exact_string(polygon[i])});
  if (!found.empty()) return found;
  for (std::size_t i = 0; i < n; ++i)
    if (orientation_2d(polygon[(i + n - 1) % n], polygon[i], polygon[(i + 1) % n]) == 0)
      found.push_back({Polygon_problem::collinear, "vertex " + std::to_string(i) + " at " + to_exact_string(polygon[i]) +
                                                       " is collinear with its neighbours"});
  if (!found.empty()) return found;
  if (twice_signed_area(polygon) == 0) found.push_back({Polygon_problem::zero_area, "signed area 0"});
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (auto p = segment_intersection_2d(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n])) {
        found.push_back({Polygon_problem::self_intersecting, "edges " + std::to_string(i) + " and " +
                                                                 std::to_string(j) + " meet at " + to_exact_string(*p)});
        return found;
      }
    }
  return found;
}

// Triangulation of a simple polygon by ear clipping (exact): index triples into `polygon`.
std::vector<std::array<int, 3>> triangulate(const std::vector<Rational_point_2>& polygon) {
  std::vector<int> rest(polygon.size());
  std::iota(rest.begin(), rest.end(), 0);
  const int orientation_sign = sgn(twice_signed_area(polygon));
  std::vector<std::array<int, 3>> triangles;
  while (rest.size() > 3) {
    bool clipped = false;
    for (std::size_t i = 0; i < rest.size() && !clipped; ++i) {
      const int a = rest[(i + rest.size() - 1) % rest.size()], b = rest[i], c = rest[(i + 1) % rest.size()];
      const auto &pa = polygon[static_cast<std::size_t>(a)], &pb = polygon[static_cast<std::size_t>(b)],
                 &pc = polygon[static_cast<std::size_t>(c)];
      if (sgn(orientation_2d(pa, pb, pc)) != orientation_sign) continue;  // reflex or flat corner
      bool is_ear = true;
      for (int v : rest) {
        if (v == a || v == b || v == c) continue;
        const auto& p = polygon[static_cast<std::size_t>(v)];
        // Inside or on the boundary of the candidate ear: not an ear.
        if (sgn(orientation_2d(pa, pb, p)) * orientation_sign >= 0 && sgn(orientation_2d(pb, pc, p)) * orientation_sign >= 0 &&
            sgn(orientation_2d(pc, pa, p)) * orientation_sign >= 0) {
          is_ear = false;
          break;
        }
      }
      if (!is_ear) continue;
      triangles.push_back({a, b, c});
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) throw Internal_error("ear clipping found no ear in a polygon validated as simple");
  }
  triangles.push_back({rest[0], rest[1], rest[2]});
  return triangles;
}

// ---- Diagnostics --------------------------------------------------------------------------------

class Reporter {
 public:
  Reporter(std::vector<Diagnostic>& out, const Region& region) : out_(out), region_(region) {}
  void operator()(const std::string& code, const std::string& what, const std::string& where = "") {
    out_.push_back({region_.location, code, what + " (region '" + region_.name + "'" + (where.empty() ? "" : ", " + where) + ")"});
    ++count_;
  }
  std::size_t count() const { return count_; }

 private:
  std::vector<Diagnostic>& out_;
  const Region& region_;
  std::size_t count_ = 0;
};

void check_polygon(const std::vector<Rational_point_2>& polygon, Reporter& report) {
  for (const auto& f : polygon_problems(polygon)) switch (f.problem) {
      case Polygon_problem::too_few: report("E0304", "polygon has fewer than three vertices", f.detail); break;
      case Polygon_problem::repeated: report("E0305", "polygon repeats a vertex", f.detail); break;
      case Polygon_problem::collinear: report("E0306", "polygon has collinear consecutive vertices", f.detail); break;
      case Polygon_problem::self_intersecting: report("E0307", "polygon intersects itself", f.detail); break;
      case Polygon_problem::zero_area: report("E0308", "polygon has zero area", f.detail); break;
    }
}

const char* axis_name(std::size_t k) { return k == 0 ? "x" : k == 1 ? "y" : "z"; }

// ---- Polyhedra ----------------------------------------------------------------------------------

// At most this many diagnostics of one kind per region, so that a broken polyhedron does not flood.
constexpr int max_reports_per_kind = 5;

std::string face_label(std::size_t f) { return "face " + std::to_string(f); }

// A face's triangles as triples of vertex indices; an edge (lo, hi) with the faces that use it, each with
// whether it runs from lo to hi.
using Face_triangulation = std::vector<std::array<int, 3>>;
using Edge_uses = std::map<std::pair<int, int>, std::vector<std::pair<std::size_t, bool>>>;

// Whether the polyhedron is within the supported numbers of vertices and faces (E0111).
bool check_polyhedron_size(const Polyhedron_shape& shape, Reporter& report) {
  if (shape.vertices.size() <= max_shape_vertices && shape.faces.size() <= max_polyhedron_faces) return true;
  report("E0111", "polyhedron too large: at most " + std::to_string(max_shape_vertices) + " vertices and " +
                      std::to_string(max_polyhedron_faces) + " faces are supported",
         std::to_string(shape.vertices.size()) + " vertices, " + std::to_string(shape.faces.size()) + " faces");
  return false;
}

// Whether face f's vertices are valid indices, at least three, used once each and with no two neighbours
// at the same point (E0401 to E0403).
bool check_face_vertices(const Polyhedron_shape& shape, std::size_t f, Reporter& report) {
  const auto& vertices = shape.vertices;
  const auto& face = shape.faces[f];
  bool ok = true;
  for (int i : face)
    if (i < 0 || static_cast<std::size_t>(i) >= vertices.size()) {
      report("E0401", "face index out of range: " + std::to_string(i) + " with " + std::to_string(vertices.size()) +
                          " vertices", face_label(f));
      ok = false;
    }
  if (!ok) return false;
  if (face.size() < 3) {
    report("E0402", "face has fewer than three vertices", face_label(f) + ", " + std::to_string(face.size()) + " vertices");
    return false;
  }
  std::set<int> seen;
  for (int i : face)
    if (!seen.insert(i).second) {
      report("E0403", "face uses a vertex twice", face_label(f) + ", vertex " + std::to_string(i));
      return false;
    }
  for (std::size_t i = 0; i < face.size(); ++i)
    if (vertices[static_cast<std::size_t>(face[i])] == vertices[static_cast<std::size_t>(face[(i + 1) % face.size()])]) {
      report("E0403", "face has two vertices at the same point",
             face_label(f) + ", at " + to_exact_string(vertices[static_cast<std::size_t>(face[i])]));
      return false;
    }
  return true;
}

// The normal of the plane through face f's first three vertices that are not collinear, or nothing after
// reporting that all are collinear (E0405) or that a vertex is off that plane (E0404).
std::optional<Rational_point> face_plane_normal(const Polyhedron_shape& shape, std::size_t f, Reporter& report) {
  const auto& vertices = shape.vertices;
  const auto& face = shape.faces[f];
  const auto& p0 = vertices[static_cast<std::size_t>(face[0])];
  Rational_point plane_normal{0, 0, 0};
  for (std::size_t i = 1; i + 1 < face.size() && is_zero(plane_normal); ++i)
    plane_normal = cross(subtract(vertices[static_cast<std::size_t>(face[i])], p0),
                         subtract(vertices[static_cast<std::size_t>(face[i + 1])], p0));
  if (is_zero(plane_normal)) {
    report("E0405", "face is degenerate: all its vertices are collinear", face_label(f));
    return std::nullopt;
  }
  for (int i : face)
    if (dot(plane_normal, subtract(vertices[static_cast<std::size_t>(i)], p0)) != 0) {
      report("E0404", "face is not planar", face_label(f) + ", vertex " + std::to_string(i) + " at " +
                                                 to_exact_string(vertices[static_cast<std::size_t>(i)]) +
                                                 " is off the plane of its first vertices");
      return std::nullopt;
    }
  return plane_normal;
}

// Checks face f: indices, size, repeated vertices, planarity, simplicity; returns its triangulation, or
// nothing after reporting. A face that cannot be fitted (E0413) does not stop the other checks: it is
// collected in `unfit_faces`.
std::optional<Face_triangulation> check_face(const Polyhedron_shape& shape, std::size_t f, Reporter& report,
                                             std::vector<std::string>& unfit_faces) {
  if (!check_face_vertices(shape, f, report)) return std::nullopt;
  const auto plane_normal = face_plane_normal(shape, f, report);
  if (!plane_normal) return std::nullopt;
  const auto& vertices = shape.vertices;
  const auto& face = shape.faces[f];
  const std::size_t dropped = dominant_axis(*plane_normal);
  std::vector<Rational_point_2> projected;
  for (int i : face) projected.push_back(drop_axis(vertices[static_cast<std::size_t>(i)], dropped));
  bool ok = true;
  for (const auto& problem : polygon_problems(projected)) {
    report("E0405", "face is not a simple polygon of non-zero area",
           face_label(f) + ", " + problem.detail + " (projected to the plane without " +
               axis_name(static_cast<std::size_t>(dropped)) + ")");
    ok = false;
  }
  if (!ok) return std::nullopt;
  const Rational_point n = newell_normal(vertices, face);
  if (n[0] != 0 && n[1] != 0 && n[2] != 0)
    unfit_faces.push_back(face_label(f) + ", normal " + to_exact_string(primitive_direction(n)));
  Face_triangulation triangles;
  for (const auto& t : triangulate(projected))
    triangles.push_back({face[static_cast<std::size_t>(t[0])], face[static_cast<std::size_t>(t[1])],
                         face[static_cast<std::size_t>(t[2])]});
  return triangles;
}

Edge_uses edge_uses(const std::vector<std::vector<int>>& faces) {
  Edge_uses edges;
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (std::size_t i = 0; i < faces[f].size(); ++i) {
      const int a = faces[f][i], b = faces[f][(i + 1) % faces[f].size()];
      edges[{std::min(a, b), std::max(a, b)}].push_back({f, a < b});
    }
  return edges;
}

// Whether every edge lies in exactly two faces, once in each direction (E0406, E0407, E0409).
bool check_edges(const std::vector<Rational_point>& vertices, const Edge_uses& edges, Reporter& report) {
  const std::size_t before = report.count();
  int open = 0, non_manifold = 0, misoriented = 0;
  for (const auto& [edge, uses] : edges) {
    const std::string where = "edge (" + std::to_string(edge.first) + ", " + std::to_string(edge.second) + ") from " +
                              to_exact_string(vertices[static_cast<std::size_t>(edge.first)]) + " to " +
                              to_exact_string(vertices[static_cast<std::size_t>(edge.second)]);
    if (uses.size() == 1) {
      if (++open <= max_reports_per_kind)
        report("E0406", "polyhedron is not closed: an edge belongs to one face only",
               where + ", face " + std::to_string(uses[0].first));
    } else if (uses.size() > 2) {
      if (++non_manifold <= max_reports_per_kind)
        report("E0407", "non-manifold edge: it belongs to " + std::to_string(uses.size()) + " faces", where);
    } else if (uses[0].second == uses[1].second) {
      if (++misoriented <= max_reports_per_kind)
        report("E0409", "inconsistent orientation: faces " + std::to_string(uses[0].first) + " and " +
                            std::to_string(uses[1].first) + " traverse their common edge in the same direction",
               where);
    }
  }
  return report.count() == before;
}

// Whether every vertex is used (E0414) and the faces around it form one fan (E0408). Around vertex v,
// faces f and g are linked when they share an edge (v, w); they form one fan when these links connect
// them all.
bool check_vertex_fans(const Polyhedron_shape& shape, const Edge_uses& edges, Reporter& report) {
  const auto& vertices = shape.vertices;
  const std::size_t before = report.count();
  std::vector<std::vector<std::size_t>> incident(vertices.size());
  for (std::size_t f = 0; f < shape.faces.size(); ++f)
    for (int v : shape.faces[f]) incident[static_cast<std::size_t>(v)].push_back(f);
  int reported = 0;
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    if (incident[v].empty()) {
      if (++reported <= max_reports_per_kind)
        report("E0414", "vertex is not used by any face", "vertex " + std::to_string(v) + " at " + to_exact_string(vertices[v]));
      continue;
    }
    std::map<std::size_t, std::size_t> parent;
    for (std::size_t f : incident[v]) parent[f] = f;
    const auto find = [&parent](std::size_t f) {
      while (parent[f] != f) f = parent[f] = parent[parent[f]];
      return f;
    };
    for (const auto& [edge, uses] : edges)
      if (static_cast<std::size_t>(edge.first) == v || static_cast<std::size_t>(edge.second) == v)
        parent[find(uses[0].first)] = find(uses[1].first);
    std::set<std::size_t> roots;
    for (std::size_t f : incident[v]) roots.insert(find(f));
    if (roots.size() > 1 && ++reported <= max_reports_per_kind)
      report("E0408", "non-manifold vertex: the faces around it form " + std::to_string(roots.size()) + " separate fans",
             "vertex " + std::to_string(v) + " at " + to_exact_string(vertices[v]));
  }
  return report.count() == before;
}

// Whether the faces are connected through their edges (E0415): nested or separate shells are refused,
// each shell must be a region of its own.
bool check_one_shell(std::size_t face_count, const Edge_uses& edges, Reporter& report) {
  std::vector<std::size_t> parent(face_count);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto find = [&parent](std::size_t f) {
    while (parent[f] != f) f = parent[f] = parent[parent[f]];
    return f;
  };
  for (const auto& [edge, uses] : edges) parent[find(uses[0].first)] = find(uses[1].first);
  std::size_t shells = 0;
  for (std::size_t f = 0; f < face_count; ++f) shells += find(f) == f ? 1 : 0;
  if (shells <= 1) return true;
  report("E0415", "polyhedron has " + std::to_string(shells) +
                      " separate shells: give each shell a region of its own (holes are not supported)");
  return false;
}

// Whether the volume is positive (E0410, E0411), by the divergence theorem over the face triangles:
// positive for outward orientation.
bool check_volume(const std::vector<Rational_point>& vertices, const std::vector<Face_triangulation>& face_triangles,
                  Reporter& report) {
  Rational six_volume = 0;
  for (const auto& triangles : face_triangles)
    for (const auto& t : triangles)
      six_volume += dot(vertices[static_cast<std::size_t>(t[0])],
                        cross(vertices[static_cast<std::size_t>(t[1])], vertices[static_cast<std::size_t>(t[2])]));
  if (six_volume == 0) {
    report("E0410", "polyhedron has zero volume");
    return false;
  }
  if (six_volume < 0) {
    report("E0411", "polyhedron has negative volume " + to_exact_string(Rational(six_volume / 6)) +
                        ": its faces are oriented inward (they must be counter-clockwise seen from outside)");
    return false;
  }
  return true;
}

// Whether the polyhedron does not intersect itself (E0412): triangles of two faces without a common
// vertex must be disjoint.
bool check_no_self_intersection(const Polyhedron_shape& shape, const std::vector<Face_triangulation>& face_triangles,
                                Reporter& report) {
  const auto& vertices = shape.vertices;
  const auto& faces = shape.faces;
  const auto to_point = [&vertices](int i) {
    const auto& v = vertices[static_cast<std::size_t>(i)];
    return Point_3(v[0], v[1], v[2]);
  };
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (std::size_t g = f + 1; g < faces.size(); ++g) {
      const std::set<int> vf(faces[f].begin(), faces[f].end());
      if (std::any_of(faces[g].begin(), faces[g].end(), [&vf](int i) { return vf.count(i) != 0; })) continue;
      for (const auto& s : face_triangles[f])
        for (const auto& t : face_triangles[g]) {
          const Kernel::Triangle_3 a(to_point(s[0]), to_point(s[1]), to_point(s[2]));
          const Kernel::Triangle_3 b(to_point(t[0]), to_point(t[1]), to_point(t[2]));
          if (!CGAL::do_intersect(a, b)) continue;
          report("E0412", "polyhedron intersects itself: faces " + std::to_string(f) + " and " + std::to_string(g) +
                              " meet although they share no vertex",
                 "near " + to_exact_string(vertices[static_cast<std::size_t>(s[0])]));
          return false;
        }
    }
  return true;
}

// Checks a polyhedron except for the fitness of its faces (E0413), which it collects in `unfit_faces`;
// returns whether it passed. Each step runs only when the ones before passed: faces one by one, then
// the topology (edges, vertex fans, one shell), the volume and self-intersection.
bool check_polyhedron_shape(const Polyhedron_shape& shape, Reporter& report, std::vector<std::string>& unfit_faces) {
  if (!check_polyhedron_size(shape, report)) return false;
  const std::size_t before = report.count();
  std::vector<Face_triangulation> face_triangles(shape.faces.size());
  for (std::size_t f = 0; f < shape.faces.size(); ++f)
    if (auto triangles = check_face(shape, f, report, unfit_faces)) face_triangles[f] = std::move(*triangles);
  if (report.count() != before) return false;
  if (shape.faces.empty()) {
    report("E0406", "polyhedron is not closed: it has no faces");
    return false;
  }
  const Edge_uses edges = edge_uses(shape.faces);
  return check_edges(shape.vertices, edges, report) && check_vertex_fans(shape, edges, report) &&
         check_one_shell(shape.faces.size(), edges, report) && check_volume(shape.vertices, face_triangles, report) &&
         check_no_self_intersection(shape, face_triangles, report);
}

// Checks a polyhedron; returns whether it is valid and every face can be fitted.
bool check_polyhedron(const Polyhedron_shape& shape, Reporter& report) {
  std::vector<std::string> unfit_faces;
  const bool ok = check_polyhedron_shape(shape, report, unfit_faces);
  for (const auto& where : unfit_faces)
    report("E0413", "face cannot be fitted by bricks, prisms and pyramids: its normal has three non-zero components", where);
  return ok && unfit_faces.empty();
}

// ---- Regions as solids, for the overlap test ----------------------------------------------------

struct Solid {
  Region_polyhedron boundary;
  std::vector<Half_space> face_planes;  // outward, one per face
  bool is_convex = false;
  Rational_point lo, hi;  // bounding box
};

Solid make_solid(const Region& region) {
  Solid s;
  s.boundary = boundary(region.shape);
  const auto& vs = s.boundary.vertices;
  s.lo = s.hi = vs.front();
  for (const auto& v : vs)
    for (std::size_t k = 0; k < 3; ++k) {
      s.lo[k] = std::min(s.lo[k], v[k]);
      s.hi[k] = std::max(s.hi[k], v[k]);
    }
  s.is_convex = true;
  for (const auto& face : s.boundary.faces) {
    const Rational_point n = primitive_direction(newell_normal(vs, face));
    const Rational offset = dot(n, vs[static_cast<std::size_t>(face[0])]);
    s.face_planes.push_back({n, offset});
    for (const auto& v : vs)
      if (dot(n, v) > offset) s.is_convex = false;
  }
  return s;
}

// Whether p lies strictly inside the solid. \pre p lies on no face plane of the solid.
// Ray casting along d_k = (1, k, k^2), k = 1, 2, ...: a ray that meets a face's boundary is abandoned.
// A plane through p contains at most two directions of the moment curve, so few k are ever abandoned.
bool is_inside(const Solid& solid, const Rational_point& p) {
  for (long k = 1;; ++k) {
    const Rational_point d{Rational(1), Rational(k), Rational(k * k)};
    bool degenerate = false, inside = false;
    for (std::size_t f = 0; f < solid.boundary.faces.size() && !degenerate; ++f) {
      const auto& plane = solid.face_planes[f];
      const Rational nd = dot(plane.normal, d);
      if (nd == 0) continue;  // parallel, and p is off the plane
      const Rational t = (plane.offset - dot(plane.normal, p)) / nd;
      if (t <= 0) continue;
      const Rational_point q{Rational(p[0] + t * d[0]), Rational(p[1] + t * d[1]), Rational(p[2] + t * d[2])};
      const std::size_t dropped = dominant_axis(plane.normal);
      std::vector<Rational_point_2> polygon;
      for (int i : solid.boundary.faces[f]) polygon.push_back(drop_axis(solid.boundary.vertices[static_cast<std::size_t>(i)], dropped));
      const int side = side_of_polygon_2d(polygon, drop_axis(q, dropped));
      if (side == 0) degenerate = true;
      if (side < 0) inside = !inside;
    }
    if (!degenerate) return inside;
  }
}

struct Overlap {
  std::optional<Rational_point> witness;
  bool limit_reached = false;
};

// A point strictly inside both solids, if their interiors meet.
//
// Convex and convex: the intersection of their half-spaces; it has a volume exactly when its vertices
// span three dimensions, and then the centroid of its vertices is strictly inside.
// Otherwise: the common bounding box is split, recursively, by every face plane of either solid that
// passes through the inside of a cell. A cell that no plane cuts lies, inside, wholly in or wholly out
// of each solid (their boundaries lie in those planes); the centroid of its vertices decides which.
// The cells cover the box, so the interiors meet exactly when some cell lies in both.
Overlap find_overlap(const Solid& a, const Solid& b) {
  Rational_point lo, hi;
  for (std::size_t k = 0; k < 3; ++k) {
    lo[k] = std::max(a.lo[k], b.lo[k]);
    hi[k] = std::min(a.hi[k], b.hi[k]);
    if (lo[k] >= hi[k]) return {};
  }
  if (a.is_convex && b.is_convex) {
    std::vector<Half_space> hs = a.face_planes;
    hs.insert(hs.end(), b.face_planes.begin(), b.face_planes.end());
    const auto vs = Convex_polytope(hs).intersection(Convex_polytope::box(lo, hi)).vertices();
    if (affine_dimension(vs) == 3) return {centroid(vs), false};
    return {};
  }
  std::vector<Half_space> planes;
  std::set<std::pair<Rational_point, Rational>> distinct;
  for (const auto* s : {&a, &b})
    for (const auto& h : s->face_planes) {
      // Normalise the sign, so that both orientations of a plane count once.
      Half_space u = h;
      const auto first = std::find_if(u.normal.begin(), u.normal.end(), [](const Rational& x) { return x != 0; });
      if (*first < 0) {
        for (auto& x : u.normal) x = -x;
        u.offset = -u.offset;
      }
      if (distinct.insert({u.normal, u.offset}).second) planes.push_back(u);
    }
  struct Cell {
    Convex_polytope polytope;
    std::size_t next_plane;
  };
  std::vector<Cell> stack{{Convex_polytope::box(lo, hi), 0}};
  std::size_t cells = 0;
  while (!stack.empty()) {
    Cell cell = std::move(stack.back());
    stack.pop_back();
    if (++cells > max_overlap_cells) return {std::nullopt, true};
    const auto vs = cell.polytope.vertices();
    // Keep only the half-spaces that bound a facet, so that vertex enumeration stays cheap however deep
    // the splitting goes.
    std::vector<Half_space> facets;
    for (const auto& h : cell.polytope.half_spaces()) {
      std::vector<Rational_point> on_plane;
      for (const auto& v : vs)
        if (dot(h.normal, v) == h.offset) on_plane.push_back(v);
      if (affine_dimension(on_plane) == 2) facets.push_back(h);
    }
    cell.polytope = Convex_polytope(std::move(facets));
    bool split = false;
    for (std::size_t i = cell.next_plane; i < planes.size() && !split; ++i) {
      bool below = false, above = false;
      for (const auto& v : vs) {
        const int s = sgn(Rational(dot(planes[i].normal, v) - planes[i].offset));
        below = below || s < 0;
        above = above || s > 0;
      }
      if (!(below && above)) continue;
      Half_space other{{Rational(-planes[i].normal[0]), Rational(-planes[i].normal[1]), Rational(-planes[i].normal[2])},
                       Rational(-planes[i].offset)};
      stack.push_back({cell.polytope.intersection(Convex_polytope({planes[i]})), i + 1});
      stack.push_back({cell.polytope.intersection(Convex_polytope({other})), i + 1});
      split = true;
    }
    if (split) continue;
    const Rational_point p = centroid(vs);
    if (is_inside(a, p) && is_inside(b, p)) return {p, false};
  }
  return {};
}

}  // namespace

std::vector<Diagnostic> validate_device(const Device& device) {
  std::vector<Diagnostic> out;
  const auto device_error = [&](const std::string& code, const std::string& what) {
    out.push_back({device.location, code, what});
  };
  if (!is_valid_name(device.name)) device_error("E0106", "device name '" + device.name + "' does not match [A-Za-z0-9_.-]+");
  if (device.regions.empty()) device_error("E0109", "the device has no region (add a [[region]] table)");
  if (device.regions.size() > max_device_regions) {
    device_error("E0111", "too many regions: " + std::to_string(device.regions.size()) + ", at most " +
                              std::to_string(max_device_regions) + " are supported");
    return out;
  }

  std::vector<bool> valid(device.regions.size(), false);
  std::map<std::string, std::size_t> first_with_name;
  for (std::size_t r = 0; r < device.regions.size(); ++r) {
    const Region& region = device.regions[r];
    Reporter report(out, region);
    if (!is_valid_name(region.name)) report("E0106", "region name does not match [A-Za-z0-9_.-]+");
    if (!is_valid_name(region.material)) report("E0106", "material name '" + region.material + "' does not match [A-Za-z0-9_.-]+");
    if (auto [it, inserted] = first_with_name.insert({region.name, r}); !inserted) {
      const auto& first = device.regions[it->second];
      report("E0107", "duplicate region name, first defined" +
                          (first.location.line > 0 ? " at line " + std::to_string(first.location.line) : std::string()));
    }
    bool ok = true;
    if (const auto* box = std::get_if<Box_shape>(&region.shape)) {
      for (std::size_t k = 0; k < 3; ++k)
        if (box->min[k] >= box->max[k]) {
          report("E0301", std::string("box has min >= max along ") + axis_name(k),
                 "min " + to_exact_string(box->min[k]) + ", max " + to_exact_string(box->max[k]));
          ok = false;
        }
    } else if (const auto* extrusion = std::get_if<Extrusion_shape>(&region.shape)) {
      if (extrusion->axis < 0 || extrusion->axis > 2) {
        report("E0302", "extrusion axis must be x, y or z", "axis " + std::to_string(extrusion->axis));
        ok = false;
      }
      if (extrusion->from >= extrusion->to) {
        report("E0303", "extrusion has from >= to",
               "from " + to_exact_string(extrusion->from) + ", to " + to_exact_string(extrusion->to));
        ok = false;
      }
      if (extrusion->polygon.size() > max_shape_vertices) {
        report("E0111", "polygon too large: at most " + std::to_string(max_shape_vertices) + " vertices are supported",
               std::to_string(extrusion->polygon.size()) + " vertices");
        ok = false;
      } else {
        const std::size_t before = report.count();
        check_polygon(extrusion->polygon, report);
        ok = ok && report.count() == before;
      }
    } else {
      ok = check_polyhedron(std::get<Polyhedron_shape>(region.shape), report);
    }
    valid[r] = ok;
  }

  // Overlaps between regions that are valid on their own.
  std::vector<std::optional<Solid>> solids(device.regions.size());
  for (std::size_t r = 0; r < device.regions.size(); ++r)
    if (valid[r]) solids[r] = make_solid(device.regions[r]);
  for (std::size_t i = 0; i < device.regions.size(); ++i)
    for (std::size_t j = i + 1; j < device.regions.size(); ++j) {
      if (!solids[i] || !solids[j]) continue;
      const Overlap overlap = find_overlap(*solids[i], *solids[j]);
      const auto& a = device.regions[i];
      const auto& b = device.regions[j];
      if (overlap.limit_reached)
        out.push_back({b.location, "E0502",
                       "overlap test of regions '" + a.name + "' and '" + b.name + "' needs more than " +
                           std::to_string(max_overlap_cells) + " cells; simplify the regions"});
      else if (overlap.witness)
        out.push_back({b.location, "E0501",
                       "regions overlap in a volume (regions '" + a.name + "' and '" + b.name + "', at " +
                           to_exact_string(*overlap.witness) + ")"});
    }
  return out;
}

}  // namespace metree::geometry
