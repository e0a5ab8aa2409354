#pragma once
// Exact oracles for a fitted macro-grid (docs/geometry.md, "Properties of the macro-grid"). Each returns
// nothing when the property holds and otherwise a description of the first violation, so that a failing
// property prints a readable counterexample.
//
//   FIT-INSIDE  every atom of every macro-element lies strictly inside the element's region and outside
//               every other region, the elements of a cell are interior-disjoint, and the exact volumes
//               of each region's elements add up to the region's volume (so the elements tile it);
//   FIT-FACES   every face of every region's boundary polyhedron is the union of the region's
//               macro-element faces that lie in it (exact areas of exact polygon intersections);
//   FIT-CONFORM face-to-face: every face of a macro-element is either on the device boundary (no other
//               element meets it in positive area from the other side) or it is exactly a face (the same
//               vertex set) of exactly one other macro-element. This does NOT hold for every device
//               (docs/geometry.md): a brick's square can meet the triangle of a prism or pyramid of the
//               neighbouring cell. What holds is
//   FIT-NESTED  whenever two macro-element faces meet in positive area from opposite sides, the vertex
//               set of one contains that of the other: they are equal, or one is a cell face (or a
//               diagonal rectangle) and the other one of its halves cut by a diagonal, so no vertex of
//               one lies inside an edge or the interior of the other.
#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "metree/geometry/cut_patterns.hpp"
#include "metree/geometry/fit.hpp"
#include "metree/kernel/vector.hpp"

namespace metree::testing {
using namespace metree::element;
using namespace metree::geometry;


using Polygon_3 = std::vector<Rational_point>;

inline std::string show(const Polygon_3& polygon) {
  std::string s = "[";
  for (std::size_t i = 0; i < polygon.size(); ++i) s += (i ? " " : "") + to_exact_string(polygon[i]);
  return s + "]";
}

inline Rational_point physical_point(const Lattice_frame& frame, const Lattice_point& p) {
  const Point_3 x = frame.physical(p);
  return {x.x(), x.y(), x.z()};
}

inline std::vector<Polygon_3> physical_faces(const Element& e, const Lattice_frame& frame) {
  std::vector<Polygon_3> faces;
  for (int f = 0; f < topology(e.type).face_count; ++f) {
    Polygon_3 polygon;
    for (const auto& p : face_vertices(e, f)) polygon.push_back(physical_point(frame, p));
    faces.push_back(std::move(polygon));
  }
  return faces;
}

// ---- Planar polygon geometry, exact ---------------------------------------------------------------

using Polygon_2 = std::vector<std::array<Rational, 2>>;

// Orientation-preserving: the two other axes in cyclic order, so that a counter-clockwise polygon seen
// along +axis stays counter-clockwise.
inline Polygon_2 project(const Polygon_3& polygon, std::size_t drop) {
  Polygon_2 q;
  for (const auto& p : polygon) q.push_back({p[(drop + 1) % 3], p[(drop + 2) % 3]});
  return q;
}

// Sutherland-Hodgman: `subject` (any simple polygon) clipped by the convex polygon `clip`; the result
// may contain zero-width bridges but its signed area is that of the intersection.
inline Polygon_2 clip_by_convex(Polygon_2 subject, Polygon_2 clip) {
  if (twice_signed_area(clip) < 0) std::reverse(clip.begin(), clip.end());
  for (std::size_t i = 0; i < clip.size() && !subject.empty(); ++i) {
    const auto& a = clip[i];
    const auto& b = clip[(i + 1) % clip.size()];
    auto side = [&](const std::array<Rational, 2>& p) { return Rational((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])); };
    Polygon_2 out;
    for (std::size_t j = 0; j < subject.size(); ++j) {
      const auto& p = subject[j];
      const auto& q = subject[(j + 1) % subject.size()];
      const Rational sp = side(p), sq = side(q);
      if (sp >= 0) out.push_back(p);
      if ((sp > 0 && sq < 0) || (sp < 0 && sq > 0)) {
        const Rational t = sp / (sp - sq);
        out.push_back({Rational(p[0] + t * (q[0] - p[0])), Rational(p[1] + t * (q[1] - p[1]))});
      }
    }
    subject = std::move(out);
  }
  return subject;
}

// |area of (subject ∩ clip)| in the projection (twice, unsigned), clip convex.
inline Rational overlap(const Polygon_2& subject, const Polygon_2& clip) {
  Polygon_2 s = subject;
  if (twice_signed_area(s) < 0) std::reverse(s.begin(), s.end());
  return abs(twice_signed_area(clip_by_convex(std::move(s), clip)));
}

// The plane of a polygon as (primitive direction up to a positive factor, offset): polygons of one plane
// with the same orientation get the same key.
inline std::pair<std::array<Rational, 3>, Rational> oriented_plane(const Polygon_3& polygon) {
  auto n = polygon_normal(polygon);
  Rational scale = 0;
  for (const auto& c : n)
    if (c != 0) { scale = abs(c); break; }
  for (auto& c : n) c /= scale;
  return {n, dot(n, {polygon[0][0], polygon[0][1], polygon[0][2]})};
}

// ---- The oracles ----------------------------------------------------------------------------------

inline std::optional<std::string> inside_violation(const Device& device, const Macro_grid& grid) {
  std::vector<Region_polyhedron> regions;
  for (const auto& r : device.regions) regions.push_back(boundary(r.shape));
  std::vector<Rational> sum(regions.size(), 0);
  std::map<Lattice_box, Atom_mask> used;
  const Lattice_coordinate unit = Lattice_coordinate{1} << grid.frame.max_depth();
  for (const auto& m : grid.elements) {
    sum[m.region] += physical_volume(m.element, grid.frame);
    const Atom_mask atoms = atom_mask(m.element.type, m.element.orientation);
    if (m.element.box.extent(0) != unit || m.element.box.extent(1) != unit || m.element.box.extent(2) != unit)
      return "macro-element " + to_string(m.element) + " is not one tensor cell";
    Atom_mask& cell = used[m.element.box];
    if (cell & atoms) return "macro-elements overlap in the cell of " + to_string(m.element);
    cell |= atoms;
    const Rational_point lo = physical_point(grid.frame, m.element.box.min), hi = physical_point(grid.frame, m.element.box.max);
    for (int a = 0; a < atom_count(); ++a) {
      if (!((atoms >> a) & 1u)) continue;
      Rational_point x;
      for (std::size_t k = 0; k < 3; ++k) x[k] = lo[k] + atom_interior_point(a)[k] * (hi[k] - lo[k]);
      for (std::size_t r = 0; r < regions.size(); ++r) {
        const int side = side_of(regions[r], x);
        if (r == m.region && side != -1)
          return "macro-element " + to_string(m.element) + " of region '" + device.regions[r].name + "' has atom " +
                 std::to_string(a) + " outside its region (at " + to_exact_string(x) + ")";
        if (r != m.region && side != 1)
          return "macro-element " + to_string(m.element) + " of region '" + device.regions[m.region].name +
                 "' has atom " + std::to_string(a) + " inside region '" + device.regions[r].name + "' (at " + to_exact_string(x) + ")";
      }
    }
  }
  for (std::size_t r = 0; r < regions.size(); ++r)
    if (sum[r] != volume(regions[r]))
      return "region '" + device.regions[r].name + "' has volume " + to_exact_string(volume(regions[r])) +
             " but its macro-elements " + to_exact_string(sum[r]);
  return std::nullopt;
}

inline std::optional<std::string> boundary_faces_violation(const Device& device, const Macro_grid& grid) {
  // The element faces of each region, by oriented plane.
  std::map<std::pair<std::uint32_t, std::pair<std::array<Rational, 3>, Rational>>, std::vector<Polygon_3>> faces;
  for (const auto& m : grid.elements)
    for (auto& f : physical_faces(m.element, grid.frame)) faces[{m.region, oriented_plane(f)}].push_back(std::move(f));
  for (std::uint32_t r = 0; r < device.regions.size(); ++r) {
    const Region_polyhedron p = boundary(device.regions[r].shape);
    for (std::size_t fi = 0; fi < p.faces.size(); ++fi) {
      Polygon_3 face;
      for (int i : p.faces[fi]) face.push_back(p.vertices[static_cast<std::size_t>(i)]);
      const auto plane = oriented_plane(face);
      const std::size_t drop = dominant_axis(plane.first);
      const Polygon_2 F = project(face, drop);
      Rational covered = 0;
      const auto it = faces.find({r, plane});
      if (it != faces.end())
        for (const auto& g : it->second) {
          const Polygon_2 G = project(g, drop);
          const Rational both = overlap(F, G);
          if (both != 0 && both != abs(twice_signed_area(G)))
            return "region '" + device.regions[r].name + "' face " + std::to_string(fi) + " " + show(face) +
                   " meets the macro-element face " + show(g) + " only in part";
          covered += both;
        }
      if (covered != abs(twice_signed_area(F)))
        return "region '" + device.regions[r].name + "' face " + std::to_string(fi) + " " + show(face) +
               " is not covered by macro-element faces: twice its area is " + to_exact_string(abs(twice_signed_area(F))) +
               ", theirs " + to_exact_string(covered);
    }
  }
  return std::nullopt;
}

inline std::optional<std::string> conformity_violation(const Macro_grid& grid, bool strict) {
  struct Face {
    std::size_t element;
    Polygon_3 polygon;
    std::vector<Rational_point> sorted;
  };
  std::map<std::pair<std::array<Rational, 3>, Rational>, std::vector<Face>> by_plane;
  for (std::size_t e = 0; e < grid.elements.size(); ++e)
    for (auto& f : physical_faces(grid.elements[e].element, grid.frame)) {
      auto sorted = f;
      std::sort(sorted.begin(), sorted.end());
      by_plane[oriented_plane(f)].push_back({e, std::move(f), std::move(sorted)});
    }
  for (const auto& [plane, list] : by_plane) {
    auto opposite_plane = plane;
    for (auto& c : opposite_plane.first) c = -c;
    opposite_plane.second = -opposite_plane.second;
    const auto it = by_plane.find(opposite_plane);
    const std::size_t drop = dominant_axis(plane.first);
    for (const auto& g : list) {
      const Polygon_2 G = project(g.polygon, drop);
      std::vector<const Face*> meeting;
      if (it != by_plane.end())
        for (const auto& h : it->second)
          if (overlap(G, project(h.polygon, drop)) != 0) meeting.push_back(&h);
      if (meeting.empty()) continue;  // on the device boundary
      auto nested = [&](const Face* h) {
        const auto& small = h->sorted.size() <= g.sorted.size() ? h->sorted : g.sorted;
        const auto& large = h->sorted.size() <= g.sorted.size() ? g.sorted : h->sorted;
        return std::includes(large.begin(), large.end(), small.begin(), small.end());
      };
      const bool ok = strict ? meeting.size() == 1 && meeting[0]->sorted == g.sorted : std::all_of(meeting.begin(), meeting.end(), nested);
      if (!ok) {
        std::string others;
        for (const Face* h : meeting) others += " " + to_string(grid.elements[h->element].element) + " face " + show(h->polygon);
        return std::string(strict ? "not face-to-face" : "not nested") + ": face " + show(g.polygon) + " of " + to_string(grid.elements[g.element].element) +
               " (region " + std::to_string(grid.elements[g.element].region) + ") meets" + others;
      }
    }
  }
  return std::nullopt;
}

inline std::optional<std::string> face_to_face_violation(const Macro_grid& grid) { return conformity_violation(grid, true); }
inline std::optional<std::string> nested_faces_violation(const Macro_grid& grid) { return conformity_violation(grid, false); }

}  // namespace metree::testing
