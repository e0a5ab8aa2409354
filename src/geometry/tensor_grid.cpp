#include "metree/geometry/tensor_grid.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace metree::geometry {
namespace {

using Lines = std::array<std::set<Rational>, 3>;

// What one pass finds: new coordinates per axis, and which faces produced them.
struct Pass_result {
  Lines added;
  std::set<std::string> sources;
};

void add_if_new(const Lines& lines, Pass_result& result, std::size_t axis, const Rational& value,
                const Grid_face& source) {
  if (!lines[axis].count(value) && result.added[axis].insert(value).second) result.sources.insert(source.description);
}

// Crossings of face edges with grid planes: the other two coordinates of the crossing point.
//
// These are all the crossings there are. A slanted face's plane n_a x_a + n_b x_b = c (n_k = 0) meets
// a grid line parallel to axis a or b at a point whose free coordinate is fixed by the other of x_a,
// x_b alone; where that point lies on the face, the face's boundary crosses the same grid plane
// (x_b = y or x_a = x) with the same coordinates, so the edge crossings already supply it.
void edge_crossings(const Grid_face& face, const Lines& lines, Pass_result& result) {
  const auto& poly = face.polygon;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % poly.size()];
    for (std::size_t j = 0; j < 3; ++j) {
      if (p[j] == q[j]) continue;
      const Rational lo = std::min(p[j], q[j]), hi = std::max(p[j], q[j]);
      for (auto it = lines[j].upper_bound(lo); it != lines[j].end() && *it < hi; ++it) {
        const Rational t = (*it - p[j]) / (q[j] - p[j]);
        for (std::size_t k = 0; k < 3; ++k)
          if (k != j) add_if_new(lines, result, k, Rational(p[k] + t * (q[k] - p[k])), face);
      }
    }
  }
}

// Every face is axis-aligned or slanted with its plane containing one axis direction; a normal with
// three non-zero components cannot be fitted (validation refuses it first; this is the guard).
void check_fittable(const std::vector<Grid_face>& faces) {
  for (const auto& f : faces) {
    const auto n = polygon_normal(f.polygon);
    const int zeros = (n[0] == 0) + (n[1] == 0) + (n[2] == 0);
    if (zeros == 3) throw Input_error(f.description + " is degenerate (zero area)");
    if (zeros == 0)
      throw Input_error(f.description + " has normal (" + to_exact_string(n[0]) + ", " + to_exact_string(n[1]) + ", " +
                        to_exact_string(n[2]) +
                        ") with three non-zero components: it cannot be fitted by bricks, prisms and pyramids");
  }
}

Pass_result find_crossings(const std::vector<Grid_face>& faces, const Lines& lines) {
  Pass_result result;
  for (const auto& f : faces) edge_crossings(f, lines, result);
  return result;
}

}  // namespace

std::vector<Grid_face> boundary_faces(const Device& device) {
  std::vector<Grid_face> faces;
  for (const auto& region : device.regions) {
    const Region_polyhedron p = boundary(region.shape);
    for (std::size_t f = 0; f < p.faces.size(); ++f) {
      Grid_face face;
      for (int i : p.faces[f]) face.polygon.push_back(p.vertices.at(static_cast<std::size_t>(i)));
      face.description = "region '" + region.name + "' face " + std::to_string(f);
      faces.push_back(std::move(face));
    }
  }
  return faces;
}

Tensor_grid close_tensor_grid(const std::vector<Grid_face>& faces, const Tensor_grid_options& options) {
  Lines lines;
  for (const auto& f : faces)
    for (const auto& p : f.polygon)
      for (std::size_t k = 0; k < 3; ++k) lines[k].insert(p[k]);
  check_fittable(faces);

  Tensor_grid grid;
  static constexpr const char* axis_names[] = {"x", "y", "z"};
  // A cascade alternates between the faces that feed it: name those of the last few passes.
  constexpr std::size_t passes_named = 4;
  std::vector<std::set<std::string>> recent_sources;
  // The Figure 12 loop, refused by either limit with the faces that feed it.
  auto loop_error = [&](const std::string& what, const char* option) {
    std::set<std::string> named;
    for (const auto& r : recent_sources) named.insert(r.begin(), r.end());
    std::string sources;
    for (const auto& name : named) sources += (sources.empty() ? "" : ", ") + name;
    return Limit_error("the tensor grid " + what + " after " + std::to_string(grid.passes) +
                       " passes of crossing insertion: slanted faces keep creating new grid planes for each "
                       "other (Figure 12 of the paper); still adding lines: " + sources +
                       ". Change the geometry so that these faces meet the grid at common points, or raise " + option);
  };
  for (;;) {
    ++grid.passes;
    const Pass_result pass = find_crossings(faces, lines);
    recent_sources.push_back(pass.sources);
    if (recent_sources.size() > passes_named) recent_sources.erase(recent_sources.begin());
    bool changed = false;
    for (std::size_t k = 0; k < 3; ++k) {
      changed = changed || !pass.added[k].empty();
      lines[k].insert(pass.added[k].begin(), pass.added[k].end());
      if (lines[k].size() > options.max_lines_per_axis)
        throw loop_error("needs more than " + std::to_string(options.max_lines_per_axis) + " lines along " + axis_names[k], "--max-grid-lines");
    }
    if (!changed) break;
    if (grid.passes >= options.max_passes) throw loop_error("is still growing", "--max-grid-passes");
  }
  for (std::size_t k = 0; k < 3; ++k) grid.lines[k].assign(lines[k].begin(), lines[k].end());
  return grid;
}

bool is_closed(const Tensor_grid& grid, const std::vector<Grid_face>& faces) {
  Lines lines;
  for (std::size_t k = 0; k < 3; ++k) lines[k].insert(grid.lines[k].begin(), grid.lines[k].end());
  for (const auto& f : faces)
    for (const auto& p : f.polygon)
      for (std::size_t k = 0; k < 3; ++k)
        if (!lines[k].count(p[k])) return false;
  check_fittable(faces);
  const Pass_result pass = find_crossings(faces, lines);
  return pass.added[0].empty() && pass.added[1].empty() && pass.added[2].empty();
}

}  // namespace metree::geometry
