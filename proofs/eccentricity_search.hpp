#pragma once
// proofs/eccentricity_search: the exact well-shaped set of one pattern class, found and proved. Shared by
// proofs/eccentricity (prisms, pyramids) and proofs/brick_table (bricks); proofs/eccentricity.md explains
// the search.
//
// Given the face triangles of a pattern (well_shaped_encoding.hpp: the Theorem 4 face test as a formula
// in the squared lengths A, B, C), `decide` returns "always", "never" or "iff K" with K a union of
// conjunctions of polynomial inequalities in A, B, C, each verdict proved by Z3 (both directions of the
// equivalence unsatisfiable), or "unresolved" with a reason.
#include <gmpxx.h>

#include <array>
#include <string>
#include <vector>

#include "well_shaped_encoding.hpp"

namespace well_shaped {

using Squares = std::array<mpq_class, 3>;

/// Every Z3 query of the search and of the table's checks.
inline constexpr unsigned query_timeout_ms = 60000;

/// A condition in disjunctive form: the well-shaped set is the union of the conjunctions.
using Condition = std::vector<std::vector<Inequality>>;

bool holds(const Inequality& h, const Squares& s);
bool holds(const std::vector<Inequality>& conjunction, const Squares& s);
bool holds(const Condition& d, const Squares& s);
z3::expr to_z3(Z3_encoding& z, const Condition& d);
/// "(... and ...) or (...)"; "p >= 0 and -p >= 0" prints as "p = 0".
std::string condition_string(const Condition& d);

struct Class_verdict {
  std::string kind;  ///< always, never, iff, unresolved
  Condition condition;
  std::string note;  ///< for unresolved: why
};

/// Decides one class: first with linear inequalities of a small menu (one conjunction, or two split by
/// a linear form), then, where that fails, with the class's own sign-changing forms as well (a deeper
/// decision tree on finer samples). `pruned`: Z3 gets the pruned emptiness conditions (bricks).
Class_verdict decide(Z3_encoding& z, const std::vector<Face_triangle>& triangles, bool pruned);

/// Whether the verdict holds at squared lengths s: true for always, the condition for iff.
bool verdict_holds(const Class_verdict& v, const Squares& s);
/// The same as a Z3 formula in A, B, C.
z3::expr to_z3(Z3_encoding& z, const Class_verdict& v);

}  // namespace well_shaped
