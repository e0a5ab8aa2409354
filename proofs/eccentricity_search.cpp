// The search for a class's exact well-shaped set (eccentricity_search.hpp; proofs/eccentricity.md).
//
// Counterexample-guided: K starts as every inequality of a menu that holds at all sampled well-shaped
// lengths, is minimised against the ill-shaped samples, and each Z3 model that refutes "K iff
// well-shaped" becomes a new sample. Where no conjunction fits, a decision tree splits the samples by
// forms first. A class whose samples no condition of the menu separates, or that does not settle in
// the rounds allowed, is unresolved.
#include "eccentricity_search.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "well_shaped_elements.hpp"


namespace well_shaped {

bool holds(const Inequality& h, const Squares& s) {
  mpq_class v = h.p.eval(s);
  return h.strict ? v > 0 : v >= 0;
}

bool holds(const std::vector<Inequality>& k, const Squares& s) {
  return std::all_of(k.begin(), k.end(), [&](const Inequality& h) { return holds(h, s); });
}

namespace {

struct Sample {
  Squares squares;
  bool well_shaped;
  std::vector<bool> atoms, splits;  ///< the menu's atoms and splitting forms at the sample (evaluate())
};

// c0 A + c1 B + c2 C > 0 (or >= 0) with |c_i| <= 4, coprime, and coefficients of both signs (a form with
// one sign only is constant on positive lengths).
std::vector<Inequality> menu() {
  std::vector<Inequality> out;
  for (int x = -4; x <= 4; ++x)
    for (int y = -4; y <= 4; ++y)
      for (int z = -4; z <= 4; ++z) {
        if (std::gcd(std::gcd(std::abs(x), std::abs(y)), std::abs(z)) != 1) continue;
        if (std::max({x, y, z}) <= 0 || std::min({x, y, z}) >= 0) continue;
        Poly p = mpq_class(x) * Poly::variable(0) + mpq_class(y) * Poly::variable(1) + mpq_class(z) * Poly::variable(2);
        out.push_back({p, true});
        out.push_back({p, false});
      }
  return out;
}

// The sign-changing factors of a class's own sphere tests, as atoms beside the menu. Each test is a
// monomial times a polynomial (the monomial is positive on positive lengths); when that polynomial has
// coefficients of both signs its sign is what the face test reads, so the well-shaped set is a Boolean
// combination of these signs, and a condition in them exists even where no menu line fits (the curved
// boundaries of four pyramid classes, proofs/eccentricity.md).
std::vector<Poly> own_forms(const std::vector<Face_triangle>& triangles) {
  std::map<std::string, Poly> forms;
  auto add = [&](const Poly& p) {
    if (p.terms.size() < 2) return;
    std::array<int, 3> low = p.terms.begin()->first;
    mpz_class content = 0;
    for (const auto& [e, c] : p.terms) {
      for (std::size_t i = 0; i < 3; ++i) low[i] = std::min(low[i], e[i]);
      mpz_gcd(content.get_mpz_t(), content.get_mpz_t(), mpz_class(c.get_num()).get_mpz_t());
    }
    Poly q;
    for (const auto& [e, c] : p.terms) q.terms[{e[0] - low[0], e[1] - low[1], e[2] - low[2]}] = c / content;
    bool positive = false, negative = false;
    for (const auto& [e, c] : q.terms) (c > 0 ? positive : negative) = true;
    if (!positive || !negative) return;  // of one sign on positive lengths
    if (q.terms.rbegin()->second < 0) q = mpq_class(-1) * q;
    forms.emplace(q.to_string(), q);
  };
  for (const Face_triangle& t : triangles) {
    for (const Poly& p : t.delaunay) add(p);
    for (const Poly& p : t.empty) add(p);
  }
  std::vector<Poly> out;
  for (auto& [text, q] : forms) out.push_back(q);
  return out;
}

// "p >= 0 and -p >= 0" prints as "p = 0" (several classes are well-shaped only at a = b, say).
std::string condition_string(const std::vector<Inequality>& k) {
  std::string out;
  std::vector<bool> used(k.size(), false);
  for (std::size_t i = 0; i < k.size(); ++i) {
    if (used[i]) continue;
    std::string text = k[i].to_string();
    for (std::size_t j = i + 1; j < k.size(); ++j)
      if (!used[j] && !k[i].strict && !k[j].strict && (k[i].p + k[j].p).terms.empty()) {
        used[j] = true;
        text = k[i].p.to_string() + " = 0";
      }
    out += (out.empty() ? "" : " and ") + text;
  }
  return out;
}

// The menu atoms true at every well-shaped sample, minimised greedily (drop one while no ill-shaped
// sample satisfies the rest), as indices into the menu's atoms. Nothing when even the full conjunction
// admits an ill-shaped sample.
std::optional<std::vector<std::size_t>> separating_condition(std::size_t atom_count, const std::vector<const Sample*>& samples) {
  std::vector<std::size_t> k;
  for (std::size_t h = 0; h < atom_count; ++h)
    if (std::all_of(samples.begin(), samples.end(), [&](const Sample* x) { return !x->well_shaped || x->atoms[h]; }))
      k.push_back(h);
  auto separates = [&](const std::vector<std::size_t>& c) {
    return std::none_of(samples.begin(), samples.end(), [&](const Sample* x) {
      return !x->well_shaped && std::all_of(c.begin(), c.end(), [&](std::size_t h) { return x->atoms[h]; });
    });
  };
  if (!separates(k)) return std::nullopt;
  for (std::size_t i = k.size(); i-- > 0;) {
    std::vector<std::size_t> shorter;  // k without k[i] (built, not erased: gcc 12 warns on the erase)
    for (std::size_t j = 0; j < k.size(); ++j)
      if (j != i) shorter.push_back(k[j]);
    if (separates(shorter)) k = shorter;
  }
  return k;
}

}  // namespace

z3::expr to_z3(Z3_encoding& z, const Condition& d) {
  z3::expr_vector terms(z.ctx);
  for (const auto& k : d) terms.push_back(z.conjunction(k));
  return z3::mk_or(terms);
}

namespace {

// The splitting forms of a two-term condition: x A + y B + z C with x, y, z in {-2, ..., 2}, coprime, of
// both signs (a = b, a^2 + b^2 = c^2, 2 a^2 = c^2, ...): the cases where one side of such a form needs one
// conjunction and the other side another.
std::vector<Inequality> split_forms() {
  std::vector<Inequality> out;
  for (int x = -2; x <= 2; ++x)
    for (int y = -2; y <= 2; ++y)
      for (int z = -2; z <= 2; ++z)
        if (std::max({x, y, z}) > 0 && std::min({x, y, z}) < 0 &&
            std::gcd(std::gcd(std::abs(x), std::abs(y)), std::abs(z)) == 1)
          out.push_back({mpq_class(x) * Poly::variable(0) + mpq_class(y) * Poly::variable(1) +
                             mpq_class(z) * Poly::variable(2), true});
  return out;
}

// What a condition may be built from: atoms for the conjunctions, forms h to split the samples by, and
// how deep and wide the search for splits goes.
struct Menu {
  std::vector<Inequality> atoms;
  std::vector<Inequality> splits;
  int depth = 1;                         ///< splits along one path
  std::size_t width = 1000;              ///< splits tried per node, the purest first
  int rounds = 12;                       ///< Z3 counterexample rounds
};

// The menu extended by the class's own sign-changing forms: each as an atom (both signs, strict and not)
// and as a splitting form (both signs, so that a side can be split again at the form's zero set).
Menu with_own_forms(Menu menu, const std::vector<Face_triangle>& triangles) {
  for (const Poly& q : own_forms(triangles))
    for (const Poly& p : {q, mpq_class(-1) * q}) {
      menu.atoms.push_back({p, true});
      menu.atoms.push_back({p, false});
      menu.splits.push_back({p, true});
    }
  menu.depth = 4;
  menu.width = 4;
  menu.rounds = 40;
  return menu;
}

// The truth values of the menu's atoms and splitting forms at a sample: computed once per sample, since
// the search reads them many times. Integer squared lengths (the grids) in 64-bit arithmetic.
void evaluate(const Menu& menu, Sample& x) {
  const bool integer = std::all_of(x.squares.begin(), x.squares.end(), [](const mpq_class& v) {
    return v.get_den() == 1 && v.get_num().fits_slong_p() && abs(v.get_num()) <= 1000;
  });
  auto sign = [&](const Inequality& h) {
    if (!integer) return holds(h, x.squares);
    long sum = 0;
    for (const auto& [e, c] : h.p.terms) {
      long t = c.get_num().get_si();
      for (std::size_t i = 0; i < 3; ++i)
        for (int k = 0; k < e[i]; ++k) t *= x.squares[i].get_num().get_si();
      sum += t;
    }
    return h.strict ? sum > 0 : sum >= 0;
  };
  x.atoms.clear();
  x.splits.clear();
  for (const Inequality& h : menu.atoms) x.atoms.push_back(sign(h));
  for (const Inequality& h : menu.splits) x.splits.push_back(sign(h));
}

// Gini impurity of the two sides of split h, weighted by their sizes: 0 when h separates the samples.
double impurity(std::size_t h, const std::vector<const Sample*>& samples) {
  double n[2][2] = {{0, 0}, {0, 0}};
  for (const Sample* x : samples) n[x->splits[h]][x->well_shaped] += 1;
  double sum = 0;
  for (auto& side : n)
    if (side[0] + side[1] > 0) sum += 2 * side[0] * side[1] / (side[0] + side[1]);
  return sum;
}

// A decision tree: one conjunction if the atoms give one; else, for a splitting form h (at most
// menu.width of them, the purest first), a tree on each side, h's side prepended. The union of the
// leaves' conjunctions is the condition; a side without well-shaped samples contributes none. With
// depth 1 and every split tried this is "(h and K1) or (not h and K2)".
std::optional<Condition> separating_tree(const Menu& menu, const std::vector<const Sample*>& samples, int depth) {
  if (std::none_of(samples.begin(), samples.end(), [](const Sample* x) { return x->well_shaped; })) return Condition{};
  if (auto k = separating_condition(menu.atoms.size(), samples)) {
    std::vector<Inequality> c;
    for (std::size_t h : *k) c.push_back(menu.atoms[h]);
    return Condition{c};
  }
  if (depth == 0) return std::nullopt;
  std::vector<std::size_t> order(menu.splits.size());
  std::iota(order.begin(), order.end(), 0);
  if (menu.width < order.size()) {
    std::vector<double> cost;
    for (std::size_t h : order) cost.push_back(impurity(h, samples));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return cost[i] < cost[j]; });
    order.resize(menu.width);
  }
  for (std::size_t h : order) {
    const Inequality& split = menu.splits[h];
    Condition d;
    bool ok = true;
    for (bool side : {true, false}) {  // h, and its negation -p >= 0 (or > 0)
      std::vector<const Sample*> part;
      for (const Sample* x : samples)
        if (x->splits[h] == side) part.push_back(x);
      std::optional<Condition> sub = part.size() == samples.size() ? std::nullopt : separating_tree(menu, part, depth - 1);
      if (!sub) {
        ok = false;
        break;
      }
      const Inequality prefix = side ? split : Inequality{mpq_class(-1) * split.p, !split.strict};
      for (auto& k : *sub) {
        k.insert(k.begin(), prefix);
        d.push_back(k);
      }
    }
    if (ok && !d.empty()) return d;
  }
  return std::nullopt;
}

// Decides one class. `ws` is the Z3 formula of the face test; `triangles` the same exactly.
Class_verdict classify(Z3_encoding& z, const std::vector<Face_triangle>& triangles, z3::expr ws,
                      std::vector<Sample> samples, const Menu& menu) {
  for (Sample& x : samples) evaluate(menu, x);
  for (int round = 0; round < menu.rounds; ++round) {
    bool any_good = std::any_of(samples.begin(), samples.end(), [](const Sample& s) { return s.well_shaped; });
    bool any_bad = std::any_of(samples.begin(), samples.end(), [](const Sample& s) { return !s.well_shaped; });
    Query_result r;
    if (!any_bad) {
      r = prove(z, {}, ws, query_timeout_ms);  // is "not well-shaped" satisfiable?
      if (r.verdict == Verdict::proved) return {"always", {}, ""};
    } else if (!any_good) {
      r = prove(z, {}, !ws, query_timeout_ms);
      if (r.verdict == Verdict::proved) return {"never", {}, ""};
    } else {
      std::vector<const Sample*> all;
      for (const Sample& x : samples) all.push_back(&x);
      std::optional<Condition> d = separating_tree(menu, all, menu.depth);
      if (!d) return {"unresolved", {}, "no condition of the menu separates the samples"};
      z3::expr k = to_z3(z, *d);
      r = prove(z, {}, !k || ws, query_timeout_ms);  // K and not well-shaped?
      if (r.verdict == Verdict::proved) {
        r = prove(z, {}, !ws || k, query_timeout_ms);  // well-shaped and not K?
        if (r.verdict == Verdict::proved) return {"iff", *d, ""};
      }
    }
    if (r.verdict == Verdict::unknown) return {"unresolved", {}, "Z3 unknown: " + r.reason};
    // A Z3 model refutes the current guess: it becomes a sample, classified exactly (an approximated
    // algebraic model may land on the other side; it still adds information, or the rounds run out).
    Squares s = r.squares;
    samples.push_back({s, formula_holds(triangles, s), {}, {}});
    evaluate(menu, samples.back());
  }
  return {"unresolved", {}, "did not settle in " + std::to_string(menu.rounds) + " rounds"};
}

// The face test at integer squared lengths, in 64-bit integers: the sphere tests have integer
// coefficients (4 u.w is an integer for lattice vectors) and the grid values are at most 60, so nothing
// overflows (cubics of 64-bit-safe size); this is what makes sampling every class affordable.
struct Integer_poly {
  std::vector<std::array<long, 4>> terms;  // coefficient, exponents of A, B, C
  explicit Integer_poly(const Poly& p) {
    for (const auto& [e, c] : p.terms) {
      if (c.get_den() != 1 || !c.get_num().fits_slong_p()) throw std::runtime_error("non-integer sphere test");
      terms.push_back({c.get_num().get_si(), e[0], e[1], e[2]});
    }
  }
  long eval(const std::array<long, 3>& s) const {
    long sum = 0;
    for (const auto& t : terms) {
      long v = t[0];
      for (int i = 0; i < 3; ++i)
        for (long k = 0; k < t[static_cast<std::size_t>(i + 1)]; ++k) v *= s[static_cast<std::size_t>(i)];
      sum += v;
    }
    return sum;
  }
};

// Integer squared lengths: {1..5}^3 (coprime triples; by homogeneity all that matters), or for the second
// pass (curved boundaries) a finer grid, A, B in {1/15, 2/15, ..., 2} at C = 1.
std::vector<std::array<long, 3>> grid(bool fine) {
  std::vector<std::array<long, 3>> out;
  if (fine) {
    for (long a = 2; a <= 60; a += 2)
      for (long b = 2; b <= 60; b += 2) out.push_back({a, b, 30});
    return out;
  }
  for (long a = 1; a <= 5; ++a)
    for (long b = 1; b <= 5; ++b)
      for (long c = 1; c <= 5; ++c)
        if (std::gcd(std::gcd(a, b), c) == 1) out.push_back({a, b, c});  // else a multiple of a smaller one
  return out;
}

std::vector<Sample> grid_samples(const std::vector<Face_triangle>& triangles, bool fine) {
  std::vector<std::pair<std::vector<Integer_poly>, std::vector<Integer_poly>>> fast;
  for (const Face_triangle& t : triangles) {
    fast.emplace_back();
    for (const Poly& p : t.delaunay) fast.back().first.emplace_back(p);
    for (const Poly& p : t.empty) fast.back().second.emplace_back(p);
  }
  std::vector<Sample> out;
  for (const std::array<long, 3>& s : grid(fine)) {
        auto nonnegative = [&](const std::vector<Integer_poly>& ps) {
          return std::all_of(ps.begin(), ps.end(), [&](const Integer_poly& p) { return p.eval(s) >= 0; });
        };
        bool ws = std::all_of(fast.begin(), fast.end(),
                              [&](const auto& t) { return !nonnegative(t.first) || nonnegative(t.second); });
        out.push_back({{mpq_class(s[0]), mpq_class(s[1]), mpq_class(s[2])}, ws, {}, {}});
  }
  return out;
}

}  // namespace

bool holds(const Condition& d, const Squares& s) {
  return std::any_of(d.begin(), d.end(), [&](const std::vector<Inequality>& k) { return holds(k, s); });
}

std::string condition_string(const Condition& d) {
  if (d.size() == 1) return condition_string(d[0]);
  std::string out;
  for (const auto& k : d) out += (out.empty() ? "(" : " or (") + condition_string(k) + ")";
  return out;
}

Class_verdict decide(Z3_encoding& z, const std::vector<Face_triangle>& triangles, bool pruned) {
  static const Menu linear{menu(), split_forms()};
  const z3::expr ws = z.well_shaped(triangles, pruned);
  Class_verdict v = classify(z, triangles, ws, grid_samples(triangles, false), linear);
  // The class's own forms, a deeper tree and finer samples only where the menu fails: the forms are
  // many, and the menu's conditions read better.
  if (v.kind == "unresolved") v = classify(z, triangles, ws, grid_samples(triangles, true), with_own_forms(linear, triangles));
  return v;
}

bool verdict_holds(const Class_verdict& v, const Squares& s) {
  return v.kind == "always" || (v.kind == "iff" && holds(v.condition, s));
}

z3::expr to_z3(Z3_encoding& z, const Class_verdict& v) {
  return v.kind == "always" ? z.ctx.bool_val(true) : v.kind == "iff" ? to_z3(z, v.condition) : z.ctx.bool_val(false);
}

}  // namespace well_shaped
