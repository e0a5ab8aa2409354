// The TetGen .poly reader (docs/geometry.md, "The TetGen .poly format"): parsing, facet checks, and the
// exact flood fill that turns the facets and region points into region polyhedra.
#include "metree/geometry/poly_reader.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <optional>
#include <set>

#include "metree/geometry/cut_patterns.hpp"
#include "metree/geometry/validation.hpp"
#include "metree/kernel/decimal.hpp"
#include "metree/kernel/vector.hpp"

namespace metree::geometry {
namespace {

// ---- Parsing ------------------------------------------------------------------------------------

// One non-empty line without its comment: TetGen ignores everything from '#' to the end of a line and
// lines without a field.
struct Record {
  int line = 0;
  std::vector<std::string_view> fields;
};

// The first byte outside a comment that is neither printable ASCII nor blank, as (line, byte): such
// bytes would end up in messages (a NUL would cut what() short). UTF-8 is fine in comments.
std::optional<std::pair<int, unsigned>> invalid_byte(std::string_view text) {
  int line = 1;
  bool comment = false;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte == '\n') {
      ++line, comment = false;
      continue;
    }
    if (byte == '#') comment = true;
    if (comment) continue;
    if ((byte < 0x20 || byte > 0x7e) && byte != '\t' && byte != '\r' && byte != '\v' && byte != '\f') return std::pair{line, unsigned{byte}};
  }
  return std::nullopt;
}

std::vector<Record> records_of(std::string_view text) {
  std::vector<Record> records;
  int line = 0;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    ++line;
    std::string_view content = text.substr(begin, end - begin);
    content = content.substr(0, std::min(content.find('#'), content.size()));
    Record r{line, {}};
    std::size_t i = 0;
    auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
    while (i < content.size()) {
      while (i < content.size() && blank(content[i])) ++i;
      const std::size_t start = i;
      while (i < content.size() && !blank(content[i])) ++i;
      if (i > start) r.fields.push_back(content.substr(start, i - start));
    }
    if (!r.fields.empty()) records.push_back(std::move(r));
    if (end == text.size()) break;
    begin = end + 1;
  }
  return records;
}

// A structural problem: the rest of the file cannot be read reliably.
struct Stop {};

struct Poly_facet {
  int line = 0;
  std::vector<std::vector<int>> polygons;  // 0-based node indices
  std::vector<int> polygon_lines;
  std::vector<Rational_point> holes;
  std::vector<int> hole_lines;
};

struct Poly_point {
  int line = 0;
  Rational_point point;
  Rational attribute;  // regions only
};

struct Poly_file {
  std::vector<Rational_point> nodes;
  std::vector<Poly_facet> facets;
  std::vector<Poly_point> holes;
  std::vector<Poly_point> regions;
  bool has_region_list = false;
  int facet_list_line = 1;
};

class Parser {
 public:
  Parser(std::string_view text, std::string file) : records_(records_of(text)), file_(std::move(file)) {}

  std::vector<Diagnostic>& diagnostics() { return diagnostics_; }

  void error(int line, const char* code, std::string message) {
    diagnostics_.push_back({Source_location{file_, line, 0}, code, std::move(message)});
  }
  [[noreturn]] void stop(int line, const char* code, std::string message) {
    error(line, code, std::move(message));
    throw Stop{};
  }

  Poly_file read(std::string_view text) {
    if (const auto bad = invalid_byte(text)) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", bad->second);
      stop(bad->first, "E0701", std::string("invalid character (byte ") + hex + ") outside a comment: only printable ASCII and blanks are allowed");
    }
    Poly_file f;
    const Record& header = next("the node list header '<# of points> <dimension> <# of attributes> <boundary markers>'");
    expect_fields(header, 1, 4, "the node list header");
    const long long count = integer(header, 0, "the number of points");
    const long long dimension = header.fields.size() > 1 ? integer(header, 1, "the dimension") : 3;
    const long long attributes = header.fields.size() > 2 ? integer(header, 2, "the number of point attributes") : 0;
    const long long markers = header.fields.size() > 3 ? integer(header, 3, "the node boundary marker flag") : 0;
    if (count == 0) stop(header.line, "E0703", "the number of points is 0: a separate .node file is not supported");
    check_count(header, count, max_poly_nodes, "points");
    if (dimension != 3) stop(header.line, "E0703", "dimension must be 3, not " + std::to_string(dimension));
    check_count(header, attributes, 1000, "point attributes");
    check_flag(header, markers, "the node boundary marker flag");

    int first_index = 0;
    for (long long i = 0; i < count; ++i) {
      const Record& r = next("node " + std::to_string(i + first_index));
      const std::size_t want = 4 + static_cast<std::size_t>(attributes + markers);
      expect_fields(r, want, want, "a node line '<point #> <x> <y> <z> [attributes] [boundary marker]'");
      const long long index = integer(r, 0, "the point index");
      if (i == 0) {
        if (index != 0 && index != 1) stop(r.line, "E0704", "the first point index must be 0 or 1, not " + std::to_string(index));
        first_index = static_cast<int>(index);
      } else if (index != first_index + i) {
        error(r.line, "E0704", "point index " + std::to_string(index) + " out of sequence: expected " + std::to_string(first_index + i));
      }
      Rational_point p;
      for (std::size_t k = 0; k < 3; ++k) p[k] = number(r, 1 + k, std::string("coordinate ") + "xyz"[k] + " of point " + std::to_string(index));
      for (std::size_t k = 0; k < static_cast<std::size_t>(attributes); ++k) number(r, 4 + k, "an attribute of point " + std::to_string(index));
      if (markers) integer(r, want - 1, "the boundary marker of point " + std::to_string(index));
      f.nodes.push_back(p);
    }

    const Record& facets = next("the facet list header '<# of facets> <boundary markers>'");
    f.facet_list_line = facets.line;
    expect_fields(facets, 1, 2, "the facet list header");
    const long long facet_count = integer(facets, 0, "the number of facets");
    const long long facet_markers = facets.fields.size() > 1 ? integer(facets, 1, "the facet boundary marker flag") : 0;
    check_count(facets, facet_count, max_poly_facets, "facets");
    check_flag(facets, facet_markers, "the facet boundary marker flag");
    for (long long i = 1; i <= facet_count; ++i) f.facets.push_back(facet(static_cast<int>(i), facet_markers != 0, first_index, f.nodes.size()));

    const Record& holes = next("the volume hole list header '<# of holes>'");
    expect_fields(holes, 1, 1, "the volume hole list header");
    const long long hole_count = integer(holes, 0, "the number of volume holes");
    check_count(holes, hole_count, max_poly_points, "volume holes");
    for (long long i = 0; i < hole_count; ++i) {
      const Record& r = next("volume hole " + std::to_string(i + first_index));
      expect_fields(r, 4, 4, "a volume hole line '<hole #> <x> <y> <z>'");
      integer(r, 0, "the hole index");
      f.holes.push_back({r.line, point(r, 1, "volume hole"), 0});
    }

    if (pos_ < records_.size()) {
      const Record& regions = next("the region list header");
      f.has_region_list = true;
      expect_fields(regions, 1, 1, "the region list header '<# of regions>'");
      const long long region_count = integer(regions, 0, "the number of regions");
      check_count(regions, region_count, max_poly_points, "regions");
      for (long long i = 0; i < region_count; ++i) {
        const Record& r = next("region " + std::to_string(i + first_index));
        expect_fields(r, 5, 6, "a region line '<region #> <x> <y> <z> <region attribute> [maximum volume]'");
        integer(r, 0, "the region index");
        Poly_point p{r.line, point(r, 1, "region point"), number(r, 4, "the region attribute")};
        if (p.attribute.get_den() != 1)
          error(r.line, "E0710", "the region attribute must be an integer (it names the region), not " + to_exact_string(p.attribute));
        if (r.fields.size() > 5) number(r, 5, "the maximum volume");
        f.regions.push_back(std::move(p));
      }
    }
    if (pos_ < records_.size())
      stop(records_[pos_].line, "E0701", "unexpected line after the end of the .poly data: '" + std::string(records_[pos_].fields[0]) + " ...'");
    return f;
  }

 private:
  const Record& next(const std::string& what) {
    if (pos_ >= records_.size())
      stop(records_.empty() ? 1 : records_.back().line, "E0701", "unexpected end of file: expected " + what);
    return records_[pos_++];
  }

  void expect_fields(const Record& r, std::size_t least, std::size_t most, const std::string& what) {
    if (r.fields.size() < least || r.fields.size() > most)
      stop(r.line, "E0701", what + " has " + std::to_string(r.fields.size()) + " fields, expected " +
                                (least == most ? std::to_string(least) : std::to_string(least) + " to " + std::to_string(most)));
  }

  // A decimal integer; anything else is a structural problem (counts and indices steer the reading).
  long long integer(const Record& r, std::size_t field, const std::string& what) {
    const std::string_view s = r.fields.at(field);
    std::size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
    bool ok = i < s.size() && s.size() - i <= 12;
    for (std::size_t k = i; ok && k < s.size(); ++k) ok = s[k] >= '0' && s[k] <= '9';
    if (!ok) stop(r.line, "E0701", what + " must be a decimal integer of at most 12 digits, not '" + std::string(s) + "'");
    long long v = std::stoll(std::string(s.substr(i)));
    return s[0] == '-' ? -v : v;
  }

  Rational number(const Record& r, std::size_t field, const std::string& what) {
    try {
      return parse_rational(r.fields.at(field));
    } catch (const Input_error& e) {
      error(r.line, "E0702", what + ": " + e.what());
      return 0;
    }
  }

  Rational_point point(const Record& r, std::size_t first, const std::string& what) {
    Rational_point p;
    for (std::size_t k = 0; k < 3; ++k) p[k] = number(r, first + k, std::string("coordinate ") + "xyz"[k] + " of the " + what);
    return p;
  }

  void check_count(const Record& r, long long count, std::size_t limit, const std::string& what) {
    if (count < 0) stop(r.line, "E0703", "the number of " + what + " must not be negative, not " + std::to_string(count));
    if (static_cast<unsigned long long>(count) > limit)
      stop(r.line, "E0703", "too many " + what + ": " + std::to_string(count) + ", at most " + std::to_string(limit) + " are supported");
  }
  void check_flag(const Record& r, long long flag, const std::string& what) {
    if (flag != 0 && flag != 1) stop(r.line, "E0703", what + " must be 0 or 1, not " + std::to_string(flag));
  }

  Poly_facet facet(int number, bool markers, int first_index, std::size_t node_count) {
    const std::string name = "facet " + std::to_string(number);
    const Record& h = next(name + " header '<# of polygons> [# of holes] [boundary marker]'");
    expect_fields(h, 1, markers ? 3 : 2, name + " header");
    Poly_facet f;
    f.line = h.line;
    const long long polygons = integer(h, 0, "the number of polygons of " + name);
    const long long holes = h.fields.size() > 1 ? integer(h, 1, "the number of holes of " + name) : 0;
    if (markers && h.fields.size() > 2) integer(h, 2, "the boundary marker of " + name);
    if (polygons < 1) stop(h.line, "E0703", name + " must have at least one polygon, not " + std::to_string(polygons));
    check_count(h, polygons, max_poly_polygons_per_facet, "polygons in " + name);
    check_count(h, holes, max_poly_points, "holes in " + name);
    for (long long p = 1; p <= polygons; ++p) {
      const std::string polygon_name = name + " polygon " + std::to_string(p);
      const Record& r = next(polygon_name + " '<# of corners> <corner 1> ...'");
      const long long corners = integer(r, 0, "the number of corners of " + polygon_name);
      if (corners < 1) stop(r.line, "E0703", polygon_name + " must have at least one corner, not " + std::to_string(corners));
      check_count(r, corners, max_poly_corners_per_polygon, "corners in " + polygon_name);
      // As in TetGen, the corner list may continue on the following lines.
      std::vector<std::pair<int, std::string_view>> fields;
      for (std::size_t k = 1; k < r.fields.size(); ++k) fields.emplace_back(r.line, r.fields[k]);
      while (fields.size() < static_cast<std::size_t>(corners)) {
        const Record& more = next("the remaining corners of " + polygon_name);
        for (const auto& s : more.fields) fields.emplace_back(more.line, s);
      }
      if (fields.size() > static_cast<std::size_t>(corners))
        stop(fields[static_cast<std::size_t>(corners)].first, "E0701",
             polygon_name + " has more fields than its " + std::to_string(corners) + " corners");
      std::vector<int> polygon;
      for (const auto& [line, s] : fields) {
        const Record one{line, {s}};
        const long long index = integer(one, 0, "a corner of " + polygon_name);
        if (index < first_index || index >= first_index + static_cast<long long>(node_count)) {
          error(line, "E0704", "corner " + std::to_string(index) + " of " + polygon_name + " is not a point index (" +
                                   std::to_string(first_index) + " to " + std::to_string(first_index + static_cast<long long>(node_count) - 1) + ")");
          polygon.push_back(-1);
        } else {
          polygon.push_back(static_cast<int>(index - first_index));
        }
      }
      f.polygons.push_back(std::move(polygon));
      f.polygon_lines.push_back(r.line);
    }
    for (long long k = 1; k <= holes; ++k) {
      const Record& r = next(name + " hole " + std::to_string(k));
      expect_fields(r, 4, 4, name + " hole line '<hole #> <x> <y> <z>'");
      integer(r, 0, "the hole index");
      f.holes.push_back(point(r, 1, name + " hole " + std::to_string(k)));
      f.hole_lines.push_back(r.line);
    }
    return f;
  }

  std::vector<Record> records_;
  std::size_t pos_ = 0;
  std::string file_;
  std::vector<Diagnostic> diagnostics_;
};

// ---- Facets as exact planar areas -------------------------------------------------------------

// A facet's area (TetGen: the polygons bound it, a hole point removes the part of the plane it lies in).
// Polygons must not cross, so their interiors are nested or disjoint; a point of the plane is in the
// facet iff some polygon contains it and no hole point lies in exactly the same polygons.
struct Facet_area {
  int number = 0;  // 1-based, as in TetGen's messages
  int line = 0;
  Rational_point normal;
  Rational offset;  // normal . x = offset
  std::size_t dropped = 2;  // the projection keeps the two other coordinates
  std::vector<std::vector<Rational_point_2>> polygons;  // those with at least three corners
  std::vector<std::vector<Rational_point>> polygons_3d;
  std::vector<std::vector<bool>> hole_signatures;
  Rational_point lo, hi;  // bounding box

  Rational_point_2 project(const Rational_point& p) const { return drop_axis(p, dropped); }

  std::vector<bool> signature(const Rational_point_2& x, bool& on_boundary) const {
    std::vector<bool> s(polygons.size(), false);
    on_boundary = false;
    for (std::size_t i = 0; i < polygons.size(); ++i) {
      const int side = side_of_polygon_2d(polygons[i], x);
      on_boundary = on_boundary || side == 0;
      s[i] = side < 0;
    }
    return s;
  }

  // Whether `x` (a point of the plane not on a polygon's boundary) lies in the facet.
  bool covers(const Rational_point& x) const {
    bool edge = false;
    const auto s = signature(project(x), edge);
    if (edge) throw Internal_error("poly reader: a point tested against a facet lies on a polygon's edge");
    if (std::none_of(s.begin(), s.end(), [](bool v) { return v; })) return false;
    return std::find(hole_signatures.begin(), hole_signatures.end(), s) == hole_signatures.end();
  }

  bool in_plane(const Rational_point& x) const { return dot(normal, x) == offset; }
};

// A facet under check: its records, its name in messages ("facet 3") and where its problems go.
struct Facet_check {
  const Poly_facet& facet;
  const std::string& name;
  Parser& report;
};

// The first two edges (0-based) of a polygon that meet although they must not: edges that are not
// neighbours never meet, neighbours meet only at their common corner.
std::optional<std::pair<std::size_t, std::size_t>> meeting_edges(const std::vector<Rational_point_2>& q) {
  const std::size_t m = q.size();
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j) {
      const bool neighbours = j == i + 1 || (i == 0 && j == m - 1);
      const Rational_point_2 &a0 = q[i], &a1 = q[(i + 1) % m], &b0 = q[j], &b1 = q[(j + 1) % m];
      bool bad = false;
      if (!neighbours) {
        bad = segment_intersection_2d(a0, a1, b0, b1).has_value();
      } else {
        // The common corner c; the edges fold back onto each other when the far ends lie on the other edge.
        const Rational_point_2& far_i = j == i + 1 ? a0 : a1;
        const Rational_point_2& far_j = j == i + 1 ? b1 : b0;
        const Rational_point_2& c = j == i + 1 ? a1 : a0;
        bad = is_on_segment_2d(c, far_i, far_j) || is_on_segment_2d(c, far_j, far_i);
      }
      if (bad) return std::pair{i, j};
    }
  return std::nullopt;
}

// Checks polygon p of the facet (distinct corners, non-zero area, in the plane of the facet's first
// polygon, simple) and adds it to `area`; returns false after reporting what is wrong with it.
bool add_polygon(const Facet_check& check, std::size_t p, const std::vector<Rational_point>& nodes, Facet_area& area) {
  const Poly_facet& f = check.facet;
  std::vector<Rational_point> v;
  for (int i : f.polygons[p]) v.push_back(nodes[static_cast<std::size_t>(i)]);
  const std::string polygon_name = check.name + " polygon " + std::to_string(p + 1);
  std::set<int> distinct(f.polygons[p].begin(), f.polygons[p].end());
  if (distinct.size() != f.polygons[p].size()) {
    check.report.error(f.polygon_lines[p], "E0706", "polygon repeats a corner (" + polygon_name + ")");
    return false;
  }
  const Rational_point n = polygon_normal(v);
  if (is_zero(n)) {
    check.report.error(f.polygon_lines[p], "E0706", "polygon has zero area (" + polygon_name + ")");
    return false;
  }
  if (area.polygons_3d.empty()) {
    area.normal = n;
    area.offset = dot(n, v[0]);
    area.dropped = dominant_axis(n);
  }
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!area.in_plane(v[i])) {
      check.report.error(f.polygon_lines[p], "E0705", "facet is not planar: point " + to_exact_string(v[i]) +
                                                          " is off the plane of its first polygon (" + polygon_name + ")");
      return false;
    }
  std::vector<Rational_point_2> q;
  for (const auto& x : v) q.push_back(area.project(x));
  if (const auto edges = meeting_edges(q)) {
    check.report.error(f.polygon_lines[p], "E0706", "polygon is not simple: edges " + std::to_string(edges->first + 1) + " and " +
                                                        std::to_string(edges->second + 1) + " meet (" + polygon_name + ")");
    return false;
  }
  area.polygons.push_back(std::move(q));
  area.polygons_3d.push_back(std::move(v));
  return true;
}

// Whether two polygons of the facet cross each other (they must be nested or disjoint).
bool polygons_cross(const Facet_area& area) {
  for (std::size_t p = 0; p < area.polygons.size(); ++p)
    for (std::size_t r = p + 1; r < area.polygons.size(); ++r) {
      const auto &P = area.polygons[p], &R = area.polygons[r];
      for (std::size_t i = 0; i < P.size(); ++i)
        for (std::size_t j = 0; j < R.size(); ++j)
          if (segments_cross_2d(P[i], P[(i + 1) % P.size()], R[j], R[(j + 1) % R.size()])) return true;
    }
  return false;
}

// Adds the signature of each facet hole point, projected orthogonally onto the facet's plane, to `area`;
// returns false after reporting a hole point that projects onto a polygon's edge.
bool add_hole_signatures(const Facet_check& check, Facet_area& area) {
  const Poly_facet& f = check.facet;
  const Rational_point& n = area.normal;
  const Rational nn = dot(n, n);
  for (std::size_t h = 0; h < f.holes.size(); ++h) {
    const Rational_point& x = f.holes[h];
    const Rational t = (dot(n, x) - area.offset) / nn;
    const Rational_point foot{Rational(x[0] - t * n[0]), Rational(x[1] - t * n[1]), Rational(x[2] - t * n[2])};
    bool edge = false;
    auto s = area.signature(area.project(foot), edge);
    if (edge) {
      check.report.error(f.hole_lines[h], "E0709", "facet hole point projects onto a polygon's edge (" + check.name + ", hole " +
                                                       std::to_string(h + 1) + " at " + to_exact_string(x) + ")");
      return false;
    }
    area.hole_signatures.push_back(std::move(s));
  }
  return true;
}

// Checks facet `f` and returns its area, or nothing after reporting what is wrong with it.
std::optional<Facet_area> facet_area(const Poly_facet& f, int number, const std::vector<Rational_point>& nodes,
                                     Parser& report) {
  const std::string name = "facet " + std::to_string(number);
  for (const auto& polygon : f.polygons)
    if (std::find(polygon.begin(), polygon.end(), -1) != polygon.end()) return std::nullopt;  // reported (E0704)
  const Facet_check check{f, name, report};
  Facet_area area;
  area.number = number;
  area.line = f.line;
  for (std::size_t p = 0; p < f.polygons.size(); ++p) {
    if (f.polygons[p].size() < 3) continue;  // a point or a segment: it only constrains TetGen's mesh
    if (!add_polygon(check, p, nodes, area)) return std::nullopt;
  }
  if (area.polygons.empty()) {
    report.error(f.line, "E0705", "facet has no polygon with three or more corners, so no area (" + name + ")");
    return std::nullopt;
  }
  const Rational_point& n = area.normal;
  if (n[0] != 0 && n[1] != 0 && n[2] != 0) {
    report.error(f.line, "E0707", "facet cannot be fitted by bricks, prisms and pyramids: its normal has three non-zero components (" +
                                      name + ", normal " + to_exact_string(primitive_direction(n)) + ")");
    return std::nullopt;
  }
  if (polygons_cross(area)) {
    report.error(f.line, "E0706", "two polygons of the facet cross each other (" + name + ")");
    return std::nullopt;
  }
  if (!add_hole_signatures(check, area)) return std::nullopt;
  area.lo = area.hi = area.polygons_3d[0][0];
  for (const auto& polygon : area.polygons_3d)
    for (const auto& x : polygon)
      for (std::size_t k = 0; k < 3; ++k) area.lo[k] = std::min(area.lo[k], x[k]), area.hi[k] = std::max(area.hi[k], x[k]);
  return area;
}

// ---- The atoms of a cell and their faces --------------------------------------------------------

// Where an atom's face lies in its cell: on cell face (axis, side), or on diagonal plane `diagonal`.
struct Atom_face {
  std::array<Rational_point, 3> unit;  // vertices in unit coordinates
  int axis = -1, side = 0;             // a cell face when axis >= 0
  int diagonal = -1;                   // else a diagonal plane
  int inner = -1;                      // the atom across it in the same cell (diagonal faces)
  int outer = -1;                      // the atom across it in the neighbouring cell (cell faces)
};

struct Atom_table {
  std::array<std::array<Atom_face, 4>, cut_atom_count> faces;
};

bool same_triangle(std::array<Rational_point, 3> x, std::array<Rational_point, 3> y) {
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  return x == y;
}

const Atom_table& atom_table() {
  static const Atom_table table = [] {
    Atom_table t;
    for (int a = 0; a < cut_atom_count; ++a) {
      const auto& v = atom_vertices(a);
      for (int j = 0; j < 4; ++j) {
        Atom_face& f = t.faces[static_cast<std::size_t>(a)][static_cast<std::size_t>(j)];
        int n = 0;
        for (int i = 0; i < 4; ++i)
          if (i != j) f.unit[static_cast<std::size_t>(n++)] = v[static_cast<std::size_t>(i)];
        for (int axis = 0; axis < 3 && f.axis < 0; ++axis)
          for (int side = 0; side < 2; ++side)
            if (std::all_of(f.unit.begin(), f.unit.end(), [&](const Rational_point& p) { return p[static_cast<std::size_t>(axis)] == side; }))
              f.axis = axis, f.side = side;
        if (f.axis < 0)
          for (int k = 0; k < diagonal_plane_count && f.diagonal < 0; ++k) {
            const Half_space h = diagonal_plane(k);
            if (std::all_of(f.unit.begin(), f.unit.end(), [&](const Rational_point& p) { return dot(h.normal, p) == h.offset; })) f.diagonal = k;
          }
        if (f.axis < 0 && f.diagonal < 0) throw Internal_error("poly reader: an atom face on no cell face and no diagonal plane");
      }
    }
    for (int a = 0; a < cut_atom_count; ++a)
      for (auto& f : t.faces[static_cast<std::size_t>(a)])
        for (int b = 0; b < cut_atom_count; ++b) {
          for (const auto& g : t.faces[static_cast<std::size_t>(b)]) {
            if (f.axis < 0 && b != a && same_triangle(f.unit, g.unit)) f.inner = b;
            if (f.axis >= 0 && g.axis == f.axis && g.side != f.side) {
              auto mirrored = g.unit;
              for (auto& p : mirrored) p[static_cast<std::size_t>(f.axis)] = f.side;
              if (same_triangle(f.unit, mirrored)) f.outer = b;
            }
          }
        }
    for (const auto& atom : t.faces)
      for (const auto& f : atom)
        if ((f.axis < 0 && f.inner < 0) || (f.axis >= 0 && f.outer < 0)) throw Internal_error("poly reader: an atom face without a neighbour");
    return t;
  }();
  return table;
}

// The four corners of the panel on diagonal plane k, in cyclic order (unit coordinates).
std::array<Rational_point, 4> diagonal_corners(int k) {
  using P = Rational_point;
  switch (k) {
    case 0: return {P{0, 0, 0}, P{1, 1, 0}, P{1, 1, 1}, P{0, 0, 1}};
    case 1: return {P{1, 0, 0}, P{0, 1, 0}, P{0, 1, 1}, P{1, 0, 1}};
    case 2: return {P{0, 0, 0}, P{0, 1, 1}, P{1, 1, 1}, P{1, 0, 0}};
    case 3: return {P{0, 1, 0}, P{0, 0, 1}, P{1, 0, 1}, P{1, 1, 0}};
    case 4: return {P{0, 0, 0}, P{1, 0, 1}, P{1, 1, 1}, P{0, 1, 0}};
    default: return {P{1, 0, 0}, P{0, 0, 1}, P{0, 1, 1}, P{1, 1, 0}};
  }
}

// ---- The flood fill ----------------------------------------------------------------------------

struct Union_find {
  std::vector<std::size_t> parent;
  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t{0}); }
  std::size_t find(std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::size_t x, std::size_t y) {
    x = find(x), y = find(y);
    if (x != y) parent[std::max(x, y)] = std::min(x, y);
  }
};

class Cell_space {
 public:
  Cell_space(const Tensor_grid& grid, const std::vector<Facet_area>& facets)
      : lines_(grid.lines), facets_(facets) {
    for (std::size_t k = 0; k < 3; ++k) n_[k] = lines_[k].size() - 1;
    cell_facets_.resize(cell_count());
    for (std::size_t f = 0; f < facets_.size(); ++f) {
      std::array<std::size_t, 3> from{}, to{};
      for (std::size_t k = 0; k < 3; ++k) {
        // Cells [X_i, X_i+1] that meet [lo, hi] (closed).
        const auto& X = lines_[k];
        const auto lo = std::lower_bound(X.begin(), X.end(), facets_[f].lo[k]) - X.begin();
        const auto hi = std::upper_bound(X.begin(), X.end(), facets_[f].hi[k]) - X.begin();
        from[k] = lo > 0 ? static_cast<std::size_t>(lo - 1) : 0;
        to[k] = std::min(static_cast<std::size_t>(hi), n_[k]);
      }
      for (std::size_t i = from[0]; i < to[0]; ++i)
        for (std::size_t j = from[1]; j < to[1]; ++j)
          for (std::size_t k = from[2]; k < to[2]; ++k) cell_facets_[cell_id({i, j, k})].push_back(f);
    }
  }

  std::size_t cell_count() const { return n_[0] * n_[1] * n_[2]; }
  std::size_t cell_id(const std::array<std::size_t, 3>& c) const { return (c[0] * n_[1] + c[1]) * n_[2] + c[2]; }
  std::array<std::size_t, 3> cell_of(std::size_t id) const { return {id / (n_[1] * n_[2]), (id / n_[2]) % n_[1], id % n_[2]}; }
  const std::array<std::size_t, 3>& extent() const { return n_; }

  Rational_point physical(std::size_t cell, const Rational_point& t) const {
    const auto c = cell_of(cell);
    Rational_point p;
    for (std::size_t k = 0; k < 3; ++k) {
      const Rational& lo = lines_[k][c[k]];
      p[k] = lo + t[k] * (lines_[k][c[k] + 1] - lo);
    }
    return p;
  }
  Rational_point unit(std::size_t cell, const Rational_point& p) const {
    const auto c = cell_of(cell);
    Rational_point t;
    for (std::size_t k = 0; k < 3; ++k) t[k] = (p[k] - lines_[k][c[k]]) / (lines_[k][c[k] + 1] - lines_[k][c[k]]);
    return t;
  }

  // Whether the atom face lies in some facet.
  bool covered(std::size_t cell, const Atom_face& face) const {
    if (cell_facets_[cell].empty()) return false;
    std::array<Rational_point, 3> v;
    for (std::size_t i = 0; i < 3; ++i) v[i] = physical(cell, face.unit[i]);
    const Rational_point n = cross(subtract(v[1], v[0]), subtract(v[2], v[0]));
    Rational_point centroid;
    for (std::size_t k = 0; k < 3; ++k) centroid[k] = (v[0][k] + v[1][k] + v[2][k]) / 3;
    for (std::size_t f : cell_facets_[cell]) {
      const Facet_area& F = facets_[f];
      if (!is_zero(cross(F.normal, n)) || !F.in_plane(v[0])) continue;
      if (F.covers(centroid)) return true;
    }
    return false;
  }

  // The atoms whose closure contains `p` (none outside the grid's box).
  std::vector<std::size_t> atoms_at(const Rational_point& p) const {
    std::array<std::vector<std::size_t>, 3> candidates;
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& X = lines_[k];
      if (p[k] < X.front() || p[k] > X.back()) return {};
      const std::size_t i = static_cast<std::size_t>(std::upper_bound(X.begin(), X.end(), p[k]) - X.begin());
      // X[i-1] <= p < X[i] (or p == X.back()).
      if (i < X.size()) candidates[k].push_back(i - 1);
      if (p[k] == X[i - 1] && i >= 2) candidates[k].push_back(i - 2);
    }
    std::vector<std::size_t> atoms;
    for (std::size_t i : candidates[0])
      for (std::size_t j : candidates[1])
        for (std::size_t k : candidates[2]) {
          const std::size_t cell = cell_id({i, j, k});
          const Rational_point t = unit(cell, p);
          for (int a = 0; a < cut_atom_count; ++a)
            if (atom_polytope(a).side_of(t) <= 0) atoms.push_back(cell * cut_atom_count + static_cast<std::size_t>(a));
        }
    return atoms;
  }

  // The atom across face j of atom `atom`, or nothing on the grid's outer boundary.
  std::optional<std::size_t> across(std::size_t atom, int j) const {
    const std::size_t cell = atom / cut_atom_count;
    const int a = static_cast<int>(atom % cut_atom_count);
    const Atom_face& f = atom_table().faces[static_cast<std::size_t>(a)][static_cast<std::size_t>(j)];
    if (f.axis < 0) return cell * cut_atom_count + static_cast<std::size_t>(f.inner);
    auto c = cell_of(cell);
    const std::size_t axis = static_cast<std::size_t>(f.axis);
    if (f.side == 0) {
      if (c[axis] == 0) return std::nullopt;
      --c[axis];
    } else {
      if (c[axis] + 1 == n_[axis]) return std::nullopt;
      ++c[axis];
    }
    return cell_id(c) * cut_atom_count + static_cast<std::size_t>(f.outer);
  }

  const std::array<std::vector<Rational>, 3>& lines() const { return lines_; }

 private:
  std::array<std::vector<Rational>, 3> lines_;
  const std::vector<Facet_area>& facets_;
  std::array<std::size_t, 3> n_{};
  std::vector<std::vector<std::size_t>> cell_facets_;
};

// Stands for the space beyond the grid's box, which a point on the box's boundary touches.
constexpr std::size_t outside_part = SIZE_MAX;

// The parts of the grid's box: atoms joined across every atom face that no facet covers. A part is open,
// outside the PLC, when one of its atoms has an uncovered face on the grid's outer boundary.
struct Flood_fill {
  const Cell_space& space;
  Union_find parts;
  std::vector<bool> open;  // by atom; at a part's root, whether the part is open

  std::size_t atom_total() const { return open.size(); }

  // The parts whose closure contains p, and outside_part when p lies on or beyond the box's boundary.
  std::set<std::size_t> roots_at(const Rational_point& p) {
    std::set<std::size_t> roots;
    for (std::size_t a : space.atoms_at(p)) roots.insert(parts.find(a));
    for (std::size_t k = 0; k < 3; ++k)
      if (p[k] <= space.lines()[k].front() || p[k] >= space.lines()[k].back()) roots.insert(outside_part);
    return roots;
  }
  bool is_outside(std::size_t root) const { return root == outside_part || open[root]; }
};

Flood_fill flood_fill(const Cell_space& space) {
  const std::size_t atom_total = space.cell_count() * cut_atom_count;
  Flood_fill fill{space, Union_find(atom_total), std::vector<bool>(atom_total, false)};
  for (std::size_t atom = 0; atom < atom_total; ++atom) {
    const auto& faces = atom_table().faces[atom % cut_atom_count];
    for (int j = 0; j < 4; ++j) {
      const auto other = space.across(atom, j);
      if (other && *other < atom) continue;  // done from the other side
      const bool is_covered = space.covered(atom / cut_atom_count, faces[static_cast<std::size_t>(j)]);
      if (is_covered) continue;
      if (other) fill.parts.unite(atom, *other);
      else fill.open[atom] = true;
    }
  }
  for (std::size_t atom = 0; atom < atom_total; ++atom)
    if (fill.open[atom]) fill.open[fill.parts.find(atom)] = true;
  return fill;
}

// The part a region point lies in, or nothing after reporting it outside the PLC (E0708) or on a facet
// (E0709).
std::optional<std::size_t> part_at(Flood_fill& fill, const Rational_point& p, int line, const std::string& what, Parser& parser) {
  const auto roots = fill.roots_at(p);
  if (std::all_of(roots.begin(), roots.end(), [&](std::size_t root) { return fill.is_outside(root); })) {
    parser.error(line, "E0708", what + " is not enclosed by facets: it lies outside the PLC or the PLC is open around it (at " + to_exact_string(p) + ")");
    return std::nullopt;
  }
  if (roots.size() > 1) {
    parser.error(line, "E0709", what + " lies on a facet (at " + to_exact_string(p) + ")");
    return std::nullopt;
  }
  return *roots.begin();
}

// What an enclosed part is: a region of the attribute of its region point, or removed by a volume hole
// point (with the line of either).
struct Part_label {
  std::optional<Rational> attribute;
  int line = 0;
  bool hole = false;
};
using Part_labels = std::map<std::size_t, Part_label>;  // by the part's root

// Labels the enclosed parts: volume hole points remove theirs, region points give theirs an attribute.
Part_labels label_parts(const Poly_file& poly, Flood_fill& fill, Parser& parser) {
  Part_labels labels;
  const auto is_outside = [&](std::size_t root) { return fill.is_outside(root); };
  for (const auto& h : poly.holes) {
    // A hole point outside the PLC removes nothing (as in TetGen); on a facet it is ambiguous.
    const auto roots = fill.roots_at(h.point);
    if (roots.size() > 1 && !std::all_of(roots.begin(), roots.end(), is_outside)) {
      parser.error(h.line, "E0709", "volume hole point lies on a facet (at " + to_exact_string(h.point) + ")");
    } else if (roots.size() == 1 && !is_outside(*roots.begin())) {
      labels[*roots.begin()].hole = true, labels[*roots.begin()].line = h.line;
    }
  }
  for (const auto& r : poly.regions) {
    const auto part = part_at(fill, r.point, r.line, "region point of attribute " + to_exact_string(r.attribute), parser);
    if (!part) continue;
    auto& label = labels[*part];
    if (label.hole) {
      parser.error(r.line, "E0711", "region point lies in the part removed by the volume hole point of line " + std::to_string(label.line) +
                                        " (at " + to_exact_string(r.point) + ")");
    } else if (label.attribute && *label.attribute != r.attribute) {
      parser.error(r.line, "E0711", "region points of attributes " + to_exact_string(*label.attribute) + " (line " + std::to_string(label.line) +
                                        ") and " + to_exact_string(r.attribute) + " lie in the same enclosed part (at " + to_exact_string(r.point) + ")");
    } else if (!label.attribute) {
      label.attribute = r.attribute, label.line = r.line;
    }
  }
  return labels;
}

// The enclosed parts (those not open) in order of their first atom, with each atom's index in that order
// (SIZE_MAX in an open part) and the atoms of each.
struct Enclosed_parts {
  std::vector<std::size_t> roots;
  std::vector<std::size_t> part_index;
  std::vector<std::vector<std::size_t>> atoms;
};

Enclosed_parts enclosed_parts(Flood_fill& fill) {
  Enclosed_parts enclosed;
  enclosed.part_index.assign(fill.atom_total(), SIZE_MAX);
  for (std::size_t atom = 0; atom < fill.atom_total(); ++atom) {
    const std::size_t root = fill.parts.find(atom);
    if (fill.open[root]) continue;
    if (enclosed.part_index[root] == SIZE_MAX) enclosed.part_index[root] = enclosed.roots.size(), enclosed.roots.push_back(root);
    enclosed.part_index[atom] = enclosed.part_index[root];
  }
  enclosed.atoms.resize(enclosed.roots.size());
  for (std::size_t atom = 0; atom < fill.atom_total(); ++atom)
    if (enclosed.part_index[atom] != SIZE_MAX) enclosed.atoms[enclosed.part_index[atom]].push_back(atom);
  return enclosed;
}

// Enclosed parts without a label: with a region list each needs a region or hole point (E0712), without
// one they get attribute 0.
void label_remaining_parts(const Poly_file& poly, const Enclosed_parts& enclosed, const Cell_space& space, Part_labels& labels,
                           Parser& parser) {
  for (std::size_t root : enclosed.roots) {
    auto& label = labels[root];
    if (label.hole || label.attribute) continue;
    if (poly.has_region_list) {
      const Rational_point inside = space.physical(root / cut_atom_count, atom_interior_point(static_cast<int>(root % cut_atom_count)));
      parser.error(poly.facet_list_line, "E0712", "an enclosed part of the PLC has neither a region point nor a volume hole point (at " +
                                                      to_exact_string(inside) + "); add one to the region or hole list");
    } else {
      label.attribute = Rational(0);
    }
  }
}

// The roots of the parts that become regions: in the order of the region list, then of the parts.
std::vector<std::size_t> region_order(const Poly_file& poly, const Enclosed_parts& enclosed, Part_labels& labels) {
  std::vector<std::size_t> order;
  for (const auto& r : poly.regions)
    for (std::size_t root : enclosed.roots)
      if (labels[root].attribute && labels[root].line == r.line && std::find(order.begin(), order.end(), root) == order.end()) order.push_back(root);
  for (std::size_t root : enclosed.roots)
    if (labels[root].attribute && std::find(order.begin(), order.end(), root) == order.end()) order.push_back(root);
  return order;
}

// ---- Region boundaries --------------------------------------------------------------------------

// A panel: a cell face (key: axis, line index, the cell's two other indices) or a diagonal rectangle
// (key: 3 + plane, the cell), with the direction of the outward normal (+1 or -1).
using Panel_key = std::array<std::size_t, 5>;

struct Panel {
  std::array<Rational_point, 4> corners;  // physical, cyclic
  Rational_point outward;                            // a vector pointing out of the region
  std::vector<Rational_point> centroids;  // of the region's boundary atom faces in it
  std::size_t total = 0;                  // atom faces in the whole panel: 4 or 6
  std::size_t cell = 0;
};

std::string cell_string(const Cell_space& space, std::size_t cell) {
  const auto c = space.cell_of(cell);
  std::string s;
  for (std::size_t k = 0; k < 3; ++k)
    s += (k ? " x [" : "[") + to_exact_string(space.lines()[k][c[k]]) + ", " + to_exact_string(space.lines()[k][c[k] + 1]) + "]";
  return s;
}

bool strictly_in_triangle(const Rational_point& a, const Rational_point& b, const Rational_point& c, const Rational_point& x) {
  const Rational_point n = cross(subtract(b, a), subtract(c, a));
  const Rational_point s1 = cross(subtract(b, a), subtract(x, a)), s2 = cross(subtract(c, b), subtract(x, b)), s3 = cross(subtract(a, c), subtract(x, c));
  return dot(n, s1) > 0 && dot(n, s2) > 0 && dot(n, s3) > 0;
}

// Where an atom face lies: the key of its panel, the panel's corners in unit coordinates of the cell and
// a vector pointing out of the atom across it.
struct Panel_place {
  Panel_key key{};
  std::array<Rational_point, 4> unit_corners;
  Rational_point outward{0, 0, 0};
};

Panel_place panel_place(const Cell_space& space, std::size_t cell, int a, const Atom_face& f) {
  Panel_place place;
  if (f.axis >= 0) {
    const auto c = space.cell_of(cell);
    const std::size_t axis = static_cast<std::size_t>(f.axis), u = (axis + 1) % 3, v = (axis + 2) % 3;
    place.key = {axis, c[axis] + static_cast<std::size_t>(f.side), c[u], c[v], static_cast<std::size_t>(f.side)};
    for (int m = 0; m < 4; ++m) {
      Rational_point t;
      t[axis] = f.side;
      t[u] = (m == 1 || m == 2) ? 1 : 0;
      t[v] = (m >= 2) ? 1 : 0;
      place.unit_corners[static_cast<std::size_t>(m)] = t;
    }
    place.outward[axis] = f.side ? 1 : -1;
  } else {
    const Half_space h = diagonal_plane(f.diagonal);
    const bool above = (atom_sides(a) >> f.diagonal) & 1u;  // the atom is on the side normal . t >= offset
    place.key = {3 + static_cast<std::size_t>(f.diagonal), cell, 0, 0, above ? 0u : 1u};
    place.unit_corners = diagonal_corners(f.diagonal);
    // The physical normal of the plane: the unit normal divided by the cell's extents.
    const Rational_point lo = space.physical(cell, {0, 0, 0}), hi = space.physical(cell, {1, 1, 1});
    for (std::size_t k = 0; k < 3; ++k) place.outward[k] = h.normal[k] / (hi[k] - lo[k]) * (above ? -1 : 1);
  }
  return place;
}

// The centroid of an atom face, in unit coordinates of its cell.
Rational_point unit_centroid(const Atom_face& f) {
  Rational_point centroid;
  for (std::size_t k = 0; k < 3; ++k) {
    Rational s = 0;
    for (const auto& p : f.unit) s += p[k];
    centroid[k] = s / 3;
  }
  return centroid;
}

// The boundary atom faces of enclosed part `me`, gathered by panel: the faces of its atoms across which
// lies another part or the outside of the grid.
std::map<Panel_key, Panel> boundary_panels(const Cell_space& space, const Enclosed_parts& enclosed, std::size_t me) {
  std::map<Panel_key, Panel> panels;
  for (std::size_t atom : enclosed.atoms[me]) {
    const std::size_t cell = atom / cut_atom_count;
    const int a = static_cast<int>(atom % cut_atom_count);
    for (int j = 0; j < 4; ++j) {
      const auto other = space.across(atom, j);
      if (other && enclosed.part_index[*other] == me) continue;
      const Atom_face& f = atom_table().faces[static_cast<std::size_t>(a)][static_cast<std::size_t>(j)];
      const Panel_place place = panel_place(space, cell, a, f);
      Panel& panel = panels[place.key];
      if (panel.total == 0) {
        panel.total = f.axis >= 0 ? 4 : 6;
        panel.cell = cell;
        for (std::size_t m = 0; m < 4; ++m) panel.corners[m] = space.physical(cell, place.unit_corners[m]);
        panel.outward = place.outward;
      }
      panel.centroids.push_back(space.physical(cell, unit_centroid(f)));
    }
  }
  return panels;
}

// The part of the panel on the region's boundary when it is the whole rectangle or one of its halves;
// empty otherwise, as anything else needs a vertex that is no grid vertex, which no macro-element has.
std::vector<Rational_point> panel_polygon(const Panel& panel) {
  std::vector<Rational_point> polygon;
  if (panel.centroids.size() == panel.total) {
    polygon.assign(panel.corners.begin(), panel.corners.end());
  } else if (panel.centroids.size() * 2 == panel.total) {
    for (std::size_t omit = 0; omit < 4 && polygon.empty(); ++omit) {
      std::vector<Rational_point> t;
      for (std::size_t m = 0; m < 4; ++m)
        if (m != omit) t.push_back(panel.corners[m]);
      if (std::all_of(panel.centroids.begin(), panel.centroids.end(),
                      [&](const Rational_point& x) { return strictly_in_triangle(t[0], t[1], t[2], x); }))
        polygon = t;
    }
  }
  return polygon;
}

// A labelled enclosed part as a region: its name and material, the line of its messages and its index
// among the enclosed parts.
struct Region_part {
  std::string name, material;
  int line = 0;
  std::size_t index = 0;
};

// Attribute N gives material region_N; from the second part of one material on, the name has a suffix
// .2, .3, ... (`uses` counts the parts of each material so far).
Region_part region_part(const Part_label& label, std::size_t index, int facet_list_line, std::map<std::string, int>& uses) {
  const std::string material = "region_" + to_exact_string(*label.attribute);
  const int use = ++uses[material];
  const std::string name = use == 1 ? material : material + "." + std::to_string(use);
  return {name, material, label.line > 0 ? label.line : facet_list_line, index};
}

// The region's boundary polyhedron, its panels' polygons oriented outward, or nothing after reporting the
// first panel that is neither whole nor half (E0713).
std::optional<Polyhedron_shape> region_boundary(const Region_part& region, const std::map<Panel_key, Panel>& panels,
                                                const Cell_space& space, Parser& parser) {
  Polyhedron_shape shape;
  std::map<Rational_point, int> vertex_index;
  auto vertex = [&](const Rational_point& p) {
    const auto [it, added] = vertex_index.emplace(p, static_cast<int>(shape.vertices.size()));
    if (added) shape.vertices.push_back(p);
    return it->second;
  };
  for (const auto& [key, panel] : panels) {
    std::vector<Rational_point> polygon = panel_polygon(panel);
    if (polygon.empty()) {
      parser.error(region.line, "E0713", "the boundary of region '" + region.name +
                                             "' cannot be made of whole faces and diagonal halves of the tensor cell " +
                                             cell_string(space, panel.cell) +
                                             ", so no bricks, prisms and pyramids fill the region there (e.g. a corner tetrahedron, Figure 4)");
      return std::nullopt;
    }
    if (dot(polygon_normal(polygon), panel.outward) < 0) std::reverse(polygon.begin(), polygon.end());
    std::vector<int> face;
    for (const auto& p : polygon) face.push_back(vertex(p));
    shape.faces.push_back(std::move(face));
  }
  return shape;
}

// ---- The steps of read_device_poly --------------------------------------------------------------

// Throws every diagnostic so far, sorted by line.
[[noreturn]] void throw_diagnostics(Parser& parser) {
  auto d = std::move(parser.diagnostics());
  std::stable_sort(d.begin(), d.end(), [](const Diagnostic& x, const Diagnostic& y) { return x.location.line < y.location.line; });
  throw Device_error(std::move(d));
}

// Parses the file; a structural problem stops the parser, any problem stops the reading.
Poly_file parse(Parser& parser, std::string_view text) {
  Poly_file poly;
  try {
    poly = parser.read(text);
  } catch (const Stop&) {
    throw_diagnostics(parser);
  }
  if (!parser.diagnostics().empty()) throw_diagnostics(parser);
  return poly;
}

// The area of every facet; there must be at least one.
std::vector<Facet_area> facet_areas(const Poly_file& poly, Parser& parser) {
  std::vector<Facet_area> areas;
  for (std::size_t f = 0; f < poly.facets.size(); ++f)
    if (auto area = facet_area(poly.facets[f], static_cast<int>(f + 1), poly.nodes, parser)) areas.push_back(std::move(*area));
  if (!parser.diagnostics().empty()) throw_diagnostics(parser);
  if (areas.empty()) {
    parser.error(poly.facet_list_line, "E0712", "the PLC has no facet, so it encloses nothing");
    throw_diagnostics(parser);
  }
  return areas;
}

// The closed tensor grid of the facets' polygons: it must span a volume, in at most options.max_cells cells.
Tensor_grid facet_grid(const std::vector<Facet_area>& areas, int facet_list_line, const Poly_options& options, Parser& parser) {
  std::vector<Grid_face> grid_faces;
  for (const auto& area : areas)
    for (std::size_t p = 0; p < area.polygons_3d.size(); ++p)
      grid_faces.push_back({area.polygons_3d[p], "facet " + std::to_string(area.number) + " polygon " + std::to_string(p + 1)});
  Tensor_grid grid = close_tensor_grid(grid_faces, options.grid);  // Limit_error for Figure 12
  for (const auto& X : grid.lines)
    if (X.size() < 2) {
      parser.error(facet_list_line, "E0712", "the facets lie in one plane, so they enclose nothing");
      throw_diagnostics(parser);
    }
  std::size_t cells = 1;
  for (const auto& X : grid.lines) {
    cells *= X.size() - 1;
    if (cells > options.max_cells) {
      parser.error(facet_list_line, "E0714", "the tensor grid of the facets has more than " + std::to_string(options.max_cells) +
                                                 " cells (" + std::to_string(grid.lines[0].size()) + " x " + std::to_string(grid.lines[1].size()) +
                                                 " x " + std::to_string(grid.lines[2].size()) + " lines); simplify the PLC");
      throw_diagnostics(parser);
    }
  }
  return grid;
}

// A device without regions, named after the file's stem.
Device device_named_after(const std::string& file_name) {
  Device device;
  std::string stem = file_name.substr(file_name.find_last_of('/') == std::string::npos ? 0 : file_name.find_last_of('/') + 1);
  if (const auto dot = stem.rfind('.'); dot != std::string::npos && dot > 0) stem = stem.substr(0, dot);
  for (char& c : stem)
    if (!is_valid_name(std::string(1, c))) c = '_';
  device.name = stem.empty() ? "device" : stem;
  device.location = Source_location{file_name, 1, 0};
  return device;
}

}  // namespace

Device read_device_poly(std::string_view text, const std::string& file_name, const Poly_options& options) {
  Parser parser(text, file_name);
  const Poly_file poly = parse(parser, text);
  const std::vector<Facet_area> areas = facet_areas(poly, parser);
  const Tensor_grid grid = facet_grid(areas, poly.facet_list_line, options, parser);
  const Cell_space space(grid, areas);
  Flood_fill fill = flood_fill(space);
  Part_labels labels = label_parts(poly, fill, parser);
  const Enclosed_parts enclosed = enclosed_parts(fill);
  label_remaining_parts(poly, enclosed, space, labels, parser);
  if (!parser.diagnostics().empty()) throw_diagnostics(parser);

  Device device = device_named_after(file_name);
  std::map<std::string, int> uses;  // the parts of each material so far
  for (std::size_t root : region_order(poly, enclosed, labels)) {
    const Region_part region = region_part(labels[root], enclosed.part_index[root], poly.facet_list_line, uses);
    if (auto shape = region_boundary(region, boundary_panels(space, enclosed, region.index), space, parser))
      device.regions.push_back(
          Region{region.name, region.material, std::move(*shape), Source_location{file_name, region.line, 0}});
  }
  if (!parser.diagnostics().empty()) throw_diagnostics(parser);
  for (auto& d : validate_device(device)) parser.diagnostics().push_back(std::move(d));
  if (!parser.diagnostics().empty()) throw_diagnostics(parser);
  return device;
}

}  // namespace metree::geometry
