// Unit tests of the io stage (docs/io.md): the sample mesh through every writer and reader, vertex
// orders of foreign formats, points.csv, and the tagged faces.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "metree/check.hpp"
#include "metree/io.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/testing/sample_mesh.hpp"


namespace metree::io {
namespace {

using testing::point;

TEST(Io, SampleMeshIsAdmissible) {
  // The sample is the fixture of every client test: it must be a good mesh to begin with.
  EXPECT_TRUE(check::check_mesh(testing::sample_mesh()).admissible());
}

TEST(Io, MshRoundTripsBothVersions) {
  const Mesh mesh = testing::sample_mesh();
  EXPECT_EQ(read_msh(write_msh(mesh, Msh_version::v4_1), "a.msh"), mesh);
  EXPECT_EQ(read_msh(write_msh(mesh, Msh_version::v2_2), "a.msh"), mesh);
}

TEST(Io, VtuRoundTrips) {
  const Mesh mesh = testing::sample_mesh();
  EXPECT_EQ(read_vtu(write_vtu(mesh, {{"net_doping", std::vector<double>(mesh.points.size(), 1e17)}}), "a.vtu"), mesh);
}

TEST(Io, MshNamesRegionsAndSurfaces) {
  const std::string text = write_msh(testing::sample_mesh(), Msh_version::v4_1);
  for (const char* name : {"3 1 \"silicon\"", "3 2 \"oxide\"", "3 3 \"nitride\"", "\"boundary:silicon\"", "\"interface:silicon:oxide\""})
    EXPECT_NE(text.find(name), std::string::npos) << name;
}

TEST(Io, TaggedFacesOfTheSample) {
  // Interface silicon|oxide: the hexahedron's faces x = 1 (against a pyramid) and y = 1 (against both prisms).
  std::size_t interface = 0, boundary = 0;
  for (const Tagged_face& f : tagged_faces(testing::sample_mesh())) (f.kind == Face_kind::interface ? interface : boundary) += 1;
  EXPECT_EQ(interface, 2u);
  const check::Theorem_4_report report = check::theorem_4_violations(testing::sample_mesh());
  EXPECT_EQ(boundary, report.boundary_faces);
  EXPECT_EQ(interface, report.interface_faces);
}

TEST(Io, DecimalCoordinatesReadExactly) {
  Mesh mesh;
  testing::add_tetrahedron(mesh, point(0, 0, 0), point(1, 0, 0), point(0, 1, 0), point(0, 0, 1));
  std::string text = write_msh(mesh, Msh_version::v2_2);
  text.replace(text.find("\n2 1 0 0\n"), 9, "\n2 0.1 0 0\n");
  EXPECT_EQ(read_msh(text, "a.msh").points[1][0], make_rational(1, 10));
}

// A VTK wedge with vtkWedge's own corner numbering: triangle (0,1,2) = (0,0,0) (0,1,0) (1,0,0), then the
// same at z = 1. Read into Gmsh order, it must be positively oriented.
TEST(Io, VtkWedgeBecomesAPositivePrism) {
  const std::string vtu = R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0">
<UnstructuredGrid><Piece NumberOfPoints="6" NumberOfCells="1">
<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">
0 0 0  0 1 0  1 0 0  0 0 1  0 1 1  1 0 1
</DataArray></Points>
<Cells>
<DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 3 4 5</DataArray>
<DataArray type="Int64" Name="offsets" format="ascii">6</DataArray>
<DataArray type="UInt8" Name="types" format="ascii">13</DataArray>
</Cells></Piece></UnstructuredGrid></VTKFile>
)";
  const Mesh mesh = read_vtu(vtu, "wedge.vtu");
  ASSERT_EQ(mesh.cells.size(), 1u);
  EXPECT_EQ(mesh.cells[0].type, Cell_type::prism);
  EXPECT_EQ(check::signed_volume(mesh, 0), make_rational(1, 2));
  EXPECT_TRUE(check::is_conforming(mesh));
}

TEST(Io, TetgenNodeAndEleWithRegions) {
  const std::string node = "# a comment\n5 3 0 1\n1 0 0 0 1\n2 1 0 0 1\n3 0 1 0 1\n4 0 0 1 1\n5 0 0 -1 1\n";
  const std::string ele = "2 4 1\n1 1 2 3 4 7\n2 1 3 2 5 -2\n";
  const Mesh mesh = read_tetgen(node, "a.node", ele, "a.ele");
  ASSERT_EQ(mesh.cells.size(), 2u);
  EXPECT_EQ(mesh.region_names, (std::vector<std::string>{"region -2", "region 7"}));
  EXPECT_EQ(mesh.cells[0].region, 1u);
  EXPECT_EQ(mesh.cells[1].vertices, (std::vector<std::uint32_t>{0, 2, 1, 4}));
  EXPECT_TRUE(check::is_conforming(mesh));
}

// A .face file: its triangles become Mesh::surfaces with their markers, renumbered from the .node's first
// number; the two adjacent-tetrahedron columns of `tetgen -nn` are skipped, with or without markers.
TEST(Io, TetgenFacesAreDeclaredSurfaces) {
  const std::string node = "5 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 0 0 -1\n";
  const std::string ele = "2 4 0\n1 1 2 3 4\n2 1 3 2 5\n";
  const Mesh mesh = read_tetgen(node, "a.node", ele, "a.ele", "3 1\n1 1 2 3 7 1 2\n2 1 2 4 0 1 -1\n3 2 3 4 -3\n", "a.face");
  ASSERT_EQ(mesh.surfaces.size(), 3u);
  EXPECT_EQ(mesh.surfaces[0], (Surface_face{{0, 1, 2}, 7}));
  EXPECT_EQ(mesh.surfaces[1], (Surface_face{{0, 1, 3}, 0}));
  EXPECT_EQ(mesh.surfaces[2], (Surface_face{{1, 2, 3}, -3}));
  const Mesh unmarked = read_tetgen(node, "a.node", ele, "a.ele", "2 0\n1 1 2 3 1 2\n2 1 2 4 1 -1\n", "a.face");
  EXPECT_EQ(unmarked.surfaces[1], (Surface_face{{0, 1, 3}, 0}));
  EXPECT_TRUE(read_tetgen(node, "a.node", ele, "a.ele").surfaces.empty());
}

TEST(Io, PointsCsvCarriesExactValues) {
  Mesh mesh;
  testing::add_tetrahedron(mesh, point(0, 0, 0), point(1, 0, 0), point(0, 1, 0), point(0, 0, 1));
  mesh.points[1][0] = make_rational(1, 3);
  const std::string csv = write_points_csv(mesh);
  EXPECT_NE(csv.find("1,0.33333333333333331,0,0,1/3,0,0\n"), std::string::npos) << csv;
  EXPECT_EQ(read_points_csv(csv, "points.csv"), mesh.points);
}

TEST(Io, PointsCsvBesideTheMeshMustMatchIt) {
  // A points.csv of another mesh beside a mesh file is refused, not silently half-applied (E1022).
  const auto dir = std::filesystem::temp_directory_path() / ("metree-io-beside-" + std::to_string(::getpid()));
  Mesh other;
  other.points = {point(0, 0, 0)};
  write_directory_atomically(dir, {{"mesh.vtu", write_vtu(testing::sample_mesh())}, {"points.csv", write_points_csv(other)}});
  try {
    read_mesh_file(dir / "mesh.vtu");
    ADD_FAILURE() << "accepted";
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("points.csv:1: error[E1022]"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(Io, SelfClosingRegionArrayHasNoValues) {
  std::string text = write_vtu(testing::sample_mesh());
  const std::size_t begin = text.find("<DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">");
  const std::size_t end = text.find("</DataArray>", begin) + 12;
  text.replace(begin, end - begin, "<DataArray type=\"Int32\" Name=\"region\" format=\"ascii\"/>");
  EXPECT_THROW(read_vtu(text, "a.vtu"), Input_error);
}

}  // namespace
}  // namespace metree::io

namespace metree::io {
namespace {

// Legacy VTK as other writers vary it: the older CELLS list with a triangle (skipped), SCALARS with a
// component count and a lookup table, a METADATA block, vtktypeint32 (meshio's int32 cell data).
TEST(IoLegacyVtk, OlderLayoutScalarsAndMetadata) {
  const std::string text =
      "# vtk DataFile Version 4.2\nany title\nASCII\nDATASET UNSTRUCTURED_GRID\n"
      "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nMETADATA\nINFORMATION 0\n\n"
      "CELLS 2 9\n3 0 1 2\n4 0 1 2 3\nCELL_TYPES 2\n5 10\n"
      "CELL_DATA 2\nSCALARS quality double 1\nLOOKUP_TABLE default\n0.5 0.5\n"
      "FIELD FieldData 1\ngmsh:physical 1 2 vtktypeint32\n7 9\n";
  const Mesh mesh = read_vtk(text, "t.vtk");
  ASSERT_EQ(mesh.cells.size(), 1u);
  EXPECT_EQ(mesh.cells[0].type, Cell_type::tetrahedron);
  EXPECT_EQ(mesh.cells[0].vertices, (std::vector<std::uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(mesh.region_names, std::vector<std::string>{"region 9"});  // the tetrahedron's gmsh:physical
}

// Medit as MMG and meshio vary it: comments, keywords repeated, triangles and corners skipped; regions by
// reference, vertices numbered from 1.
TEST(IoMedit, CommentsRepeatedKeywordsAndSkippedRecords) {
  const std::string text =
      "MeshVersionFormatted 2\n# a comment\nDimension 3\nVertices\n5\n0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n1 1 1 1\n"
      "Triangles\n1\n1 2 3 4\nCorners\n1\n1\nTetrahedra\n1\n1 2 3 4 7\nTetrahedra\n1\n2 3 4 5 3\nEnd\n";
  const Mesh mesh = read_medit(text, "t.mesh");
  ASSERT_EQ(mesh.cells.size(), 2u);
  EXPECT_EQ(mesh.cells[1].vertices, (std::vector<std::uint32_t>{1, 2, 3, 4}));
  EXPECT_EQ(mesh.region_names, (std::vector<std::string>{"region 3", "region 7"}));
  EXPECT_EQ(mesh.cells[0].region, 1u);
}

}  // namespace
}  // namespace metree::io
