// Spheres of boundary leaves against every point of the mesh (encroachment.hpp).
#include "encroachment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "metree/kernel/parallel.hpp"
#include "metree/kernel/predicates.hpp"

namespace metree::tessellate::detail {
using forest::Node_index;

namespace {

using predicates::Box;
using predicates::Point_set;

// The mesh points in a uniform grid of buckets (about one point per bucket) by the low corners of their
// exact enclosures, to preselect the points that may lie in a box; the decisions are exact predicates.
// A point exactly inside a box Q has its low corner in [Q.lo - w, Q.hi], w the widest enclosure, and the
// bucket of a double is monotone in it, so no point of Q is ever missed.
class Point_index {
 public:
  explicit Point_index(const Point_set& set) {
    for (std::uint32_t i = 0; i < set.size(); ++i) {
      const Box& e = set.enclosure(i);
      for (std::size_t k = 0; k < 3; ++k) {
        lo_[k] = i == 0 ? e.lo[k] : std::min(lo_[k], e.lo[k]);
        hi_[k] = i == 0 ? e.lo[k] : std::max(hi_[k], e.lo[k]);
        widest_[k] = std::max(widest_[k], e.hi[k] - e.lo[k]);
      }
    }
    const double cells_per_axis = std::max(1.0, std::ceil(std::cbrt(static_cast<double>(set.size()))));
    for (std::size_t k = 0; k < 3; ++k) {
      size_[k] = std::max((hi_[k] - lo_[k]) / cells_per_axis, 1e-300);
      count_[k] = static_cast<std::int64_t>(cells_per_axis);
    }
    // Counting sort into one flat array: bucket b holds points_[start_[b] .. start_[b + 1]).
    std::vector<std::size_t> of(set.size());
    start_.assign(static_cast<std::size_t>(count_[0] * count_[1] * count_[2]) + 1, 0);
    for (std::uint32_t i = 0; i < set.size(); ++i) {
      std::array<std::int64_t, 3> b{};
      for (std::size_t k = 0; k < 3; ++k) b[k] = bucket(k, set.enclosure(i).lo[k]);
      of[i] = flat(b);
      ++start_[of[i] + 1];
    }
    for (std::size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
    points_.resize(set.size());
    std::vector<std::size_t> next(start_.begin(), start_.end() - 1);
    for (std::uint32_t i = 0; i < set.size(); ++i) points_[next[of[i]]++] = i;
  }

  /// Whether `inside` holds for a point that may lie in the box q (every point when there is no box).
  template <class Inside>
  bool any_in(const std::optional<Box>& q, const Inside& inside) const {
    std::array<std::int64_t, 3> first{}, last{};
    for (std::size_t k = 0; k < 3; ++k) {
      first[k] = q ? bucket(k, std::nextafter(q->lo[k] - widest_[k], -HUGE_VAL)) : 0;
      last[k] = q ? bucket(k, q->hi[k]) : count_[k] - 1;
    }
    for (std::int64_t i = first[0]; i <= last[0]; ++i)
      for (std::int64_t j = first[1]; j <= last[1]; ++j)
        for (std::int64_t k = first[2]; k <= last[2]; ++k) {
          const std::size_t b = flat({i, j, k});
          for (std::size_t n = start_[b]; n < start_[b + 1]; ++n)
            if (inside(points_[n])) return true;
        }
    return false;
  }

 private:
  std::int64_t bucket(std::size_t axis, double x) const {
    const double b = std::floor((x - lo_[axis]) / size_[axis]);
    return static_cast<std::int64_t>(std::clamp(b, 0.0, static_cast<double>(count_[axis] - 1)));
  }
  std::size_t flat(const std::array<std::int64_t, 3>& b) const {
    return static_cast<std::size_t>((b[2] * count_[1] + b[1]) * count_[0] + b[0]);
  }

  std::array<double, 3> lo_{}, hi_{}, size_{}, widest_{};
  std::array<std::int64_t, 3> count_{};
  std::vector<std::size_t> start_;
  std::vector<std::uint32_t> points_;
};

// Whether a mesh point lies strictly inside the diametral sphere of the face's first three vertices.
bool face_sphere_encroached(const Point_set& set, const Point_index& index, const std::vector<std::uint32_t>& face) {
  const std::uint32_t a = face[0], b = face[1], c = face[2];
  return index.any_in(set.diametral_sphere_box(a, b, c), [&](std::uint32_t e) {
    // a, b, c lie on the sphere; skipping them saves the exact path that a zero takes.
    return e != a && e != b && e != c &&
           set.side_of_diametral_sphere(a, b, c, e) == CGAL::ON_BOUNDED_SIDE;
  });
}

// Whether a mesh point lies strictly inside the cell's sphere. Every cell metree makes is cospherical:
// its sphere is the one through its first three vertices and the first vertex off their plane.
bool cell_sphere_encroached(const Point_set& set, const Point_index& index, const Cell& cell) {
  const auto& v = cell.vertices;
  for (std::size_t k = 3; k < v.size(); ++k) {
    const CGAL::Orientation o = set.orientation(v[0], v[1], v[2], v[k]);
    if (o == CGAL::COPLANAR) continue;
    const std::array<std::uint32_t, 4> t{v[0], v[1], v[2], v[k]};
    return index.any_in(set.circumsphere_box(t), [&](std::uint32_t e) {
      return std::find(t.begin(), t.end(), e) == t.end() &&
             set.side_of_oriented_sphere(t[0], t[1], t[2], t[3], e) * o == CGAL::ON_POSITIVE_SIDE;
    });
  }
  return false;
}

// The faces of exactly one cell.
std::vector<Face_ref> boundary_faces(const Mesh& mesh) {
  const std::vector<Keyed_face> entries = faces_by_vertex_set(mesh);
  std::vector<Face_ref> faces;
  for_each_face_group(entries, [&](std::size_t first, std::size_t end) {
    if (end - first == 1) faces.push_back(entries[first].face);
  });
  return faces;
}

}  // namespace

std::vector<Node_index> leaves_encroached_across_the_boundary(const Mesh& mesh, const std::vector<Node_index>& cell_leaf,
                                                             unsigned threads) {
  const Point_set set(mesh.points, threads);
  const Point_index index(set);
  const std::vector<Face_ref> faces = boundary_faces(mesh);
  std::vector<Node_index> boundary_leaves;
  for (const Face_ref& face : faces) boundary_leaves.push_back(cell_leaf[face.cell]);
  std::sort(boundary_leaves.begin(), boundary_leaves.end());
  // The faces and cells are tested independently, on threads; the result is sorted.
  std::vector<Node_index> encroached = parallel::parallel_concatenation<Node_index>(faces.size(), threads, [&](std::size_t i) {
    return face_sphere_encroached(set, index, face_vertices(mesh, faces[i])) ? std::vector{cell_leaf[faces[i].cell]}
                                                                             : std::vector<Node_index>{};
  });
  const auto in_cells = parallel::parallel_concatenation<Node_index>(mesh.cells.size(), threads, [&](std::size_t c) {
    return std::binary_search(boundary_leaves.begin(), boundary_leaves.end(), cell_leaf[c]) &&
                   cell_sphere_encroached(set, index, mesh.cells[c])
               ? std::vector{cell_leaf[c]}
               : std::vector<Node_index>{};
  });
  encroached.insert(encroached.end(), in_cells.begin(), in_cells.end());
  std::sort(encroached.begin(), encroached.end());
  encroached.erase(std::unique(encroached.begin(), encroached.end()), encroached.end());
  return encroached;
}

}  // namespace metree::tessellate::detail
