// proofs/eccentricity: the "eccentricity requirements satisfying Theorem 4 for each particular 1-irregular
// element" of Section 3.4, for the right triangular prism and the corner-apex rectangular pyramid
// (well_shaped_elements.hpp): for every closed-face pattern class, the exact set of squared lengths
// (A, B, C) = (a^2, b^2, c^2) for which the Theorem 4 face test holds, as "always", "never" or "iff K"
// with K a union of conjunctions of polynomial inequalities in A, B, C, proved equivalent by Z3
// (eccentricity_search.hpp). The table is exported to proofs/well_shaped_table_elements.inc for the
// tessellate property. proofs/eccentricity.md explains the search.
#include <chrono>
#include <iostream>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "claims.hpp"
#include "table_export.hpp"
#include "well_shaped_elements.hpp"


namespace {

using namespace well_shaped;
using metree::proofs::Claim;
using metree::proofs::claim;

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
    std::array<mpq_class, 3> s;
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

}  // namespace

int main() {
  auto start = std::chrono::steady_clock::now();
  int status = metree::proofs::run_proof("ECCENTRICITY", [] {
    Z3_encoding z;
    std::mt19937_64 rng(2026121304);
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
    std::vector<metree::well_shaped_table::Entry> entries;
    std::vector<std::string> comments;
    for (const Element& e : {corner_pyramid(), right_prism()}) {
      Element_classes classes{e.name, {}, 0, e.symmetries.size(),
                              [&](Pattern m) { return face_triangles(e, m); }, false,
                              [&](Pattern m) { return id_of(e, m); },
                              [&](Pattern m, const Lengths& L) {
                                return brute_force_face_test(e, m, {L[0] * L[0], L[1] * L[1], L[2] * L[2]});
                              }};
      classes.representatives = orbit_representatives(e, classes.patterns);
      decide_classes(z, classes, rng, claim(e.name == "prism" ? "PRISM-TABLE" : "PYRAMID-TABLE", ""), resampled,
                     entries, comments);
    }
    resampled.statement = "every decided verdict agrees with the brute-force face test at 4 random rational lengths "
                          "per class (" + std::to_string(resampled.cases) + " checks)";
    const Element prism = right_prism(), pyramid = corner_pyramid();
    check_exported(z, claim("ECC-TABLE-EXPORTED", ""), entries, comments, metree::well_shaped_table::element_entries,
                   [&](const metree::well_shaped_table::Entry& e) {
                     return face_triangles(std::string_view(e.element) == "prism" ? prism : pyramid, e.pattern);
                   }, false, "well_shaped_table_elements.inc");
  });
  std::cout << "run time " << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
  return status;
}
