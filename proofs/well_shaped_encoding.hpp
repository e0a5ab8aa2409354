#pragma once
// proofs/well_shaped: the polynomial encoding of well-shapedness and of the hypotheses of Theorem 6,
// Corollary 7 and the Contreras-Hitschfeld remark, and their translation to Z3.
//
// Variables are the *squared* edge lengths A = L0^2, B = L1^2, C = L2^2 (all > 0). Every inner product of
// lattice vectors u, w is (u0 w0 A + u1 w1 B + u2 w2 C) / 4, linear in A, B, C, so every condition below
// is a polynomial in A, B, C with integer coefficients, homogeneous (degree 3 for the sphere tests,
// degree 1 for the hypotheses). well_shaped.md derives them.
#include <gmpxx.h>

#include <array>
#include <map>
#include <string>
#include <vector>
#include <z3++.h>

#include "well_shaped_brick.hpp"

namespace well_shaped {


/// A polynomial in A, B, C: exponent triple -> rational coefficient (no zero coefficients stored).
struct Poly {
  std::map<std::array<int, 3>, mpq_class> terms;
  static Poly variable(int axis);
  static Poly constant(const mpq_class& c);
  Poly& operator+=(const Poly& q);
  friend Poly operator+(Poly p, const Poly& q) { return p += q; }
  friend Poly operator-(const Poly& p, const Poly& q);
  friend Poly operator*(const Poly& p, const Poly& q);
  friend Poly operator*(const mpq_class& c, const Poly& p);
  mpq_class eval(const std::array<mpq_class, 3>& squares) const;
  /// -1 if not homogeneous (the zero polynomial counts as homogeneous of every degree: -2).
  int homogeneous_degree() const;
  std::string to_string() const;
};

/// p > 0 (strict) or p >= 0.
struct Inequality {
  Poly p;
  bool strict = true;
  std::string to_string() const;
};

/// The sphere test of a face triangle T = (v0, v1, v2) against point q: Q_T(q) < 0 iff q lies strictly
/// inside the sphere centred at T's circumcentre through v0 (T's "diametral" sphere of Theorem 4; for q
/// on T's face: strictly inside T's circumcircle). Q_T = 64 det(G) (|q - o|^2 - |v0 - o|^2) with o the
/// circumcentre and G the Gram matrix of T's edge vectors, det(G) > 0: the denominator cleared.
Poly sphere_test(Point v0, Point v1, Point v2, Point q);

/// One candidate Delaunay cell of one face: a non-collinear triple of the face's existing points.
struct Face_triangle {
  int face = 0;
  std::array<Point, 3> vertices{};
  std::vector<Poly> delaunay;  ///< Q_T(q) >= 0 for every existing face point q: T is Delaunay in the face
  std::vector<Poly> empty;     ///< Q_T(q) >= 0 for every existing point q of the brick: sphere point-free
  /// The off-face points of `empty` that can be inside the sphere at all: those whose projection onto the
  /// face plane is no existing face point (well_shaped.md: otherwise Q_T(q) > Q_T(q') >= 0), the nearest
  /// one per projected position.
  std::vector<Poly> empty_pruned;
};

/// Whether three lattice points are collinear.
bool collinear(Point p0, Point p1, Point p2);
/// The triangle v of face `face` with its Delaunay conditions against `face_points` and its emptiness
/// conditions against every existing point of m (empty_pruned left empty).
Face_triangle face_triangle(int face, const std::array<Point, 3>& v, const std::vector<Point>& face_points, Pattern m);

/// Every face triangle of a pattern, with its conditions.
std::vector<Face_triangle> face_triangles(Pattern m);

/// The hypotheses, as a conjunction of inequalities.
/// Theorem 6: a face with normal n carrying a centre has 4 L_n^2 > L_u^2 + L_v^2 (not 2 L_n <=
/// sqrt(L_u^2 + L_v^2)); an edge along axis d carrying a midpoint has 4 L_e^2 > L_d^2 for both other axes e.
std::vector<Inequality> theorem6_hypotheses(Pattern m, bool strict = true);
/// Corollary 7: an edge along d carrying a midpoint has L_d^2 < 2 L_e^2 for both other axes e.
std::vector<Inequality> corollary7_hypotheses(Pattern m, bool strict = true);
/// Contreras-Hitschfeld: every ratio L_i / L_j is at most sqrt(2): 2 L_j^2 - L_i^2 >= 0 for i != j.
std::vector<Inequality> aspect_hypotheses();

/// Z3 side: A, B, C as real constants of one context.
struct Z3_encoding {
  z3::context ctx;
  z3::expr A, B, C;
  Z3_encoding();
  z3::expr to_z3(const Poly& p);
  z3::expr to_z3(const Inequality& h);
  z3::expr conjunction(const std::vector<Inequality>& hs);
  /// The well-shapedness formula: for all face triangles, delaunay -> empty (or empty_pruned).
  z3::expr well_shaped(const std::vector<Face_triangle>& triangles, bool pruned);
  /// The formula with A, B, C replaced by the given values, simplified: true or false.
  bool evaluate(z3::expr formula, const std::array<mpq_class, 3>& squares);
};

enum class Verdict { proved, refuted, unknown };

/// The outcome of "for all A, B, C > 0: hypotheses -> well-shaped", asked as satisfiability of
/// hypotheses && !well_shaped with C = 1 (homogeneity) and A, B > 0.
struct Query_result {
  Verdict verdict = Verdict::unknown;
  std::array<mpq_class, 3> squares{};  ///< for refuted: a model (rational; algebraic values approximated)
  bool model_is_exact = true;          ///< false when an algebraic model value had to be approximated
  std::string reason;                  ///< for unknown: Z3's reason
};
Query_result prove(Z3_encoding& z, const std::vector<Inequality>& hypotheses, z3::expr well_shaped,
                   unsigned timeout_ms);

std::string to_string(const mpq_class& q);

}  // namespace well_shaped
