// Every reader refuses a broken file with Input_error `file:line: error[code]: ...` (docs/formats.md).
#include <gtest/gtest.h>

#include <functional>

#include "metree/io.hpp"
#include "metree/kernel/errors.hpp"

namespace metree::io {
namespace {

struct Broken {
  const char* name;
  const char* code;
  const char* where;  // "file:line"
  std::function<Mesh()> read;
};

const std::string msh_head = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
const std::string msh_nodes = "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n";
Mesh msh(const std::string& text) { return read_msh(text, "m.msh"); }
Mesh msh22(const std::string& nodes, const std::string& elements) { return msh(msh_head + nodes + "$Elements\n" + elements + "$EndElements\n"); }

std::string vtu(const std::string& points, const std::string& connectivity, const std::string& offsets, const std::string& types) {
  return "<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid><Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n"
         "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">" + points + "</DataArray></Points>\n"
         "<Cells><DataArray Name=\"connectivity\">" + connectivity + "</DataArray>\n<DataArray Name=\"offsets\">" + offsets +
         "</DataArray>\n<DataArray Name=\"types\">" + types + "</DataArray></Cells>\n</Piece></UnstructuredGrid></VTKFile>\n";
}
const std::string tet_points = "0 0 0 1 0 0 0 1 0 0 0 1";
Mesh tetgen(const std::string& node, const std::string& ele) { return read_tetgen(node, "t.node", ele, "t.ele"); }
const std::string tet_node = "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n";
Mesh tetgen_faces(const std::string& face) { return read_tetgen(tet_node, "t.node", "1 4 0\n1 1 2 3 4\n", "t.ele", face, "t.face"); }

const std::vector<Broken>& broken_files() {
  static const std::vector<Broken> files{
      {"msh_empty", "E1002", "m.msh:1", [] { return msh(""); }},
      {"msh_version_3", "E1005", "m.msh:2", [] { return msh("$MeshFormat\n3.0 0 8\n$EndMeshFormat\n"); }},
      {"msh_binary_byte_order", "E1005", "m.msh:offset 24", [] { return msh("$MeshFormat\n4.1 1 8\n$EndMeshFormat\n"); }},
      {"msh_bad_coordinate", "E1003", "m.msh:6", [] { return msh22("$Nodes\n1\n1 0 0,5 0\n$EndNodes\n", "0\n"); }},
      {"msh_truncated", "E1002", "m.msh:7", [] { return msh(msh_head + "$Nodes\n2\n1 0 0 0\n"); }},
      {"msh_unknown_node", "E1006", "m.msh:13", [] { return msh22(msh_nodes, "1\n1 4 2 1 1 1 2 3 9\n"); }},
      {"msh_second_order", "E1007", "m.msh:13", [] { return msh22(msh_nodes, "1\n1 11 2 1 1 1 2 3 4 1 2 3 4 1 2\n"); }},
      {"msh_duplicate_node", "E1008", "m.msh:7", [] { return msh22("$Nodes\n2\n1 0 0 0\n1 1 0 0\n$EndNodes\n", "0\n"); }},
      {"msh_count", "E1009", "m.msh:14", [] {
         return msh("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 5 1 4\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n");
       }},
      {"msh_physical_name", "E1010", "m.msh:6", [] { return msh(msh_head + "$PhysicalNames\n1\n3 1 silicon\n$EndPhysicalNames\n"); }},
      {"msh_no_volumes", "E1014", "m.msh:14", [] { return msh22(msh_nodes, "1\n1 2 2 1 1 1 2 3\n"); }},
      {"vtu_not_xml", "E1011", "v.vtu:1", [] { return read_vtu("<VTKFile type=\"UnstructuredGrid\"", "v.vtu"); }},
      {"vtu_unclosed", "E1011", "v.vtu:2", [] { return read_vtu("<VTKFile type=\"UnstructuredGrid\">\n", "v.vtu"); }},
      {"vtu_not_grid", "E1004", "v.vtu:1", [] { return read_vtu("<VTKFile type=\"PolyData\"></VTKFile>", "v.vtu"); }},
      // "000100010001" is base64 too: a header declaring far more bytes than follow.
      {"vtu_binary_header_lies", "E1041", "v.vtu:3", [] {
         std::string t = vtu(tet_points, "0 1 2 3", "4", "10");
         return read_vtu(t.replace(t.find("format=\"ascii\""), 14, "format=\"binary\""), "v.vtu");
       }},
      {"vtu_bad_coordinate", "E1003", "v.vtu:3", [] { return read_vtu(vtu("0 0 nan 1 0 0 0 1 0 0 0 1", "0 1 2 3", "4", "10"), "v.vtu"); }},
      {"vtu_point_index", "E1006", "v.vtu:4", [] { return read_vtu(vtu(tet_points, "0 1 2 4", "4", "10"), "v.vtu"); }},
      {"vtu_cell_type", "E1007", "v.vtu:6", [] { return read_vtu(vtu(tet_points, "0 1 2 3", "4", "24"), "v.vtu"); }},
      {"vtu_offsets", "E1009", "v.vtu:5", [] { return read_vtu(vtu(tet_points, "0 1 2 3", "3", "10"), "v.vtu"); }},
      {"vtu_no_types", "E1012", "v.vtu:1", [] {
         std::string t = vtu(tet_points, "0 1 2 3", "4", "10");
         return read_vtu(t.replace(t.find("Name=\"types\""), 12, "Name=\"kinds\""), "v.vtu");
       }},
      {"tetgen_dimension", "E1013", "t.node:1", [] { return tetgen("4 2 0 0\n", "0 4 0\n"); }},
      {"tetgen_corners", "E1013", "t.ele:1", [] { return tetgen(tet_node, "1 5 0\n"); }},
      {"tetgen_numbering", "E1008", "t.node:3", [] { return tetgen("2 3 0 0\n1 0 0 0\n3 1 0 0\n", "0 4 0\n"); }},
      {"tetgen_unknown_point", "E1006", "t.ele:2", [] { return tetgen(tet_node, "1 4 0\n1 1 2 3 5\n"); }},
      {"tetgen_extra", "E1009", "t.ele:3", [] { return tetgen(tet_node, "1 4 0\n1 1 2 3 4\n2 1 2 3 4\n"); }},
      {"tetgen_no_tetrahedra", "E1014", "t.ele:1", [] { return tetgen(tet_node, "0 4 0\n"); }},
      {"tetgen_face_point", "E1006", "t.face:3", [] { return tetgen_faces("2 1\n1 1 2 3 1\n2 1 2 5 1\n"); }},
      {"tetgen_face_extra", "E1009", "t.face:3", [] { return tetgen_faces("1 0\n1 1 2 3\n2 1 2 4\n"); }},
      {"tetgen_face_truncated", "E1002", "t.face:3", [] { return tetgen_faces("2 1\n1 1 2 3 1\n"); }},
      {"tetgen_face_marker_flag", "E1002", "t.face:1", [] { return tetgen_faces("1 2\n1 1 2 3\n"); }},
  };
  return files;
}

class Refused : public ::testing::TestWithParam<Broken> {};

TEST_P(Refused, WithItsCodeAndLine) {
  const Broken& broken = GetParam();
  try {
    broken.read();
    FAIL() << broken.name << " was accepted";
  } catch (const Input_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(std::string("error[") + broken.code + "]"), std::string::npos) << message;
    EXPECT_EQ(message.rfind(std::string(broken.where) + ": ", 0), 0u) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(BrokenFiles, Refused, ::testing::ValuesIn(broken_files()),
                         [](const ::testing::TestParamInfo<Broken>& param) { return std::string(param.param.name); });

TEST(PointsCsv, RefusesBrokenRows) {
  auto code = [](const std::string& text) {
    try {
      read_points_csv(text, "points.csv");
    } catch (const Input_error& e) {
      const std::string m = e.what();
      return m.substr(m.find("error[") + 6, 5);
    }
    return std::string("accepted");
  };
  EXPECT_EQ(code("i,x,y,z\n"), "E1020");
  EXPECT_EQ(code(""), "E1020");
  EXPECT_EQ(code("i,x,y,z,x_exact,y_exact,z_exact\n0,0,0,0,0,0\n"), "E1021");
  EXPECT_EQ(code("i,x,y,z,x_exact,y_exact,z_exact\n1,0,0,0,0,0,0\n"), "E1021");
  EXPECT_EQ(code("i,x,y,z,x_exact,y_exact,z_exact\n0,0,0,0,1/0,0,0\n"), "E1003");
  EXPECT_EQ(code("i,x,y,z,x_exact,y_exact,z_exact\n0,0,0,0,1/3,0,0\n"), "accepted");
}

TEST(BoxData, RefusesBrokenRows) {
  Mesh mesh;
  mesh.points.resize(3);
  mesh.region_names = {"silicon"};
  auto code = [&](const std::function<void()>& read) {
    try {
      read();
    } catch (const Input_error& e) {
      const std::string m = e.what();
      return m.substr(0, m.find(": ")) + " " + m.substr(m.find("error[") + 6, 5);
    }
    return std::string("accepted");
  };
  const std::string volumes = "i,region,volume,volume_exact\n";
  const std::string edges = "i,j,region,coupling,coupling_exact\n";
  EXPECT_EQ(code([&] { read_volumes_csv(volumes + "0,silicon,0.5,1/2\n", "v.csv", mesh); }), "accepted");
  EXPECT_EQ(code([&] { read_volumes_csv(edges, "v.csv", mesh); }), "v.csv:1 E1030");
  EXPECT_EQ(code([&] { read_volumes_csv(volumes + "0,silicon,0.5,1/2\n0,metal,1,1\n", "v.csv", mesh); }), "v.csv:3 E1031");
  EXPECT_EQ(code([&] { read_volumes_csv(volumes + "3,silicon,1,1\n", "v.csv", mesh); }), "v.csv:2 E1031");
  EXPECT_EQ(code([&] { read_volumes_csv(volumes + "0,silicon,1\n", "v.csv", mesh); }), "v.csv:2 E1031");
  EXPECT_EQ(code([&] { read_edges_csv(edges + "0,1,silicon,0.25,1/4\n", "e.csv", mesh); }), "accepted");
  EXPECT_EQ(code([&] { read_edges_csv(edges + "1,0,silicon,0.25,1/4\n", "e.csv", mesh); }), "e.csv:2 E1031");
  EXPECT_EQ(code([&] { read_edges_csv(edges + "0,1,silicon,0.25,x\n", "e.csv", mesh); }), "e.csv:2 E1003");
}

}  // namespace
}  // namespace metree::io
