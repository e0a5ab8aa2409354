// proofs/theorem_4: an exact randomized check of Theorem 4 of the paper (Section 2) in 2-D and 3-D:
// "no Voronoi point of S lies outside the convex hull C of S iff, for each Delaunay edge (2-D) or face
// (3-D) on the surface of C, the circle (sphere) centred at its circumcentre through its vertices is
// point-free". The two sides are computed independently of each other and of metree's library, by brute
// force in GMP rationals; the library's checker (check::violates_theorem_4) is compared with both in 3-D.
// proofs/theorem_4.md explains the point sets and the claims; docs/theorems.md has the proof.
//
// "Point-free" means no point of S *strictly* inside (points on the sphere are allowed), and "outside"
// means strictly outside: a Voronoi vertex on the hull's boundary is not outside.
#include <algorithm>
#include <array>
#include <chrono>
#include <iostream>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "claims.hpp"
#include "gram_centre.hpp"
#include "metree/check.hpp"
#include "metree/kernel/number.hpp"

namespace {

using metree::Rational;
using metree::proofs::Claim;
using metree::proofs::claim;

template <int D>
using Vec = std::array<Rational, D>;

template <int D>
Rational dot(const Vec<D>& u, const Vec<D>& w) {
  Rational s = 0;
  for (int i = 0; i < D; ++i) s += u[i] * w[i];
  return s;
}

template <int D>
Vec<D> minus(const Vec<D>& u, const Vec<D>& w) {
  Vec<D> r;
  for (int i = 0; i < D; ++i) r[i] = u[i] - w[i];
  return r;
}

template <int D>
Rational squared_distance(const Vec<D>& u, const Vec<D>& w) {
  Vec<D> d = minus<D>(u, w);
  return dot<D>(d, d);
}

// The circumcentre of p_0..p_k in their affine hull (gram_centre.hpp): with D + 1 points the centre
// of the circumsphere, with D (points on a hull facet) the centre of their diametral sphere.
template <int D>
std::optional<Vec<D>> circumcentre(const std::vector<Vec<D>>& p) {
  return metree::proofs::gram_centre(p, [](const Vec<D>& u, const Vec<D>& w) { return dot<D>(u, w); });
}

// Calls f(subset) for every subset of `size` indices of 0..n-1.
template <class F>
void for_each_subset(std::size_t n, std::size_t size, F&& f) {
  if (size > n) return;
  std::vector<std::size_t> idx(size);
  for (std::size_t i = 0; i < size; ++i) idx[i] = i;
  for (;;) {
    f(idx);
    std::size_t i = size;
    while (i > 0 && idx[i - 1] == n - size + i - 1) --i;
    if (i == 0) return;
    ++idx[i - 1];
    for (std::size_t j = i; j < size; ++j) idx[j] = idx[j - 1] + 1;
  }
}

// Is some point of `pts` strictly inside the sphere of centre o through q?
template <int D>
bool some_point_inside(const std::vector<Vec<D>>& pts, const Vec<D>& o, const Vec<D>& q) {
  Rational r2 = squared_distance<D>(o, q);
  return std::any_of(pts.begin(), pts.end(), [&](const Vec<D>& x) { return squared_distance<D>(x, o) < r2; });
}

// A hull facet: outward normal n, n.x <= offset on all of S, and the points of S on it.
template <int D>
struct Facet {
  Vec<D> normal;
  Rational offset;
  std::vector<Vec<D>> points;
};

// A normal of the hyperplane through D points (2-D: the perpendicular; 3-D: the cross product); zero
// when they are affinely dependent.
template <int D>
Vec<D> hyperplane_normal(const std::vector<Vec<D>>& p) {
  if constexpr (D == 2) {
    Vec<2> e = minus<2>(p[1], p[0]);
    return {-e[1], e[0]};
  } else {
    Vec<3> u = minus<3>(p[1], p[0]), w = minus<3>(p[2], p[0]);
    return {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  }
}

// The facets of the hull by brute force: every hyperplane through D points with all of S on one closed
// side, once per hyperplane (the first D-subset found on it).
template <int D>
std::vector<Facet<D>> hull_facets(const std::vector<Vec<D>>& s) {
  std::vector<Facet<D>> out;
  for_each_subset(s.size(), D, [&](const std::vector<std::size_t>& idx) {
    std::vector<Vec<D>> p;
    for (std::size_t i : idx) p.push_back(s[i]);
    Vec<D> n = hyperplane_normal<D>(p);
    if (dot<D>(n, n) == 0) return;
    Rational off = dot<D>(n, p[0]);
    bool below = true, above = true;
    for (const Vec<D>& x : s) {
      Rational h = dot<D>(n, x) - off;
      below = below && h <= 0;
      above = above && h >= 0;
    }
    if (!below && !above) return;
    if (!below) {
      for (auto& c : n) c = -c;
      off = -off;
    }
    for (const Facet<D>& f : out)
      if (std::find(f.points.begin(), f.points.end(), p[0]) != f.points.end() &&
          std::all_of(p.begin(), p.end(), [&](const Vec<D>& x) { return dot<D>(f.normal, x) == f.offset; }))
        return;  // the same hyperplane: f contains p[0] and all of p lie on f's plane
    Facet<D> f{n, off, {}};
    for (const Vec<D>& x : s)
      if (dot<D>(n, x) == off) f.points.push_back(x);
    out.push_back(std::move(f));
  });
  return out;
}

// The left side of Theorem 4, from Definition 1: the Voronoi vertices are the centres of the empty
// circumspheres of D+1 affinely independent points (every Voronoi vertex is one: its nearest points
// span the space, or it would not be a vertex). Returns 2 if one lies strictly outside the hull, 1 if
// none does but one lies on the hull's boundary, 0 otherwise.
template <int D>
int voronoi_vertex_position(const std::vector<Vec<D>>& s, const std::vector<Facet<D>>& facets) {
  int worst = 0;
  for_each_subset(s.size(), D + 1, [&](const std::vector<std::size_t>& idx) {
    if (worst == 2) return;
    std::vector<Vec<D>> p;
    for (std::size_t i : idx) p.push_back(s[i]);
    std::optional<Vec<D>> o = circumcentre<D>(p);
    if (!o || some_point_inside<D>(s, *o, p[0])) return;
    for (const Facet<D>& f : facets) {
      Rational h = dot<D>(f.normal, *o) - f.offset;
      if (h > 0) worst = 2;
      if (h == 0) worst = std::max(worst, 1);
    }
  });
  return worst;
}

// The right side of Theorem 4 negated: some Delaunay cell of a facet's points (a D-subset of them with no
// facet point strictly inside its circumsphere centred in the facet) has a point of S strictly inside that
// sphere. Taking every such D-subset instead of the maximal cocircular groups changes nothing: all
// subsets of one group share the centre and the sphere (proofs/well_shaped.md, "Triangles or cells").
template <int D>
bool facet_test_fails(const std::vector<Vec<D>>& s, const std::vector<Facet<D>>& facets) {
  for (const Facet<D>& f : facets) {
    bool fails = false;
    for_each_subset(f.points.size(), D, [&](const std::vector<std::size_t>& idx) {
      if (fails) return;
      std::vector<Vec<D>> p;
      for (std::size_t i : idx) p.push_back(f.points[i]);
      std::optional<Vec<D>> o = circumcentre<D>(p);
      if (!o || some_point_inside<D>(f.points, *o, p[0])) return;  // not a Delaunay cell of the facet
      fails = some_point_inside<D>(s, *o, p[0]);
    });
    if (fails) return true;
  }
  return false;
}

// ---------------------------------------------------------------------------------------------------
// Point sets: many degenerate ones, since Theorem 4 is used on bricks, prisms and pyramids, whose points
// are cocircular and cospherical by construction.

Rational rational(std::mt19937_64& rng, long max_numerator, long max_denominator) {
  return metree::make_rational(
      static_cast<long>(rng() % static_cast<unsigned long>(2 * max_numerator + 1)) - max_numerator,
      1 + static_cast<long>(rng() % static_cast<unsigned long>(max_denominator)));
}

// A rational point on the unit circle (Pythagorean parametrisation) or sphere (inverse stereographic).
template <int D>
Vec<D> on_unit_sphere(std::mt19937_64& rng) {
  Vec<D> t;
  for (int i = 0; i < D - 1; ++i) t[i] = rational(rng, 4, 3);
  Rational n2 = 0;
  for (int i = 0; i < D - 1; ++i) n2 += t[i] * t[i];
  Vec<D> x;
  for (int i = 0; i < D - 1; ++i) x[i] = 2 * t[i] / (1 + n2);
  x[D - 1] = (n2 - 1) / (1 + n2);
  return x;
}

// The vertices of a right triangle (2-D) or right triangular prism / rectangular pyramid with its apex
// over a base corner (3-D), legs in [1, 2], and each edge midpoint with probability 1/3.
template <int D>
void element_with_midpoints(std::mt19937_64& rng, std::vector<Vec<D>>& s, bool pyramid) {
  auto length = [&] { return metree::make_rational(4 + static_cast<long>(rng() % 5), 4); };
  std::vector<Vec<D>> v;
  std::vector<std::array<int, 2>> edges;
  if constexpr (D == 2) {
    v = {{0, 0}, {length(), 0}, {0, length()}};
    edges = {{0, 1}, {0, 2}, {1, 2}};
  } else if (pyramid) {
    Rational a = length(), b = length();
    v = {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}, {0, 0, length()}};
    edges = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 4}, {2, 4}, {3, 4}};
  } else {
    Rational a = length(), b = length(), c = length();
    v = {{0, 0, 0}, {a, 0, 0}, {0, b, 0}, {0, 0, c}, {a, 0, c}, {0, b, c}};
    edges = {{0, 1}, {0, 2}, {1, 2}, {3, 4}, {3, 5}, {4, 5}, {0, 3}, {1, 4}, {2, 5}};
  }
  s = v;
  for (auto [i, j] : edges)
    if (rng() % 3 == 0) {
      Vec<D> m;
      for (int d = 0; d < D; ++d) m[d] = (v[i][d] + v[j][d]) / 2;
      s.push_back(m);
    }
}

// `element` is set for the point sets of 1-irregular elements (kinds 2 and 3 without extra points).
template <int D>
std::vector<Vec<D>> random_point_set(std::mt19937_64& rng, int kind, bool& element) {
  std::vector<Vec<D>> s;
  const int extra = static_cast<int>(rng() % 4);
  element = kind == 3 || (kind == 2 && extra < 2);
  auto add_lattice = [&](int count, long side) {
    for (int k = 0; k < count; ++k) {
      Vec<D> x;
      for (auto& c : x) c = static_cast<long>(rng() % static_cast<unsigned long>(side + 1));
      s.push_back(x);
    }
  };
  switch (kind) {
    case 0:  // lattice points of a small cube: collinear, cocircular, cospherical groups everywhere
      add_lattice(D + 1 + static_cast<int>(rng() % 6), 3);
      break;
    case 1:  // small rationals
      for (int k = 0; k < D + 1 + static_cast<int>(rng() % 5); ++k) {
        Vec<D> x;
        for (auto& c : x) c = rational(rng, 6, 4);
        s.push_back(x);
      }
      break;
    case 2: {  // a rectangle / brick, aspect ratios up to 2, some of its half-lattice points, extra points
      Vec<D> len;
      for (auto& c : len) c = metree::make_rational(4 + static_cast<long>(rng() % 5), 4);
      for (int code = 0; code < (D == 2 ? 9 : 27); ++code) {
        Vec<D> x;
        int ones = 0;
        for (int i = 0, c = code; i < D; ++i, c /= 3) {
          x[i] = len[i] * (c % 3) / 2;
          ones += c % 3 == 1;
        }
        if (ones == 0 || (ones < D && rng() % 5 == 0)) s.push_back(x);
      }
      for (int k = 0; k < (extra >= 2 ? extra - 1 : 0); ++k) {
        Vec<D> x;
        for (int i = 0; i < D; ++i) x[i] = len[i] * rational(rng, 5, 4);
        s.push_back(x);
      }
      break;
    }
    case 3:  // the other elements: a right triangle / prism, or a pyramid with its apex over a corner,
             // each with some of its edge midpoints (Section 3.2)
      element_with_midpoints<D>(rng, s, rng() % 2 == 0);
      break;
    default:  // cocircular / cospherical points plus a few others
      for (int k = 0; k < D + 1 + static_cast<int>(rng() % 4); ++k) s.push_back(on_unit_sphere<D>(rng));
      for (int k = 0; k < extra; ++k) {
        Vec<D> x;
        for (auto& c : x) c = rational(rng, 3, 2);
        s.push_back(x);
      }
  }
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  return s;
}

template <int D>
std::string points_string(const std::vector<Vec<D>>& s) {
  std::string out = "{";
  for (const Vec<D>& x : s) {
    out += out.size() > 1 ? " (" : "(";
    for (int i = 0; i < D; ++i) out += (i ? "," : "") + x[i].get_str();
    out += ")";
  }
  return out + "}";
}

template <int D>
bool spans_space(const std::vector<Vec<D>>& s) {
  bool spans = false;
  for_each_subset(s.size(), D + 1, [&](const std::vector<std::size_t>& idx) {
    if (spans) return;
    std::vector<Vec<D>> p;
    for (std::size_t i : idx) p.push_back(s[i]);
    spans = circumcentre<D>(p).has_value();
  });
  return spans;
}

// The counts that show the check is not vacuous: sets with a Voronoi vertex outside, with one on the
// hull's boundary and none outside, and with all strictly inside.
struct Tally {
  long outside = 0, on_boundary = 0, inside = 0;
};

std::string tally_string(const Tally& t) {
  return std::to_string(t.outside) + " with a Voronoi vertex strictly outside, " + std::to_string(t.on_boundary) +
         " with one on the hull's boundary and none outside, " + std::to_string(t.inside) + " with all strictly inside";
}

// The claims of one dimension. In 3-D the equivalence is false (docs/theorems.md, Theorem 4): `converse`
// records the sets where a Voronoi vertex escapes although every hull facet's test passes, `elements`
// the equivalence restricted to element point sets, `checker` the library against the facet test.
struct Dimension_claims {
  Claim* equivalence = nullptr;  // 2-D: both directions
  Claim* facet_implies_outside = nullptr;
  Claim* converse_fails = nullptr;
  Claim* elements = nullptr;
  Claim* checker = nullptr;
  std::string first_converse_failure;
};

template <int D>
Tally check_dimension(Dimension_claims& c, long samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Tally tally;
  for (long k = 0; k < samples; ++k) {
    bool element = false;
    std::vector<Vec<D>> s = random_point_set<D>(rng, static_cast<int>(k % 5), element);
    if (!spans_space<D>(s)) continue;
    std::vector<Facet<D>> facets = hull_facets<D>(s);
    const int voronoi = voronoi_vertex_position<D>(s, facets);
    const bool outside = voronoi == 2, facet_fails = facet_test_fails<D>(s, facets);
    (outside ? tally.outside : voronoi == 1 ? tally.on_boundary : tally.inside) += 1;
    auto why = [&] {
      return points_string<D>(s) + ": Voronoi vertex outside " + std::to_string(outside) +
             ", a hull Delaunay cell's diametral sphere holds a point " + std::to_string(facet_fails);
    };
    if (c.equivalence) c.equivalence->check(outside == facet_fails, why);
    if (c.facet_implies_outside) c.facet_implies_outside->check(!facet_fails || outside, why);
    if (c.elements && element) c.elements->check(outside == facet_fails, why);
    if (c.converse_fails && outside && !facet_fails) {
      if (c.first_converse_failure.empty()) c.first_converse_failure = points_string<D>(s);
      c.converse_fails->check(true, [] { return std::string(); });
    }
    if constexpr (D == 3) {
      std::vector<metree::Rational_point> pts(s.begin(), s.end());
      const bool library = metree::check::violates_theorem_4(pts);
      c.checker->check(library == facet_fails, [&] {
        return points_string<D>(s) + ": check::violates_theorem_4 " + std::to_string(library) + ", facet test " +
               std::to_string(facet_fails);
      });
    }
  }
  return tally;
}

// The smallest escape found by the seeds below, re-checked on its own: five points in general position
// whose Delaunay cell {p0, p1, p3, p4} has its circumcentre beyond the hull facet {p0, p2, p4}, which is
// not a face of that cell, while all six hull facets pass the diametral-sphere test.
void check_escape(Claim& c) {
  auto q = [](long n, long d) { return metree::make_rational(n, d); };
  std::vector<Vec<3>> s = {{q(0, 1), q(1, 1), q(1, 4)},  {q(1, 1), q(-3, 2), q(1, 1)}, {q(1, 1), q(1, 2), q(-6, 1)},
                           {q(3, 1), q(-5, 3), q(3, 2)}, {q(5, 1), q(-3, 2), q(0, 1)}};
  std::vector<Facet<3>> facets = hull_facets<3>(s);
  std::vector<metree::Rational_point> pts(s.begin(), s.end());
  const bool outside = voronoi_vertex_position<3>(s, facets) == 2, facet_fails = facet_test_fails<3>(s, facets);
  const bool library = metree::check::violates_theorem_4(pts);
  c.check(outside && !facet_fails && !library && facets.size() == 6, [&] {
    return points_string<3>(s) + ": Voronoi outside " + std::to_string(outside) + ", facet test fails " +
           std::to_string(facet_fails) + ", library " + std::to_string(library);
  });
}

}  // namespace

int main() {
  auto start = std::chrono::steady_clock::now();
  int status = metree::proofs::run_proof("THM4", [] {
    constexpr long samples_2d = 10000, samples_3d = 4000;
    const std::string kinds = " (lattice points of a small grid, small rationals, rectangles/bricks with some of "
                              "their half-lattice points, right triangles/prisms and pyramids with some edge "
                              "midpoints, rational points on a circle/sphere; most plus extra points)";
    Dimension_claims two{&claim("THM4-2D", ""), nullptr, nullptr, nullptr, nullptr, {}};
    Dimension_claims three{nullptr, &claim("THM4-3D-FACET", ""), &claim("ERRATUM-THM4-3D", ""),
                           &claim("THM4-3D-ELEMENTS", ""), &claim("THM4-CHECKER", ""), {}};
    Claim& cases = claim("THM4-CASES", "");
    Tally t2 = check_dimension<2>(two, samples_2d, 2026121302);
    Tally t3 = check_dimension<3>(three, samples_3d, 2026121303);
    check_escape(*three.converse_fails);
    two.equivalence->statement =
        "in the plane, for " + std::to_string(two.equivalence->cases) + " random point sets" + kinds +
        ": some Voronoi vertex (centre of an empty circle through 3 points) lies strictly outside the hull iff some "
        "Delaunay edge on a hull edge has a point strictly inside its diametral circle";
    three.facet_implies_outside->statement =
        "in space, for " + std::to_string(three.facet_implies_outside->cases) + " random point sets" + kinds +
        ": if some Delaunay polygon on a hull facet has a point strictly inside its diametral sphere, some Voronoi "
        "vertex lies strictly outside the hull (the half of Theorem 4 that holds in 3-D)";
    three.converse_fails->statement =
        "Theorem 4's other half is false in 3-D: a Voronoi vertex escapes through a hull facet that is no face of its "
        "Delaunay cell while every hull facet passes, e.g. " +
        (three.first_converse_failure.empty() ? std::string("the fixed 5-point set of check_escape")
                                              : three.first_converse_failure) + " (" +
        std::to_string(three.converse_fails->cases - 1) + " of the random 3-D sets, and a fixed 5-point set re-checked "
        "with check::violates_theorem_4); corrected: the facet test is sufficient for a Voronoi vertex outside, not "
        "necessary";
    three.elements->statement =
        "on the " + std::to_string(three.elements->cases) + " element point sets among them (bricks with some "
        "half-lattice points, right prisms and corner-apex pyramids with some edge midpoints, nothing else) both "
        "halves hold: Voronoi vertex outside iff the facet test fails";
    three.checker->statement = "metree::check::violates_theorem_4 equals the facet test on all " +
                               std::to_string(three.checker->cases) + " 3-D sets";
    // Non-vacuous: both verdicts and the boundary case (a Voronoi vertex on the hull, allowed) occur often.
    for (const Tally& t : {t2, t3})
      cases.check(t.outside >= 100 && t.on_boundary >= 100 && t.inside >= 100, [&] { return tally_string(t); });
    cases.statement = "both sides occur: 2-D " + tally_string(t2) + "; 3-D " + tally_string(t3);
  });
  std::cout << "run time " << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
            << " s\n";
  return status;
}
