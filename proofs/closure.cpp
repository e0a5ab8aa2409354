// proofs/closure: an exhaustive exact proof of the closure of regular refinement (Theorem 5 (ii),
// Section 3.3 of the paper) and a check of metree's split table against it. proofs/closure.md explains
// every claim and why the unit cube suffices.
//
// The derivation (closure_derivation.*) builds the three types from their half-space descriptions, their
// orbits under 48 self-made cube symmetries and every midplane split, with exact rationals. This file
// states the claims about that derivation (CLOSE-*) and compares metree's public split API with it in all
// 1*7 + 12*7 + 24*7 = 259 cases (TABLE-*). Output: the derived table, then one line per claim
// "proved ID: statement" or "refuted ID: counterexample", then "N proved, M refuted"; exit status 1 when
// anything is refuted.
#include <algorithm>
#include <array>
#include <cstdint>
#include <exception>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "claims.hpp"
#include "closure_derivation.hpp"
#include "metree/element/split.hpp"

using namespace metree::element;

namespace {

using namespace closure;

// Claims are kept in proofs/claims.hpp.
using metree::proofs::Claim;
using metree::proofs::claim;

// ---------------------------------------------------------------------------------------------------
// The derived splits of every shape across every non-empty axis set

struct Case {
  const Shape* shape = nullptr;
  unsigned axes = 0;
  Split split;
  unsigned superset = 0;  // the smallest closed superset, 0 when there is none or it is not unique
};

struct Derivation {
  Catalogue catalogue;
  std::vector<Case> cases;  // shape by shape (catalogue order), axes 1..7
  std::array<std::vector<std::size_t>, 3> first;  // index of (kind, shape, axes 1) in cases

  const Case& at(Kind kind, int shape, unsigned axes) const {
    return cases[first[slot(kind)][static_cast<std::size_t>(shape)] + axes - 1];
  }
  const Case& at(const Shape& s, unsigned axes) const { return at(s.kind, s.index, axes); }
};

int popcount(unsigned bits) { return static_cast<int>((bits & 1u) + ((bits >> 1) & 1u) + ((bits >> 2) & 1u)); }

Derivation derive() {
  Derivation d;
  d.catalogue = build_catalogue();
  for (Kind kind : all_kinds)
    for (const Shape& s : d.catalogue.orbit(kind)) {
      d.first[slot(kind)].push_back(d.cases.size());
      for (unsigned axes = 1; axes < 8; ++axes) d.cases.push_back({&s, axes, derive_split(d.catalogue, s, axes), 0});
    }
  // Smallest closed superset: the unique inclusion-minimal closed axis set containing the axes.
  for (Case& c : d.cases) {
    std::vector<unsigned> minimal;
    for (unsigned b = 1; b < 8; ++b) {
      if ((b & c.axes) != c.axes || !d.at(*c.shape, b).split.closed) continue;
      bool has_smaller = false;
      for (unsigned e = 1; e < 8; ++e)
        if (e != b && (e & c.axes) == c.axes && (e & b) == e && d.at(*c.shape, e).split.closed) has_smaller = true;
      if (!has_smaller) minimal.push_back(b);
    }
    c.superset = minimal.size() == 1 ? minimal.front() : 0;
  }
  return d;
}

struct Census {
  int same = 0;  // pieces with the parent's own shape (scaled into their box)
  int none = 0;  // pieces that are no macro-element
  std::array<int, 3> kind{0, 0, 0};
};

Census census(const Split& split) {
  Census n;
  for (const Piece& p : split.pieces) {
    if (p.shape == nullptr) {
      ++n.none;
      continue;
    }
    ++n.kind[slot(p.shape->kind)];
    if (p.shape == split.parent) ++n.same;
  }
  return n;
}

std::string children_summary(const Split& split) {
  const Census n = census(split);
  std::string s;
  for (Kind k : all_kinds) {
    const int count = n.kind[slot(k)];
    if (count == 0) continue;
    s += (s.empty() ? "" : " + ") + std::to_string(count) + " " + name(k) + (count > 1 ? "s" : "");
  }
  return s;
}

std::string describe_piece(const Piece& p, unsigned axes, const char* names = "xyz") {
  std::string s = "piece " + octant_string(p.octant, axes) + " with vertices " + to_string(p.vertices);
  if (p.shape == nullptr) return s + " (none of the 37 shapes in its bounding box " + to_string(p.bounds) + ")";
  return s + " (" + name(p.shape->kind) + " #" + std::to_string(p.shape->index) + " " + formula(*p.shape, names) +
         " in " + to_string(p.bounds) + ")";
}

std::string describe_case(const Case& c) { return describe(*c.shape) + " across " + axes_string(c.axes); }

const Piece* first_bad_piece(const Split& split) {
  for (const Piece& p : split.pieces)
    if (p.shape == nullptr) return &p;
  return nullptr;
}

// ---------------------------------------------------------------------------------------------------
// The derived table, in the local axes of the canonical orientation of each type

void print_table(const Derivation& d) {
  std::cout << "Derivation of regular refinement (Section 3.3) in the unit cube, exact rationals.\n"
               "Types by half-spaces: brick = cube; prism = cube with v <= u; pyramid = cube with w <= u, w <= v.\n"
               "Orbits under the 48 cube symmetries: brick "
            << d.catalogue.orbit(Kind::brick).size() << ", prism " << d.catalogue.orbit(Kind::prism).size()
            << ", pyramid " << d.catalogue.orbit(Kind::pyramid).size()
            << " orientations. Each orientation splits as the image of the canonical one listed here\n"
               "(CLOSE-EQUIVARIANCE); octants (u,v,w): - lower half, + upper half, . not split.\n";
  for (Kind kind : all_kinds) {
    const Shape& s = d.catalogue.canonical(kind);
    std::cout << "\n" << name(kind) << " " << formula(s, "uvw") << ", " << d.catalogue.orbit(kind).size()
              << (d.catalogue.orbit(kind).size() == 1 ? " orientation" : " orientations") << ", vertices " << to_string(s.vertices) << "\n";
    for (unsigned axes = 1; axes < 8; ++axes) {
      const Case& c = d.at(kind, 0, axes);
      std::string label = "  across " + axes_string(axes, "uvw");
      label.resize(20, ' ');
      std::cout << label;
      if (!c.split.closed) {
        const Piece* bad = first_bad_piece(c.split);
        std::cout << "not closed; smallest closed superset " << axes_string(c.superset, "uvw") << "\n"
                  << "      e.g. " << describe_piece(*bad, axes, "uvw") << "\n";
        continue;
      }
      std::cout << "closed: " << c.split.pieces.size() << " children = " << children_summary(c.split) << "\n";
      for (const Piece& p : c.split.pieces) {
        std::cout << "      " << octant_string(p.octant, axes) << " " << name(p.shape->kind) << " "
                  << formula(*p.shape, "uvw") << (p.shape == &s && kind != Kind::brick ? " (the parent's shape)" : "")
                  << "\n";
      }
    }
  }
  std::cout << "\n";
}

// ---------------------------------------------------------------------------------------------------
// CLOSE-*: claims about the derivation alone

Vertex_set cube_corners() {
  Vertex_set corners;
  for (int c = 0; c < 8; ++c)
    corners.push_back({Rational(c & 1), Rational((c >> 1) & 1), Rational((c >> 2) & 1)});
  std::sort(corners.begin(), corners.end());
  return corners;
}

void prove_symmetries_and_orbits(const Derivation& d) {
  const Catalogue& cat = d.catalogue;
  {
    Claim& c = claim("CLOSE-SYMMETRIES",
                     "the 48 signed permutations t -> (t_p(i) or 1 - t_p(i)) are 48 distinct maps of the cube's 8 "
                     "corners onto themselves, and transforming the half-spaces of each type by each of them "
                     "transforms its exact vertex set by it (48 + 3 x 48 cases)");
    const Vertex_set corners = cube_corners();
    std::vector<std::vector<Rational_point>> actions;
    for (const Symmetry& s : cat.symmetries) {
      std::vector<Rational_point> action;
      for (const auto& q : corners) action.push_back(s.apply(q));
      const bool fresh = std::find(actions.begin(), actions.end(), action) == actions.end();
      c.check(fresh && s.apply(corners) == corners,
              [&] { return "symmetry " + s.to_string() + " repeats another or does not permute the corners"; });
      actions.push_back(action);
    }
    c.check(cat.symmetries.size() == 48, [&] { return std::to_string(cat.symmetries.size()) + " symmetries built"; });
    for (Kind kind : all_kinds)
      for (std::size_t si = 0; si < cat.symmetries.size(); ++si) {
        const Vertex_set expected = cat.symmetries[si].apply(cat.canonical(kind).vertices);
        c.check(cat.images[slot(kind)][si] == expected, [&] {
          return std::string(name(kind)) + " under " + cat.symmetries[si].to_string() + ": half-spaces give " +
                 to_string(cat.images[slot(kind)][si]) + ", mapped vertices " + to_string(expected);
        });
      }
  }
  const std::array<std::size_t, 3> expected_orbit{1, 12, 24};
  const std::array<const char*, 3> orbit_ids{"CLOSE-ORBIT-BRICK", "CLOSE-ORBIT-PRISM", "CLOSE-ORBIT-PYRAMID"};
  for (Kind kind : all_kinds) {
    const auto& orbit = cat.orbit(kind);
    Claim& c = claim(orbit_ids[slot(kind)],
                     "the 48 images of the " + std::string(name(kind)) + " " + formula(cat.canonical(kind), "uvw") +
                         " have exactly " + std::to_string(expected_orbit[slot(kind)]) + " distinct vertex set" +
                         (expected_orbit[slot(kind)] == 1 ? "" : "s") + ": a " + name(kind) + " has " +
                         std::to_string(expected_orbit[slot(kind)]) + " orientation" +
                         (expected_orbit[slot(kind)] == 1 ? "" : "s"));
    c.check(orbit.size() == expected_orbit[slot(kind)], [&] {
      std::string s = std::to_string(orbit.size()) + " distinct vertex sets:";
      for (const Shape& shape : orbit) s += " " + to_string(shape.vertices);
      return s;
    });
  }
  {
    Claim& c = claim("CLOSE-SHAPES",
                     "each of the 37 shapes is the convex hull of 8 (brick), 6 (prism) or 5 (pyramid) corners of "
                     "the cube, has the whole cube as bounding box, volume 1, 1/2 or 1/3, 12, 9 or 8 edges and 6, 5 "
                     "or 5 faces of which 6, 3 or 1 are quadrilaterals; no two have the same vertex set");
    const Vertex_set corners = cube_corners();
    const std::array<std::size_t, 3> n_vertices{8, 6, 5}, n_edges{12, 9, 8}, n_faces{6, 5, 5}, n_quads{6, 3, 1};
    const std::array<Rational, 3> volumes{Rational(1), Rational(1, 2), Rational(1, 3)};
    const auto all = cat.all();
    c.check(all.size() == 37, [&] { return std::to_string(all.size()) + " shapes in all"; });
    for (const Shape* s : all) {
      const std::size_t k = slot(s->kind);
      const Skeleton sk = skeleton(*s);
      const auto quads = std::count_if(sk.faces.begin(), sk.faces.end(), [](const Vertex_set& f) { return f.size() == 4; });
      const bool at_corners = std::includes(corners.begin(), corners.end(), s->vertices.begin(), s->vertices.end());
      c.check(at_corners && s->vertices.size() == n_vertices[k] && bounding_box(s->vertices) == unit_box() &&
                  s->volume == volumes[k] && sk.edges.size() == n_edges[k] && sk.faces.size() == n_faces[k] &&
                  static_cast<std::size_t>(quads) == n_quads[k],
              [&] {
                return describe(*s) + ": volume " + to_string(s->volume) + ", " + std::to_string(sk.edges.size()) +
                       " edges, " + std::to_string(sk.faces.size()) + " faces (" + std::to_string(quads) +
                       " quadrilaterals), bounding box " + to_string(bounding_box(s->vertices));
              });
    }
    for (std::size_t i = 0; i < all.size(); ++i)
      for (std::size_t j = i + 1; j < all.size(); ++j)
        c.check(all[i]->vertices != all[j]->vertices, [&] { return describe(*all[i]) + " equals " + describe(*all[j]); });
  }
}

/// The axes along which flipping the coordinate maps the shape onto itself.
unsigned invariant_axes(const Shape& s) {
  unsigned axes = 0;
  for (int i = 0; i < 3; ++i) {
    Symmetry flip;
    flip.flip[static_cast<std::size_t>(i)] = true;
    if (flip.apply(s.vertices) == s.vertices) axes |= 1u << i;
  }
  return axes;
}

void prove_axes_and_equivariance(const Derivation& d) {
  const Catalogue& cat = d.catalogue;
  {
    Claim& c = claim("CLOSE-PRISM-AXIS",
                     "each of the 12 prisms is mapped onto itself by flipping exactly one coordinate, its extrusion "
                     "axis w, which is the image of the canonical prism's w (the other two are its triangle axes u, "
                     "v); a brick is invariant under all three flips, a pyramid under none");
    for (const Shape* s : cat.all()) {
      const unsigned inv = invariant_axes(*s);
      const unsigned expected = s->kind == Kind::brick   ? 7u
                                : s->kind == Kind::prism ? cat.symmetries[static_cast<std::size_t>(s->symmetry)].push_axes(4u)
                                                         : 0u;
      c.check(inv == expected, [&] {
        return describe(*s) + " is invariant under flipping " + axes_string(inv) + ", expected " + axes_string(expected);
      });
    }
  }
  {
    Claim& c = claim("CLOSE-EQUIVARIANCE",
                     "for every orientation k of every type, with s the first symmetry mapping orientation 0 onto k, "
                     "the split of k across global axes A is the image under s of the split of orientation 0 across "
                     "the local axes s^-1(A): same closedness, pieces the images of the pieces (259 cases), so the "
                     "local-axis table above holds in every orientation");
    for (const Case& k : d.cases) {
      const Symmetry& s = cat.symmetries[static_cast<std::size_t>(k.shape->symmetry)];
      const Case& base = d.at(k.shape->kind, 0, s.pull_axes(k.axes));
      std::vector<Vertex_set> mapped, own;
      for (const Piece& p : base.split.pieces) mapped.push_back(s.apply(p.vertices));
      for (const Piece& p : k.split.pieces) own.push_back(p.vertices);
      std::sort(mapped.begin(), mapped.end());
      std::sort(own.begin(), own.end());
      c.check(mapped == own && base.split.closed == k.split.closed, [&] {
        return describe_case(k) + ": pieces " + std::to_string(own.size()) + (k.split.closed ? " closed" : " not closed") +
               ", image of the canonical split across " + axes_string(base.axes, "uvw") + ": " +
               std::to_string(mapped.size()) + (base.split.closed ? " closed" : " not closed");
      });
    }
  }
}

void prove_split_table(const Derivation& d) {
  const Catalogue& cat = d.catalogue;
  {
    Claim& c = claim("CLOSE-BRICK",
                     "a brick split across any of the 7 non-empty axis sets A is closed: 2^|A| bricks, one filling "
                     "each sub-box (Fig. 5)");
    for (unsigned axes = 1; axes < 8; ++axes) {
      const Case& k = d.at(Kind::brick, 0, axes);
      const Census n = census(k.split);
      bool fill = k.split.empty_octants.empty();
      for (const Piece& p : k.split.pieces) fill = fill && p.bounds == p.sub_box;
      c.check(k.split.closed && n.kind[0] == (1 << popcount(axes)) && k.split.pieces.size() == (1u << popcount(axes)) && fill,
              [&] { return describe_case(k) + ": " + children_summary(k.split) + (k.split.closed ? "" : ", not closed"); });
    }
  }

  // Prism claims in local axes: w = the invariant axis (CLOSE-PRISM-AXIS), u, v = the other two.
  Claim& w = claim("CLOSE-PRISM-W",
                   "every prism (12 orientations) split across {w} is closed: 2 prisms of the parent's own shape, one "
                   "in each half along w (Fig. 6)");
  Claim& uv = claim("CLOSE-PRISM-UV",
                    "every prism split across its two triangle axes {u,v} is closed: 2 prisms of the parent's own shape "
                    "and 1 brick (12 cases, Fig. 6)");
  Claim& uvw = claim("CLOSE-PRISM-UVW",
                     "every prism split across {u,v,w} is closed: 4 prisms of the parent's own shape and 2 bricks "
                     "(12 cases, Fig. 6)");
  Claim& prism_refused = claim("CLOSE-PRISM-REFUSED", "");
  const Case& prism_example = d.at(Kind::prism, 0, 1u);
  prism_refused.statement =
      "every prism split across a set with exactly one triangle axis ({u}, {v}, {u,w}, {v,w}; 48 cases) is not "
      "closed: some piece is none of the 37 shapes in its bounding box, e.g. the canonical prism " + formula(*prism_example.shape, "uvw") + " across {u} leaves the " +
      std::string(first_bad_piece(prism_example.split) ? describe_piece(*first_bad_piece(prism_example.split), 1u, "uvw") : "?");
  for (const Shape& s : cat.orbit(Kind::prism)) {
    const unsigned extrusion = invariant_axes(s);
    for (unsigned axes = 1; axes < 8; ++axes) {
      const Case& k = d.at(s, axes);
      const Census n = census(k.split);
      const int triangle_axes = popcount(axes & ~extrusion);
      const bool along_w = (axes & extrusion) != 0;
      auto why = [&] {
        return describe_case(k) + (k.split.closed ? ": closed, " + children_summary(k.split) : ": not closed") +
               " (" + std::to_string(n.same) + " of the parent's shape)";
      };
      if (popcount(extrusion) != 1) {
        prism_refused.check(false, [&] { return describe(s) + " has no unique extrusion axis"; });
      } else if (triangle_axes == 0) {
        w.check(k.split.closed && k.split.pieces.size() == 2 && n.same == 2, why);
      } else if (triangle_axes == 2 && !along_w) {
        uv.check(k.split.closed && k.split.pieces.size() == 3 && n.same == 2 && n.kind[0] == 1, why);
      } else if (triangle_axes == 2) {
        uvw.check(k.split.closed && k.split.pieces.size() == 6 && n.same == 4 && n.kind[0] == 2, why);
      } else {
        prism_refused.check(!k.split.closed, why);
      }
    }
  }

  Claim& pyramid = claim("CLOSE-PYRAMID-UVW",
                         "every pyramid (24 orientations) split across {u,v,w} is closed: 2 pyramids of the parent's "
                         "own shape, 2 prisms and 1 brick (Fig. 7)");
  Claim& pyramid_refused = claim("CLOSE-PYRAMID-REFUSED", "");
  const Case& pyramid_example = d.at(Kind::pyramid, 0, 3u);
  pyramid_refused.statement =
      "every pyramid split across any of the 6 axis sets other than {u,v,w} (144 cases) is not closed, e.g. the canonical pyramid " + formula(*pyramid_example.shape, "uvw") + " across {u,v} leaves the " +
      std::string(first_bad_piece(pyramid_example.split) ? describe_piece(*first_bad_piece(pyramid_example.split), 3u, "uvw") : "?");
  for (const Shape& s : cat.orbit(Kind::pyramid))
    for (unsigned axes = 1; axes < 8; ++axes) {
      const Case& k = d.at(s, axes);
      const Census n = census(k.split);
      auto why = [&] {
        return describe_case(k) + (k.split.closed ? ": closed, " + children_summary(k.split) : ": not closed");
      };
      if (axes == 7)
        pyramid.check(k.split.closed && k.split.pieces.size() == 5 && n.same == 2 && n.kind[2] == 2 && n.kind[1] == 2 &&
                          n.kind[0] == 1,
                      why);
      else
        pyramid_refused.check(!k.split.closed, why);
    }
}

Convex_polytope intersect_distinct(const Convex_polytope& a, const Convex_polytope& b) {
  std::vector<Half_space> h;
  auto add = [&](const Half_space& x) {
    for (const auto& y : h)
      if (y.normal == x.normal && y.offset == x.offset) return;
    h.push_back(x);
  };
  for (const auto& x : a.half_spaces()) add(x);
  for (const auto& x : b.half_spaces()) add(x);
  return Convex_polytope(std::move(h));
}

void prove_children(const Derivation& d) {
  {
    Claim& c = claim("CLOSE-VERTICES",
                     "every vertex of every child of every closed split (67 splits) is a vertex of the parent, the "
                     "midpoint of a parent edge, the centre of a parent quadrilateral face or the centre of the box");
    for (const Case& k : d.cases) {
      if (!k.split.closed) continue;
      const Skeleton sk = skeleton(*k.shape);
      for (const Piece& p : k.split.pieces)
        for (const auto& q : p.vertices)
          c.check(std::binary_search(sk.refinement_points.begin(), sk.refinement_points.end(), q), [&] {
            return describe_case(k) + ": vertex " + to_string(q) + " of the " + describe_piece(p, k.axes) +
                   " is none of " + to_string(sk.refinement_points);
          });
    }
  }
  {
    Claim& c = claim("CLOSE-TILING",
                     "in every one of the 259 splits the pieces lie in the parent, their volumes sum exactly to the "
                     "parent's and every two of them meet in a set of zero volume: the children tile the parent");
    for (const Case& k : d.cases) {
      Rational sum = 0;
      for (const Piece& p : k.split.pieces) {
        sum += p.volume;
        for (const auto& q : p.vertices)
          c.check(k.shape->polytope.side_of(q) <= 0, [&] {
            return describe_case(k) + ": vertex " + to_string(q) + " of the " + describe_piece(p, k.axes) +
                   " is outside the parent";
          });
      }
      c.check(sum == k.shape->volume, [&] {
        return describe_case(k) + ": pieces sum to volume " + to_string(sum) + ", parent " + to_string(k.shape->volume);
      });
      for (std::size_t i = 0; i < k.split.pieces.size(); ++i)
        for (std::size_t j = i + 1; j < k.split.pieces.size(); ++j) {
          const Piece &a = k.split.pieces[i], &b = k.split.pieces[j];
          const Rational overlap = intersect_distinct(a.polytope, b.polytope).volume();
          c.check(overlap == 0, [&] {
            return describe_case(k) + ": the " + describe_piece(a, k.axes) + " and the " + describe_piece(b, k.axes) +
                   " overlap in volume " + to_string(overlap);
          });
        }
    }
  }
  {
    Claim& c = claim("CLOSE-TYPES",
                     "every child of every closed split (67 splits) is a brick, prism or pyramid whose bounding box is "
                     "its whole sub-box, so it is a macro-element of an octant box and the derivation applies to it "
                     "again (closure, Theorem 5 (ii)); bricks and prisms never produce pyramids, a pyramid exactly 2");
    for (const Case& k : d.cases) {
      if (!k.split.closed) continue;
      const Census n = census(k.split);
      for (const Piece& p : k.split.pieces)
        c.check(p.shape != nullptr && p.bounds == p.sub_box, [&] {
          return describe_case(k) + ": the " + describe_piece(p, k.axes) + " does not fill its sub-box " +
                 to_string(p.sub_box);
        });
      c.check(n.kind[2] == (k.shape->kind == Kind::pyramid ? 2 : 0),
              [&] { return describe_case(k) + ": " + std::to_string(n.kind[2]) + " pyramid children"; });
    }
  }
  {
    Claim& c = claim("CLOSE-SUPERSET",
                     "for every axis set A of every shape (259 cases) the closed axis sets containing A have a unique "
                     "smallest element: A itself when closed; for a prism with one triangle axis both triangle axes "
                     "(plus w when w is in A); for a pyramid {u,v,w}");
    for (const Case& k : d.cases) {
      unsigned expected = k.axes;
      if (!k.split.closed) {
        if (k.shape->kind == Kind::pyramid) expected = 7u;
        if (k.shape->kind == Kind::prism) expected = k.axes | (7u & ~invariant_axes(*k.shape));
        if (k.shape->kind == Kind::brick) expected = 0;  // a brick split is never refused (CLOSE-BRICK)
      }
      c.check(k.superset != 0 && k.superset == expected, [&] {
        return describe_case(k) + ": smallest closed superset " +
               (k.superset == 0 ? std::string("not unique or none") : axes_string(k.superset)) + ", expected " +
               axes_string(expected);
      });
    }
  }
}

// ---------------------------------------------------------------------------------------------------
// TABLE-*: metree's split API against the derivation

metree::element::Element_type library_type(Kind kind) {
  switch (kind) {
    case Kind::brick: return metree::element::Element_type::brick;
    case Kind::prism: return metree::element::Element_type::prism;
    case Kind::pyramid: return metree::element::Element_type::pyramid;
  }
  return metree::element::Element_type::brick;
}

std::string type_name(metree::element::Element_type t) { return metree::element::to_string(t); }

/// A lattice box of the library and the per-axis affine map x -> (x - min) / extent onto the unit cube.
struct Library_box {
  metree::element::Lattice_box box;

  std::string text() const { return metree::to_string(box.min) + "-" + metree::to_string(box.max); }
  Rational unit(int axis, const Rational& x) const {
    return Rational((x - static_cast<long>(box.min[axis])) / static_cast<long>(box.extent(axis)));
  }
  Rational_point unit(const Rational_point& x) const { return {unit(0, x[0]), unit(1, x[1]), unit(2, x[2])}; }
  Rational_point unit(const metree::Lattice_point& p) const { return unit(metree::element::to_rational(p)); }
  /// The element's vertices (metree::vertices) in the unit cube, sorted; `raw` counts them with repetitions.
  Vertex_set unit_vertices(const metree::element::Element& e, std::size_t* raw = nullptr) const {
    Vertex_set v;
    for (const auto& p : metree::element::vertices(e)) v.push_back(unit(p));
    if (raw) *raw = v.size();
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
  }
  Rational volume() const {
    return Rational(static_cast<long>(box.extent(0))) * static_cast<long>(box.extent(1)) * static_cast<long>(box.extent(2));
  }
  metree::element::Element element(Kind kind, int orientation) const {
    metree::element::Element e;
    e.type = library_type(kind);
    e.orientation = static_cast<std::uint8_t>(orientation);
    e.box = box;
    return e;
  }
};

Library_box make_box(metree::Lattice_coordinate x0, metree::Lattice_coordinate y0, metree::Lattice_coordinate z0,
                     metree::Lattice_coordinate x1, metree::Lattice_coordinate y1, metree::Lattice_coordinate z1) {
  Library_box b;
  b.box.min = metree::Lattice_point{{x0, y0, z0}};
  b.box.max = metree::Lattice_point{{x1, y1, z1}};
  return b;
}

/// A child as the proof compares it: type name, box in the unit cube, exact vertex set.
struct Child {
  std::string type;
  Box box;
  Vertex_set vertices;
  friend bool operator==(const Child&, const Child&) = default;
};

std::string child_string(const Child& c) { return c.type + " in " + to_string(c.box) + " with vertices " + to_string(c.vertices); }

/// The library orientation of each derived shape, -1 when none.
using Orientation_map = std::array<std::vector<int>, 3>;

Orientation_map check_orientations(const Derivation& d, const Library_box& lb, Claim& c) {
  const Catalogue& cat = d.catalogue;
  Orientation_map orientation_of;
  for (Kind kind : all_kinds) {
    const auto& orbit = cat.orbit(kind);
    orientation_of[slot(kind)].assign(orbit.size(), -1);
    const int count = metree::element::orientation_count(library_type(kind));
    c.check(static_cast<std::size_t>(count) == orbit.size(), [&] {
      return std::string(name(kind)) + ": library has " + std::to_string(count) + " orientations, derived " +
             std::to_string(orbit.size());
    });
    for (int o = 0; o < count; ++o) {
      const metree::element::Element e = lb.element(kind, o);
      std::size_t raw = 0;
      const Vertex_set v = lb.unit_vertices(e, &raw);
      Vertex_set poly;
      for (const auto& q : metree::element::polytope(e).vertices()) poly.push_back(lb.unit(q));
      std::sort(poly.begin(), poly.end());
      const Rational vol = metree::element::volume(e) / lb.volume();
      const auto match = std::find_if(orbit.begin(), orbit.end(), [&](const Shape& s) { return s.vertices == v; });
      c.check(match != orbit.end() && orientation_of[slot(kind)][static_cast<std::size_t>(match->index)] == -1 &&
                  raw == v.size() && poly == v && vol == match->volume,
              [&] {
                return std::string(name(kind)) + " orientation " + std::to_string(o) + " in " + lb.text() +
                       ": vertices " + to_string(v) + " (" + std::to_string(raw) + " listed), polytope vertices " +
                       to_string(poly) + ", volume " + to_string(vol) + " of the box" +
                       (match == orbit.end() ? " - no derived shape has these vertices" : " - duplicate or mismatch");
              });
      if (match != orbit.end()) orientation_of[slot(kind)][static_cast<std::size_t>(match->index)] = o;
    }
    for (const Shape& s : orbit)
      c.check(orientation_of[slot(kind)][static_cast<std::size_t>(s.index)] >= 0,
              [&] { return describe(s) + " is no library orientation"; });
  }
  return orientation_of;
}

void check_cases(const Derivation& d, const Library_box& lb, const Orientation_map& orientation_of, Claim& closed,
                 Claim& superset, Claim& refusal, Claim& children) {
  for (const Case& k : d.cases) {
    const int o = orientation_of[slot(k.shape->kind)][static_cast<std::size_t>(k.shape->index)];
    const std::string where = describe_case(k);
    if (o < 0) {
      const auto missing = [&] { return where + ": no library orientation has these vertices"; };
      closed.check(false, missing);
      superset.check(false, missing);
      (k.split.closed ? children : refusal).check(false, missing);
      continue;
    }
    const metree::element::Element e = lb.element(k.shape->kind, o);
    const metree::element::Axis_set axes(k.axes);
    const std::string lib = " (library orientation " + std::to_string(o) + " in " + lb.text() + ")";
    try {
      const bool is = metree::element::is_closed_split(e, axes);
      closed.check(is == k.split.closed, [&] {
        return where + lib + ": library says " + (is ? "closed" : "not closed") + ", derived " +
               (k.split.closed ? "closed" : "not closed") +
               (k.split.closed ? "" : "; e.g. the " + describe_piece(*first_bad_piece(k.split), k.axes));
      });
    } catch (const std::exception& x) {
      closed.check(false, [&] { return where + lib + ": is_closed_split threw " + x.what(); });
    }
    try {
      const unsigned got = metree::element::smallest_closed_superset(e, axes).bits();
      superset.check(got == k.superset, [&] {
        return where + lib + ": library " + axes_string(got) + ", derived " + axes_string(k.superset);
      });
    } catch (const std::exception& x) {
      superset.check(false, [&] { return where + lib + ": smallest_closed_superset threw " + x.what(); });
    }

    std::vector<Child> derived;
    for (const Piece& p : k.split.pieces)
      derived.push_back({p.shape ? name(p.shape->kind) : "none", p.sub_box, p.vertices});
    std::sort(derived.begin(), derived.end(), [](const Child& a, const Child& b) { return a.vertices < b.vertices; });
    try {
      const metree::element::Children got = metree::element::split(e, axes);
      std::vector<Child> library;
      for (const metree::element::Element& child : got)
        library.push_back({type_name(child.type), Box{lb.unit(child.box.min), lb.unit(child.box.max)}, lb.unit_vertices(child)});
      std::sort(library.begin(), library.end(), [](const Child& a, const Child& b) { return a.vertices < b.vertices; });
      if (!k.split.closed) {
        refusal.check(false, [&] {
          return where + lib + ": split returned " + std::to_string(got.size()) + " children, but the " +
                 describe_piece(*first_bad_piece(k.split), k.axes);
        });
        continue;
      }
      children.check(library == derived, [&] {
        for (const Child& c : library)
          if (std::find(derived.begin(), derived.end(), c) == derived.end())
            return where + lib + ": library child " + child_string(c) + " is not a derived child";
        for (const Child& c : derived)
          if (std::find(library.begin(), library.end(), c) == library.end())
            return where + lib + ": derived child " + child_string(c) + " is missing from the library's children";
        return where + lib + ": " + std::to_string(library.size()) + " library children, " +
               std::to_string(derived.size()) + " derived";
      });
    } catch (const metree::element::Unclosed_split_error& x) {
      if (k.split.closed) {
        children.check(false, [&] { return where + lib + ": split refused a closed split: " + x.what(); });
      } else {
        const unsigned got = x.suggestion().bits();
        refusal.check(got == k.superset, [&] {
          return where + lib + ": suggestion " + axes_string(got) + ", derived " + axes_string(k.superset);
        });
      }
    } catch (const std::exception& x) {
      (k.split.closed ? children : refusal).check(false, [&] { return where + lib + ": split threw " + x.what(); });
    }
  }
}

void check_library(const Derivation& d) {
  // The box of the brief: (0,0,0)-(2,2,2) in lattice units, so midpoints are integers; unit = lattice / 2.
  const Library_box cube = make_box(0, 0, 0, 2, 2, 2);
  const Orientation_map orientation_of = check_orientations(
      d, cube,
      claim("TABLE-ORIENTATIONS",
            "metree::orientation_count is 1, 12, 24 and the library's orientations, as exact vertex sets of "
            "metree::vertices and of metree::polytope in the lattice box (0,0,0)-(2,2,2) scaled to the unit cube, are "
            "exactly the derived orbits, one to one, with the derived volumes"));
  Claim& closed = claim("TABLE-CLOSED",
                        "metree::is_closed_split agrees with the derivation in all 259 cases (type, orientation, "
                        "global axis set)");
  Claim& superset = claim("TABLE-SUPERSET",
                          "metree::smallest_closed_superset equals the derived smallest closed superset in all 259 "
                          "cases");
  Claim& refusal = claim("TABLE-REFUSAL",
                         "metree::split throws Unclosed_split_error for each of the 192 non-closed cases, and its "
                         "suggestion() is the derived smallest closed superset");
  Claim& children = claim("TABLE-CHILDREN",
                          "metree::split returns, for each of the 67 closed cases, exactly the derived children: the "
                          "same set of (type, sub-box, exact vertex set), compared in the unit cube");
  check_cases(d, cube, orientation_of, closed, superset, refusal, children);

  // The unit-cube argument covers the mathematics in every box; whether the library's own box arithmetic
  // (midpoints, offsets, orientation numbering) is equivariant too is checked in one anisotropic,
  // translated box with mixed signs.
  const Library_box other = make_box(-6, 2, 10, 2, 6, 22);
  Claim& box = claim("TABLE-BOX",
                     "in the anisotropic, translated lattice box " + other.text() +
                         " the library's orientations (same numbering), closedness, closed supersets, refusals and "
                         "children, mapped to the unit cube by x -> (x - min) / extent, agree with the derivation in "
                         "all 259 cases as well");
  const Orientation_map other_orientation_of = check_orientations(d, other, box);
  box.check(other_orientation_of == orientation_of,
            [&] { return "the orientation numbering in " + other.text() + " differs from that in " + cube.text(); });
  check_cases(d, other, other_orientation_of, box, box, box, box);
}

}  // namespace

int main() {
  return metree::proofs::run_proof("CLOSE-RUN", [] {
    const Derivation d = derive();
    print_table(d);
    prove_symmetries_and_orbits(d);
    prove_axes_and_equivariance(d);
    prove_split_table(d);
    prove_children(d);
    check_library(d);
  });
}
