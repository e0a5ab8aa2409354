// The refinement criteria of criteria.hpp (docs/refinement.md).
#include "metree/forest/criteria.hpp"

#include <algorithm>
#include <map>
#include <unordered_set>

#include "metree/kernel/elementary_enclosures.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/kernel/parallel.hpp"
#include "metree/kernel/vector.hpp"

namespace metree::forest {
using element::Axis_set;
using element::topology;
using element::vertices;
using geometry::Device;
using geometry::Macro_grid;
using geometry::Refinement_input;
using geometry::Size_limits;

namespace {

Rational_point physical_point(const Lattice_frame& frame, const Lattice_point& p) {
  return {frame.physical(0, p[0]), frame.physical(1, p[1]), frame.physical(2, p[2])};
}

// A box of doubles around physical_point(frame, p): X[i] + (X[i+1] - X[i]) r / 2^D with the grid lines
// enclosed and r / 2^D exact (r < 2^D <= 2^46); nothing when a line is beyond the doubles.
std::optional<Enclosed_point> physical_enclosure(const Lattice_frame& frame, const Lattice_point& p) {
  using enclosures::Interval;
  const Lattice_coordinate unit = Lattice_coordinate{1} << frame.max_depth();
  Enclosed_point box;
  for (int axis = 0; axis < 3; ++axis) {
    const auto k = static_cast<std::size_t>(axis);
    const auto& lines = frame.lines(axis);
    const auto index = static_cast<std::size_t>(p[k] / unit);
    const Lattice_coordinate offset = p[k] % unit;
    const auto line = enclosures::enclosure(lines.at(index));
    if (!line) return std::nullopt;
    if (offset == 0) {
      box[k] = {line->inf(), line->sup()};
      continue;
    }
    const auto next = enclosures::enclosure(lines.at(index + 1));
    if (!next) return std::nullopt;
    const CGAL::Protect_FPU_rounding<true> upward;
    const Interval x = *line + (*next - *line) * std::ldexp(static_cast<double>(offset), -frame.max_depth());
    box[k] = {x.inf(), x.sup()};
  }
  return box;
}

std::uint32_t region_index(const Device& device, const std::string& name) {
  for (std::size_t r = 0; r < device.regions.size(); ++r)
    if (device.regions[r].name == name) return static_cast<std::uint32_t>(r);
  throw Input_error("the refinement criteria name an unknown region '" + name + "'");
}

// Whether the closed box [lo, hi] and the closed convex polygon meet: the separating axis theorem, with
// the box's axes, the polygon's normal and the cross products of both sets of edge directions.
bool box_meets_polygon(const Rational_point& lo, const Rational_point& hi, const std::vector<Rational_point>& polygon) {
  std::vector<Rational_point> axes = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::size_t n = polygon.size();
  axes.push_back(cross(subtract(polygon[1], polygon[0]), subtract(polygon[2], polygon[0])));
  for (std::size_t i = 0; i < n; ++i) {
    const Rational_point edge = subtract(polygon[(i + 1) % n], polygon[i]);
    for (int k = 0; k < 3; ++k) {
      Rational_point e{0, 0, 0};
      e[static_cast<std::size_t>(k)] = 1;
      axes.push_back(cross(e, edge));
    }
  }
  for (const auto& axis : axes) {
    bool zero = true;
    for (const auto& c : axis) zero = zero && sgn(c) == 0;
    if (zero) continue;
    Rational poly_lo = dot(axis, polygon[0]), poly_hi = poly_lo;
    for (const auto& v : polygon) {
      const Rational d = dot(axis, v);
      poly_lo = std::min(poly_lo, d);
      poly_hi = std::max(poly_hi, d);
    }
    // The box's projection: per component, the end that minimises or maximises it.
    Rational box_lo = 0, box_hi = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const Rational a = axis[k] * lo[k], b = axis[k] * hi[k];
      box_lo += std::min(a, b);
      box_hi += std::max(a, b);
    }
    if (box_hi < poly_lo || poly_hi < box_lo) return false;
  }
  return true;
}

// The separating axis test's first three axes (the box's own) on the polygon's bounding box: most
// interface faces are far from most leaves, and this decides those without arithmetic.
bool boxes_meet(const Rational_point& lo, const Rational_point& hi, const Rational_point& other_lo,
                const Rational_point& other_hi) {
  for (std::size_t k = 0; k < 3; ++k)
    if (hi[k] < other_lo[k] || other_hi[k] < lo[k]) return false;
  return true;
}

// Four distinct vertices, each at a corner of the bounding box in the face's plane (normal to one
// axis): then they are the rectangle's four corners, and the convex face is its bounding box.
bool is_its_bounding_box(const Interface_face& face) {
  if (face.vertices.size() != 4 || face.normal_axes.size() != 1) return false;
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t k = 0; k < 3; ++k)
      if (face.vertices[i][k] != face.lo[k] && face.vertices[i][k] != face.hi[k]) return false;
    for (std::size_t j = 0; j < i; ++j)
      if (face.vertices[i] == face.vertices[j]) return false;
  }
  return true;
}

Interface_face interface_face(const Lattice_frame& frame, const std::vector<Lattice_point>& vertices) {
  Interface_face face;
  for (const auto& v : vertices) face.vertices.push_back(physical_point(frame, v));
  face.lo = face.hi = face.vertices.front();
  for (const auto& v : face.vertices)
    for (std::size_t k = 0; k < 3; ++k) {
      if (v[k] < face.lo[k]) face.lo[k] = v[k];
      if (face.hi[k] < v[k]) face.hi[k] = v[k];
    }
  const auto normal = polygon_normal(face.vertices);
  for (int k = 0; k < 3; ++k)
    if (sgn(normal[static_cast<std::size_t>(k)]) != 0) face.normal_axes = face.normal_axes | Axis_set::of(k);
  face.is_its_bounding_box = is_its_bounding_box(face);
  return face;
}

// The faces where macro-elements of regions a and b meet: faces with the same vertex set, and nested
// faces (docs/geometry.md, FIT-NESTED: a square or diagonal rectangle against one of its halves, whose
// three vertices are three of its four), for which the half is the interface.
std::vector<Interface_face> interface_faces_of(const Macro_grid& grid, std::uint32_t a, std::uint32_t b) {
  struct Face {
    std::uint32_t region;
    std::vector<Lattice_point> vertices, sorted;
  };
  std::vector<Face> faces;
  std::map<std::vector<Lattice_point>, std::vector<std::size_t>> by_key;
  std::map<Lattice_point, std::vector<std::size_t>> by_vertex;  // the faces of region b at each vertex
  for (const auto& m : grid.elements) {
    if (m.region != a && m.region != b) continue;
    for (int f = 0; f < topology(m.element.type).face_count; ++f) {
      Face face{m.region, face_vertices(m.element, f), {}};
      face.sorted = face.vertices;
      std::sort(face.sorted.begin(), face.sorted.end());
      by_key[face.sorted].push_back(faces.size());
      if (m.region == b)
        for (const auto& v : face.vertices) by_vertex[v].push_back(faces.size());
      faces.push_back(std::move(face));
    }
  }
  std::vector<Interface_face> result;
  for (const auto& [key, sides] : by_key) {
    if (sides.size() == 2 && faces[sides[0]].region != faces[sides[1]].region) {
      result.push_back(interface_face(grid.frame, faces[sides[0]].vertices));
      continue;
    }
    if (sides.size() != 1 || faces[sides[0]].region != a) continue;
    const Face& f = faces[sides[0]];
    std::vector<std::size_t> candidates;  // the faces of region b at some vertex of f, once each
    for (const auto& v : f.vertices)
      if (const auto it = by_vertex.find(v); it != by_vertex.end()) candidates.insert(candidates.end(), it->second.begin(), it->second.end());
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    for (const std::size_t g : candidates) {
      const Face& other = faces[g];
      if (other.sorted.size() == f.sorted.size() || by_key[other.sorted].size() != 1) continue;
      const Face& small = f.sorted.size() < other.sorted.size() ? f : other;
      const Face& large = f.sorted.size() < other.sorted.size() ? other : f;
      if (std::includes(large.sorted.begin(), large.sorted.end(), small.sorted.begin(), small.sorted.end()))
        result.push_back(interface_face(grid.frame, small.vertices));
    }
  }
  return result;
}

void take_smaller(std::optional<Rational>& current, const std::optional<Rational>& other) {
  if (other && (!current || *other < *current)) current = other;
}

}  // namespace

Refinement_criteria::Refinement_criteria(const Device& device, const Macro_grid& grid, Refinement_input input,
                                         Doping_field doping, std::vector<Sample_field> fields)
    : frame_(grid.frame), input_(std::move(input)), doping_(std::move(doping)), fields_(std::move(fields)) {
  if (fields_.size() != input_.fields.size())
    throw Input_error("the refinement criteria need one sample field per [[refinement.field]]");
  for (const auto& b : input_.boxes) {
    if (b.min.has_value() != b.max.has_value()) throw Input_error("a refinement box needs both min and max");
    box_regions_.push_back(b.region ? std::optional(region_index(device, *b.region)) : std::nullopt);
  }
  for (const auto& f : input_.interfaces)
    interface_faces_.push_back(interface_faces_of(grid, region_index(device, f.regions[0]), region_index(device, f.regions[1])));
}

namespace {

Leaf_view leaf_view(const Forest_node& node, Rational_point min, Rational_point max) {
  Leaf_view v{node, std::move(min), std::move(max), {}};
  for (std::size_t k = 0; k < 3; ++k) v.extent[k] = v.max[k] - v.min[k];
  return v;
}

}  // namespace

Leaf_view Refinement_criteria::view(const Forest_node& node) const {
  return leaf_view(node, physical_point(frame_, node.element.box.min), physical_point(frame_, node.element.box.max));
}

Leaf_view Refinement_criteria::view(const Forest_node& node, const Criteria_cache& cache) const {
  const auto physical = [&](const Lattice_point& p) -> Rational_point {
    return {cache.physical_coordinates[0].at(p[0]), cache.physical_coordinates[1].at(p[1]), cache.physical_coordinates[2].at(p[2])};
  };
  return leaf_view(node, physical(node.element.box.min), physical(node.element.box.max));
}

void Refinement_criteria::add_physical_coordinates(const Forest& forest, const std::vector<Node_index>& leaves,
                                                   Criteria_cache& cache, unsigned threads) const {
  struct Missing {
    int axis;
    Lattice_coordinate coordinate;
  };
  std::vector<Missing> missing;
  std::array<std::unordered_set<Lattice_coordinate>, 3> listed;
  for (const Node_index leaf : leaves) {
    const element::Lattice_box& box = forest.node(leaf).element.box;
    for (int axis = 0; axis < 3; ++axis)
      for (const Lattice_coordinate c : {box.min[axis], box.max[axis]})
        if (!cache.physical_coordinates[static_cast<std::size_t>(axis)].contains(c) &&
            listed[static_cast<std::size_t>(axis)].insert(c).second)
          missing.push_back({axis, c});
  }
  std::vector<Rational> values(missing.size());
  parallel::parallel_for(missing.size(), threads, [&](std::size_t i) { values[i] = frame_.physical(missing[i].axis, missing[i].coordinate); });
  for (std::size_t i = 0; i < missing.size(); ++i)
    cache.physical_coordinates[static_cast<std::size_t>(missing[i].axis)].emplace(missing[i].coordinate, std::move(values[i]));
}

Size_limits Refinement_criteria::limits(const Leaf_view& leaf) const {
  Size_limits l = input_.limits;
  for (std::size_t i = 0; i < input_.boxes.size(); ++i) {
    const auto& b = input_.boxes[i];
    if (box_regions_[i] && *box_regions_[i] != leaf.node.region) continue;
    if (b.min) {
      bool overlaps = true;
      for (std::size_t k = 0; k < 3; ++k) overlaps = overlaps && leaf.min[k] < (*b.max)[k] && (*b.min)[k] < leaf.max[k];
      if (!overlaps) continue;
    }
    for (std::size_t k = 0; k < 3; ++k) {
      take_smaller(l.max_size[k], b.limits.max_size[k]);
      take_smaller(l.min_size[k], b.limits.min_size[k]);
    }
  }
  return l;
}

Axis_set Refinement_criteria::size_request(const Leaf_view& leaf) const {
  const Size_limits l = limits(leaf);
  Axis_set axes;
  for (int k = 0; k < 3; ++k) {
    const auto& max = l.max_size[static_cast<std::size_t>(k)];
    if (max && leaf.extent[static_cast<std::size_t>(k)] > *max) axes = axes | Axis_set::of(k);
  }
  return axes;
}

// Calls f(a, b, k) for every edge ab of the element parallel to axis k: the pairs of vertices that differ
// in one coordinate only, which for all three types are exactly their axis-parallel edges.
template <typename Vertices, typename F>
void for_each_axis_edge(const Vertices& vertices, F&& f) {
  for (std::size_t i = 0; i < vertices.size(); ++i)
    for (std::size_t j = i + 1; j < vertices.size(); ++j) {
      int differing = 0, axis = 0;
      for (int k = 0; k < 3; ++k)
        if (vertices[i][k] != vertices[j][k]) ++differing, axis = k;
      if (differing == 1) f(vertices[i], vertices[j], axis);
    }
}

namespace {
// The number of a leaf corner, which Forest::refine and the constructor entered in the point table.
Point_number corner_number(const Forest& forest, const Lattice_point& corner) {
  const auto number = forest.find_point(corner);
  if (!number) throw Internal_error("refinement: a leaf corner is not in the forest's point table");
  return *number;
}
}  // namespace

void Refinement_criteria::add_doping_enclosures(const Forest& forest, const std::vector<Node_index>& leaves,
                                                Criteria_cache& cache, unsigned threads) const {
  if (!input_.max_asinh_difference || doping_.empty()) return;
  struct Missing {
    std::uint32_t doping_class, region;
    Point_number number;
  };
  std::vector<Missing> missing;
  std::vector<std::vector<char>> listed;  // per class and point number: in `missing` already
  for (const Node_index leaf : leaves) {
    const Forest_node& node = forest.node(leaf);
    const std::uint32_t doping_class = doping_.doping_class(node.region);
    if (doping_class == 0) continue;
    if (cache.asinh_by_class.size() <= doping_class) cache.asinh_by_class.resize(doping_class + 1);
    if (listed.size() <= doping_class) listed.resize(doping_class + 1);
    auto& known = cache.asinh_by_class[doping_class];
    auto& seen = listed[doping_class];
    known.resize(std::max(known.size(), forest.point_count()));
    seen.resize(forest.point_count());
    for (const Lattice_point& p : element_vertices(node.element)) {
      const Point_number n = corner_number(forest, p);
      if (known[n] || seen[n]) continue;
      seen[n] = 1;
      missing.push_back({doping_class, node.region, n});
    }
  }
  // The regions of one doping class have the same profiles, so any of them gives the enclosure.
  std::vector<Enclosure> values(missing.size());
  parallel::parallel_for(missing.size(), threads, [&](std::size_t i) {
    // Doubles first; MPFR where they cannot bound the value. Either is an enclosure, and every
    // decision on them is exact (Doping_field::asinh_difference_exceeds), so the forest is the same.
    const Lattice_point& point = forest.points()[missing[i].number];
    const auto box = physical_enclosure(frame_, point);
    const auto in_doubles = box ? doping_.asinh_enclosure_in_doubles(*box, missing[i].region) : std::nullopt;
    values[i] = in_doubles ? *in_doubles : doping_.asinh_enclosure(physical_point(frame_, point), missing[i].region);
  });
  for (std::size_t i = 0; i < missing.size(); ++i) cache.asinh_by_class[missing[i].doping_class][missing[i].number] = values[i];
}

Axis_set Refinement_criteria::doping_request(const Forest& forest, const Forest_node& node, const Criteria_cache& cache,
                                             std::size_t& ties) const {
  if (!input_.max_asinh_difference || doping_.empty()) return {};
  const std::uint32_t doping_class = doping_.doping_class(node.region);
  if (doping_class == 0) return {};
  const auto& values = cache.asinh_by_class.at(doping_class);
  const auto value = [&](const Lattice_point& p) {
    const auto& enclosure = values.at(corner_number(forest, p));
    if (!enclosure) throw Internal_error("refinement: a leaf corner has no doping enclosure");
    return *enclosure;
  };
  Axis_set axes;
  for_each_axis_edge(element_vertices(node.element), [&](const Lattice_point& a, const Lattice_point& b, int k) {
    if (axes.contains(k)) return;
    const Enclosure ea = value(a), eb = value(b);
    // The points' physical coordinates (rationals) only when the enclosures do not decide.
    if (const auto decided = Doping_field::asinh_difference_decided(ea, eb, *input_.max_asinh_difference)) {
      if (*decided) axes = axes | Axis_set::of(k);
      return;
    }
    if (doping_.asinh_difference_exceeds(physical_point(frame_, a), physical_point(frame_, b), node.region, ea, eb,
                                         *input_.max_asinh_difference, &ties))
      axes = axes | Axis_set::of(k);
  });
  return axes;
}

Axis_set Refinement_criteria::interface_request(const Leaf_view& leaf) const {
  Axis_set axes;
  for (std::size_t i = 0; i < input_.interfaces.size(); ++i) {
    const auto& spec = input_.interfaces[i];
    Axis_set wanted;
    for (int k = 0; k < 3; ++k)
      if (leaf.extent[static_cast<std::size_t>(k)] > spec.max_size && !axes.contains(k)) wanted = wanted | Axis_set::of(k);
    if (wanted.is_empty()) continue;
    Rational_point lo = leaf.min, hi = leaf.max;
    for (std::size_t k = 0; k < 3; ++k) lo[k] -= spec.distance, hi[k] += spec.distance;
    for (const auto& face : interface_faces_[i]) {
      const Axis_set normal_wanted(face.normal_axes.bits() & wanted.bits());
      if (normal_wanted.is_empty() || axes.includes(normal_wanted)) continue;
      if (boxes_meet(lo, hi, face.lo, face.hi) && (face.is_its_bounding_box || box_meets_polygon(lo, hi, face.vertices)))
        axes = axes | normal_wanted;
    }
  }
  return axes;
}

Axis_set Refinement_criteria::field_request(const Forest_node& node, Criteria_cache& cache) const {
  if (fields_.empty()) return {};
  if (cache.field_values.size() < fields_.size()) cache.field_values.resize(fields_.size());
  Axis_set axes;
  const auto corners = vertices(node.element);
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    auto& values = cache.field_values[i];
    const auto value = [&](const Lattice_point& p) -> const Rational& {
      const auto it = values.find(p);
      if (it != values.end()) return it->second;
      return values.emplace(p, fields_[i].nearest(physical_point(frame_, p)).value).first->second;
    };
    for_each_axis_edge(corners, [&](const Lattice_point& a, const Lattice_point& b, int k) {
      if (axes.contains(k)) return;
      if (abs(value(a) - value(b)) > input_.fields[i].max_difference) axes = axes | Axis_set::of(k);
    });
  }
  return axes;
}

Axis_request Refinement_criteria::built_in_request(const Forest& forest, const Forest_node& node,
                                                  const Criteria_cache& cache, std::size_t& ties) const {
  const Leaf_view v = view(node, cache);
  Axis_request r;
  r.size = size_request(v);
  r.doping = doping_request(forest, node, cache, ties);
  r.interface = interface_request(v);
  return r;
}

Axis_request Refinement_criteria::requested(const Forest& forest, Node_index leaf, Criteria_cache& cache) const {
  return requested(forest, std::vector<Node_index>{leaf}, cache, 1).front();
}

std::vector<Axis_request> Refinement_criteria::requested(const Forest& forest, const std::vector<Node_index>& leaves,
                                                         Criteria_cache& cache, unsigned threads) const {
  add_doping_enclosures(forest, leaves, cache, threads);
  add_physical_coordinates(forest, leaves, cache, threads);
  struct Chunk {
    std::vector<Axis_request> requests;
    std::size_t ties = 0;
  };
  const auto chunks = parallel::parallel_chunks<Chunk>(leaves.size(), threads, [&](std::size_t begin, std::size_t end) {
    Chunk c;
    for (std::size_t i = begin; i < end; ++i) c.requests.push_back(built_in_request(forest, forest.node(leaves[i]), cache, c.ties));
    return c;
  });
  std::vector<Axis_request> requests;
  requests.reserve(leaves.size());
  for (const auto& c : chunks) {
    requests.insert(requests.end(), c.requests.begin(), c.requests.end());
    cache.doping_ties += c.ties;
  }
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    const Forest_node& node = forest.node(leaves[i]);
    requests[i].field = field_request(node, cache);
    if (indicators_.empty()) continue;
    const Leaf_view v = view(node, cache);
    for (const auto& indicator : indicators_) requests[i].custom = requests[i].custom | indicator(v);
  }
  return requests;
}

}  // namespace metree::forest
