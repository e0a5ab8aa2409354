// proofs/patterns: an exhaustive exact derivation of the pattern table of cut cells (Section 4.2.2,
// Figure 13 of the paper) and a check of metree's table (include/metree/geometry/cut_patterns.hpp)
// against it. proofs/patterns.md explains every claim and why the unit cell suffices.
//
// The derivation uses only the kernel's Convex_polytope (exact vertices and volumes) and the
// first-principles shapes and symmetries of proofs/closure_derivation: the diagonal planes are found
// among the planes through four cube corners, the atoms are the cells of their arrangement, a shape's
// atoms are those it meets in the atom's full volume, and covers are families of shapes whose pairwise
// intersections have zero volume. The library's table is built differently (by interior points and bit
// masks) and only read here, through its public functions. Output: the derived table, then one line per
// claim "proved ID: statement [n checks]" or "refuted ID: counterexample", then "N proved, M refuted";
// exit status 1 when anything is refuted.
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <exception>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "claims.hpp"
#include "closure_derivation.hpp"
#include "metree/element/element.hpp"
#include "metree/geometry/cut_patterns.hpp"
#include "metree/kernel/vector.hpp"

using namespace metree::element;
using namespace metree::geometry;

namespace {

using namespace closure;
using Mask = std::uint32_t;

// Claims are kept in proofs/claims.hpp (the convention of proofs/closure).
using metree::cross;
using metree::dot;
using metree::proofs::Claim;
using metree::proofs::claim;
using metree::subtract;

std::string hex(Mask m) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (int k = 5; k >= 0; --k) s += digits[(m >> (4 * k)) & 15u];
  return "0x" + s;
}

Rational_point corner_point(int c) { return {Rational(c & 1), Rational((c >> 1) & 1), Rational((c >> 2) & 1)}; }


// ---------------------------------------------------------------------------------------------------
// The derivation

struct Plane {
  Half_space h;       // normal . t <= offset, normal with coprime integer entries, first non-zero positive
  unsigned corners;   // the corners on it
};

struct Atom {
  Convex_polytope polytope;
  Vertex_set vertices;
  Rational volume;
};

// A cover: shape indices (into Derivation::shapes), increasing.
using Family = std::vector<int>;

struct Derivation {
  Catalogue catalogue;
  std::vector<const Shape*> shapes;   // the 37: brick, prisms, pyramids
  std::vector<Plane> corner_planes;   // every plane through 4 or more cube corners
  std::vector<Plane> diagonal;        // those that are not cube faces and contain an axis direction
  std::vector<Atom> atoms;            // sorted by vertex set
  Rational cell_volume;               // the sum of the atoms' volumes
  std::vector<Mask> shape_atoms;      // bit a: the shape meets atom a in the atom's whole volume
  std::vector<std::string> not_union; // shapes that meet an atom in part of it
  std::vector<std::vector<bool>> disjoint;  // pairwise intersection of zero volume
  std::map<Mask, std::vector<Family>> covers;
  std::vector<std::vector<int>> symmetry_atoms;   // [s][a]: the image of atom a under symmetry s
  std::vector<std::vector<int>> symmetry_shapes;  // [s][k]: the image of shape k
};

// The plane through three non-collinear points, normalised (integer coordinates: corners only).
Half_space plane_through(const Rational_point& a, const Rational_point& b, const Rational_point& c) {
  auto n = cross(subtract(b, a), subtract(c, a));
  for (int k = 0; k < 3; ++k)
    if (n[static_cast<std::size_t>(k)] != 0) {
      const Rational scale = n[static_cast<std::size_t>(k)] > 0 ? Rational(1) : Rational(-1);
      // corners give entries in {-1,0,1} up to a common factor: divide by the largest magnitude
      Rational largest = 0;
      for (const auto& x : n) largest = std::max(largest, Rational(abs(x)));
      for (auto& x : n) x = x * scale / largest;
      break;
    }
  return {n, dot(n, a)};
}

std::vector<Plane> derive_corner_planes() {
  std::vector<Plane> planes;
  for (int a = 0; a < 8; ++a)
    for (int b = a + 1; b < 8; ++b)
      for (int c = b + 1; c < 8; ++c) {
        const auto pa = corner_point(a), pb = corner_point(b), pc = corner_point(c);
        if (metree::affine_dimension(std::vector<Rational_point>{pa, pb, pc}) != 2) continue;
        const Half_space h = plane_through(pa, pb, pc);
        unsigned on = 0;
        for (int k = 0; k < 8; ++k)
          if (dot(h.normal, corner_point(k)) == h.offset) on |= 1u << k;
        if (std::popcount(on) < 4) continue;
        if (std::any_of(planes.begin(), planes.end(), [&](const Plane& p) { return p.corners == on; })) continue;
        planes.push_back({h, on});
      }
  return planes;
}

Half_space flipped(Half_space h) {
  for (auto& x : h.normal) x = -x;
  h.offset = -h.offset;
  return h;
}

int shape_of_vertices(const Derivation& d, const Vertex_set& v) {
  for (std::size_t k = 0; k < d.shapes.size(); ++k)
    if (d.shapes[k]->vertices == v) return static_cast<int>(k);
  return -1;
}

void collect(const Derivation& d, std::size_t next, Family& family, Rational volume,
             std::map<Mask, std::vector<Family>>& covers) {
  for (std::size_t k = next; k < d.shapes.size(); ++k) {
    bool ok = true;
    for (int j : family) ok = ok && d.disjoint[static_cast<std::size_t>(j)][k];
    const Rational total = volume + d.shapes[k]->volume;
    if (!ok || total > d.cell_volume) continue;
    family.push_back(static_cast<int>(k));
    Mask united = 0;
    for (int j : family) united |= d.shape_atoms[static_cast<std::size_t>(j)];
    // Pairwise zero-volume overlaps: the family covers its union exactly iff the volumes add up to the
    // union's volume (the atoms' volumes, each atom lying in the union).
    Rational union_volume = 0;
    for (int a = 0; a < static_cast<int>(d.atoms.size()); ++a)
      if ((united >> a) & 1u) union_volume += d.atoms[static_cast<std::size_t>(a)].volume;
    if (union_volume == total) covers[united].push_back(family);
    collect(d, k + 1, family, total, covers);
    family.pop_back();
  }
}

Derivation derive() {
  Derivation d;
  d.catalogue = build_catalogue();
  d.shapes = d.catalogue.all();
  d.corner_planes = derive_corner_planes();
  for (const Plane& p : d.corner_planes) {
    const int zeros = static_cast<int>(std::count(p.h.normal.begin(), p.h.normal.end(), Rational(0)));
    if (zeros == 1) d.diagonal.push_back(p);
  }
  // The arrangement of the diagonal planes in the cube.
  const Convex_polytope cube = Convex_polytope::box({0, 0, 0}, {1, 1, 1});
  for (unsigned sides = 0; sides < (1u << d.diagonal.size()); ++sides) {
    std::vector<Half_space> h;
    for (std::size_t k = 0; k < d.diagonal.size(); ++k)
      h.push_back((sides >> k) & 1u ? flipped(d.diagonal[k].h) : d.diagonal[k].h);
    Atom a;
    a.polytope = cube.intersection(Convex_polytope(std::move(h)));
    a.volume = a.polytope.volume();
    if (a.volume == 0) continue;
    a.vertices = a.polytope.vertices();
    d.atoms.push_back(std::move(a));
  }
  std::sort(d.atoms.begin(), d.atoms.end(), [](const Atom& x, const Atom& y) { return x.vertices < y.vertices; });
  d.cell_volume = 0;
  for (const Atom& a : d.atoms) d.cell_volume += a.volume;
  // The atoms of each shape, by volume.
  for (const Shape* s : d.shapes) {
    Mask m = 0;
    for (std::size_t a = 0; a < d.atoms.size(); ++a) {
      const Rational v = s->polytope.intersection(d.atoms[a].polytope).volume();
      if (v == d.atoms[a].volume)
        m |= Mask{1} << a;
      else if (v != 0)
        d.not_union.push_back(describe(*s) + " meets atom " + std::to_string(a) + " in volume " + to_string(v));
    }
    d.shape_atoms.push_back(m);
  }
  const std::size_t n = d.shapes.size();
  d.disjoint.assign(n, std::vector<bool>(n, false));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      d.disjoint[i][j] = d.disjoint[j][i] = d.shapes[i]->polytope.intersection(d.shapes[j]->polytope).volume() == 0;
  Family family;
  collect(d, 0, family, 0, d.covers);
  // The symmetries acting on atoms and shapes, by vertex sets.
  for (const Symmetry& s : d.catalogue.symmetries) {
    std::vector<int> atom_image, shape_image;
    for (const Atom& a : d.atoms) {
      const Vertex_set v = s.apply(a.vertices);
      int found = -1;
      for (std::size_t b = 0; b < d.atoms.size(); ++b)
        if (d.atoms[b].vertices == v) found = static_cast<int>(b);
      atom_image.push_back(found);
    }
    for (const Shape* shape : d.shapes) shape_image.push_back(shape_of_vertices(d, s.apply(shape->vertices)));
    d.symmetry_atoms.push_back(atom_image);
    d.symmetry_shapes.push_back(shape_image);
  }
  return d;
}

Mask apply_to_atoms(const Derivation& d, std::size_t s, Mask m) {
  Mask image = 0;
  for (std::size_t a = 0; a < d.atoms.size(); ++a)
    if ((m >> a) & 1u) image |= Mask{1} << d.symmetry_atoms[s][a];
  return image;
}

Family apply_to_family(const Derivation& d, std::size_t s, const Family& f) {
  Family image;
  for (int k : f) image.push_back(d.symmetry_shapes[s][static_cast<std::size_t>(k)]);
  std::sort(image.begin(), image.end());
  return image;
}

// ---------------------------------------------------------------------------------------------------
// Library names: a derived shape is named by the library's (type, orientation) of its corner set.

using Named = std::pair<metree::element::Element_type, int>;

Named library_name(const Shape& s) {
  unsigned corners = 0;
  for (const auto& p : s.vertices) {
    int c = 0;
    for (int i = 0; i < 3; ++i)
      if (p[static_cast<std::size_t>(i)] == 1) c |= 1 << i;
    corners |= 1u << c;
  }
  const auto e = metree::element::element_of_corners(static_cast<metree::element::Corner_mask>(corners));
  if (!e) return {metree::element::Element_type::brick, -1};
  return *e;
}

metree::geometry::Cut_decomposition named(const Derivation& d, const Family& f) {
  metree::geometry::Cut_decomposition out;
  for (int k : f) out.push_back(library_name(*d.shapes[static_cast<std::size_t>(k)]));
  std::sort(out.begin(), out.end());
  return out;
}

std::string describe(const metree::geometry::Cut_decomposition& pieces) {
  if (pieces.empty()) return "nothing";
  std::string s;
  for (const auto& [type, o] : pieces) s += (s.empty() ? "" : " + ") + std::string(metree::element::to_string(type)) + " " + std::to_string(o);
  return s;
}

std::array<int, 3> type_counts(const Derivation& d, const Family& f) {
  std::array<int, 3> n{0, 0, 0};
  for (int k : f) ++n[slot(d.shapes[static_cast<std::size_t>(k)]->kind)];
  return n;
}

// The rule of decompose(), applied to the derived covers in library names: fewest pieces, most bricks,
// most prisms, then the lexicographically smallest sorted (type, orientation) list.
auto coarse_key(const Derivation& d, const Family& f) {
  const auto n = type_counts(d, f);
  return std::make_tuple(f.size(), -n[0], -n[1]);
}

struct Choice {
  metree::geometry::Cut_decomposition pieces;
  int best_count = 0;  // covers equal to the chosen one under the coarse key
};

Choice choose(const Derivation& d, const std::vector<Family>& list) {
  const Family* best = nullptr;
  for (const Family& f : list)
    if (best == nullptr || std::make_tuple(coarse_key(d, f), named(d, f)) < std::make_tuple(coarse_key(d, *best), named(d, *best)))
      best = &f;
  Choice c;
  c.pieces = named(d, *best);
  for (const Family& f : list) c.best_count += coarse_key(d, f) == coarse_key(d, *best) ? 1 : 0;
  return c;
}

std::string census_string(const std::array<int, 3>& n) {
  std::string s;
  const char* names[3] = {"brick", "prism", "pyramid"};
  for (std::size_t k = 0; k < 3; ++k)
    if (n[k] > 0) s += (s.empty() ? "" : " + ") + std::to_string(n[k]) + " " + names[k] + (n[k] > 1 ? "s" : "");
  return s;
}

// ---------------------------------------------------------------------------------------------------
// Output of the derived table

void print_table(const Derivation& d) {
  std::cout << "Derived pattern table of a cut cell (unit cube, corners c = u + 2v + 4w)\n\n";
  std::cout << "Diagonal planes (through 4 corners, containing one axis direction):\n";
  for (const Plane& p : d.diagonal) std::cout << "  " << inequality(p.h, "uvw") << "  (boundary: the plane)\n";
  std::cout << "\nAtoms (" << d.atoms.size() << ", bit a of an atom set):\n";
  for (std::size_t a = 0; a < d.atoms.size(); ++a)
    std::cout << "  " << a << ": " << to_string(d.atoms[a].vertices) << " volume " << to_string(d.atoms[a].volume) << "\n";
  std::cout << "\nShapes and their atoms:\n";
  for (std::size_t k = 0; k < d.shapes.size(); ++k) {
    const auto name = library_name(*d.shapes[k]);
    std::cout << "  " << metree::element::to_string(name.first) << " " << name.second << " " << formula(*d.shapes[k], "uvw")
              << ": " << hex(d.shape_atoms[k]) << " (" << std::popcount(d.shape_atoms[k]) << " atoms)\n";
  }
  std::map<std::array<int, 3>, std::vector<Mask>> groups;
  for (const auto& [mask, list] : d.covers) {
    const auto best = choose(d, list);
    std::array<int, 3> n{0, 0, 0};
    for (const auto& piece : best.pieces) ++n[static_cast<std::size_t>(piece.first)];
    groups[n].push_back(mask);
  }
  std::cout << "\nCoverable atom sets (" << d.covers.size() << "), grouped by the chosen decomposition; every cover listed:\n";
  for (auto it = groups.rbegin(); it != groups.rend(); ++it) {
    std::cout << "  " << census_string(it->first) << ": " << it->second.size() << (it->second.size() == 1 ? " set\n" : " sets\n");
    for (Mask m : it->second) {
      const auto& list = d.covers.at(m);
      std::cout << "    " << hex(m) << " -> " << describe(choose(d, list).pieces);
      if (list.size() > 1) {
        std::cout << "   covers:";
        for (const Family& f : list) std::cout << " [" << describe(named(d, f)) << "]";
      }
      std::cout << "\n";
    }
  }
  std::cout << "\n";
}

// ---------------------------------------------------------------------------------------------------
// The claims

// The vertex set with roles: centre, face centres, corners.
bool is_centre_face_edge(const Vertex_set& v) {
  const Rational h(1, 2);
  if (v.size() != 4) return false;
  int centres = 0, face_centres = 0;
  std::vector<Rational_point> corners;
  Rational_point face{0, 0, 0};
  for (const auto& p : v) {
    const int halves = static_cast<int>(std::count(p.begin(), p.end(), h));
    if (halves == 3) ++centres;
    else if (halves == 2) {
      ++face_centres;
      face = p;
    } else if (halves == 0) corners.push_back(p);
  }
  if (centres != 1 || face_centres != 1 || corners.size() != 2) return false;
  // the two corners: an edge (differ in one coordinate) of the face (share the face's fixed coordinate)
  int differ = 0;
  for (std::size_t i = 0; i < 3; ++i) differ += corners[0][i] != corners[1][i] ? 1 : 0;
  std::size_t fixed = 0;
  while (face[fixed] == h) ++fixed;
  return differ == 1 && corners[0][fixed] == face[fixed] && corners[1][fixed] == face[fixed];
}

void prove_atoms(const Derivation& d) {
  {
    auto& c = claim("PAT-PLANES", "exactly 12 planes pass through 4 cube corners: the 6 faces and the 6 diagonal planes u=v, u+v=1, v=w, v+w=1, u=w, u+w=1 (normal with exactly one zero component); none has a normal with three non-zero components");
    c.check(d.corner_planes.size() == 12, [&] { return std::to_string(d.corner_planes.size()) + " planes"; });
    int faces = 0;
    for (const Plane& p : d.corner_planes) {
      const auto zeros = std::count(p.h.normal.begin(), p.h.normal.end(), Rational(0));
      faces += zeros == 2 ? 1 : 0;
      c.check(zeros == 1 || zeros == 2, [&] { return "plane " + inequality(p.h, "uvw"); });
    }
    c.check(faces == 6 && d.diagonal.size() == 6, [&] { return std::to_string(faces) + " faces"; });
    for (int k = 0; k < 6; ++k) {
      const Half_space lib = metree::geometry::diagonal_plane(k);
      const bool found = std::any_of(d.diagonal.begin(), d.diagonal.end(), [&](const Plane& p) {
        return (p.h.normal == lib.normal && p.h.offset == lib.offset) ||
               (flipped(p.h).normal == lib.normal && flipped(p.h).offset == lib.offset);
      });
      c.check(found, [&] { return "library plane " + std::to_string(k) + " " + inequality(lib, "uvw") + " not derived"; });
    }
  }
  {
    auto& c = claim("PAT-ATOMS", "the 6 diagonal planes cut the cell into 24 atoms (24 of the 64 side choices have positive volume), each a tetrahedron conv(cell centre, the centre of one face, one edge of that face) of volume 1/24, one per (face, edge of the face); they sum to volume 1 and meet pairwise in zero volume");
    c.check(d.atoms.size() == 24, [&] { return std::to_string(d.atoms.size()) + " atoms"; });
    c.check(d.cell_volume == 1, [&] { return "total volume " + to_string(d.cell_volume); });
    std::set<Vertex_set> distinct;
    for (std::size_t a = 0; a < d.atoms.size(); ++a) {
      c.check(d.atoms[a].volume == Rational(1, 24) && is_centre_face_edge(d.atoms[a].vertices),
              [&] { return "atom " + to_string(d.atoms[a].vertices) + " volume " + to_string(d.atoms[a].volume); });
      distinct.insert(d.atoms[a].vertices);
      for (std::size_t b = a + 1; b < d.atoms.size(); ++b)
        c.check(d.atoms[a].polytope.intersection(d.atoms[b].polytope).volume() == 0,
                [&] { return "atoms " + std::to_string(a) + " and " + std::to_string(b) + " overlap"; });
    }
    c.check(distinct.size() == 24, [&] { return "atoms repeat"; });
  }
  {
    auto& c = claim("PAT-LIB-ATOMS", "the library has the same 24 atoms in the same order: atom_count() = 24, atom_vertices(a) is derived atom a, atom_interior_point(a) is strictly inside it and atom_of gives a back");
    c.check(metree::geometry::atom_count() == static_cast<int>(d.atoms.size()), [&] { return "atom_count() = " + std::to_string(metree::geometry::atom_count()); });
    for (int a = 0; a < std::min<int>(metree::geometry::atom_count(), static_cast<int>(d.atoms.size())); ++a) {
      const auto& atom = d.atoms[static_cast<std::size_t>(a)];
      c.check(metree::geometry::atom_vertices(a) == atom.vertices, [&] { return "library atom " + std::to_string(a) + " is " + to_string(metree::geometry::atom_vertices(a)); });
      c.check(atom.polytope.side_of(metree::geometry::atom_interior_point(a)) < 0, [&] { return "interior point of atom " + std::to_string(a); });
      c.check(metree::geometry::atom_of(metree::geometry::atom_interior_point(a)) == a, [&] { return "atom_of of atom " + std::to_string(a); });
    }
  }
}

void prove_shapes(const Derivation& d) {
  auto& c = claim("PAT-SHAPES", "each of the 37 shapes is a union of atoms (it meets every atom in volume 0 or in the atom's volume): the brick of all 24, each prism of 12, each pyramid of 8; the 37 atom sets are distinct, two shapes are interior-disjoint iff their atom sets are disjoint, and the library's atom_mask(type, orientation) is the derived set");
  c.check(d.shapes.size() == 37, [&] { return std::to_string(d.shapes.size()) + " shapes"; });
  c.check(d.not_union.empty(), [&] { return d.not_union.front(); });
  std::set<Mask> distinct(d.shape_atoms.begin(), d.shape_atoms.end());
  c.check(distinct.size() == d.shapes.size(), [&] { return "two shapes have the same atoms"; });
  for (std::size_t k = 0; k < d.shapes.size(); ++k) {
    const Shape& s = *d.shapes[k];
    const int expected = s.kind == Kind::brick ? 24 : s.kind == Kind::prism ? 12 : 8;
    c.check(std::popcount(d.shape_atoms[k]) == expected, [&] { return describe(s) + " has " + std::to_string(std::popcount(d.shape_atoms[k])) + " atoms"; });
    const Named n = library_name(s);
    c.check(n.second >= 0 && slot(s.kind) == static_cast<std::size_t>(n.first), [&] { return describe(s) + " has no library name of its kind"; });
    if (n.second >= 0)
      c.check(metree::geometry::atom_mask(n.first, n.second) == d.shape_atoms[k], [&] {
        return describe(s) + ": library atom_mask " + hex(metree::geometry::atom_mask(n.first, n.second)) + ", derived " + hex(d.shape_atoms[k]);
      });
    for (std::size_t j = 0; j < d.shapes.size(); ++j)
      if (j != k)
        c.check(d.disjoint[k][j] == ((d.shape_atoms[k] & d.shape_atoms[j]) == 0), [&] { return describe(s) + " vs " + describe(*d.shapes[j]); });
  }
}

// Expected census of the covers, stated in the claim: chosen type counts -> (sets, covers per set).
void prove_covers(const Derivation& d) {
  auto& c = claim("PAT-COVERABLE", "exactly 145 non-empty atom sets have an exact cover by interior-disjoint shapes: the cell (15 covers: 1 brick, 2 prisms in 6 ways, 3 pyramids in 8 ways), the 12 prisms and 24 pyramids (1 cover each), 84 unions of two pyramids (1 cover each) and 24 sets of 20 atoms (prism + pyramid in 2 ways each); no cover has 4 or more pieces");
  std::map<std::array<int, 3>, int> sets;
  long covers_total = 0;
  for (const auto& [mask, list] : d.covers) {
    const auto best = choose(d, list);
    std::array<int, 3> n{0, 0, 0};
    for (const auto& piece : best.pieces) ++n[static_cast<std::size_t>(piece.first)];
    ++sets[n];
    covers_total += static_cast<long>(list.size());
    const std::size_t expected_covers = n == std::array<int, 3>{1, 0, 0} ? 15 : n == std::array<int, 3>{0, 1, 1} ? 2 : 1;
    c.check(list.size() == expected_covers, [&] { return hex(mask) + " has " + std::to_string(list.size()) + " covers"; });
    for (const Family& f : list) c.check(f.size() <= 3, [&] { return hex(mask) + " has a cover with " + std::to_string(f.size()) + " pieces"; });
    if (n == std::array<int, 3>{1, 0, 0}) {
      std::map<std::array<int, 3>, int> kinds;
      for (const Family& f : list) ++kinds[type_counts(d, f)];
      c.check(kinds == std::map<std::array<int, 3>, int>{{{1, 0, 0}, 1}, {{0, 2, 0}, 6}, {{0, 0, 3}, 8}},
              [&] { return "the covers of the cell are not 1 brick, 6 prism pairs, 8 pyramid triples"; });
    }
  }
  c.check(d.covers.size() == 145, [&] { return std::to_string(d.covers.size()) + " coverable sets"; });
  const std::map<std::array<int, 3>, int> expected{{{1, 0, 0}, 1}, {{0, 1, 0}, 12}, {{0, 0, 1}, 24}, {{0, 1, 1}, 24}, {{0, 0, 2}, 84}};
  c.check(sets == expected, [&] {
    std::string s = "census:";
    for (const auto& [n, k] : sets) s += " " + census_string(n) + " x" + std::to_string(k);
    return s;
  });
  c.check(covers_total == 1 * 15 + 12 + 24 + 84 + 24 * 2, [&] { return std::to_string(covers_total) + " covers"; });
}

// The Kuhn simplices among the corner tetrahedra (their atom sets), derived by volume.
std::vector<std::pair<std::vector<int>, Mask>> atom_tetrahedra(const Derivation& d, std::vector<std::vector<int>>& others) {
  std::vector<std::pair<std::vector<int>, Mask>> unions;
  for (int a = 0; a < 8; ++a)
    for (int b = a + 1; b < 8; ++b)
      for (int e = b + 1; e < 8; ++e)
        for (int f = e + 1; f < 8; ++f) {
          const std::vector<int> corners{a, b, e, f};
          std::vector<Rational_point> pts;
          for (int k : corners) pts.push_back(corner_point(k));
          if (metree::affine_dimension(pts) != 3) continue;
          // The tetrahedron as half-spaces: each face plane, oriented away from the fourth vertex.
          std::vector<Half_space> h;
          for (int skip = 0; skip < 4; ++skip) {
            std::vector<Rational_point> face;
            for (int k = 0; k < 4; ++k)
              if (k != skip) face.push_back(pts[static_cast<std::size_t>(k)]);
            Half_space plane = plane_through(face[0], face[1], face[2]);
            if (dot(plane.normal, pts[static_cast<std::size_t>(skip)]) > plane.offset) plane = flipped(plane);
            h.push_back(plane);
          }
          const Convex_polytope t(h);
          Mask m = 0;
          bool is_union = true;
          for (std::size_t i = 0; i < d.atoms.size(); ++i) {
            const Rational v = t.intersection(d.atoms[i].polytope).volume();
            if (v == d.atoms[i].volume) m |= Mask{1} << i;
            else if (v != 0) is_union = false;
          }
          if (is_union) unions.push_back({corners, m});
          else others.push_back(corners);
        }
  return unions;
}

// A path of three edges along three different axes.
bool is_kuhn_path(const std::vector<int>& corners) {
  // corners sorted; a Kuhn simplex is {c, c^e1, c^e1^e2, c^e1^e2^e3} for a corner c and distinct axis bits:
  for (int c : corners)
    for (int p = 0; p < 6; ++p) {
      static const int order[6][3] = {{1, 2, 4}, {1, 4, 2}, {2, 1, 4}, {2, 4, 1}, {4, 1, 2}, {4, 2, 1}};
      std::vector<int> path{c, c ^ order[p][0], c ^ order[p][0] ^ order[p][1], c ^ 7};
      std::sort(path.begin(), path.end());
      if (path == corners) return true;
    }
  return false;
}

void prove_fig13_and_tetra(const Derivation& d) {
  const Mask full = (Mask{1} << d.atoms.size()) - 1;
  {
    auto& c = claim("PAT-FIG13", "Figure 13: each side of each diagonal plane is exactly one prism (decompose gives that prism alone), so the cell cut by one plane is 2 prisms, the 6 ways of covering the cell by 2 prisms; the three pyramids with a common apex corner tile the cell, for all 8 corners, and these are all 8 covers by 3 pyramids; decompose(cell) is the brick");
    int pairs = 0, triples = 0;
    for (const Plane& p : d.diagonal) {
      Mask below = 0;
      for (std::size_t a = 0; a < d.atoms.size(); ++a) {
        Rational_point centre{0, 0, 0};
        for (const auto& v : d.atoms[a].vertices)
          for (std::size_t i = 0; i < 3; ++i) centre[i] += v[i] / 4;
        if (dot(p.h.normal, centre) < p.h.offset) below |= Mask{1} << a;
      }
      for (Mask side : {below, Mask(full & ~below)}) {
        const auto it = std::find(d.shape_atoms.begin(), d.shape_atoms.end(), side);
        c.check(it != d.shape_atoms.end() && d.shapes[static_cast<std::size_t>(it - d.shape_atoms.begin())]->kind == Kind::prism,
                [&] { return "a side of " + inequality(p.h, "uvw") + " is no prism"; });
        const auto lib = metree::geometry::decompose(side);
        c.check(lib && lib->size() == 1 && lib->front().first == metree::element::Element_type::prism &&
                    metree::geometry::atom_mask(lib->front().first, lib->front().second) == side,
                [&] { return "decompose of a side of " + inequality(p.h, "uvw") + " is " + (lib ? describe(*lib) : "refused"); });
      }
    }
    for (const Family& f : d.covers.at(full)) {
      const auto n = type_counts(d, f);
      pairs += n == std::array<int, 3>{0, 2, 0} ? 1 : 0;
      if (n != std::array<int, 3>{0, 0, 3}) continue;
      ++triples;
      // a common corner of the three pyramids that lies on no base (the base is a cube face)
      std::vector<int> common;
      for (int corner = 0; corner < 8; ++corner) {
        bool in_all = true;
        for (int k : f) {
          const auto& v = d.shapes[static_cast<std::size_t>(k)]->vertices;
          in_all = in_all && std::find(v.begin(), v.end(), corner_point(corner)) != v.end();
        }
        if (in_all) common.push_back(corner);
      }
      // the pyramids share the apex and the diagonal from it: exactly 2 common corners, c and 7 - c
      c.check(common.size() == 2 && common[0] + common[1] == 7, [&] { return "3-pyramid cover " + describe(named(d, f)) + " has no common apex"; });
    }
    c.check(pairs == 6 && triples == 8, [&] { return std::to_string(pairs) + " prism pairs, " + std::to_string(triples) + " pyramid triples"; });
    // every corner is the apex of exactly one 3-pyramid cover
    for (int corner = 0; corner < 8; ++corner) {
      Family apexed;
      for (std::size_t k = 0; k < d.shapes.size(); ++k) {
        const Shape& s = *d.shapes[k];
        if (s.kind != Kind::pyramid) continue;
        // apex: the vertex not on the base; the base is the 4 vertices on one cube face
        for (const auto& apex : s.vertices) {
          if (apex != corner_point(corner)) continue;
          std::size_t fixed_axis = 3;
          for (std::size_t i = 0; i < 3; ++i) {
            int same = 0;
            for (const auto& v : s.vertices) same += (v != apex && v[i] != apex[i]) ? 1 : 0;
            if (same == 4) fixed_axis = i;
          }
          if (fixed_axis < 3) apexed.push_back(static_cast<int>(k));
        }
      }
      Mask united = 0;
      for (int k : apexed) united |= d.shape_atoms[static_cast<std::size_t>(k)];
      c.check(apexed.size() == 3 && std::find(d.covers.at(full).begin(), d.covers.at(full).end(), apexed) != d.covers.at(full).end(),
              [&] { return "the pyramids with apex corner " + std::to_string(corner) + " do not tile the cell"; });
    }
    const auto lib = metree::geometry::decompose(full);
    c.check(lib && *lib == metree::geometry::Cut_decomposition{{metree::element::Element_type::brick, 0}}, [&] { return "decompose(cell) = " + (lib ? describe(*lib) : "refused"); });
  }
  {
    auto& c = claim("PAT-TETRA", "of the 58 tetrahedra on cube corners exactly 24 are unions of atoms (4 each): the Kuhn simplices 0 <= t_a <= t_b <= t_c <= 1 up to flips (the path of three edges along the three axes, e.g. corners 0,1,3,7), and none of them is coverable (derived and decompose() refuses); the other 34 - among them the corner tetrahedron conv(0,1,2,4) of Fig. 4 with its face u+v+w=1 - are no unions of atoms; a single atom is refused too");
    std::vector<std::vector<int>> others;
    const auto unions = atom_tetrahedra(d, others);
    c.check(unions.size() + others.size() == 58, [&] { return std::to_string(unions.size() + others.size()) + " tetrahedra"; });
    c.check(unions.size() == 24, [&] { return std::to_string(unions.size()) + " unions of atoms"; });
    for (const auto& [corners, m] : unions) {
      const std::string name = "conv(" + std::to_string(corners[0]) + "," + std::to_string(corners[1]) + "," + std::to_string(corners[2]) + "," + std::to_string(corners[3]) + ")";
      c.check(is_kuhn_path(corners) && std::popcount(m) == 4, [&] { return name + " is a union of atoms but no Kuhn simplex"; });
      c.check(d.covers.count(m) == 0 && !metree::geometry::decompose(m), [&] { return name + " is coverable"; });
    }
    c.check(std::find(others.begin(), others.end(), std::vector<int>{0, 1, 2, 4}) != others.end(), [&] { return "conv(0,1,2,4) is a union of atoms"; });
    for (std::size_t a = 0; a < d.atoms.size(); ++a)
      c.check(d.covers.count(Mask{1} << a) == 0 && !metree::geometry::decompose(Mask{1} << a), [&] { return "atom " + std::to_string(a) + " is coverable"; });
  }
}

void prove_ties(const Derivation& d) {
  const Mask full = (Mask{1} << d.atoms.size()) - 1;
  std::vector<std::vector<int>> others;
  std::set<Mask> kuhn_complements;
  for (const auto& [corners, m] : atom_tetrahedra(d, others)) kuhn_complements.insert(full & ~m);
  auto& c = claim("PAT-TIES", "the cover by fewest pieces (rules 1-2 of decompose) is unique for 121 of the 145 sets; the other 24 are exactly the cell minus one Kuhn simplex, each with exactly 2 fewest-piece covers (prism + pyramid) that a symmetry mapping the set onto itself exchanges: no tie-break commutes with all 48 symmetries there");
  int unique = 0, tied = 0;
  for (const auto& [mask, list] : d.covers) {
    const Choice best = choose(d, list);
    if (best.best_count == 1) {
      ++unique;
      continue;
    }
    ++tied;
    c.check(best.best_count == 2 && kuhn_complements.count(mask) == 1, [&] { return hex(mask) + " has " + std::to_string(best.best_count) + " tied covers"; });
    // the two tied covers and a stabilising symmetry that swaps them
    auto key = coarse_key(d, list.front());
    for (const Family& f : list) key = std::min(key, coarse_key(d, f));
    std::vector<Family> ties;
    for (const Family& f : list)
      if (coarse_key(d, f) == key) ties.push_back(f);
    bool swapped = false;
    for (std::size_t s = 0; s < d.catalogue.symmetries.size() && ties.size() == 2; ++s)
      swapped = swapped || (apply_to_atoms(d, s, mask) == mask && apply_to_family(d, s, ties[0]) == ties[1]);
    c.check(swapped, [&] { return "no symmetry of " + hex(mask) + " swaps its two covers"; });
  }
  c.check(unique == 121 && tied == 24, [&] { return std::to_string(unique) + " unique, " + std::to_string(tied) + " tied"; });
}

// PAT-TABLE: the library against the derivation, on every atom mask.
void prove_table(const Derivation& d) {
  auto& c = claim("PAT-TABLE", "decompose(m) equals the derived choice (fewest pieces, most bricks, most prisms, smallest (type, orientation) list) for every one of the 2^24 atom masks m - the empty decomposition for m = 0, nothing for the 16777070 uncoverable ones - and for masks with bits above the atoms; coverable_patterns() lists exactly the derived sets with the derived cover counts");
  std::vector<std::int16_t> index(std::size_t{1} << 24, -1);
  std::vector<Choice> choices;
  for (const auto& [mask, list] : d.covers) {
    index[mask] = static_cast<std::int16_t>(choices.size());
    choices.push_back(choose(d, list));
  }
  for (Mask m = 0; m < (Mask{1} << 24); ++m) {
    const auto lib = metree::geometry::decompose(m);
    if (m == 0) {
      c.check(lib && lib->empty(), [&] { return "decompose(0) is not the empty decomposition"; });
      continue;
    }
    const int k = index[m];
    if (k < 0) {
      if (lib) c.check(false, [&] { return "decompose(" + hex(m) + ") = " + describe(*lib) + ", derived: not coverable"; });
      else ++c.cases;
    } else {
      c.check(lib && *lib == choices[static_cast<std::size_t>(k)].pieces, [&] {
        return "decompose(" + hex(m) + ") = " + (lib ? describe(*lib) : "refused") + ", derived " + describe(choices[static_cast<std::size_t>(k)].pieces);
      });
    }
  }
  for (Mask extra : {Mask{1} << 24, (Mask{1} << 24) | 0xFFFFFFu, 0xFFFFFFFFu})
    c.check(!metree::geometry::decompose(extra), [&] { return "decompose(" + std::to_string(extra) + ") is not refused"; });
  const auto& table = metree::geometry::coverable_patterns();
  c.check(table.size() == d.covers.size(), [&] { return "coverable_patterns() has " + std::to_string(table.size()) + " entries"; });
  for (const auto& p : table) {
    const auto it = d.covers.find(p.atoms);
    c.check(it != d.covers.end() && static_cast<std::size_t>(p.cover_count) == it->second.size() &&
                p.best_cover_count == choose(d, it->second).best_count,
            [&] { return "coverable_patterns() entry " + hex(p.atoms) + " with " + std::to_string(p.cover_count) + " covers"; });
  }
}

// PAT-REGION: two regions sharing a cell along diagonal planes.
void prove_regions(const Derivation& d) {
  const Mask full = (Mask{1} << d.atoms.size()) - 1;
  auto& c = claim("PAT-REGION", "for every partition of the atoms into two non-empty coverable sets (60 ordered partitions: prism | prism 12, pyramid | two pyramids 24 + 24), decompose() of the two parts together tiles the cell: pairwise zero-volume intersections, volumes summing to 1; the other 84 proper coverable sets have an uncoverable complement (24 cells minus a Kuhn simplex, 60 two-pyramid sets whose complement is no pyramid), so such an interface is refused on the other side");
  int pairs = 0, lonely = 0;
  for (const auto& [mask, list] : d.covers) {
    if (mask == full) continue;
    const Mask rest = full & ~mask;
    if (d.covers.count(rest) == 0) {
      ++lonely;
      continue;
    }
    ++pairs;
    const auto one = metree::geometry::decompose(mask), other = metree::geometry::decompose(rest);
    c.check(one.has_value() && other.has_value(), [&] { return "decompose refuses " + hex(mask) + " or " + hex(rest); });
    if (!one || !other) continue;
    auto pieces = *one;
    pieces.insert(pieces.end(), other->begin(), other->end());
    std::vector<std::size_t> ks;
    Rational volume = 0;
    for (const auto& piece : pieces)
      for (std::size_t k = 0; k < d.shapes.size(); ++k)
        if (library_name(*d.shapes[k]) == piece) {
          ks.push_back(k);
          volume += d.shapes[k]->volume;
        }
    c.check(ks.size() == pieces.size() && volume == 1, [&] { return hex(mask) + " | " + hex(rest) + ": volume " + to_string(volume); });
    for (std::size_t i = 0; i < ks.size(); ++i)
      for (std::size_t j = i + 1; j < ks.size(); ++j)
        c.check(d.shapes[ks[i]]->polytope.intersection(d.shapes[ks[j]]->polytope).volume() == 0,
                [&] { return hex(mask) + " | " + hex(rest) + ": pieces overlap"; });
  }
  c.check(pairs == 60 && lonely == 84, [&] { return std::to_string(pairs) + " partitions, " + std::to_string(lonely) + " without"; });
}

// PAT-SYM: invariance under the 48 cube symmetries.
void prove_symmetry(const Derivation& d) {
  auto& c = claim("PAT-SYM", "for each of the 48 symmetries s (built in the proof): s permutes the atoms and the 37 shapes, the derived covers of s(m) are the images of the covers of m for every coverable m (so coverability is invariant and, with PAT-TABLE, decompose refuses s(m) iff it refuses m for all 2^24 masks), and decompose(s(m)) = s(decompose(m)) for the 121 sets with a unique fewest-piece cover; for the 24 tied sets s(decompose(m)) is a fewest-piece cover of s(m) with the same type counts as decompose(s(m))");
  for (std::size_t s = 0; s < d.catalogue.symmetries.size(); ++s) {
    std::set<int> atoms(d.symmetry_atoms[s].begin(), d.symmetry_atoms[s].end());
    std::set<int> shapes(d.symmetry_shapes[s].begin(), d.symmetry_shapes[s].end());
    c.check(atoms.size() == d.atoms.size() && atoms.count(-1) == 0 && shapes.size() == d.shapes.size() && shapes.count(-1) == 0,
            [&] { return "symmetry " + d.catalogue.symmetries[s].to_string() + " does not permute atoms and shapes"; });
    for (const auto& [mask, list] : d.covers) {
      const Mask image = apply_to_atoms(d, s, mask);
      const auto it = d.covers.find(image);
      std::set<Family> expected, found;
      for (const Family& f : list) expected.insert(apply_to_family(d, s, f));
      if (it != d.covers.end()) found.insert(it->second.begin(), it->second.end());
      c.check(expected == found, [&] { return d.catalogue.symmetries[s].to_string() + " maps the covers of " + hex(mask) + " to " + hex(image) + " wrongly"; });
      const Choice choice = choose(d, list);
      const auto lib = metree::geometry::decompose(mask), lib_image = metree::geometry::decompose(image);
      if (!lib || !lib_image) {
        c.check(false, [&] { return "decompose refuses " + hex(mask) + " or its image"; });
        continue;
      }
      // s(decompose(m)) in library names, through the derived shapes
      metree::geometry::Cut_decomposition moved;
      for (const auto& piece : *lib)
        for (std::size_t k = 0; k < d.shapes.size(); ++k)
          if (library_name(*d.shapes[k]) == piece) moved.push_back(library_name(*d.shapes[static_cast<std::size_t>(d.symmetry_shapes[s][k])]));
      std::sort(moved.begin(), moved.end());
      if (choice.best_count == 1) {
        c.check(*lib_image == moved, [&] {
          return "decompose(" + hex(image) + ") = " + describe(*lib_image) + " but " + d.catalogue.symmetries[s].to_string() + " of decompose(" + hex(mask) + ") is " + describe(moved);
        });
      } else {
        bool is_cover = false;
        for (const Family& f : found) is_cover = is_cover || named(d, f) == moved;
        auto types = [](const metree::geometry::Cut_decomposition& x) {
          std::vector<metree::element::Element_type> t;
          for (const auto& piece : x) t.push_back(piece.first);
          return t;
        };
        c.check(is_cover && moved.size() == lib_image->size() && types(moved) == types(*lib_image),
                [&] { return "tied set " + hex(mask) + " under " + d.catalogue.symmetries[s].to_string(); });
      }
    }
  }
}

}  // namespace

int main() {
  return metree::proofs::run_proof("PAT-RUN", [] {
    const Derivation d = derive();
    print_table(d);
    prove_atoms(d);
    prove_shapes(d);
    prove_covers(d);
    prove_fig13_and_tetra(d);
    prove_ties(d);
    prove_table(d);
    prove_regions(d);
    prove_symmetry(d);
  });
}
