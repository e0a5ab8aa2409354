// The prism and the pyramid of proofs/well_shaped_elements (well_shaped_elements.hpp explains the setting).
#include "well_shaped_elements.hpp"

#include "gram_centre.hpp"

#include <algorithm>
#include <optional>
#include <set>


namespace well_shaped {

namespace {

int dot(const Lattice& u, const Lattice& w) { return u[0] * w[0] + u[1] * w[1] + u[2] * w[2]; }

bool inside(const std::vector<Half_space>& hs, const Lattice& x) {
  return std::all_of(hs.begin(), hs.end(), [&](const Half_space& h) { return dot(h.normal, x) <= h.offset; });
}

Point midpoint(Point p, Point q) {
  Lattice x = coordinates(p), y = coordinates(q);
  return point_of({(x[0] + y[0]) / 2, (x[1] + y[1]) / 2, (x[2] + y[2]) / 2});
}

// Fills in everything from the half-spaces, the vertices and the edges: the edge midpoints, the faces
// (the lattice points on each bounding plane), the face centres (lattice points on a face that are
// neither vertices nor edge midpoints: only quadrilaterals have one), and the symmetries (those of the
// 48 that map the element's lattice points onto themselves).
Element build(std::string name, std::vector<Half_space> hs, std::vector<Lattice> vertices,
              std::vector<std::array<int, 2>> edges) {
  Element e;
  e.name = std::move(name);
  e.half_spaces = std::move(hs);
  std::vector<Point> v;
  for (const Lattice& x : vertices) {
    v.push_back(point_of(x));
    e.vertices |= Pattern{1} << v.back();
  }
  for (auto [i, j] : edges) e.edge_midpoints.push_back(midpoint(v[static_cast<std::size_t>(i)], v[static_cast<std::size_t>(j)]));
  std::sort(e.edge_midpoints.begin(), e.edge_midpoints.end());
  Pattern all = 0;
  for (Point p = 0; p < lattice_size; ++p)
    if (inside(e.half_spaces, coordinates(p))) all |= Pattern{1} << p;
  for (const Half_space& h : e.half_spaces) {
    Element_face f;
    for (Point p = 0; p < lattice_size; ++p) {
      if (!has(all, p) || dot(h.normal, coordinates(p)) != h.offset) continue;
      f.positions.push_back(p);
      bool is_edge = std::find(e.edge_midpoints.begin(), e.edge_midpoints.end(), p) != e.edge_midpoints.end();
      if (is_edge) f.edges.push_back(p);
      if (!is_edge && !has(e.vertices, p)) f.centre = p;
    }
    if (f.centre >= 0) e.face_centres.push_back(f.centre);
    e.faces.push_back(std::move(f));
  }
  std::sort(e.face_centres.begin(), e.face_centres.end());
  for (const Symmetry& s : symmetries())
    if (s.apply(all) == all && s.apply(e.vertices) == e.vertices) e.symmetries.push_back(s);
  return e;
}

}  // namespace

Element right_prism() {
  return build("prism", {{{-1, 0, 0}, 0}, {{0, -1, 0}, 0}, {{1, 1, 0}, 2}, {{0, 0, -1}, 0}, {{0, 0, 1}, 2}},
               {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {2, 0, 2}, {0, 2, 2}},
               {{0, 1}, {0, 2}, {1, 2}, {3, 4}, {3, 5}, {4, 5}, {0, 3}, {1, 4}, {2, 5}});
}

Element corner_pyramid() {
  return build("pyramid", {{{0, 0, -1}, 0}, {{-1, 0, 0}, 0}, {{0, -1, 0}, 0}, {{1, 0, 1}, 2}, {{0, 1, 1}, 2}},
               {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {0, 0, 2}},
               {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 4}, {2, 4}, {3, 4}});
}

bool closed_faces(const Element& e, Pattern m) {
  for (const Element_face& f : e.faces)
    if (f.centre >= 0 && has(m, f.centre))
      for (Point p : f.edges)
        if (!has(m, p)) return false;
  return true;
}

Pattern canonical(const Element& e, Pattern m) {
  Pattern best = m;
  for (const Symmetry& s : e.symmetries) best = std::min(best, s.apply(m));
  return best;
}

std::vector<Pattern> orbit_representatives(const Element& e, long& total) {
  std::vector<Point> optional = e.edge_midpoints;
  optional.insert(optional.end(), e.face_centres.begin(), e.face_centres.end());
  std::set<Pattern> reps;
  total = 0;
  for (std::uint32_t code = 0; code < (1u << optional.size()); ++code) {
    Pattern m = e.vertices;
    for (std::size_t b = 0; b < optional.size(); ++b)
      if ((code >> b) & 1u) m |= Pattern{1} << optional[b];
    if (!closed_faces(e, m)) continue;
    ++total;
    reps.insert(canonical(e, m));
  }
  return {reps.begin(), reps.end()};
}

std::vector<Face_triangle> face_triangles(const Element& e, Pattern m) {
  std::vector<Face_triangle> out;
  for (std::size_t fi = 0; fi < e.faces.size(); ++fi) {
    std::vector<Point> pts;
    for (Point p : e.faces[fi].positions)
      if (has(m, p)) pts.push_back(p);
    for (std::size_t i = 0; i < pts.size(); ++i)
      for (std::size_t j = i + 1; j < pts.size(); ++j)
        for (std::size_t k = j + 1; k < pts.size(); ++k) {
          if (collinear(pts[i], pts[j], pts[k])) continue;
          Face_triangle t = face_triangle(static_cast<int>(fi), {pts[i], pts[j], pts[k]}, pts, m);
          t.empty_pruned = t.empty;
          out.push_back(std::move(t));
        }
  }
  return out;
}

bool formula_holds(const std::vector<Face_triangle>& triangles, const std::array<mpq_class, 3>& squares) {
  auto nonnegative = [&](const std::vector<Poly>& ps) {
    return std::all_of(ps.begin(), ps.end(), [&](const Poly& p) { return p.eval(squares) >= 0; });
  };
  return std::all_of(triangles.begin(), triangles.end(),
                     [&](const Face_triangle& t) { return !nonnegative(t.delaunay) || nonnegative(t.empty); });
}

// ---------------------------------------------------------------------------------------------------
// Brute force in lattice coordinates with the metric <u, w> = (u0 w0 A + u1 w1 B + u2 w2 C) / 4.

namespace {

using Vec = std::array<mpq_class, 3>;
using Squares = std::array<mpq_class, 3>;

mpq_class inner(const Vec& u, const Vec& w, const Squares& s) {
  return (u[0] * w[0] * s[0] + u[1] * w[1] * s[1] + u[2] * w[2] * s[2]) / 4;
}
Vec sub(const Vec& u, const Vec& w) { return {u[0] - w[0], u[1] - w[1], u[2] - w[2]}; }
Vec as_vec(Point p) {
  Lattice x = coordinates(p);
  return {x[0], x[1], x[2]};
}

// The centre of the sphere through p in their affine hull, in this metric (gram_centre.hpp).
std::optional<Vec> centre(const std::vector<Vec>& p, const Squares& s) {
  return metree::proofs::gram_centre(p, [&](const Vec& u, const Vec& w) { return inner(u, w, s); });
}

bool some_inside(const std::vector<Vec>& pts, const Vec& o, const Vec& on, const Squares& s) {
  mpq_class r2 = inner(sub(on, o), sub(on, o), s);
  return std::any_of(pts.begin(), pts.end(), [&](const Vec& q) { return inner(sub(q, o), sub(q, o), s) < r2; });
}

std::vector<Vec> points(Pattern m, const std::vector<Point>& among) {
  std::vector<Vec> out;
  for (Point p : among)
    if (has(m, p)) out.push_back(as_vec(p));
  return out;
}

std::vector<Point> all_points() {
  std::vector<Point> out;
  for (Point p = 0; p < lattice_size; ++p) out.push_back(p);
  return out;
}

}  // namespace

bool brute_force_face_test(const Element& e, Pattern m, const Squares& s) {
  const std::vector<Vec> all = points(m, all_points());
  for (const Element_face& f : e.faces) {
    const std::vector<Vec> face = points(m, f.positions);
    for (std::size_t i = 0; i < face.size(); ++i)
      for (std::size_t j = i + 1; j < face.size(); ++j)
        for (std::size_t k = j + 1; k < face.size(); ++k) {
          std::optional<Vec> o = centre({face[i], face[j], face[k]}, s);
          if (!o || some_inside(face, *o, face[i], s)) continue;
          if (some_inside(all, *o, face[i], s)) return false;
        }
  }
  return true;
}

bool brute_force_definition_6(const Element& e, Pattern m, const Squares& s) {
  const std::vector<Vec> all = points(m, all_points());
  const std::size_t n = all.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k)
        for (std::size_t l = k + 1; l < n; ++l) {
          std::optional<Vec> o = centre({all[i], all[j], all[k], all[l]}, s);
          if (!o || some_inside(all, *o, all[i], s)) continue;
          for (const Half_space& h : e.half_spaces) {
            mpq_class side = h.normal[0] * (*o)[0] + h.normal[1] * (*o)[1] + h.normal[2] * (*o)[2];
            if (side > h.offset) return false;
          }
        }
  return true;
}

}  // namespace well_shaped
