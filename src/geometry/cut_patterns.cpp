// The pattern table of cut cells (Section 4.2.2, Figure 13): atoms of the six diagonal planes, the
// atom sets of the 37 shapes and the exact covers of atom sets by them. proofs/patterns derives the same
// table by exact volumes and checks it against this code.
#include "metree/geometry/cut_patterns.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <map>
#include <sstream>
#include <tuple>

#include "metree/kernel/errors.hpp"
#include "metree/kernel/vector.hpp"

namespace metree::geometry {
using element::all_element_types;
using element::Element;
using element::Element_type;
using element::Lattice_box;
using element::orientation_count;
using element::polytope;
using element::vertices;

namespace {

struct Atom {
  Convex_polytope polytope;
  std::vector<Rational_point> vertices;
  Rational_point interior;
  unsigned sides = 0;
};

// The half-space on side `upper` of diagonal plane k: normal . t <= offset, or >= offset when upper.
Half_space side_of_plane(int plane, bool upper) {
  Half_space h = diagonal_plane(plane);
  if (upper) {
    for (auto& n : h.normal) n = -n;
    h.offset = -h.offset;
  }
  return h;
}

// The side vector (bit k: on the upper side of diagonal plane k) of a point.
// \throws Input_error for a point on one of the planes
unsigned sides_of(const Rational_point& point) {
  unsigned sides = 0;
  for (int k = 0; k < diagonal_plane_count; ++k) {
    const Half_space h = diagonal_plane(k);
    const Rational s = h.normal[0] * point[0] + h.normal[1] * point[1] + h.normal[2] * point[2] - h.offset;
    if (s == 0) throw Input_error("atom_of: the point " + to_exact_string(point) + " lies on diagonal plane " + std::to_string(k));
    if (s > 0) sides |= 1u << k;
  }
  return sides;
}

// The tetrahedra (cube centre, one face centre, one edge of that face) that the six planes, all through
// the centre, cut the cube into.
std::vector<std::vector<Rational_point>> centre_face_edge_tetrahedra() {
  const Rational half(1, 2);
  const Rational_point centre{half, half, half};
  std::vector<std::vector<Rational_point>> tetrahedra;
  for (std::size_t axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      Rational_point face_centre = centre;
      face_centre[axis] = side;
      const std::size_t b = (axis + 1) % 3, c = (axis + 2) % 3;
      for (std::size_t along : {b, c})  // the face's edges parallel to axis `along`, at 0 and 1 across
        for (int across = 0; across < 2; ++across) {
          Rational_point e0 = face_centre, e1 = face_centre;
          const std::size_t other = along == b ? c : b;
          e0[other] = e1[other] = across;
          e0[along] = 0, e1[along] = 1;
          tetrahedra.push_back({centre, face_centre, e0, e1});
        }
    }
  return tetrahedra;
}

// The arrangement of the six planes in the cube: one cell per side vector of positive volume (each is
// convex, an intersection of half-spaces), sorted by vertex list. Only the cells of the 24 tetrahedra's
// side vectors are built (the other 40 of the 64 took most of this table's start-up time): each must be
// its tetrahedron, and their volumes must add up to the cube's, so that no other side vector has volume.
std::vector<Atom> build_atoms() {
  std::vector<Atom> atoms;
  const Convex_polytope cube = Convex_polytope::box({0, 0, 0}, {1, 1, 1});
  Rational total = 0;
  for (std::vector<Rational_point>& tetrahedron : centre_face_edge_tetrahedra()) {
    Atom a;
    a.interior = centroid(tetrahedron);
    a.sides = sides_of(a.interior);
    std::vector<Half_space> h;
    for (int k = 0; k < diagonal_plane_count; ++k) h.push_back(side_of_plane(k, (a.sides >> k) & 1u));
    a.polytope = cube.intersection(Convex_polytope(std::move(h)));
    a.vertices = a.polytope.vertices();
    std::vector<Rational_point> sorted = a.vertices;
    std::sort(sorted.begin(), sorted.end());
    std::sort(tetrahedron.begin(), tetrahedron.end());
    if (sorted != tetrahedron) throw Internal_error("cut_patterns: a side vector's cell is not its tetrahedron");
    const auto& t = tetrahedron;
    const Rational volume = abs(determinant(subtract(t[1], t[0]), subtract(t[2], t[0]), subtract(t[3], t[0]))) / 6;
    if (volume == 0 || a.polytope.side_of(a.interior) >= 0) throw Internal_error("cut_patterns: an atom is flat");
    total += volume;
    atoms.push_back(std::move(a));
  }
  if (total != 1) throw Internal_error("cut_patterns: the atoms do not fill the unit cell");
  std::sort(atoms.begin(), atoms.end(), [](const Atom& x, const Atom& y) { return x.vertices < y.vertices; });
  if (static_cast<int>(atoms.size()) != cut_atom_count)
    throw Internal_error("cut_patterns: the diagonal planes cut the cell into " + std::to_string(atoms.size()) +
                         " atoms, not " + std::to_string(cut_atom_count));
  return atoms;
}

const std::vector<Atom>& atoms() {
  static const std::vector<Atom> table = build_atoms();
  return table;
}

const Atom& checked_atom(int atom) {
  if (atom < 0 || atom >= cut_atom_count)
    throw Input_error("atom " + std::to_string(atom) + " is out of range 0.." + std::to_string(cut_atom_count - 1));
  return atoms()[static_cast<std::size_t>(atom)];
}

// One of the 37 shapes with its atom set.
struct Shape_atoms {
  Element_type type;
  int orientation;
  Atom_mask atoms;
};

// The shapes in the unit box, bricks first, then prisms and pyramids by orientation. An atom belongs to a
// shape iff its interior point is inside (a shape is a union of atoms, checked by the volumes).
std::vector<Shape_atoms> build_shapes() {
  std::vector<Shape_atoms> shapes;
  const Rational atom_volume = atoms().front().polytope.volume();
  for (Element_type type : all_element_types)
    for (int o = 0; o < orientation_count(type); ++o) {
      const Element e{type, static_cast<std::uint8_t>(o), Lattice_box{{{0, 0, 0}}, {{1, 1, 1}}}};
      const Convex_polytope p = polytope(e);
      Atom_mask mask = 0;
      for (int a = 0; a < cut_atom_count; ++a)
        if (p.side_of(atoms()[static_cast<std::size_t>(a)].interior) < 0) mask |= Atom_mask{1} << a;
      if (atom_volume * std::popcount(mask) != p.volume())
        throw Internal_error("cut_patterns: " + to_string(e) + " is not a union of atoms");
      shapes.push_back({type, o, mask});
    }
  return shapes;
}

const std::vector<Shape_atoms>& shapes() {
  static const std::vector<Shape_atoms> table = build_shapes();
  return table;
}

// The rule of decompose(): fewer pieces, more bricks, more prisms, then lexicographically smaller pieces.
auto coarse_rank(const Cut_decomposition& d) {
  const auto count = [&](Element_type t) {
    return std::count_if(d.begin(), d.end(), [t](const auto& piece) { return piece.first == t; });
  };
  return std::make_tuple(d.size(), -count(Element_type::brick), -count(Element_type::prism));
}
auto rank(const Cut_decomposition& d) { return std::make_tuple(coarse_rank(d), d); }

// What the covers of one atom set have shown so far: how many there are, the best by rank, and how
// many share its coarse rank. Kept as they are found, rather than every cover kept and ranked at the
// end (the enumeration is the start-up cost of every fit).
struct Covers_seen {
  int count = 0;
  Cut_decomposition best;
  int best_coarse_count = 0;

  void add(const Cut_decomposition& cover) {
    ++count;
    if (count == 1 || coarse_rank(cover) < coarse_rank(best)) {
      best = cover, best_coarse_count = 1;
    } else if (coarse_rank(cover) == coarse_rank(best)) {
      ++best_coarse_count;
      if (rank(cover) < rank(best)) best = cover;
    }
  }
};

// Every family of pairwise disjoint shapes (indices increasing), grouped by its union.
void collect_covers(std::size_t next, Atom_mask used, Cut_decomposition& family, std::map<Atom_mask, Covers_seen>& covers) {
  for (std::size_t i = next; i < shapes().size(); ++i) {
    const Shape_atoms& s = shapes()[i];
    if ((s.atoms & used) != 0) continue;
    family.emplace_back(s.type, s.orientation);
    covers[used | s.atoms].add(family);
    collect_covers(i + 1, used | s.atoms, family, covers);
    family.pop_back();
  }
}

std::vector<Cut_pattern> build_patterns() {
  std::map<Atom_mask, Covers_seen> covers;
  Cut_decomposition family;
  collect_covers(0, 0, family, covers);
  std::vector<Cut_pattern> patterns;
  for (const auto& [mask, seen] : covers) patterns.push_back({mask, seen.best, seen.count, seen.best_coarse_count});
  return patterns;  // std::map iterates in increasing mask order
}

}  // namespace

Half_space diagonal_plane(int plane) {
  // normal . t <= offset, t = (u, v, w)
  switch (plane) {
    case 0: return {{1, -1, 0}, 0};  // u = v
    case 1: return {{1, 1, 0}, 1};   // u + v = 1
    case 2: return {{0, 1, -1}, 0};  // v = w
    case 3: return {{0, 1, 1}, 1};   // v + w = 1
    case 4: return {{1, 0, -1}, 0};  // u = w
    case 5: return {{1, 0, 1}, 1};   // u + w = 1
    default: break;
  }
  throw Input_error("diagonal plane " + std::to_string(plane) + " is out of range 0..5");
}

int atom_count() { return static_cast<int>(atoms().size()); }

Atom_mask full_atom_mask() { return (Atom_mask{1} << cut_atom_count) - 1; }

const Convex_polytope& atom_polytope(int atom) { return checked_atom(atom).polytope; }
const std::vector<Rational_point>& atom_vertices(int atom) { return checked_atom(atom).vertices; }
const Rational_point& atom_interior_point(int atom) { return checked_atom(atom).interior; }
unsigned atom_sides(int atom) { return checked_atom(atom).sides; }

int atom_of(const Rational_point& point) {
  for (const auto& x : point)
    if (x <= 0 || x >= 1)
      throw Input_error("atom_of: the point " + to_exact_string(point) + " is not strictly inside the unit cell");
  const unsigned sides = sides_of(point);
  for (int a = 0; a < cut_atom_count; ++a)
    if (atoms()[static_cast<std::size_t>(a)].sides == sides) return a;
  throw Internal_error("atom_of: no atom has the sides of " + to_exact_string(point));
}

Atom_mask atom_mask(Element_type type, int orientation) {
  if (orientation < 0 || orientation >= orientation_count(type))
    throw Input_error("orientation " + std::to_string(orientation) + " of a " + to_string(type) +
                      " is out of range 0.." + std::to_string(orientation_count(type) - 1));
  for (const auto& s : shapes())
    if (s.type == type && s.orientation == orientation) return s.atoms;
  throw Internal_error("atom_mask: shape not in the table");
}

const std::vector<Cut_pattern>& coverable_patterns() {
  static const std::vector<Cut_pattern> table = build_patterns();
  return table;
}

std::optional<Cut_decomposition> decompose(Atom_mask region_part) {
  if (region_part == 0) return Cut_decomposition{};
  const auto& table = coverable_patterns();
  const auto it = std::lower_bound(table.begin(), table.end(), region_part,
                                   [](const Cut_pattern& p, Atom_mask m) { return p.atoms < m; });
  if (it == table.end() || it->atoms != region_part) return std::nullopt;
  return it->pieces;
}

std::string explain_cut_patterns() {
  std::ostringstream out;
  out << "Cut cells (Section 4.2.2, Figure 13): the six diagonal planes u=v, u+v=1, v=w, v+w=1, u=w, u+w=1\n"
      << "cut the unit cell into " << atom_count() << " atoms, tetrahedra of volume "
      << to_exact_string(atom_polytope(0).volume())
      << " (cell centre, one face centre, one edge of that face).\n"
      << "Atom a is bit a of an atom set; atoms by their vertices:\n";
  for (int a = 0; a < atom_count(); ++a) {
    out << "  atom " << a << ":";
    for (const auto& p : atom_vertices(a)) out << " " << to_exact_string(p);
    out << "\n";
  }
  // Group by (bricks, prisms, pyramids) of the chosen decomposition, fewest pieces first.
  std::map<std::tuple<std::size_t, int, int, int>, std::vector<const Cut_pattern*>> groups;
  for (const auto& p : coverable_patterns()) {
    int counts[3] = {0, 0, 0};
    for (const auto& piece : p.pieces) ++counts[static_cast<std::size_t>(piece.first)];
    groups[{p.pieces.size(), -counts[0], -counts[1], counts[2]}].push_back(&p);
  }
  out << coverable_patterns().size() << " coverable non-empty atom sets; every other set is refused.\n";
  for (const auto& [key, list] : groups) {
    const int bricks = -std::get<1>(key), prisms = -std::get<2>(key), pyramids = std::get<3>(key);
    out << "\n" << bricks << " brick(s) + " << prisms << " prism(s) + " << pyramids << " pyramid(s): "
        << list.size() << " pattern(s)\n";
    for (const Cut_pattern* p : list) {
      std::ostringstream hex;
      hex << std::hex << p->atoms;
      out << "  0x" << std::string(6 - std::min<std::size_t>(6, hex.str().size()), '0') << hex.str() << " =";
      for (std::size_t i = 0; i < p->pieces.size(); ++i)
        out << (i ? " +" : "") << " " << to_string(p->pieces[i].first) << " " << p->pieces[i].second;
      out << "  (" << p->cover_count << (p->cover_count == 1 ? " cover" : " covers");
      if (p->best_cover_count > 1) out << ", " << p->best_cover_count << " with fewest pieces: tie broken by orientation";
      out << ")\n";
    }
  }
  return out.str();
}

}  // namespace metree::geometry
