// The box-method data as the checker computes them, to judge data that another program supplies
// (`metree check --edges --volumes`). Cell by cell from each cell's circumsphere, by a formulation of
// its own (not the voronoi stage's code, so that a bug there cannot hide here):
// - the box of vertex i in cell K is the union of the tetrahedra (p_i, m_e, c_F, c_K) over the faces F
//   through i and their edges e through i (m_e the edge midpoint, c_F the face's circumcentre in its
//   plane, c_K the cell's circumcentre), each with the sign its orientation gives, so that centres outside
//   their face or cell subtract, as the box method's signed pieces do;
// - the Voronoi face of edge ij in K is the polygon m_e, c_F, c_K, c_G over the two faces F, G through
//   the edge: its area divided by |e|, again signed, from the triangle (m_e, c_F, c_K) of each face.
// For a Delaunay mesh whose Voronoi vertices lie in their regions, this is the Voronoi diagram clipped to
// each region; elsewhere it is what the box method would integrate.
#include <CGAL/Sphere_3.h>
#include <CGAL/Vector_3.h>

#include <algorithm>
#include <map>
#include <tuple>

#include "exact.hpp"

namespace metree::check {

namespace {

/// The circumcentre of a face in its plane: that of its first three vertices (the others are on the
/// same circle in a cospherical cell with planar faces).
Point_3 face_centre(const Mesh& mesh, const std::vector<std::uint32_t>& face) {
  return CGAL::circumcenter(to_point_3(mesh.points[face[0]]), to_point_3(mesh.points[face[1]]), to_point_3(mesh.points[face[2]]));
}

}  // namespace

Reference_box_data reference_box_data(const Mesh& mesh) {
  validate_mesh(mesh);
  Reference_box_data result;
  std::map<std::pair<std::uint32_t, std::uint32_t>, Rational> volumes;                      // (point, region)
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>, Rational> couplings;  // (i, j, region)
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c) {
    const detail::Cell_sphere sphere = detail::cell_sphere(mesh, c);
    if (!sphere.sphere) {
      result.cells_without_circumsphere.push_back(c);
      continue;
    }
    const Point_3 centre = to_point_3(sphere.sphere->centre);
    const std::uint32_t region = mesh.cells[c].region;
    for (std::uint8_t f = 0; f < cell_faces(mesh.cells[c].type).size(); ++f) {
      const std::vector<std::uint32_t> face = face_vertices(mesh, Face_ref{c, f});  // counter-clockwise from outside
      const Point_3 face_c = face_centre(mesh, face);
      for (std::size_t k = 0; k < face.size(); ++k) {
        const std::uint32_t a = face[k], b = face[(k + 1) % face.size()];
        const Point_3 pa = to_point_3(mesh.points[a]), pb = to_point_3(mesh.points[b]);
        const Point_3 m = CGAL::midpoint(pa, pb);
        const Vector_3 d = pb - pa;
        // Seen from outside the face runs a -> b counter-clockwise: the face lies left of the edge and the
        // cell behind it, so (c_F - m) x (c_K - c_F) points along -d when both centres are inside.
        couplings[{std::min(a, b), std::max(a, b), region}] -= CGAL::cross_product(face_c - m, centre - face_c) * d / (2 * (d * d));
        // The tetrahedra (p_a, m, c_F, c_K) and (p_b, c_F, m, c_K): their bases run counter-clockwise
        // from outside, so their volume is positive when c_K lies behind the face (CGAL's volume is
        // positive for the opposite order of the base).
        volumes[{a, region}] -= CGAL::volume(pa, m, face_c, centre);
        volumes[{b, region}] -= CGAL::volume(pb, face_c, m, centre);
      }
    }
  }
  for (auto& [key, coupling] : couplings)
    if (coupling != 0) result.data.couplings.push_back({std::get<0>(key), std::get<1>(key), std::get<2>(key), std::move(coupling)});
    else result.data.degenerate_edges.push_back({std::get<0>(key), std::get<1>(key), std::get<2>(key)});
  for (auto& [key, volume] : volumes) result.data.volumes.push_back({key.first, key.second, std::move(volume)});
  return result;
}

namespace {

/// Every key whose value differs between the two maps (a missing key counts as 0), in key order.
template <class Key, class Make>
void differing(const std::map<Key, Rational>& supplied, const std::map<Key, Rational>& reference, Make make,
               std::vector<Box_data_difference>& out) {
  std::map<Key, std::pair<Rational, Rational>> both;
  for (const auto& [key, value] : supplied) both[key].first = value;
  for (const auto& [key, value] : reference) both[key].second = value;
  for (const auto& [key, values] : both) {
    if (values.first == values.second) continue;
    Box_data_difference d = make(key);
    d.supplied = values.first;
    d.reference = values.second;
    const Rational difference = abs(values.first - values.second);
    d.relative_size = values.second != 0 ? Rational(difference / abs(values.second)) : Rational(1);
    out.push_back(std::move(d));
  }
}

}  // namespace

std::vector<Box_data_difference> box_data_differences(const Box_data& reference, std::span<const Edge_coupling> couplings,
                                                      std::span<const Box_volume> volumes, bool compare_couplings,
                                                      bool compare_volumes) {
  std::vector<Box_data_difference> out;
  if (compare_couplings) {
    using Key = std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>;
    std::map<Key, Rational> supplied, expected;
    for (const Edge_coupling& e : couplings) supplied[{e.i, e.j, e.region}] += e.coupling;
    for (const Edge_coupling& e : reference.couplings) expected[{e.i, e.j, e.region}] += e.coupling;
    differing(supplied, expected, [](const Key& k) {
      return Box_data_difference{Box_data_difference::Kind::coupling, std::get<2>(k), std::get<0>(k), std::get<1>(k), 0, 0, 0};
    }, out);
  }
  if (compare_volumes) {
    using Key = std::pair<std::uint32_t, std::uint32_t>;
    std::map<Key, Rational> supplied, expected;
    for (const Box_volume& v : volumes) supplied[{v.point, v.region}] += v.volume;
    for (const Box_volume& v : reference.volumes) expected[{v.point, v.region}] += v.volume;
    differing(supplied, expected, [](const Key& k) {
      return Box_data_difference{Box_data_difference::Kind::volume, k.second, k.first, k.first, 0, 0, 0};
    }, out);
  }
  return out;
}

}  // namespace metree::check
