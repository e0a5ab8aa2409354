// The pattern table of cut cells (Section 4.2.2, Figure 13): unit tests worked out by hand and
// RapidCheck properties. Claim ids refer to proofs/patterns.md.
//
// Corners c = u + 2v + 4w of the unit cell:
//
//        6-----------7          w
//       /|          /|          |  v
//      4-----------5 |          | /
//      | |         | |          |/
//      | 2---------|-3          +------ u
//      |/          |/
//      0-----------1
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <bit>

#include "metree/geometry/cut_patterns.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/testing/generators.hpp"

using namespace metree::element;
using namespace metree::geometry;

namespace metree {
namespace {

// The atoms whose interior point satisfies `inside`.
template <class Predicate>
Atom_mask atoms_where(Predicate inside) {
  Atom_mask m = 0;
  for (int a = 0; a < atom_count(); ++a)
    if (inside(atom_interior_point(a))) m |= Atom_mask{1} << a;
  return m;
}

Convex_polytope unit_polytope(Element_type type, int orientation) {
  return polytope(Element{type, static_cast<std::uint8_t>(orientation), Lattice_box{{{0, 0, 0}}, {{1, 1, 1}}}});
}

int orientation(Element_type type, Corner_mask corners) {
  const auto o = orientation_of(type, corners);
  if (!o) throw std::logic_error("no such orientation");
  return *o;
}

// The image of a unit-cell point under a cube symmetry: x_i = t_{p(i)}, or 1 - t_{p(i)} when flipped.
Rational_point apply(Cube_symmetry s, const Rational_point& t) {
  Rational_point x;
  for (int i = 0; i < 3; ++i) {
    const Rational& ti = t[static_cast<std::size_t>(s.source_axis(i))];
    x[static_cast<std::size_t>(i)] = s.flips(i) ? Rational(1 - ti) : ti;
  }
  return x;
}

Atom_mask apply(Cube_symmetry s, Atom_mask m) {
  Atom_mask image = 0;
  for (int a = 0; a < atom_count(); ++a)
    if ((m >> a) & 1u) image |= Atom_mask{1} << atom_of(apply(s, atom_interior_point(a)));
  return image;
}

Cut_decomposition apply(Cube_symmetry s, const Cut_decomposition& d) {
  Cut_decomposition image;
  for (const auto& [type, o] : d) image.emplace_back(type, orientation(type, s.apply_to_corners(corner_mask(type, o))));
  std::sort(image.begin(), image.end());
  return image;
}

// "" when the pieces are pairwise interior-disjoint and their atom sets union to `atoms`.
std::string check_cover(const Cut_decomposition& pieces, Atom_mask atoms) {
  Atom_mask united = 0;
  Rational volume = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    united |= atom_mask(pieces[i].first, pieces[i].second);
    const Convex_polytope p = unit_polytope(pieces[i].first, pieces[i].second);
    volume += p.volume();
    for (std::size_t j = 0; j < i; ++j)
      if (p.intersection(unit_polytope(pieces[j].first, pieces[j].second)).volume() != 0)
        return "pieces " + std::to_string(j) + " and " + std::to_string(i) + " overlap";
  }
  if (united != atoms) return "the pieces' atoms are not the input";
  if (volume * atom_count() != std::popcount(atoms)) return "the pieces' volume is not the input's";
  return "";
}

rc::Gen<Cut_pattern> coverable_pattern() {
  const auto& table = coverable_patterns();
  return rc::gen::map(rc::gen::inRange<std::size_t>(0, table.size()), [&table](std::size_t i) { return table[i]; });
}

// ---------------------------------------------------------------------------------------------------
// By hand

// PAT-ATOMS: 24 tetrahedra of volume 1/24, one per (face, edge of the face).
TEST(CutPatterns, AtomsAreTwentyFourTetrahedra) {
  ASSERT_EQ(atom_count(), 24);
  EXPECT_EQ(full_atom_mask(), 0xFFFFFFu);
  for (int a = 0; a < atom_count(); ++a) {
    EXPECT_EQ(atom_vertices(a).size(), 4u);
    EXPECT_EQ(atom_polytope(a).volume(), make_rational(1, 24));
    EXPECT_EQ(atom_of(atom_interior_point(a)), a);
  }
  // Atom 0 is the lexicographically first: centre, the centre of face u = 0, the edge 0-4.
  const std::vector<Rational_point> first{{0, 0, 0}, {0, 0, 1}, {0, make_rational(1, 2), make_rational(1, 2)},
                                          {make_rational(1, 2), make_rational(1, 2), make_rational(1, 2)}};
  EXPECT_EQ(atom_vertices(0), first);
}

TEST(CutPatterns, AtomOfRefusesPointsOnPlanesOrOutside) {
  const Rational h = make_rational(1, 2), q = make_rational(1, 4);
  EXPECT_THROW(atom_of({q, q, h}), Input_error);                        // on u = v
  EXPECT_THROW(atom_of({q, make_rational(3, 4), h}), Input_error);      // on u + v = 1
  EXPECT_THROW(atom_of({0, q, make_rational(1, 8)}), Input_error);      // on the face u = 0
  EXPECT_THROW(atom_of({make_rational(3, 2), q, h}), Input_error);      // outside
  EXPECT_NO_THROW(atom_of({make_rational(1, 8), q, make_rational(5, 8)}));
}

// A shape covers 24, 12 or 8 atoms.
TEST(CutPatterns, ShapesAreUnionsOfAtoms) {
  EXPECT_EQ(atom_mask(Element_type::brick, 0), full_atom_mask());
  for (Element_type type : all_element_types)
    for (int o = 0; o < orientation_count(type); ++o)
      EXPECT_EQ(std::popcount(atom_mask(type, o)), type == Element_type::brick ? 24 : type == Element_type::prism ? 12 : 8);
  EXPECT_THROW(atom_mask(Element_type::prism, 12), Input_error);
}

// PAT-FIG13: the plane u = v cuts the cell into the prism v <= u (corners 0,1,3,4,5,7 = 0xBB, orientation 0)
// and the prism u <= v (corners 0,2,3,4,6,7 = 0xDD).
//
//      2-------3          seen from above (w): the diagonal 0-3 is the plane u = v
//      | u<=v /|
//      |    /  |
//      |  / v<=u
//      0-------1
TEST(CutPatterns, OneDiagonalPlaneGivesTwoPrisms) {
  const Atom_mask below = atoms_where([](const Rational_point& t) { return t[1] < t[0]; });
  const Atom_mask above = atoms_where([](const Rational_point& t) { return t[0] < t[1]; });
  EXPECT_EQ(below | above, full_atom_mask());
  EXPECT_EQ(below & above, 0u);
  ASSERT_TRUE(decompose(below));
  ASSERT_TRUE(decompose(above));
  EXPECT_EQ(*decompose(below), (Cut_decomposition{{Element_type::prism, 0}}));
  EXPECT_EQ(*decompose(above), (Cut_decomposition{{Element_type::prism, orientation(Element_type::prism, 0xDD)}}));
  EXPECT_EQ(atom_mask(Element_type::prism, 0), below);
}

// PAT-FIG13: the three pyramids with apex at corner 7 - bases w = 0 (corners 0,1,2,3 + 7 = 0x8F),
// v = 0 (0,1,4,5 + 7 = 0xB3) and u = 0 (0,2,4,6 + 7 = 0xD5) - tile the cell; any two of them are the
// decomposition of their union, the whole cell is one brick.
TEST(CutPatterns, ThreePyramidsWithACommonApex) {
  const int base_w = orientation(Element_type::pyramid, 0x8F), base_v = orientation(Element_type::pyramid, 0xB3),
            base_u = orientation(Element_type::pyramid, 0xD5);
  EXPECT_EQ(base_w, 0);
  const Atom_mask mw = atom_mask(Element_type::pyramid, base_w), mv = atom_mask(Element_type::pyramid, base_v),
                  mu = atom_mask(Element_type::pyramid, base_u);
  EXPECT_EQ(mw & mv, 0u);
  EXPECT_EQ(mw & mu, 0u);
  EXPECT_EQ(mv & mu, 0u);
  EXPECT_EQ(mw | mv | mu, full_atom_mask());
  auto pair = [](int a, int b) {
    return Cut_decomposition{{Element_type::pyramid, std::min(a, b)}, {Element_type::pyramid, std::max(a, b)}};
  };
  EXPECT_EQ(decompose(mw | mv), pair(base_w, base_v));
  EXPECT_EQ(decompose(mw | mu), pair(base_w, base_u));
  EXPECT_EQ(decompose(mu | mv), pair(base_u, base_v));
  EXPECT_EQ(decompose(full_atom_mask()), (Cut_decomposition{{Element_type::brick, 0}}));
  EXPECT_EQ(decompose(0), Cut_decomposition{});
}

// PAT-TETRA: the Kuhn simplex 0 <= w <= v <= u <= 1 (corners 0, 1, 3, 7; a rectangular tetrahedron,
// Fig. 4) is a union of 4 atoms but no macro-element cover: refused. So is a single atom.
TEST(CutPatterns, CornerTetrahedronIsRefused) {
  const Atom_mask kuhn = atoms_where([](const Rational_point& t) { return t[2] < t[1] && t[1] < t[0]; });
  EXPECT_EQ(std::popcount(kuhn), 4);
  EXPECT_FALSE(decompose(kuhn));
  EXPECT_FALSE(decompose(1));
  // The prism v <= u minus the Kuhn simplex is the pyramid v <= u, v <= w (base v = 0, apex corner 7):
  const Atom_mask rest = atom_mask(Element_type::prism, 0) & ~kuhn;
  ASSERT_TRUE(decompose(rest));
  EXPECT_EQ(decompose(rest)->size(), 1u);
  EXPECT_EQ(decompose(rest)->front().first, Element_type::pyramid);
  EXPECT_FALSE(decompose(1u << 24));  // bits beyond the atoms
}

// PAT-TIES: the cell minus the Kuhn simplex w <= v <= u is {u < v} or {v < w}: prism + pyramid in 2 ways,
// the prism u <= v (0xDD) with the pyramid v <= u, v <= w (base v = 0, apex 7; 0xB3), or the prism
// v <= w with the pyramid u <= v, w <= v (base v = 1, apex 0). The reflection (u, v, w) -> (1-w, 1-v, 1-u)
// fixes the simplex and swaps the two covers; the rule takes the smaller orientation numbers.
TEST(CutPatterns, CellMinusKuhnSimplexIsATie) {
  const Atom_mask kuhn = atoms_where([](const Rational_point& t) { return t[2] < t[1] && t[1] < t[0]; });
  const Atom_mask rest = full_atom_mask() & ~kuhn;
  const auto d = decompose(rest);
  ASSERT_TRUE(d);
  ASSERT_EQ(d->size(), 2u);
  EXPECT_EQ((*d)[0].first, Element_type::prism);
  EXPECT_EQ((*d)[1].first, Element_type::pyramid);
  EXPECT_EQ(check_cover(*d, rest), "");
  const auto p = std::find_if(coverable_patterns().begin(), coverable_patterns().end(),
                              [rest](const Cut_pattern& x) { return x.atoms == rest; });
  ASSERT_NE(p, coverable_patterns().end());
  EXPECT_EQ(p->cover_count, 2);
  EXPECT_EQ(p->best_cover_count, 2);
  // The other cover: the prism u <= v (corners 0,2,3,4,6,7) and the pyramid v <= u, v <= w.
  const Cut_decomposition first{{Element_type::prism, orientation(Element_type::prism, 0xDD)},
                                {Element_type::pyramid, orientation(Element_type::pyramid, 0xB3)}};
  EXPECT_EQ(check_cover(first, rest), "");
}

TEST(CutPatterns, ExplainListsEveryPattern) {
  const std::string text = explain_cut_patterns();
  EXPECT_NE(text.find(std::to_string(coverable_patterns().size()) + " coverable"), std::string::npos);
  EXPECT_NE(text.find("1 brick(s) + 0 prism(s) + 0 pyramid(s): 1 pattern(s)"), std::string::npos);
  EXPECT_NE(text.find("0xffffff = brick 0  (15 covers)"), std::string::npos);
  EXPECT_EQ(coverable_patterns().size(), 145u);
}

// ---------------------------------------------------------------------------------------------------
// Properties

// PAT-TABLE: a decomposition is an exact cover: pairwise interior-disjoint (intersection volume 0) and
// its atoms union to the input.
RC_GTEST_PROP(CutPatterns, DecompositionIsAnExactCover, ()) {
  const Cut_pattern p = *coverable_pattern();
  RC_CLASSIFY(p.pieces.size() == 1, "1 piece");
  RC_CLASSIFY(p.pieces.size() == 2, "2 pieces");
  RC_CLASSIFY(p.pieces.size() == 3, "3 pieces");
  const auto d = decompose(p.atoms);
  RC_ASSERT(d.has_value());
  RC_ASSERT(*d == p.pieces);
  RC_ASSERT(std::is_sorted(d->begin(), d->end()));
  RC_ASSERT(check_cover(*d, p.atoms) == "");
}

// PAT-SYM: decompose(s(mask)) = s(decompose(mask)) for a random cube symmetry s, for coverable masks and
// random (mostly uncoverable) ones. Where rules 1-2 leave a tie (best_cover_count 2, the cell minus a
// Kuhn simplex) only the type counts are invariant, and s(decompose(mask)) is another cover of s(mask).
RC_GTEST_PROP(CutPatterns, CommutesWithCubeSymmetries, ()) {
  const Cube_symmetry s = *testing::cube_symmetry();
  const bool pick_coverable = *rc::gen::arbitrary<bool>();
  const Atom_mask m = pick_coverable ? (*coverable_pattern()).atoms : *rc::gen::inRange<Atom_mask>(0, 1u << 24);
  const auto d = decompose(m);
  RC_CLASSIFY(d.has_value(), "coverable");
  const auto image = decompose(apply(s, m));
  RC_ASSERT(d.has_value() == image.has_value());
  if (!d || d->empty()) return;
  const auto it = std::find_if(coverable_patterns().begin(), coverable_patterns().end(),
                               [m](const Cut_pattern& p) { return p.atoms == m; });
  RC_ASSERT(it != coverable_patterns().end());
  RC_CLASSIFY(it->best_cover_count > 1, "tie");
  if (it->best_cover_count == 1) {
    RC_ASSERT(*image == apply(s, *d));
  } else {
    RC_ASSERT(check_cover(apply(s, *d), apply(s, m)) == "");
    auto types = [](const Cut_decomposition& x) {
      std::vector<Element_type> t;
      for (const auto& piece : x) t.push_back(piece.first);
      return t;
    };
    RC_ASSERT(types(*image) == types(*d));
  }
}

// PAT-REGION: when the complement of a coverable set is coverable, both decompositions together tile
// the cell.
RC_GTEST_PROP(CutPatterns, ComplementTogetherTilesTheCell, ()) {
  const Cut_pattern p = *coverable_pattern();
  const auto rest = decompose(full_atom_mask() & ~p.atoms);
  RC_CLASSIFY(rest.has_value(), "complement coverable");
  if (!rest) return;
  Cut_decomposition both = p.pieces;
  both.insert(both.end(), rest->begin(), rest->end());
  RC_ASSERT(check_cover(both, full_atom_mask()) == "");
}

// Atom sets from regions: any union of atoms given by random points lands in the atoms of those points.
RC_GTEST_PROP(CutPatterns, AtomOfFindsTheContainingAtom, ()) {
  const int a = *testing::uniform_in_range(0, 24);
  const auto& v = atom_vertices(a);
  // A random strictly positive convex combination of the vertices is strictly inside the atom.
  std::array<Rational, 4> weight;
  Rational total = 0;
  for (auto& x : weight) {
    x = *rc::gen::inRange(1, 1000);
    total += x;
  }
  Rational_point p{0, 0, 0};
  for (std::size_t k = 0; k < 4; ++k)
    for (std::size_t i = 0; i < 3; ++i) p[i] += weight[k] * v[k][i] / total;
  RC_ASSERT(atom_polytope(a).side_of(p) < 0);
  RC_ASSERT(atom_of(p) == a);
}

}  // namespace
}  // namespace metree
