// Fuzz harness for the io readers (docs/io.md, docs/formats.md): any bytes end in a Mesh or an
// Input_error whose message has the form `file:line: error[E10xx]: ...` (or `file:offset N: ...` inside
// binary data), never a crash, a read past the buffer or another
// exception. A mesh that is read must pass validate_mesh (the readers check every index), and
// survive the writers: MSH 4.1, MSH 2.2 and VTU read back with the same cells and regions, points.csv
// gives back the same exact points. The writers may refuse only coordinates beyond the range of doubles.
//
// Input layout (fuzz/README.md): byte 0 selects the reader (mod 6: 0 MSH, 1 VTU, 2 TetGen, 3 points.csv,
// 4 legacy VTK, 5 Medit); the rest is the file's bytes: ASCII, binary (MSH, VTK), base64, zlib (VTU). For TetGen, the first '@' splits it into the .node and the .ele text.
#include <cstddef>
#include <cstdint>
#include <regex>
#include <string>
#include <string_view>

#include "decode.h"
#include "metree/check.hpp"
#include "metree/io.hpp"
#include "metree/kernel/errors.hpp"

namespace {

using metree::Mesh;
namespace io = metree::io;

constexpr std::size_t max_input_size = 16384;

/// Same cells (types, vertices, regions) and region names: what survives rounding the coordinates.
bool same_topology(const Mesh& a, const Mesh& b) { return a.cells == b.cells && a.region_names == b.region_names && a.points.size() == b.points.size(); }

void check_written(const Mesh& mesh) {
  metree::validate_mesh(mesh);  // an Input_error here is a finding: run_guarded reports it below
  for (auto version : {io::Msh_version::v4_1, io::Msh_version::v2_2})
    METREE_FUZZ_CHECK(same_topology(io::read_msh(io::write_msh(mesh, version), "again.msh"), mesh), "MSH write then read keeps cells and regions", "");
  METREE_FUZZ_CHECK(same_topology(io::read_vtu(io::write_vtu(mesh), "again.vtu"), mesh), "VTU write then read keeps cells and regions", "");
  METREE_FUZZ_CHECK(io::read_points_csv(io::write_points_csv(mesh), "points.csv") == mesh.points, "points.csv keeps the exact points", "");
}

Mesh read(int selector, std::string_view text, std::vector<metree::Rational_point>& csv_points) {
  switch (selector) {
    case 0: return io::read_msh(text, "fuzz.msh");
    case 1: return io::read_vtu(text, "fuzz.vtu");
    case 2: {
      // node@ele, or node@ele@face with a .face file
      const std::size_t at = text.find('@');
      const std::string_view node = text.substr(0, at), rest = at == std::string_view::npos ? std::string_view() : text.substr(at + 1);
      const std::size_t at_face = rest.find('@');
      if (at_face == std::string_view::npos) return io::read_tetgen(node, "fuzz.node", rest, "fuzz.ele");
      return io::read_tetgen(node, "fuzz.node", rest.substr(0, at_face), "fuzz.ele", rest.substr(at_face + 1), "fuzz.face");
    }
    case 4: return io::read_vtk(text, "fuzz.vtk");
    case 5: return io::read_medit(text, "fuzz.mesh");
    default: csv_points = io::read_points_csv(text, "points.csv"); return {};
  }
}

int run(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > max_input_size) return -1;
  const int selector = data[0] % 6;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  std::vector<metree::Rational_point> csv_points;
  Mesh mesh;
  try {
    mesh = read(selector, text, csv_points);
  } catch (const metree::Input_error& error) {
    static const std::regex form(R"(^(fuzz\.(msh|vtu|vtk|mesh|node|ele|face)|points\.csv):([0-9]+|offset [0-9]+): error\[E10[0-9][0-9]\]: )");
    METREE_FUZZ_CHECK(std::regex_search(error.what(), form), "a reader error reads file:line: error[E10xx]: ...", error.what());
    return 0;
  }
  try {
    if (selector == 3) {
      Mesh points_only;
      points_only.points = csv_points;
      METREE_FUZZ_CHECK(io::read_points_csv(io::write_points_csv(points_only), "points.csv") == csv_points, "points.csv round trip", "");
    } else {
      check_written(mesh);
    }
  } catch (const metree::Input_error& error) {
    // The one documented refusal of the writers: a coordinate beyond the range of doubles ("1e999").
    METREE_FUZZ_CHECK(std::string_view(error.what()).find("cannot be written as a double") != std::string_view::npos,
                      "the writers write every mesh a reader returns", error.what());
  }
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return metree::fuzz::run_guarded(run, data, size);
}
