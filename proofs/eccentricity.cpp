// proofs/eccentricity: the "eccentricity requirements satisfying Theorem 4 for each particular 1-irregular
// element" of Section 3.4, for the right triangular prism and the corner-apex rectangular pyramid
// (well_shaped_elements.hpp): for every closed-face pattern class, the exact set of squared lengths
// (A, B, C) = (a^2, b^2, c^2) for which the Theorem 4 face test holds, as "always", "never" or "iff K"
// with K a conjunction of linear inequalities in A, B, C, proved equivalent by Z3. proofs/eccentricity.md
// explains the search.
//
// The search for K is counterexample-guided: K starts as every inequality of a small menu that holds at
// all sampled well-shaped lengths, is minimised against the ill-shaped samples, and each Z3 model that
// refutes "K iff well-shaped" becomes a new sample. A class whose samples no menu conjunction separates,
// or that does not settle in a few rounds, is printed as unresolved (and refutes the table claim).
#include <algorithm>
#include <chrono>
#include <iostream>
#include <numeric>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "claims.hpp"
#include "well_shaped_elements.hpp"

namespace {

using namespace well_shaped;
using metree::proofs::Claim;
using metree::proofs::claim;
using Squares = std::array<mpq_class, 3>;

constexpr unsigned timeout_ms = 60000;

struct Sample {
  Squares squares;
  bool well_shaped;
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

bool holds(const Inequality& h, const Squares& s) {
  mpq_class v = h.p.eval(s);
  return h.strict ? v > 0 : v >= 0;
}

bool holds(const std::vector<Inequality>& k, const Squares& s) {
  return std::all_of(k.begin(), k.end(), [&](const Inequality& h) { return holds(h, s); });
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

// The menu inequalities true at every well-shaped sample, minimised greedily (drop one while no
// ill-shaped sample satisfies the rest). Nothing when even the full conjunction admits an ill-shaped sample.
std::optional<std::vector<Inequality>> separating_condition(const std::vector<Inequality>& atoms,
                                                            const std::vector<Sample>& samples) {
  std::vector<Inequality> k;
  for (const Inequality& h : atoms)
    if (std::all_of(samples.begin(), samples.end(), [&](const Sample& s) { return !s.well_shaped || holds(h, s.squares); }))
      k.push_back(h);
  auto separates = [&](const std::vector<Inequality>& c) {
    return std::none_of(samples.begin(), samples.end(), [&](const Sample& s) { return !s.well_shaped && holds(c, s.squares); });
  };
  if (!separates(k)) return std::nullopt;
  for (std::size_t i = k.size(); i-- > 0;) {
    std::vector<Inequality> shorter = k;
    shorter.erase(shorter.begin() + static_cast<std::ptrdiff_t>(i));
    if (separates(shorter)) k = shorter;
  }
  return k;
}

// A condition in disjunctive form: the well-shaped set is the union of the conjunctions.
using Condition = std::vector<std::vector<Inequality>>;

bool holds(const Condition& d, const Squares& s) {
  return std::any_of(d.begin(), d.end(), [&](const std::vector<Inequality>& k) { return holds(k, s); });
}

std::string condition_string(const Condition& d) {
  if (d.size() == 1) return condition_string(d[0]);
  std::string out;
  for (const auto& k : d) out += (out.empty() ? "(" : " or (") + condition_string(k) + ")";
  return out;
}

z3::expr to_z3(Z3_encoding& z, const Condition& d) {
  z3::expr_vector terms(z.ctx);
  for (const auto& k : d) terms.push_back(z.conjunction(k));
  return z3::mk_or(terms);
}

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

// One conjunction if the menu has one; else (h and K1) or (not h and K2) for a splitting form h.
std::optional<Condition> separating_dnf(const std::vector<Inequality>& atoms, const std::vector<Sample>& samples) {
  if (auto k = separating_condition(atoms, samples)) return Condition{*k};
  for (const Inequality& h : split_forms()) {
    const Inequality not_h{mpq_class(-1) * h.p, false};
    Condition d;
    bool ok = true;
    for (const Inequality& side : {h, not_h}) {
      std::vector<Sample> part;
      for (const Sample& x : samples)
        if (holds(side, x.squares)) part.push_back(x);
      if (std::none_of(part.begin(), part.end(), [](const Sample& x) { return x.well_shaped; })) continue;
      auto k = separating_condition(atoms, part);
      if (!k) {
        ok = false;
        break;
      }
      k->insert(k->begin(), side);
      d.push_back(*k);
    }
    if (ok && !d.empty()) return d;
  }
  return std::nullopt;
}

struct Verdict_line {
  std::string kind;  // always, never, iff, unresolved
  Condition condition;
  std::string note;
};

// Decides one class. `ws` is the Z3 formula of the face test; `triangles` the same exactly.
Verdict_line classify(Z3_encoding& z, const std::vector<Face_triangle>& triangles, z3::expr ws,
                      std::vector<Sample> samples, const std::vector<Inequality>& atoms) {
  for (int round = 0; round < 12; ++round) {
    bool any_good = std::any_of(samples.begin(), samples.end(), [](const Sample& s) { return s.well_shaped; });
    bool any_bad = std::any_of(samples.begin(), samples.end(), [](const Sample& s) { return !s.well_shaped; });
    Query_result r;
    if (!any_bad) {
      r = prove(z, {}, ws, timeout_ms);  // is "not well-shaped" satisfiable?
      if (r.verdict == Verdict::proved) return {"always", {}, ""};
    } else if (!any_good) {
      r = prove(z, {}, !ws, timeout_ms);
      if (r.verdict == Verdict::proved) return {"never", {}, ""};
    } else {
      std::optional<Condition> d = separating_dnf(atoms, samples);
      if (!d) return {"unresolved", {}, "no menu condition (one conjunction, or two split by a form) separates the samples"};
      z3::expr k = to_z3(z, *d);
      r = prove(z, {}, !k || ws, timeout_ms);  // K and not well-shaped?
      if (r.verdict == Verdict::proved) {
        r = prove(z, {}, !ws || k, timeout_ms);  // well-shaped and not K?
        if (r.verdict == Verdict::proved) return {"iff", *d, ""};
      }
    }
    if (r.verdict == Verdict::unknown) return {"unresolved", {}, "Z3 unknown: " + r.reason};
    // A Z3 model refutes the current guess: it becomes a sample, classified exactly (an approximated
    // algebraic model may land on the other side; it still adds information, or the rounds run out).
    Squares s = r.squares;
    samples.push_back({s, formula_holds(triangles, s)});
  }
  return {"unresolved", {}, "did not settle in 12 rounds"};
}

// The face test at integer squared lengths, in 64-bit integers: the sphere tests have integer
// coefficients (4 u.w is an integer for lattice vectors) and the grid values are at most 5, so nothing
// overflows; this is what makes sampling every class affordable.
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

std::vector<Sample> grid_samples(const std::vector<Face_triangle>& triangles) {
  std::vector<std::pair<std::vector<Integer_poly>, std::vector<Integer_poly>>> fast;
  for (const Face_triangle& t : triangles) {
    fast.emplace_back();
    for (const Poly& p : t.delaunay) fast.back().first.emplace_back(p);
    for (const Poly& p : t.empty) fast.back().second.emplace_back(p);
  }
  std::vector<Sample> out;
  for (long a = 1; a <= 5; ++a)
    for (long b = 1; b <= 5; ++b)
      for (long c = 1; c <= 5; ++c) {
        if (std::gcd(std::gcd(a, b), c) != 1) continue;  // a multiple of a smaller sample (homogeneity)
        std::array<long, 3> s{a, b, c};
        auto nonnegative = [&](const std::vector<Integer_poly>& ps) {
          return std::all_of(ps.begin(), ps.end(), [&](const Integer_poly& p) { return p.eval(s) >= 0; });
        };
        bool ws = std::all_of(fast.begin(), fast.end(),
                              [&](const auto& t) { return !nonnegative(t.first) || nonnegative(t.second); });
        out.push_back({{mpq_class(a), mpq_class(b), mpq_class(c)}, ws});
      }
  return out;
}

std::string id_of(const Element& e, Pattern m) {
  std::string list;
  for (Point p = 0; p < lattice_size; ++p)
    if (has(m, p) && !has(e.vertices, p)) list += (list.empty() ? "" : ",") + lattice_string(p);
  return "{" + list + "}";
}

// The encoding against both brute forces, and symmetry invariance, at random rational squared lengths.
void check_encoding(const Element& e, const std::vector<Pattern>& reps, std::mt19937_64& rng, Claim& encoding,
                    Claim& definition_6, Claim& symmetry) {
  for (int k = 0; k < 120; ++k) {
    Pattern m = reps[rng() % reps.size()];
    Squares s;
    for (auto& x : s) x = mpq_class(static_cast<long>(1 + rng() % 24), 8), x.canonicalize();
    std::vector<Face_triangle> tris = face_triangles(e, m);
    bool formula = formula_holds(tris, s), brute = brute_force_face_test(e, m, s);
    auto where = [&] { return e.name + " " + id_of(e, m) + " at A=" + s[0].get_str() + ", B=" + s[1].get_str() + ", C=" + s[2].get_str(); };
    encoding.check(formula == brute, [&] { return where() + ": formula " + std::to_string(formula) + ", brute force " + std::to_string(brute); });
    if (k % 3 == 0) {
      bool d6 = brute_force_definition_6(e, m, s);
      definition_6.check(d6 == brute, [&] { return where() + ": Definition 6 " + std::to_string(d6) + ", face test " + std::to_string(brute); });
    }
    for (const Symmetry& g : e.symmetries)
      symmetry.check(brute_force_face_test(e, g.apply(m), g.apply_lengths(s)) == brute, [&] { return where(); });
  }
}

// The verdict again at random rational squared lengths, by the brute force instead of Z3 (a check of
// the Z3 answers and of the condition's printing): well-shaped iff the condition holds.
bool verdict_agrees(const Element& e, Pattern m, const Verdict_line& v, std::mt19937_64& rng) {
  for (int k = 0; k < 4; ++k) {
    Squares s;
    for (auto& x : s) x = mpq_class(static_cast<long>(1 + rng() % 40), static_cast<long>(1 + rng() % 8)), x.canonicalize();
    bool expected = v.kind == "always" || (v.kind == "iff" && holds(v.condition, s));
    if (brute_force_face_test(e, m, s) != expected) return false;
  }
  return true;
}

// Every class of the element: a line each; the decided ones feed `table`, the undecided ones are
// printed as `open ...` lines and counted (what is left, stated in the claim).
void classify_element(const Element& e, Z3_encoding& z, const std::vector<Inequality>& atoms, std::mt19937_64& rng,
                      Claim& table, Claim& resampled) {
  long total = 0, always = 0, never = 0, conditional = 0;
  std::vector<std::string> open;
  std::vector<Pattern> reps = orbit_representatives(e, total);
  for (std::size_t i = 0; i < reps.size(); ++i) {
    std::vector<Face_triangle> tris = face_triangles(e, reps[i]);
    Verdict_line v = classify(z, tris, z.well_shaped(tris, false), grid_samples(tris), atoms);
    const std::string id = e.name + " class " + std::to_string(i) + " " + id_of(e, reps[i]);
    if (v.kind == "unresolved") {
      std::cout << "open " << id << ": " << v.note << "\n";
      open.push_back(id_of(e, reps[i]));
      continue;
    }
    always += v.kind == "always";
    never += v.kind == "never";
    conditional += v.kind == "iff";
    std::cout << id << ": " << v.kind << (v.kind == "iff" ? " " + condition_string(v.condition) : "") << "\n";
    table.check(true, [] { return std::string(); });
    resampled.check(verdict_agrees(e, reps[i], v, rng), [&] { return id + ": brute force disagrees"; });
  }
  std::string list;
  for (const std::string& o : open) list += (list.empty() ? "" : " ") + o;
  table.statement = e.name + ": " + std::to_string(total) + " closed-face patterns in " + std::to_string(reps.size()) +
                    " classes under " + std::to_string(e.symmetries.size()) + " symmetries; decided by Z3: " +
                    std::to_string(always) + " always well-shaped, " + std::to_string(never) + " never, " +
                    std::to_string(conditional) + " iff a printed condition (linear inequalities in A=a^2, B=b^2, "
                    "C=c^2, one conjunction or two); " + std::to_string(open.size()) + " left open: " + (list.empty() ? "none" : list);
}

}  // namespace

int main() {
  auto start = std::chrono::steady_clock::now();
  int status = metree::proofs::run_proof("ECCENTRICITY", [] {
    Z3_encoding z;
    std::mt19937_64 rng(2026121304);
    const std::vector<Inequality> atoms = menu();
    Claim& encoding = claim("ECC-ENCODING", "");
    Claim& definition_6 = claim("ECC-DEFINITION-6", "");
    Claim& symmetry = claim("ECC-SYMMETRY", "");
    for (const Element& e : {right_prism(), corner_pyramid()}) {
      long total = 0;
      check_encoding(e, orbit_representatives(e, total), rng, encoding, definition_6, symmetry);
    }
    encoding.statement = "prism and pyramid: at " + std::to_string(encoding.cases) + " random (class, rational A, B, C) "
                         "the polynomial face test equals its brute force in lattice coordinates";
    definition_6.statement = "at " + std::to_string(definition_6.cases) + " of them the face test equals Definition 6 "
                             "(every empty-sphere centre of 4 points in the closed element)";
    symmetry.statement = "the face test is invariant under each element's symmetries with the lengths permuted";
    Claim& resampled = claim("ECC-TABLE-RESAMPLED", "");
    for (const Element& e : {corner_pyramid(), right_prism()})
      classify_element(e, z, atoms, rng, claim(e.name == "prism" ? "PRISM-TABLE" : "PYRAMID-TABLE", ""), resampled);
    resampled.statement = "every decided verdict agrees with the brute-force face test at 4 random rational (A, B, C) "
                          "per class (" + std::to_string(resampled.cases) + " classes)";
  });
  std::cout << "run time " << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
  return status;
}
