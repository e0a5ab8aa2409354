// proofs/brick_table: the table behind Algorithm 3 for bricks (issue 8): for every closed-face pattern
// class of a 1-irregular brick (227 under the 48 cube symmetries, well_shaped.md), the exact set of
// squared edge lengths (A, B, C) = (a^2, b^2, c^2) for which it passes Theorem 4's face test, as
// "always", "never" or "iff K", proved equivalent by Z3 with the search of proofs/eccentricity
// (eccentricity_search.hpp) on the brick's encoding (well_shaped_encoding.hpp, pruned). Theorem 6 and
// Corollary 7 (proofs/well_shaped) are sufficient conditions; this is the exact set. Exported to
// proofs/well_shaped_table_brick.inc for the tessellate property. proofs/well_shaped.md, "The table".
#include <algorithm>
#include <chrono>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "claims.hpp"
#include "table_export.hpp"
#include "well_shaped_brick.hpp"
#include "well_shaped_encoding.hpp"

int main() {
  using namespace well_shaped;
  using metree::proofs::claim;
  auto start = std::chrono::steady_clock::now();
  int status = metree::proofs::run_proof("BRICK-TABLE", [] {
    Z3_encoding z;
    std::mt19937_64 rng(2026121401);
    Element_classes bricks{"brick", {}, 0, symmetries().size(), [](Pattern m) { return face_triangles(m); }, true,
                           [](Pattern m) { return pattern_id(m); },
                           [](Pattern m, const Lengths& L) { return brute_force_well_shaped(m, L); }};
    bricks.representatives = orbit_representatives(true, bricks.patterns);
    std::vector<metree::well_shaped_table::Entry> entries;
    std::vector<std::string> comments;
    auto& resampled = claim("BRICK-TABLE-RESAMPLED", "");
    decide_classes(z, bricks, rng, claim("BRICK-TABLE", ""), resampled, entries, comments);
    resampled.statement = "every verdict agrees with the brute-force face test in Cartesian coordinates (well_shaped.md) "
                          "at 4 random rational lengths per class (" + std::to_string(resampled.cases) + " checks)";
    // Contreras-Hitschfeld's sqrt(2) (CH-SQRT2 in proofs/well_shaped) cannot be raised: the bottom face split
    // with its centre, {100,010,110,210,120}, is well-shaped iff a^2 + b^2 <= 4 c^2 (its table entry), so at
    // a = b = r c iff r <= sqrt(2). Checked at the entry and by the brute force on both sides of sqrt(2).
    const Pattern face = 0x51401ff;
    auto& sharp = claim("CH-SQRT2-SHARP", "sqrt(2) is the largest aspect-ratio bound under which every closed-face "
                                          "brick is well-shaped: the class " + pattern_id(face) + " is well-shaped "
                                          "iff a^2 + b^2 <= 4 c^2 (BRICK-TABLE), ill-shaped at a = b = 71/50 c, "
                                          "well-shaped at a = b = 7/5 c (brute force)");
    const auto it = std::find_if(entries.begin(), entries.end(), [&](const auto& e) { return e.pattern == face; });
    const std::string line = it == entries.end() ? "no class" : comments[static_cast<std::size_t>(it - entries.begin())];
    sharp.check(line.ends_with(": iff -A - B + 4C >= 0"), [&] { return line; });
    sharp.check(!brute_force_well_shaped(face, {mpq_class(71, 50), mpq_class(71, 50), mpq_class(1)}), [] { return "71/50"; });
    sharp.check(brute_force_well_shaped(face, {mpq_class(7, 5), mpq_class(7, 5), mpq_class(1)}), [] { return "7/5"; });
    // Theorem 6 against the exact sets: its hypotheses (with closed bounds) imply every class's printed
    // condition - THM6-CLOSED-BOUNDS of proofs/well_shaped, checked again against the table - and are the
    // whole set only for some classes.
    auto& thm6 = claim("BRICK-TABLE-THM6", "");
    long exact = 0;
    for (const auto& e : entries) {
      const z3::expr k = to_z3(z, verdict_of(e));
      const std::vector<Inequality> hypotheses = theorem6_hypotheses(e.pattern, false);
      thm6.check(prove(z, hypotheses, k, query_timeout_ms).verdict == Verdict::proved, [&] { return pattern_id(e.pattern); });
      exact += prove(z, {}, !k || z.conjunction(hypotheses), query_timeout_ms).verdict == Verdict::proved;
    }
    thm6.statement = "on every class Theorem 6's hypotheses (closed bounds) imply the table's condition (Z3); they are "
                     "exactly the well-shaped set on " + std::to_string(exact) + " of the " + std::to_string(entries.size()) +
                     " classes, a proper subset on the others";
    check_exported(z, claim("BRICK-TABLE-EXPORTED", ""), entries, comments, metree::well_shaped_table::brick_entries,
                   [](const metree::well_shaped_table::Entry& e) { return face_triangles(e.pattern); }, true,
                   "well_shaped_table_brick.inc");
  });
  std::cout << "run time " << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
  return status;
}
