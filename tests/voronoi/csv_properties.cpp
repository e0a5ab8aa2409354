// edges.csv and volumes.csv (docs/formats.md): the writers read back through the readers of io, exactly,
// and their double columns are the nearest doubles of the exact ones.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "metree/testing/meshes.hpp"
#include "metree/testing/leaf_generators.hpp"
#include "metree/io.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/voronoi.hpp"

using namespace metree::tessellate;
using namespace metree::voronoi;

namespace metree {
namespace {

using namespace metree::testing;

/// Column `column` of every data row, as the text between commas.
std::vector<std::string> column(const std::string& csv, std::size_t index) {
  std::vector<std::string> result;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::size_t from = 0;
    for (std::size_t k = 0; k < index; ++k) from = line.find(',', from) + 1;
    result.push_back(line.substr(from, line.find(',', from) - from));
  }
  return result;
}

// VOR-8: read_edges_csv(write_edges_csv(d)) == d.couplings and read_volumes_csv(write_volumes_csv(d)) ==
// d.volumes, and every double column is the exact value rounded to nearest. On the tessellations of
// random leaves (cheap, and often not well-shaped: negative couplings are written too).
RC_GTEST_PROP(VoronoiCsv, WritersRoundTripThroughTheReaders, ()) {
  const Leaf_key key = *random_leaf_key();
  Mesh mesh = leaf_mesh(key, tessellate_leaf(key));
  mesh.region_names = {"silicon"};
  const Box_data data = assemble_voronoi_surfaces(mesh);
  RC_CLASSIFY(std::any_of(data.couplings.begin(), data.couplings.end(), [](const Edge_coupling& c) { return c.coupling < 0; }),
              "a negative coupling");
  const std::string edges = io::write_edges_csv(mesh, data), volumes = io::write_volumes_csv(mesh, data);
  RC_ASSERT(io::read_edges_csv(edges, "edges.csv", mesh) == data.couplings);
  RC_ASSERT(io::read_volumes_csv(volumes, "volumes.csv", mesh) == data.volumes);
  const auto couplings = column(edges, 3);
  RC_ASSERT(couplings.size() == data.couplings.size());
  for (std::size_t k = 0; k < couplings.size(); ++k) {
    const double d = std::strtod(couplings[k].c_str(), nullptr);
    // The nearest double: no double lies strictly closer to the exact value.
    const Rational error = abs(Rational(d) - data.couplings[k].coupling);
    RC_ASSERT(abs(Rational(std::nextafter(d, 1e300)) - data.couplings[k].coupling) >= error);
    RC_ASSERT(abs(Rational(std::nextafter(d, -1e300)) - data.couplings[k].coupling) >= error);
  }
}

// The brick pair of docs/formats.md, written: 24 coupling rows of 1/4, 16 box rows of 1/8, regions by
// name; a mesh without region names, or with a comma in one, cannot be written.
TEST(VoronoiCsv, BrickPairFiles) {
  Mesh mesh;
  mesh.region_names = {"silicon", "oxide"};
  add_box(mesh, point(0, 0, 0), point(1, 1, 1), 0);
  add_box(mesh, point(1, 0, 0), point(2, 1, 1), 1);
  const Box_data data = assemble_voronoi_surfaces(mesh);
  const std::string edges = io::write_edges_csv(mesh, data), volumes = io::write_volumes_csv(mesh, data);
  EXPECT_EQ(edges.substr(0, edges.find('\n')), "i,j,region,coupling,coupling_exact");
  EXPECT_EQ(volumes.substr(0, volumes.find('\n')), "i,region,volume,volume_exact");
  EXPECT_EQ(column(edges, 4), std::vector<std::string>(24, "1/4"));
  EXPECT_EQ(column(edges, 3), std::vector<std::string>(24, "0.25"));
  EXPECT_EQ(column(volumes, 3), std::vector<std::string>(16, "1/8"));
  EXPECT_EQ(column(volumes, 1)[0], "silicon");
  Mesh unnamed = mesh;
  unnamed.region_names.clear();
  EXPECT_THROW(io::write_edges_csv(unnamed, data), Input_error);
  Mesh comma = mesh;
  comma.region_names[1] = "oxide,thin";
  EXPECT_THROW(io::write_volumes_csv(comma, data), Input_error);
}

}  // namespace
}  // namespace metree
