// Writes the sample mesh (sample_mesh.hpp) as mesh-4.1.msh, mesh-2.2.msh, mesh.vtu and points.csv into
// DIR, for the real clients of the tests (meshio, gmsh, metree check), and the hand-made broken meshes
// into DIR-broken, one per class that `metree check` must report (tests/io/CMakeLists.txt), and the brick
// pair with its box data into DIR-pair (right), DIR-pair-bad (a negative coupling, a missing box) and
// DIR-pair-rounded (couplings off by decimal round-off).
#include <iostream>
#include <set>
#include <tuple>

#include "metree/io.hpp"
#include "metree/testing/sample_mesh.hpp"


namespace {

using namespace metree;
using testing::point;

Mesh flipped_tetrahedron() {
  Mesh mesh = testing::cube_as_six_tetrahedra();
  std::swap(mesh.cells[2].vertices[1], mesh.cells[2].vertices[2]);
  return mesh;
}

/// A unit cube against two half bricks: (1,0,1/2) and (1,1,1/2) hang on the cube's face x = 1.
Mesh t_junction() {
  Mesh mesh;
  testing::add_box(mesh, point(0, 0, 0), point(1, 1, 1));
  const Rational half = make_rational(1, 2);
  testing::add_box(mesh, point(1, 0, 0), {Rational(2), Rational(1), half});
  testing::add_box(mesh, {Rational(1), Rational(0), half}, point(2, 1, 1));
  return mesh;
}

/// Kuhn's cube (all eight corners on one sphere) with the corner (1,1,1) moved up by 10^-6: every cell
/// stays positive, but the other corners now lie inside the spheres through the moved one, by a relative
/// size of about 10^-6 - as decimal round-off would (the --tolerance tests).
Mesh moved_vertex() {
  Mesh mesh = testing::cube_as_six_tetrahedra();
  for (Rational_point& p : mesh.points)
    if (p == point(1, 1, 1)) p[2] = make_rational(1'000'001, 1'000'000);
  return mesh;
}

/// Two regions meet at x = 1, but only the silicon side has the quadrilateral interface face: the
/// oxide cube is cut into Kuhn tetrahedra, which cover it with two triangles.
Mesh missing_interface_face() {
  Mesh mesh;
  mesh.region_names = {"silicon", "oxide"};
  testing::add_box(mesh, point(0, 0, 0), point(1, 1, 1), 0);
  const Mesh kuhn = testing::cube_as_six_tetrahedra();
  for (const Cell& cell : kuhn.cells) {
    std::vector<Rational_point> corners;
    for (std::uint32_t v : cell.vertices) corners.push_back({kuhn.points[v][0] + 1, kuhn.points[v][1], kuhn.points[v][2]});
    testing::add_cell(mesh, Cell_type::tetrahedron, corners, 1);
  }
  return mesh;
}

/// Two tetrahedra of two regions on the triangle (0,0,0) (4,0,0) (2,1,0), obtuse at (2,1,0): its diametral
/// sphere (centre (2,-3/2,0), r^2 = 25/4) holds both apexes (2,0,1) and (2,0,-1), at squared distance 13/4.
Mesh obtuse_interface() {
  Mesh mesh;
  mesh.region_names = {"silicon", "oxide"};
  testing::add_tetrahedron(mesh, point(0, 0, 0), point(4, 0, 0), point(2, 1, 0), point(2, 0, 1), 0);
  testing::add_tetrahedron(mesh, point(0, 0, 0), point(4, 0, 0), point(2, 1, 0), point(2, 0, -1), 1);
  return mesh;
}

/// The 2 x 1 x 1 brick pair of docs/formats.md (silicon, oxide) and its exact box-method data: in a
/// unit cube every corner's box is 1/8 and every edge's coupling (dual face area / length) is 1/4.
/// `bad` makes one coupling negative and drops one box, as a broken Voronoi stage might; `rounded`
/// writes every coupling as the decimal 0.2500001 in both columns, as a foreign tool's round-off might
/// (relative size 4 10^-7, the --tolerance tests).
enum class Pair_data { right, bad, rounded };
std::map<std::string, std::string> brick_pair(Pair_data variant) {
  const bool bad = variant == Pair_data::bad;
  Mesh mesh;
  mesh.region_names = {"silicon", "oxide"};
  testing::add_box(mesh, point(0, 0, 0), point(1, 1, 1), 0);
  testing::add_box(mesh, point(1, 0, 0), point(2, 1, 1), 1);
  std::map<std::pair<std::uint32_t, std::uint32_t>, Rational> volumes;                       // (point, region)
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>, Rational> couplings;  // (i, j, region)
  for (const Cell& cell : mesh.cells) {
    for (std::uint32_t v : cell.vertices) volumes[{v, cell.region}] += make_rational(1, 8);
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (const Local_face& f : cell_faces(cell.type))
      for (std::size_t k = 0; k < f.size; ++k) {
        const std::uint32_t a = cell.vertices[f.vertices[k]], b = cell.vertices[f.vertices[(k + 1) % f.size]];
        edges.insert({std::min(a, b), std::max(a, b)});
      }
    for (const auto& [a, b] : edges) couplings[{a, b, cell.region}] += make_rational(1, 4);
  }
  if (bad) {
    couplings.begin()->second = make_rational(-1, 4);
    volumes.erase(volumes.begin());
  }
  std::string volumes_csv = "i,region,volume,volume_exact\n", edges_csv = "i,j,region,coupling,coupling_exact\n";
  for (const auto& [key, volume] : volumes)
    volumes_csv += std::to_string(key.first) + "," + mesh.region_names[key.second] + "," + std::to_string(volume.get_d()) + "," + to_exact_string(volume) + "\n";
  for (const auto& [key, coupling] : couplings)
    edges_csv += std::to_string(std::get<0>(key)) + "," + std::to_string(std::get<1>(key)) + "," + mesh.region_names[std::get<2>(key)] + "," +
                 (variant == Pair_data::rounded ? std::string("0.2500001,0.2500001") : std::to_string(coupling.get_d()) + "," + to_exact_string(coupling)) +
                 "\n";
  return {{"mesh.msh", io::write_msh(mesh)}, {"volumes.csv", volumes_csv}, {"edges.csv", edges_csv}};
}

std::map<std::string, std::string> broken_meshes() {
  std::map<std::string, std::string> files;
  auto add = [&](const std::string& name, const Mesh& mesh) { files[name + ".msh"] = io::write_msh(mesh); };
  add("flipped-tetrahedron", flipped_tetrahedron());
  add("t-junction", t_junction());
  add("moved-vertex", moved_vertex());
  add("non-delaunay-pair", testing::non_delaunay_pair());  // the 2-3 flip of a Delaunay triangulation undone
  add("missing-interface-face", missing_interface_face());
  add("obtuse-interface", obtuse_interface());
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: metree_io_write_samples DIR\n";
    return 2;
  }
  const Mesh mesh = testing::sample_mesh();
  std::vector<double> x;
  for (const auto& p : mesh.points) x.push_back(p[0].get_d());
  io::write_directory_atomically(argv[1], {{"mesh-4.1.msh", io::write_msh(mesh, io::Msh_version::v4_1)},
                                           {"mesh-2.2.msh", io::write_msh(mesh, io::Msh_version::v2_2)},
                                           {"mesh.vtu", io::write_vtu(mesh, {{"box_volume", x}})},
                                           {"points.csv", io::write_points_csv(mesh)}});
  io::write_directory_atomically(std::string(argv[1]) + "-broken", broken_meshes());
  io::write_directory_atomically(std::string(argv[1]) + "-pair", brick_pair(Pair_data::right));
  io::write_directory_atomically(std::string(argv[1]) + "-pair-bad", brick_pair(Pair_data::bad));
  io::write_directory_atomically(std::string(argv[1]) + "-pair-rounded", brick_pair(Pair_data::rounded));
  return 0;
}
