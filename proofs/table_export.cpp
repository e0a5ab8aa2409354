// The table of one element decided, re-checked and exported (table_export.hpp).
#include "table_export.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string_view>

namespace well_shaped {

namespace table = metree::well_shaped_table;

table::Entry table_entry(const std::string& element, Pattern representative, const Class_verdict& v) {
  static const std::string names[] = {"brick", "prism", "pyramid"};  // static: e.element outlives v
  table::Entry e;
  for (const std::string& n : names)
    if (n == element) e.element = n.c_str();
  e.pattern = representative;
  e.verdict = v.kind == "always" ? table::Verdict::always : v.kind == "never" ? table::Verdict::never : table::Verdict::iff;
  for (const auto& k : v.condition) {
    e.condition.emplace_back();
    for (const Inequality& h : k) {
      table::Atom a{{}, h.strict};
      for (const auto& [x, c] : h.p.terms) {
        if (c.get_den() != 1 || !c.get_num().fits_slong_p()) throw std::runtime_error("non-integer condition");
        a.terms.push_back({c.get_num().get_si(), x});
      }
      e.condition.back().push_back(a);
    }
  }
  return e;
}

std::string entry_source(const table::Entry& e, const std::string& comment) {
  static const char* verdicts[] = {"always", "never", "iff"};
  char mask[16];
  std::snprintf(mask, sizeof mask, "0x%07x", e.pattern);
  std::string s = "// " + comment + "\n{\"" + std::string(e.element) + "\", " + mask + ", Verdict::" +
                  verdicts[static_cast<int>(e.verdict)] + ", {";
  for (std::size_t i = 0; i < e.condition.size(); ++i) {
    s += i ? ", {" : "{";
    for (std::size_t j = 0; j < e.condition[i].size(); ++j) {
      const table::Atom& a = e.condition[i][j];
      s += std::string(j ? ", " : "") + "{{";
      for (std::size_t k = 0; k < a.terms.size(); ++k) {
        const table::Term& t = a.terms[k];
        s += std::string(k ? ", " : "") + "{" + std::to_string(t.coefficient) + ", {" + std::to_string(t.exponents[0]) +
             ", " + std::to_string(t.exponents[1]) + ", " + std::to_string(t.exponents[2]) + "}}";
      }
      s += std::string("}, ") + (a.strict ? "true" : "false") + "}";
    }
    s += "}";
  }
  return s + "}},\n";
}

void decide_classes(Z3_encoding& z, const Element_classes& e, std::mt19937_64& rng, metree::proofs::Claim& table_claim,
                    metree::proofs::Claim& resampled, std::vector<metree::well_shaped_table::Entry>& entries,
                    std::vector<std::string>& comments) {
  long always = 0, never = 0, conditional = 0, nonlinear = 0;
  std::vector<std::string> open;
  for (std::size_t i = 0; i < e.representatives.size(); ++i) {
    const Pattern m = e.representatives[i];
    Class_verdict v = decide(z, e.triangles(m), e.pruned);
    const std::string id = e.name + " class " + std::to_string(i) + " " + e.id(m);
    if (v.kind == "unresolved") {
      std::cout << "open " << id << ": " << v.note << "\n";
      open.push_back(e.id(m));
      continue;
    }
    always += v.kind == "always";
    never += v.kind == "never";
    conditional += v.kind == "iff";
    bool curved = false;
    for (const auto& k : v.condition)
      for (const Inequality& h : k) curved = curved || h.p.homogeneous_degree() > 1;
    nonlinear += curved;
    const std::string line = id + ": " + v.kind + (v.kind == "iff" ? " " + condition_string(v.condition) : "");
    std::cout << line << "\n";
    table_claim.check(true, [] { return std::string(); });
    // The verdict again by the brute force instead of Z3 (a check of the Z3 answers and of the
    // condition's printing): well-shaped iff the condition holds.
    for (int k = 0; k < 4; ++k) {
      Lengths L;
      for (auto& x : L) x = mpq_class(static_cast<long>(1 + rng() % 24), static_cast<long>(1 + rng() % 6)), x.canonicalize();
      const Squares s{L[0] * L[0], L[1] * L[1], L[2] * L[2]};
      resampled.check(e.brute_force(m, L) == verdict_holds(v, s), [&] {
        return id + ": brute force disagrees at a=" + L[0].get_str() + ", b=" + L[1].get_str() + ", c=" + L[2].get_str();
      });
    }
    entries.push_back(table_entry(e.name, m, v));
    comments.push_back(line);
  }
  std::string list;
  for (const std::string& o : open) list += (list.empty() ? "" : " ") + o;
  table_claim.statement = e.name + ": " + std::to_string(e.patterns) + " closed-face patterns in " +
                    std::to_string(e.representatives.size()) + " classes under " + std::to_string(e.symmetries) +
                    " symmetries; decided by Z3: " + std::to_string(always) + " always well-shaped, " +
                    std::to_string(never) + " never, " + std::to_string(conditional) +
                    " iff a printed condition (a union of conjunctions of polynomial inequalities in A=a^2, B=b^2, "
                    "C=c^2; " + std::to_string(nonlinear) + " of them not linear); " + std::to_string(open.size()) +
                    " left open: " + (list.empty() ? "none" : list);
  if (!open.empty()) table_claim.check(false, [&] { return std::to_string(open.size()) + " classes open: " + list; });
}

Class_verdict verdict_of(const table::Entry& e) {
  Class_verdict v{e.verdict == table::Verdict::always ? "always" : e.verdict == table::Verdict::never ? "never" : "iff", {}, ""};
  for (const auto& k : e.condition) {
    v.condition.emplace_back();
    for (const table::Atom& a : k) {
      Inequality h{{}, a.strict};
      for (const table::Term& t : a.terms) h.p.terms[t.exponents] = mpq_class(t.coefficient);
      v.condition.back().push_back(h);
    }
  }
  return v;
}

namespace {

// Z3: the verdict is the face test's, both ways (K and not WS, WS and not K unsatisfiable).
bool proved_equivalent(Z3_encoding& z, const Class_verdict& v, z3::expr ws) {
  z3::expr k = to_z3(z, v);
  return prove(z, {}, !k || ws, query_timeout_ms).verdict == Verdict::proved &&
         prove(z, {}, !ws || k, query_timeout_ms).verdict == Verdict::proved;
}

}  // namespace

void check_exported(Z3_encoding& z, metree::proofs::Claim& exported, const std::vector<table::Entry>& derived,
                    const std::vector<std::string>& comments, const std::vector<table::Entry>& checked_in,
                    const std::function<std::vector<Face_triangle>(const table::Entry&)>& triangles, bool pruned,
                    const std::string& file) {
  exported.statement = "the checked-in table proofs/" + file + " (" + std::to_string(checked_in.size()) +
                       " entries, read by the tessellate property WellShapedTable.TessellationAgreesWithTheTable) "
                       "has the derived classes in order, and each entry is the derived one or proved equivalent "
                       "to the face test by Z3";
  auto write_derived = [&] {
    std::ofstream out(file);
    out << "// Generated by the proof programs (proofs/well_shaped_table.hpp); do not edit.\n";
    for (std::size_t i = 0; i < derived.size(); ++i) out << entry_source(derived[i], comments[i]);
    return "; the derived table is in " + file + " in the working directory";
  };
  exported.check(derived.size() == checked_in.size(), [&] {
    return std::to_string(derived.size()) + " classes derived, " + std::to_string(checked_in.size()) + " checked in" + write_derived();
  });
  for (std::size_t i = 0; i < std::min(derived.size(), checked_in.size()); ++i) {
    const table::Entry &d = derived[i], &c = checked_in[i];
    // Another Z3 may find another condition for the same set: then the checked-in one is proved instead.
    const bool same_class = std::string_view(d.element) == c.element && d.pattern == c.pattern;
    exported.check(d == c || (same_class && proved_equivalent(z, verdict_of(c), z.well_shaped(triangles(c), pruned))), [&] {
      char mask[16];
      std::snprintf(mask, sizeof mask, "0x%07x", c.pattern);
      return "checked-in entry " + std::to_string(i) + " (" + c.element + " " + mask + ") is " +
             (same_class ? "not equivalent to the face test" : "not the derived class " + comments[i]) + write_derived();
    });
  }
}

}  // namespace well_shaped
