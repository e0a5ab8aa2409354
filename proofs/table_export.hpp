#pragma once
// proofs/table_export: one element's classes decided by the search (eccentricity_search.hpp), printed,
// re-checked by brute force and exported to the plain-data table of well_shaped_table.hpp; and the check
// that the checked-in table files are what the proofs derive. Shared by proofs/eccentricity and
// proofs/brick_table.
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "claims.hpp"
#include "eccentricity_search.hpp"
#include "well_shaped_table.hpp"

namespace well_shaped {

/// The verdict as an entry of the exported table (well_shaped_table.hpp), and the entry as the C++ text
/// of the generated .inc files (one entry, with a comment line in the printed form).
metree::well_shaped_table::Entry table_entry(const std::string& element, Pattern representative,
                                             const Class_verdict& v);
std::string entry_source(const metree::well_shaped_table::Entry& entry, const std::string& comment);
/// The entry back as a verdict.
Class_verdict verdict_of(const metree::well_shaped_table::Entry& entry);

using Lengths = std::array<mpq_class, 3>;

struct Element_classes {
  std::string name;  ///< brick, prism, pyramid
  std::vector<Pattern> representatives;
  long patterns = 0;           ///< closed-face patterns in all classes
  std::size_t symmetries = 0;  ///< the element's symmetry group
  std::function<std::vector<Face_triangle>(Pattern)> triangles;
  bool pruned = false;
  std::function<std::string(Pattern)> id;
  /// The face test by brute force (not the polynomial formula), at rational edge lengths.
  std::function<bool(Pattern, const Lengths&)> brute_force;
};

/// Decides every class of `e` (a line each: `NAME class I ID: always|never|iff K`, or `open ...`), checks
/// each verdict against the brute force at 4 random rational lengths (`resampled`), states `table_claim`
/// (refuted when a class is left open), and appends the entries and their comment lines.
void decide_classes(Z3_encoding& z, const Element_classes& e, std::mt19937_64& rng, metree::proofs::Claim& table_claim,
                    metree::proofs::Claim& resampled, std::vector<metree::well_shaped_table::Entry>& entries,
                    std::vector<std::string>& comments);

/// `exported`: the checked-in entries are the derived classes, in order, each entry equal to the derived
/// one or proved equivalent to the face test by Z3 (`triangles` of the entry's class). On a failure the
/// derived file is written to `file` in the working directory, to be copied over proofs/`file` after review.
void check_exported(Z3_encoding& z, metree::proofs::Claim& exported, const std::vector<metree::well_shaped_table::Entry>& derived,
                    const std::vector<std::string>& comments,
                    const std::vector<metree::well_shaped_table::Entry>& checked_in,
                    const std::function<std::vector<Face_triangle>(const metree::well_shaped_table::Entry&)>& triangles,
                    bool pruned, const std::string& file);

}  // namespace well_shaped
