#pragma once
// Cut cuboids become macro-elements (Section 4.2.2, Figure 13 of the paper): the pattern table.
//
// After the tensor grid is closed, a region boundary face crosses a tensor cell only along one of the
// cell's six DIAGONAL PLANES: the planes through four cell corners that contain one axis direction. In
// the cell's unit coordinates (u, v, w) in [0,1]^3 they are, numbered 0..5,
//
//   0: u = v     1: u + v = 1     2: v = w     3: v + w = 1     4: u = w     5: u + w = 1
//
// (axis-aligned faces lie on cell faces; a face whose normal has three non-zero components is refused
// before this stage). Inside a cell every region is therefore a union of ATOMS, the cells of the
// arrangement of the six planes in the cube. There are 24 atoms, all congruent tetrahedra of volume
// 1/24: atom = conv(cell centre, the centre of one cell face, the two ends of one edge of that face),
// one for each (face, edge of the face) pair. proofs/patterns derives this (PAT-ATOMS).
//
// Each of the 37 macro-element shapes of a cell (1 brick, 12 prisms, 24 pyramids; element.hpp) is a
// union of atoms (24, 12 and 8 of them). A region's part of a cell, given as an atom set, is fitted by
// an exact cover with pairwise interior-disjoint shapes (decompose); a part that has none - e.g. the
// Kuhn simplex 0 <= w <= v <= u <= 1, a rectangular tetrahedron (Fig. 4) - must be refused by the
// fitter. Exactly 145 non-empty atom sets are coverable: the 37 shapes, 84 unions of two pyramids and
// 24 sets "cell minus a Kuhn simplex" (prism + pyramid); no cover has more than 3 pieces, so three
// regions meet in a cell only as three pyramids with a common apex. The table is derived once from the
// shapes' atom sets; proofs/patterns re-derives it by exact volumes and checks it against decompose()
// on all 2^24 atom sets (proofs/patterns.md).
//
// Every function is pure; the tables are built on first use in function-local statics (thread-safe,
// immutable afterwards).
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "metree/element/element.hpp"
#include "metree/kernel/polytope.hpp"

namespace metree::geometry {

/// A set of atoms of the unit cell: bit a for atom a (0 <= a < atom_count()).
using Atom_mask = std::uint32_t;

/// The number of diagonal planes of a cell.
inline constexpr int diagonal_plane_count = 6;
/// The number of atoms (checked against the computed arrangement when the table is built).
inline constexpr int cut_atom_count = 24;

/// Diagonal plane `plane` (0..5, numbered as above) as the half-space `normal . t <= offset` whose
/// boundary is the plane, in unit coordinates: 0: u - v <= 0, 1: u + v <= 1, 2: v - w <= 0,
/// 3: v + w <= 1, 4: u - w <= 0, 5: u + w <= 1.
/// \throws Input_error for a plane number out of range.
Half_space diagonal_plane(int plane);

/// The number of atoms of the unit cell: 24.
int atom_count();

/// The atom set of the whole cell (all atom_count() bits).
Atom_mask full_atom_mask();

/// Atom `atom` as a polytope: the unit cube and one side of each of the six diagonal planes.
/// Atoms are numbered by their sorted exact vertex lists, compared lexicographically (the stable order).
/// \throws Input_error for an atom number out of range.
const Convex_polytope& atom_polytope(int atom);
/// The vertices of atom `atom`, sorted lexicographically (4 points: a tetrahedron).
const std::vector<Rational_point>& atom_vertices(int atom);
/// A point strictly inside atom `atom` (the centroid of its vertices): classify it against a region to
/// find out whether the region contains the atom.
const Rational_point& atom_interior_point(int atom);
/// Bit k set iff atom `atom` lies on the side `normal . t >= offset` of diagonal plane k (and so on the
/// side `<=` when the bit is clear).
unsigned atom_sides(int atom);

/// The atom containing `point`, in unit cell coordinates.
/// \pre 0 < point_i < 1 for every i, and `point` lies on none of the six diagonal planes (callers pass
///      strictly interior points, such as centroids).
/// \throws Input_error naming the point when the precondition fails.
int atom_of(const Rational_point& point);

/// The atoms covered by the shape `type`, `orientation` in the unit cell: 24 for the brick, 12 for a
/// prism, 8 for a pyramid.
/// \throws Input_error for an orientation out of range.
Atom_mask atom_mask(element::Element_type type, int orientation);

/// The pieces of a decomposition, each (type, orientation in the cell), sorted by type (bricks, prisms,
/// pyramids) and then orientation.
using Cut_decomposition = std::vector<std::pair<element::Element_type, int>>;

/// An exact cover of `region_part` by pairwise interior-disjoint shapes among the 37, or nothing when
/// there is none (the fitter must refuse the cell). An empty atom set has the empty decomposition.
///
/// Among all covers the one chosen is the first by this deterministic rule:
///   1. fewest pieces;
///   2. then most bricks, then most prisms (bricks over prisms over pyramids);
///   3. then the smallest list of (type, orientation) pairs, sorted as above, in lexicographic order.
/// Uniqueness (proofs/patterns, PAT-COVERABLE, PAT-TIES): of the 145 coverable non-empty sets, 121 have
/// exactly one cover by fewest pieces, so rules 1-2 decide and the choice commutes with the 48 cube
/// symmetries (PAT-SYM). The other 24 are the cell minus one Kuhn simplex (a rectangular tetrahedron
/// 0 <= t_a <= t_b <= t_c <= 1 up to flips): each is prism + pyramid in exactly 2 ways, swapped by a
/// reflection that maps the set onto itself, so no tie-break can commute with every symmetry; rule 3
/// picks by orientation number (Cut_pattern::best_cover_count is 2 for them). Covers with more pieces
/// exist too: the whole cell is a brick, 2 prisms in 6 ways or 3 pyramids in 8 ways (Fig. 13).
/// A mask with bits at or above atom_count() is not coverable.
std::optional<Cut_decomposition> decompose(Atom_mask region_part);

/// One coverable atom set of the table.
struct Cut_pattern {
  Atom_mask atoms = 0;
  /// The decomposition chosen by the rule of decompose().
  Cut_decomposition pieces;
  /// The number of distinct exact covers of `atoms` by pairwise interior-disjoint shapes (any sizes).
  int cover_count = 0;
  /// The number of covers that rules 1 and 2 of decompose() cannot tell apart (1: the choice is
  /// canonical and commutes with the cube symmetries; 2 for the cell minus a Kuhn simplex).
  int best_cover_count = 0;
};

/// Every non-empty coverable atom set, sorted by `atoms`.
const std::vector<Cut_pattern>& coverable_patterns();

/// The coverable patterns grouped by the type counts of their decomposition (like Figure 13): per group
/// the number of patterns and then one line per pattern with its atom set (hexadecimal), its pieces and
/// the number of covers; first the atoms and the six planes.
std::string explain_cut_patterns();

}  // namespace metree::geometry
