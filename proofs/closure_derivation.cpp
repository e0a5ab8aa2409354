#include "closure_derivation.hpp"

#include <algorithm>


namespace closure {
namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

Rational dot(const std::array<Rational, 3>& n, const Rational_point& x) {
  return Rational(n[0] * x[0] + n[1] * x[1] + n[2] * x[2]);
}

Vertex_set sorted_unique(Vertex_set points) {
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

Half_space half_space(int a, int b, int c, int offset) {
  return {{Rational(a), Rational(b), Rational(c)}, Rational(offset)};
}

// The defining half-spaces of each type besides the cube's, in unit coordinates (u, v, w).
std::vector<Half_space> defining_cuts(Kind kind) {
  switch (kind) {
    case Kind::brick: return {};
    case Kind::prism: return {half_space(-1, 1, 0, 0)};                            // v <= u
    case Kind::pyramid: return {half_space(-1, 0, 1, 0), half_space(0, -1, 1, 0)};  // w <= u, w <= v
  }
  return {};
}

std::vector<Half_space> unit_cube_half_spaces() {
  std::vector<Half_space> h;
  for (int i = 0; i < 3; ++i) {
    std::array<int, 3> n{0, 0, 0};
    n[at(i)] = 1;
    h.push_back(half_space(n[0], n[1], n[2], 1));  // t_i <= 1
    n[at(i)] = -1;
    h.push_back(half_space(n[0], n[1], n[2], 0));  // -t_i <= 0
  }
  return h;
}

Rational half() { return Rational(1, 2); }

}  // namespace

const char* name(Kind kind) {
  switch (kind) {
    case Kind::brick: return "brick";
    case Kind::prism: return "prism";
    case Kind::pyramid: return "pyramid";
  }
  return "?";
}

Rational_point Symmetry::apply(const Rational_point& t) const {
  Rational_point x;
  for (int i = 0; i < 3; ++i) {
    const Rational& source = t[at(p[at(i)])];
    x[at(i)] = flip[at(i)] ? Rational(1 - source) : source;
  }
  return x;
}

Vertex_set Symmetry::apply(const Vertex_set& points) const {
  Vertex_set image;
  for (const auto& q : points) image.push_back(apply(q));
  return sorted_unique(std::move(image));
}

Half_space Symmetry::apply(const Half_space& h) const {
  // n.t <= c with t_{p(i)} = x_i, or 1 - x_i where flipped: sum_i n_{p(i)} (x_i or 1 - x_i) <= c.
  Half_space image{{Rational(0), Rational(0), Rational(0)}, h.offset};
  for (int i = 0; i < 3; ++i) {
    const Rational& n = h.normal[at(p[at(i)])];
    if (flip[at(i)]) {
      image.normal[at(i)] = -n;
      image.offset -= n;
    } else {
      image.normal[at(i)] = n;
    }
  }
  return image;
}

unsigned Symmetry::push_axes(unsigned local) const {
  unsigned global = 0;
  for (int i = 0; i < 3; ++i)
    if ((local >> p[at(i)]) & 1u) global |= 1u << i;
  return global;
}

unsigned Symmetry::pull_axes(unsigned global) const {
  unsigned local = 0;
  for (int i = 0; i < 3; ++i)
    if ((global >> i) & 1u) local |= 1u << p[at(i)];
  return local;
}

std::string Symmetry::to_string() const {
  std::string s = "(x,y,z) <- (";
  for (int i = 0; i < 3; ++i) {
    if (i > 0) s += ",";
    if (flip[at(i)]) s += "1-";
    s += "uvw"[p[at(i)]];
  }
  return s + ")";
}

std::vector<Symmetry> cube_symmetries() {
  std::vector<Symmetry> all;
  std::array<int, 3> p{0, 1, 2};
  do {
    for (unsigned flips = 0; flips < 8; ++flips) {
      Symmetry s;
      s.p = p;
      for (int i = 0; i < 3; ++i) s.flip[at(i)] = ((flips >> i) & 1u) != 0;
      all.push_back(s);
    }
  } while (std::next_permutation(p.begin(), p.end()));
  return all;
}

std::vector<const Shape*> Catalogue::all() const {
  std::vector<const Shape*> shapes;
  for (const auto& orbit_of_kind : orbits)
    for (const auto& s : orbit_of_kind) shapes.push_back(&s);
  return shapes;
}

Catalogue build_catalogue() {
  Catalogue c;
  c.symmetries = cube_symmetries();
  for (Kind kind : all_kinds) {
    const std::vector<Half_space> cuts = defining_cuts(kind);
    std::vector<Half_space> defining = unit_cube_half_spaces();
    defining.insert(defining.end(), cuts.begin(), cuts.end());
    for (std::size_t si = 0; si < c.symmetries.size(); ++si) {
      const Symmetry& s = c.symmetries[si];
      std::vector<Half_space> image;
      for (const auto& h : defining) image.push_back(s.apply(h));
      Convex_polytope polytope(image);
      Vertex_set vertices = polytope.vertices();
      c.images[slot(kind)].push_back(vertices);
      auto& orbit = c.orbits[slot(kind)];
      const bool seen =
          std::any_of(orbit.begin(), orbit.end(), [&](const Shape& shape) { return shape.vertices == vertices; });
      if (seen) continue;
      Shape shape;
      shape.kind = kind;
      shape.index = static_cast<int>(orbit.size());
      shape.symmetry = static_cast<int>(si);
      for (const auto& h : cuts) shape.cuts.push_back(s.apply(h));
      shape.volume = polytope.volume();
      shape.polytope = std::move(polytope);
      shape.vertices = std::move(vertices);
      orbit.push_back(std::move(shape));
    }
  }
  return c;
}

Box unit_box() { return {{Rational(0), Rational(0), Rational(0)}, {Rational(1), Rational(1), Rational(1)}}; }

Box bounding_box(const Vertex_set& points) {
  Box b{points.front(), points.front()};
  for (const auto& q : points)
    for (std::size_t i = 0; i < 3; ++i) {
      if (q[i] < b.lo[i]) b.lo[i] = q[i];
      if (q[i] > b.hi[i]) b.hi[i] = q[i];
    }
  return b;
}

Vertex_set map_into(const Vertex_set& unit_points, const Box& box) {
  Vertex_set image;
  for (const auto& t : unit_points) {
    Rational_point x;
    for (std::size_t i = 0; i < 3; ++i) x[i] = box.lo[i] + t[i] * (box.hi[i] - box.lo[i]);
    image.push_back(x);
  }
  return sorted_unique(std::move(image));
}

const Shape* classify(const Catalogue& catalogue, const Vertex_set& vertices) {
  if (vertices.empty()) return nullptr;
  const Box bounds = bounding_box(vertices);
  for (const Shape* s : catalogue.all())
    if (s->vertices.size() == vertices.size() && map_into(s->vertices, bounds) == vertices) return s;
  return nullptr;
}

Split derive_split(const Catalogue& catalogue, const Shape& parent, unsigned axes) {
  Split split;
  split.parent = &parent;
  split.axes = axes;
  split.closed = true;
  for (unsigned octant = 0; octant < 8; ++octant) {
    if ((octant & ~axes) != 0) continue;
    Box sub = unit_box();
    for (std::size_t i = 0; i < 3; ++i) {
      if (((axes >> i) & 1u) == 0) continue;
      if ((octant >> i) & 1u)
        sub.lo[i] = half();
      else
        sub.hi[i] = half();
    }
    Piece piece;
    piece.octant = octant;
    piece.sub_box = sub;
    piece.polytope = parent.polytope.intersection(Convex_polytope::box(sub.lo, sub.hi));
    piece.volume = piece.polytope.volume();
    if (piece.volume <= 0) {
      split.empty_octants.push_back(octant);
      continue;
    }
    piece.vertices = piece.polytope.vertices();
    piece.bounds = bounding_box(piece.vertices);
    piece.shape = classify(catalogue, piece.vertices);
    if (piece.shape == nullptr) split.closed = false;
    split.pieces.push_back(std::move(piece));
  }
  return split;
}

Skeleton skeleton(const Shape& shape) {
  Skeleton k;
  const Vertex_set& v = shape.vertices;
  for (const auto& h : shape.polytope.half_spaces()) {
    Vertex_set on;
    for (const auto& q : v)
      if (dot(h.normal, q) == h.offset) on.push_back(q);
    if (metree::affine_dimension(on) != 2) continue;
    if (std::find(k.faces.begin(), k.faces.end(), on) == k.faces.end()) k.faces.push_back(on);
  }
  auto on_face = [](const Vertex_set& face, const Rational_point& q) {
    return std::binary_search(face.begin(), face.end(), q);
  };
  Vertex_set points = v;
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = i + 1; j < v.size(); ++j) {
      const auto common = std::count_if(k.faces.begin(), k.faces.end(),
                                        [&](const Vertex_set& f) { return on_face(f, v[i]) && on_face(f, v[j]); });
      if (common < 2) continue;
      k.edges.push_back({v[i], v[j]});
      Rational_point m;
      for (std::size_t a = 0; a < 3; ++a) m[a] = (v[i][a] + v[j][a]) / 2;
      points.push_back(m);
    }
  for (const auto& f : k.faces) {
    if (f.size() != 4) continue;
    Rational_point centre{Rational(0), Rational(0), Rational(0)};
    for (const auto& q : f)
      for (std::size_t a = 0; a < 3; ++a) centre[a] += q[a] / 4;
    points.push_back(centre);
  }
  points.push_back({half(), half(), half()});
  k.refinement_points = sorted_unique(std::move(points));
  return k;
}

std::string to_string(const Rational& r) {
  Rational c = r;
  c.canonicalize();
  return c.get_str();
}

std::string to_string(const Rational_point& p) {
  return "(" + to_string(p[0]) + "," + to_string(p[1]) + "," + to_string(p[2]) + ")";
}

std::string to_string(const Vertex_set& points) {
  std::string s = "{";
  for (const auto& q : points) s += (s.size() > 1 ? "," : "") + to_string(q);
  return s + "}";
}

std::string to_string(const Box& box) {
  std::string s;
  for (std::size_t i = 0; i < 3; ++i)
    s += (i > 0 ? "x" : "") + std::string("[") + to_string(box.lo[i]) + "," + to_string(box.hi[i]) + "]";
  return s;
}

std::string axes_string(unsigned axes, const char* names) {
  std::string s = "{";
  for (int i = 0; i < 3; ++i)
    if ((axes >> i) & 1u) {
      if (s.size() > 1) s += ",";
      s += names[i];
    }
  return s + "}";
}

std::string inequality(const Half_space& h, const char* names) {
  // Positive terms on the left, negative ones on the right; ">=" when no term is positive.
  std::array<Rational, 3> n = h.normal;
  Rational c = h.offset;
  const bool any_positive = std::any_of(n.begin(), n.end(), [](const Rational& a) { return a > 0; });
  if (!any_positive) {
    for (auto& a : n) a = -a;
    c = -c;
  }
  auto term = [&](const Rational& a, int i) {
    return (a == 1 ? std::string() : to_string(a)) + names[i];
  };
  std::string left, right;
  for (int i = 0; i < 3; ++i) {
    const Rational& a = n[at(i)];
    if (a > 0) left += (left.empty() ? "" : " + ") + term(a, i);
    if (a < 0) right += (right.empty() ? "" : " + ") + term(Rational(-a), i);
  }
  if (c != 0) right += right.empty() ? to_string(c) : (c > 0 ? " + " + to_string(c) : " - " + to_string(Rational(-c)));
  if (right.empty()) right = "0";
  return left + (any_positive ? " <= " : " >= ") + right;
}

std::string formula(const Shape& shape, const char* names) {
  if (shape.cuts.empty()) return "[cube]";
  std::string s = "[";
  for (const auto& h : shape.cuts) s += (s.size() > 1 ? ", " : "") + inequality(h, names);
  return s + "]";
}

std::string describe(const Shape& shape) {
  return std::string(name(shape.kind)) + " #" + std::to_string(shape.index) + " " + formula(shape) +
         " with vertices " + to_string(shape.vertices);
}

std::string octant_string(unsigned octant, unsigned axes) {
  std::string s = "(";
  for (int i = 0; i < 3; ++i) {
    if (i > 0) s += ",";
    s += ((axes >> i) & 1u) == 0 ? '.' : ((octant >> i) & 1u) ? '+' : '-';
  }
  return s + ")";
}

}  // namespace closure
