// The polynomial encoding of proofs/well_shaped and its Z3 translation (well_shaped_encoding.hpp).
#include "well_shaped_encoding.hpp"

#include <algorithm>
#include <stdexcept>

namespace well_shaped {

// ---------------------------------------------------------------------------------------------------
// Polynomials

Poly Poly::variable(int axis) {
  Poly p;
  std::array<int, 3> e{0, 0, 0};
  e[static_cast<std::size_t>(axis)] = 1;
  p.terms[e] = 1;
  return p;
}

Poly Poly::constant(const mpq_class& c) {
  Poly p;
  if (c != 0) p.terms[{0, 0, 0}] = c;
  return p;
}

Poly& Poly::operator+=(const Poly& q) {
  for (const auto& [e, c] : q.terms) {
    mpq_class& t = terms[e];
    t += c;
    if (t == 0) terms.erase(e);
  }
  return *this;
}

Poly operator-(const Poly& p, const Poly& q) { return p + mpq_class(-1) * q; }

Poly operator*(const mpq_class& c, const Poly& p) {
  Poly out;
  if (c == 0) return out;
  for (const auto& [e, x] : p.terms) out.terms[e] = c * x;
  return out;
}

Poly operator*(const Poly& p, const Poly& q) {
  Poly out;
  for (const auto& [e1, c1] : p.terms)
    for (const auto& [e2, c2] : q.terms) {
      Poly t;
      t.terms[{e1[0] + e2[0], e1[1] + e2[1], e1[2] + e2[2]}] = c1 * c2;
      out += t;
    }
  return out;
}

mpq_class Poly::eval(const std::array<mpq_class, 3>& s) const {
  mpq_class sum = 0;
  for (const auto& [e, c] : terms) {
    mpq_class t = c;
    for (std::size_t i = 0; i < 3; ++i)
      for (int k = 0; k < e[i]; ++k) t *= s[i];
    sum += t;
  }
  return sum;
}

int Poly::homogeneous_degree() const {
  if (terms.empty()) return -2;
  int d = terms.begin()->first[0] + terms.begin()->first[1] + terms.begin()->first[2];
  for (const auto& [e, c] : terms)
    if (e[0] + e[1] + e[2] != d) return -1;
  return d;
}

std::string to_string(const mpq_class& q) { return q.get_str(); }

std::string Poly::to_string() const {
  if (terms.empty()) return "0";
  std::string s;
  static const char* names = "ABC";
  for (auto it = terms.rbegin(); it != terms.rend(); ++it) {
    const auto& [e, c] = *it;
    mpq_class magnitude = abs(c);
    s += c < 0 ? (s.empty() ? "-" : " - ") : (s.empty() ? "" : " + ");
    std::string mono;
    for (std::size_t i = 0; i < 3; ++i)
      for (int k = 0; k < e[i]; ++k) mono += names[i];
    if (magnitude != 1 || mono.empty()) s += well_shaped::to_string(magnitude);
    s += mono;
  }
  return s;
}

std::string Inequality::to_string() const { return p.to_string() + (strict ? " > 0" : " >= 0"); }

// ---------------------------------------------------------------------------------------------------
// The sphere test and the face triangles

namespace {

// 4 u.w for lattice vectors u, w: the physical vector of lattice vector u has components u_i L_i / 2.
Poly dot(const Lattice& u, const Lattice& w) {
  Poly p;
  for (int i = 0; i < 3; ++i)
    p += mpq_class(u[static_cast<std::size_t>(i)] * w[static_cast<std::size_t>(i)]) * Poly::variable(i);
  return p;
}

Lattice minus(Point p, Point q) {
  Lattice x = coordinates(p), y = coordinates(q);
  return {x[0] - y[0], x[1] - y[1], x[2] - y[2]};
}

}  // namespace

bool collinear(Point p0, Point p1, Point p2) {
  Lattice u = minus(p1, p0), w = minus(p2, p0);
  return u[1] * w[2] - u[2] * w[1] == 0 && u[2] * w[0] - u[0] * w[2] == 0 && u[0] * w[1] - u[1] * w[0] == 0;
}

Face_triangle face_triangle(int face, const std::array<Point, 3>& v, const std::vector<Point>& face_points, Pattern m) {
  Face_triangle t;
  t.face = face;
  t.vertices = v;
  for (Point q : face_points) t.delaunay.push_back(sphere_test(v[0], v[1], v[2], q));
  for (Point q = 0; q < lattice_size; ++q)
    if (has(m, q)) t.empty.push_back(sphere_test(v[0], v[1], v[2], q));
  return t;
}

Poly sphere_test(Point v0, Point v1, Point v2, Point q) {
  // o - v0 = s e1 + t e2 with (o - v0).e_k = |e_k|^2 / 2 (o is equidistant from v0 and v_k, in T's plane):
  // G (s, t) = (G11, G22) / 2, so s = G22 (G11 - G12) / (2 det G), t = G11 (G22 - G12) / (2 det G), and
  // |q - o|^2 - |v0 - o|^2 = |d|^2 - 2 d.(o - v0) with d = q - v0. Multiplied by det G > 0.
  Lattice e1 = minus(v1, v0), e2 = minus(v2, v0), d = minus(q, v0);
  Poly g11 = dot(e1, e1), g12 = dot(e1, e2), g22 = dot(e2, e2);
  Poly det = g11 * g22 - g12 * g12;
  return det * dot(d, d) - g22 * (g11 - g12) * dot(d, e1) - g11 * (g22 - g12) * dot(d, e2);
}

std::vector<Face_triangle> face_triangles(Pattern m) {
  std::vector<Face_triangle> out;
  for (std::size_t fi = 0; fi < faces().size(); ++fi) {
    const Face& f = faces()[fi];
    std::vector<Point> pts;
    for (Point p : f.positions)
      if (has(m, p)) pts.push_back(p);
    for (std::size_t i = 0; i < pts.size(); ++i)
      for (std::size_t j = i + 1; j < pts.size(); ++j)
        for (std::size_t k = j + 1; k < pts.size(); ++k) {
          if (collinear(pts[i], pts[j], pts[k])) continue;
          Face_triangle t = face_triangle(static_cast<int>(fi), {pts[i], pts[j], pts[k]}, pts, m);
          // Pruned: per position of the face that holds no point, the existing off-face point nearest
          // above it (lattice distance 1 before 2); farther points are inside only if the nearer one is.
          const auto n = static_cast<std::size_t>(f.normal);
          for (Point pos : f.positions) {
            if (has(m, pos)) continue;
            for (int dist : {1, 2}) {
              Lattice x = coordinates(pos);
              x[n] = f.side == 0 ? dist : 2 - dist;
              Point q = point_of(x);
              if (!has(m, q)) continue;
              t.empty_pruned.push_back(sphere_test(pts[i], pts[j], pts[k], q));
              break;
            }
          }
          out.push_back(std::move(t));
        }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------------
// Hypotheses

namespace {
Poly L2(int axis) { return Poly::variable(axis); }
}  // namespace

std::vector<Inequality> theorem6_hypotheses(Pattern m, bool strict) {
  std::vector<Inequality> out;
  for (Point f : face_centres()) {
    if (!has(m, f)) continue;
    int n = face_normal(f), u = (n + 1) % 3, v = (n + 2) % 3;
    out.push_back({mpq_class(4) * L2(n) - L2(u) - L2(v), strict});
  }
  for (Point e : edge_midpoints()) {
    if (!has(m, e)) continue;
    int d = edge_axis(e);
    for (int o : {(d + 1) % 3, (d + 2) % 3}) out.push_back({mpq_class(4) * L2(o) - L2(d), strict});
  }
  return out;
}

std::vector<Inequality> corollary7_hypotheses(Pattern m, bool strict) {
  std::vector<Inequality> out;
  for (Point e : edge_midpoints()) {
    if (!has(m, e)) continue;
    int d = edge_axis(e);
    for (int o : {(d + 1) % 3, (d + 2) % 3}) out.push_back({mpq_class(2) * L2(o) - L2(d), strict});
  }
  return out;
}

std::vector<Inequality> aspect_hypotheses() {
  std::vector<Inequality> out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j) out.push_back({mpq_class(2) * L2(j) - L2(i), false});
  return out;
}

// ---------------------------------------------------------------------------------------------------
// Z3

Z3_encoding::Z3_encoding() : A(ctx.real_const("A")), B(ctx.real_const("B")), C(ctx.real_const("C")) {}

z3::expr Z3_encoding::to_z3(const Poly& p) {
  z3::expr sum = ctx.real_val(0);
  const z3::expr vars[3] = {A, B, C};
  for (const auto& [e, c] : p.terms) {
    z3::expr t = ctx.real_val(c.get_str().c_str());
    for (std::size_t i = 0; i < 3; ++i)
      for (int k = 0; k < e[i]; ++k) t = t * vars[i];
    sum = sum + t;
  }
  return sum;
}

z3::expr Z3_encoding::to_z3(const Inequality& h) { return h.strict ? to_z3(h.p) > 0 : to_z3(h.p) >= 0; }

z3::expr Z3_encoding::conjunction(const std::vector<Inequality>& hs) {
  z3::expr_vector v(ctx);
  for (const Inequality& h : hs) v.push_back(to_z3(h));
  return z3::mk_and(v);
}

z3::expr Z3_encoding::well_shaped(const std::vector<Face_triangle>& triangles, bool pruned) {
  z3::expr_vector all(ctx);
  for (const Face_triangle& t : triangles) {
    z3::expr_vector del(ctx), emp(ctx);
    for (const Poly& p : t.delaunay) del.push_back(to_z3(p) >= 0);
    for (const Poly& p : pruned ? t.empty_pruned : t.empty) emp.push_back(to_z3(p) >= 0);
    if (emp.empty()) continue;  // nothing can be inside: the implication holds
    all.push_back(z3::implies(z3::mk_and(del), z3::mk_and(emp)));
  }
  return z3::mk_and(all);
}

bool Z3_encoding::evaluate(z3::expr formula, const std::array<mpq_class, 3>& s) {
  z3::expr_vector from(ctx), to(ctx);
  from.push_back(A);
  from.push_back(B);
  from.push_back(C);
  for (const mpq_class& x : s) to.push_back(ctx.real_val(x.get_str().c_str()));
  z3::expr e = formula.substitute(from, to).simplify();
  if (e.is_true()) return true;
  if (e.is_false()) return false;
  throw std::runtime_error("the formula did not simplify to a constant at a point");
}

namespace {

// A model value as a rational: exact for a numeral, else the midpoint of Z3's isolating interval.
mpq_class rational_value(const z3::expr& v, bool& exact) {
  if (v.is_numeral() && !v.is_algebraic()) return mpq_class(Z3_get_numeral_string(v.ctx(), v));
  exact = false;
  mpq_class lo(Z3_get_numeral_string(v.ctx(), v.algebraic_lower(30)));
  mpq_class hi(Z3_get_numeral_string(v.ctx(), v.algebraic_upper(30)));
  return (lo + hi) / 2;
}

}  // namespace

Query_result prove(Z3_encoding& z, const std::vector<Inequality>& hypotheses, z3::expr well_shaped,
                   unsigned timeout_ms) {
  // Homogeneity: every polynomial is homogeneous, so its sign at (A, B, C) is its sign at (A/C, B/C, 1).
  z3::expr_vector from(z.ctx), to(z.ctx);
  from.push_back(z.C);
  to.push_back(z.ctx.real_val(1));
  z3::solver s(z.ctx, "QF_NRA");
  z3::params p(z.ctx);
  p.set("timeout", timeout_ms);
  s.set(p);
  s.add(z.A > 0);
  s.add(z.B > 0);
  s.add(z.conjunction(hypotheses).substitute(from, to));
  s.add(!well_shaped.substitute(from, to));
  Query_result r;
  switch (s.check()) {
    case z3::unsat: r.verdict = Verdict::proved; break;
    case z3::sat: {
      r.verdict = Verdict::refuted;
      z3::model m = s.get_model();
      r.squares = {rational_value(m.eval(z.A, true), r.model_is_exact),
                   rational_value(m.eval(z.B, true), r.model_is_exact), mpq_class(1)};
      break;
    }
    case z3::unknown: r.reason = s.reason_unknown(); break;
  }
  return r;
}

}  // namespace well_shaped
