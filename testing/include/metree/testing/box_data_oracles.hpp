#pragma once
// The identities of the box-method data (docs/voronoi.md, "Identities"), as functions that return the
// first failure as a sentence or nothing: shared by the property tests (RC_ASSERT on them) and by
// fuzz/voronoi_fuzzer.cpp (abort on them). Written from the definitions, not from src/voronoi: the
// volume identity in particular integrates each box by the divergence theorem about the origin, through
// every one of its boundary polygons, where the stage uses pyramids with apex p_i.
#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "metree/check.hpp"
#include "metree/kernel/box_data.hpp"
#include "metree/kernel/mesh.hpp"
#include "metree/kernel/number.hpp"
#include "metree/kernel/vector.hpp"
#include "metree/voronoi.hpp"

namespace metree::testing {
using namespace metree::voronoi;


inline Rational_point edge_vector(const Mesh& mesh, std::uint32_t i, std::uint32_t j) { return subtract(mesh.points[j], mesh.points[i]); }

/// Box data keyed by positions instead of point numbers (regions ignored): equal for two meshes of the
/// same point set whatever their numbering.
struct Data_by_position {
  std::map<std::pair<Rational_point, Rational_point>, Rational> couplings;
  std::map<Rational_point, Rational> volumes;
  friend bool operator==(const Data_by_position&, const Data_by_position&) = default;
};

inline Data_by_position by_position(const Mesh& mesh, const Box_data& data) {
  Data_by_position result;
  for (const Edge_coupling& c : data.couplings)
    result.couplings[std::minmax(mesh.points[c.i], mesh.points[c.j])] += c.coupling;
  for (const Box_volume& v : data.volumes) result.volumes[mesh.points[v.point]] += v.volume;
  return result;
}

inline std::string edge_name(const Edge_coupling& c) {
  return "edge " + std::to_string(c.i) + "-" + std::to_string(c.j) + " in region " + std::to_string(c.region);
}

/// The points on a face of exactly one cell (the mesh boundary; faces compared as vertex sets).
inline std::set<std::uint32_t> boundary_points(const Mesh& mesh) {
  std::map<std::vector<std::uint32_t>, int> count;
  for (const Cell& cell : mesh.cells)
    for (const Local_face& f : cell_faces(cell.type)) {
      std::vector<std::uint32_t> face;
      for (std::size_t k = 0; k < f.size; ++k) face.push_back(cell.vertices[f.vertices[k]]);
      std::sort(face.begin(), face.end());
      ++count[face];
    }
  std::set<std::uint32_t> result;
  for (const auto& [face, n] : count)
    if (n == 1) result.insert(face.begin(), face.end());
  return result;
}

/// VOR-1, closed boxes: sum_j lambda_ij (p_j - p_i) = 0 exactly (all regions together) at every point
/// not on the mesh boundary - the vector area of a closed surface is zero.
inline std::optional<std::string> closed_box_failure(const Mesh& mesh, const Box_data& data) {
  std::vector<std::array<Rational, 3>> flux(mesh.points.size(), {Rational(0), Rational(0), Rational(0)});
  for (const Edge_coupling& c : data.couplings) {
    const auto e = edge_vector(mesh, c.i, c.j);
    for (std::size_t a = 0; a < 3; ++a) {
      flux[c.i][a] += c.coupling * e[a];
      flux[c.j][a] -= c.coupling * e[a];
    }
  }
  const auto boundary = boundary_points(mesh);
  for (std::uint32_t i = 0; i < mesh.points.size(); ++i)
    if (!boundary.contains(i) && (flux[i][0] != 0 || flux[i][1] != 0 || flux[i][2] != 0))
      return "the box of interior point " + std::to_string(i) + " is not closed: sum_j lambda_ij e_ij = (" +
             to_exact_string(flux[i][0]) + ", " + to_exact_string(flux[i][1]) + ", " + to_exact_string(flux[i][2]) + ")";
  return std::nullopt;
}

/// VOR-2, volumes: per region, the boxes sum to the exact volume of the region's cells.
inline std::optional<std::string> region_volume_failure(const Mesh& mesh, const Box_data& data) {
  std::map<std::uint32_t, Rational> cells, boxes;
  for (std::uint32_t k = 0; k < mesh.cells.size(); ++k) cells[mesh.cells[k].region] += check::signed_volume(mesh, k);
  for (const Box_volume& v : data.volumes) boxes[v.region] += v.volume;
  for (const auto& [region, volume] : cells)
    if (boxes[region] != volume)
      return "region " + std::to_string(region) + ": the boxes sum to " + to_exact_string(boxes[region]) + ", the cells to " +
             to_exact_string(volume);
  return std::nullopt;
}

inline Rational_point midpoint(const Rational_point& a, const Rational_point& b) {
  return {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
}
/// VOR-3, the volume identity: V_i^R (the stage's pyramids, sum_j lambda_ij |e|^2 / 6) equals the volume
/// of the box computed cell by cell with the divergence theorem about the origin, V = (1/3) sum over the
/// box's boundary polygons of x . n dA: the signed dual triangles (m, c_F, c_K) and, on each face F of
/// K through p_i, the kite (p_i, m_ib, c_F, m_ai) (F = ..., a, i, b, ... counter-clockwise from outside)
/// - which only add up when the boxes close and their boundary parts lie in planes through p_i.
inline std::optional<std::string> volume_identity_failure(const Mesh& mesh, const Box_data& data) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, Rational> sixfold;  // (point, region) -> 6 V, 3 x the flux integral
  for (std::uint32_t k = 0; k < mesh.cells.size(); ++k) {
    const Cell& cell = mesh.cells[k];
    const auto sphere = check::circumsphere(mesh, k);
    if (!sphere) return "cell " + std::to_string(k) + " has no circumsphere";
    const Rational_point& c_K = sphere->centre;
    for (const Local_face& f : cell_faces(cell.type)) {
      auto at = [&](std::size_t s) -> const Rational_point& { return mesh.points[cell.vertices[f.vertices[s % f.size]]]; };
      // The circumcentre of the face: the centre of its first three vertices' circle, in their plane.
      const auto u = edge_vector(mesh, cell.vertices[f.vertices[0]], cell.vertices[f.vertices[1]]);
      const auto w = edge_vector(mesh, cell.vertices[f.vertices[0]], cell.vertices[f.vertices[2]]);
      const auto n = cross(u, w);
      const Rational n2 = dot(n, n);
      const auto t1 = cross(n, u), t2 = cross(w, n);
      Rational_point c_F = at(0);
      for (std::size_t a = 0; a < 3; ++a) c_F[a] += (dot(w, w) * t1[a] + dot(u, u) * t2[a]) / (2 * n2);
      for (std::size_t s = 0; s < f.size; ++s) {
        const std::uint32_t i = cell.vertices[f.vertices[s]];
        const Rational_point &p = at(s), &next = at(s + 1), &previous = at(s + f.size - 1);
        const Rational_point m_next = midpoint(p, next), m_previous = midpoint(p, previous);
        // The kite of i on F, oriented like F (outward).
        const auto kite = polygon_normal({p, m_next, c_F, m_previous});
        sixfold[{i, cell.region}] += dot(p, kite);
        // The dual triangle (m, c_F, c_K) of edge (i, next) on this side. With F outward-ordered, c_F - m
        // runs along n x e (n F's outward normal, e = next - i) when c_F lies on F's side of the edge,
        // and c_K - c_F along -n when c_K lies on K's side of F; (n x e) x (-n) = -e: the vertex order
        // faces from next to i. So it bounds i's box with the reversed order and next's box with it.
        const std::uint32_t j = cell.vertices[f.vertices[(s + 1) % f.size]];
        const auto triangle = polygon_normal({m_next, c_F, c_K});
        sixfold[{i, cell.region}] -= dot(m_next, triangle);
        sixfold[{j, cell.region}] += dot(m_next, triangle);
      }
    }
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, Rational> stage;
  for (const Box_volume& v : data.volumes) stage[{v.point, v.region}] = v.volume;
  for (const auto& [key, six] : sixfold)
    if (stage[key] * 6 != six)  // V = (1/3) sum x . A and each term above is x . 2A
      return "the box of point " + std::to_string(key.first) + " in region " + std::to_string(key.second) + ": the stage says " +
             to_exact_string(stage[key]) + ", the divergence theorem " + to_exact_string(six / 6);
  return std::nullopt;
}

/// VOR-4, admissibility: every coupling >= 0 and every box volume > 0.
inline std::optional<std::string> admissibility_failure(const Box_data& data) {
  for (const Edge_coupling& c : data.couplings)
    if (c.coupling < 0) return edge_name(c) + " has a negative coupling " + to_exact_string(c.coupling);
  for (const Box_volume& v : data.volumes)
    if (v.volume <= 0)
      return "the box of point " + std::to_string(v.point) + " in region " + std::to_string(v.region) + " has volume " +
             to_exact_string(v.volume);
  return std::nullopt;
}

/// VOR-5, interfaces: the parts of every box and face in the regions add up to the box and face of the
/// mesh with all its regions merged into one.
inline std::optional<std::string> interface_split_failure(const Box_data& data, const Box_data& merged) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, Rational> couplings, merged_couplings;
  std::map<std::uint32_t, Rational> volumes, merged_volumes;
  for (const Edge_coupling& c : data.couplings) couplings[{c.i, c.j}] += c.coupling;
  for (const Edge_coupling& c : merged.couplings) merged_couplings[{c.i, c.j}] += c.coupling;
  for (const Box_volume& v : data.volumes) volumes[v.point] += v.volume;
  for (const Box_volume& v : merged.volumes) merged_volumes[v.point] += v.volume;
  std::erase_if(couplings, [](const auto& kv) { return kv.second == 0; });
  std::erase_if(volumes, [](const auto& kv) { return kv.second == 0; });
  std::erase_if(merged_volumes, [](const auto& kv) { return kv.second == 0; });
  if (couplings != merged_couplings) return "the couplings per region do not add up to the merged mesh's";
  if (volumes != merged_volumes) return "the box volumes per region do not add up to the merged mesh's";
  return std::nullopt;
}

/// VOR-7, leaf by leaf: the mesh's cells are its leaves' cells one leaf after the other
/// (`leaf_cell_counts`); each leaf's own data (the leaf as a grid per se, Section 4.5) are admissible,
/// and they sum to the mesh's data.
inline std::optional<std::string> leaf_by_leaf_failure(const Mesh& mesh, const std::vector<std::size_t>& leaf_cell_counts,
                                                       const Box_data& whole) {
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>, Rational> couplings;
  std::map<std::pair<std::uint32_t, std::uint32_t>, Rational> volumes;
  std::size_t first = 0;
  for (std::size_t leaf = 0; leaf < leaf_cell_counts.size(); ++leaf) {
    Mesh part = mesh;
    part.cells.assign(mesh.cells.begin() + static_cast<std::ptrdiff_t>(first),
                      mesh.cells.begin() + static_cast<std::ptrdiff_t>(first + leaf_cell_counts[leaf]));
    first += leaf_cell_counts[leaf];
    const Box_data data = assemble_voronoi_surfaces(part);
    if (const auto failure = admissibility_failure(data)) return "leaf " + std::to_string(leaf) + ": " + *failure;
    for (const Edge_coupling& c : data.couplings) couplings[{c.i, c.j, c.region}] += c.coupling;
    for (const Box_volume& v : data.volumes) volumes[{v.point, v.region}] += v.volume;
  }
  if (first != mesh.cells.size()) return "the leaves have " + std::to_string(first) + " cells, the mesh " + std::to_string(mesh.cells.size());
  std::erase_if(couplings, [](const auto& kv) { return kv.second == 0; });
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>, Rational> whole_couplings;
  for (const Edge_coupling& c : whole.couplings) whole_couplings[{c.i, c.j, c.region}] = c.coupling;
  std::map<std::pair<std::uint32_t, std::uint32_t>, Rational> whole_volumes;
  for (const Box_volume& v : whole.volumes) whole_volumes[{v.point, v.region}] = v.volume;
  if (couplings != whole_couplings) return "the leaves' couplings do not sum to the mesh's";
  if (volumes != whole_volumes) return "the leaves' box volumes do not sum to the mesh's";
  return std::nullopt;
}

/// VOR-9: the checker's own box data (check::reference_box_data: tetrahedra p_i, m_e, c_F, c_K and
/// shoelace polygons, written apart from src/voronoi) equal the stage's, degenerate edges included.
inline std::optional<std::string> reference_failure(const Mesh& mesh, const Box_data& data) {
  const check::Reference_box_data reference = check::reference_box_data(mesh);
  if (!reference.cells_without_circumsphere.empty()) return "the checker finds cells without a circumsphere";
  const auto differences = check::box_data_differences(reference.data, data.couplings, data.volumes, true, true);
  if (!differences.empty()) {
    const auto& d = differences.front();
    return std::string(d.kind == check::Box_data_difference::Kind::coupling ? "coupling of edge " : "box volume of point ") +
           std::to_string(d.i) + "-" + std::to_string(d.j) + ": the stage's " + to_exact_string(d.supplied) + ", the checker's " +
           to_exact_string(d.reference);
  }
  if (reference.data.degenerate_edges != data.degenerate_edges) return "the degenerate edges differ from the checker's";
  return std::nullopt;
}

}  // namespace metree::testing
