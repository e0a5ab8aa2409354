// Every variant of every format metree reads, in files written by the real tools (Gmsh, meshio, VTK;
// tests/io/data/formats/make.py made them from the sample mesh): each must read back as the sample,
// exactly - the same points in the same order, the same cells with their vertices in Gmsh's order, and
// the same regions (and names, where the format carries them).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "metree/io.hpp"
#include "metree/testing/sample_mesh.hpp"

namespace metree::io {
namespace {

namespace fs = std::filesystem;

const fs::path formats = fs::path(METREE_SOURCE_DIR) / "tests/io/data/formats";

/// What a file carries besides points and cells.
struct Expected {
  bool regions;  ///< the cells' regions (else every cell is in one region)
  bool names;    ///< the regions' names
  bool prisms_and_pyramids = true;  ///< Gmsh's Medit writer drops them
};

const std::map<std::string, Expected> expected_files = {
    {"gmsh-4.1-binary.msh", {true, true}},
    {"gmsh-2.2-ascii.msh", {true, true}},
    {"gmsh-2.2-binary.msh", {true, true}},
    {"gmsh-4.1-partitioned.msh", {true, true}},
    {"gmsh-4.1-partitioned-binary.msh", {true, true}},
    {"gmsh.mesh", {true, false, false}},
    {"gmsh-2.0.vtk", {true, false}},  // CellEntityIds
    {"meshio-4.1-binary.msh", {true, true}},
    {"meshio-2.2-binary.msh", {true, true}},
    {"meshio-2.2-ascii.msh", {true, true}},
    {"meshio-ascii.vtu", {true, false}},
    {"meshio-base64.vtu", {true, false}},
    {"meshio-zlib.vtu", {true, false}},
    {"meshio-ascii.vtk", {true, false}},
    {"meshio-binary.vtk", {true, false}},
    {"meshio.mesh", {true, false}},
    {"vtk-ascii.vtu", {true, true}},
    {"vtk-base64.vtu", {true, true}},
    {"vtk-base64-zlib-uint64.vtu", {true, true}},
    {"vtk-appended-raw.vtu", {true, true}},
    {"vtk-appended-raw-zlib.vtu", {true, true}},
    {"vtk-appended-raw-uint64.vtu", {true, true}},
    {"vtk-appended-base64.vtu", {true, true}},
    {"vtk-appended-base64-zlib-uint64.vtu", {true, true}},
    {"vtk-appended-raw-big-endian.vtu", {true, true}},
    {"vtk-base64-zlib-big-endian-uint64.vtu", {true, true}},
    {"vtk-5.1-ascii.vtk", {true, true}},
    {"vtk-5.1-binary.vtk", {true, true}},
    {"vtk-4.2-ascii.vtk", {true, true}},
    {"vtk-4.2-binary.vtk", {true, true}},
};

/// The tools keep the points' order but not always the cells' (meshio groups them by type, Gmsh's MSH 2.2
/// and VTK writers renumber): cells are compared as a set, each with its vertex list as it stands.
void expect_sample(const Mesh& mesh, const Mesh& sample, const Expected& expected) {
  ASSERT_EQ(mesh.points, sample.points);
  ASSERT_EQ(mesh.cells.size(), sample.cells.size());
  std::map<std::pair<Cell_type, std::vector<std::uint32_t>>, std::uint32_t> sample_region;
  for (const Cell& cell : sample.cells) sample_region[{cell.type, cell.vertices}] = cell.region;
  // Regions as a partition of the cells: cells share a region in the file iff in the sample.
  std::map<std::uint32_t, std::uint32_t> region_of;  // the file's region -> the sample's
  for (const Cell& cell : mesh.cells) {
    const auto found = sample_region.find({cell.type, cell.vertices});
    ASSERT_NE(found, sample_region.end()) << "a " << to_string(cell.type) << " the sample does not have";
    const std::uint32_t region = found->second;
    sample_region.erase(found);  // each cell of the sample once
    if (!expected.regions) continue;
    const auto [it, fresh] = region_of.emplace(cell.region, region);
    EXPECT_EQ(it->second, region) << "a " << to_string(cell.type) << " is in the region of another";
    if (expected.names) {
      EXPECT_EQ(mesh.region_names.at(cell.region), sample.region_names.at(region));
    }
  }
  std::set<std::uint32_t> sample_regions;
  for (const Cell& cell : sample.cells) sample_regions.insert(cell.region);
  if (expected.regions) EXPECT_EQ(mesh.region_names.size(), sample_regions.size());
  else EXPECT_EQ(mesh.region_names.size(), 1u);
}

TEST(Formats, EveryVariantReadsAsTheSample) {
  for (const auto& [name, expected] : expected_files) {
    SCOPED_TRACE(name);
    Mesh sample = testing::sample_mesh();
    if (!expected.prisms_and_pyramids) std::erase_if(sample.cells, [](const Cell& c) { return c.type == Cell_type::prism || c.type == Cell_type::pyramid; });
    expect_sample(read_mesh_file(formats / name), sample, expected);
  }
}

TEST(Formats, EveryFileHereIsTested) {
  // A file added to the directory but not to the table would go unread.
  for (const auto& entry : fs::directory_iterator(formats))
    if (entry.path().extension() != ".py") {
      EXPECT_TRUE(expected_files.count(entry.path().filename().string())) << entry.path();
    }
}

}  // namespace
}  // namespace metree::io
