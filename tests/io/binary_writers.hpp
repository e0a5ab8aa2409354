#pragma once
// Test-side writers of the binary variants no tool here writes in every combination (big-endian MSH,
// every VTU encoding over random meshes), for the round-trip properties IO-4 and IO-5. They follow the
// formats' documents (docs/formats.md, "Reading"), not metree's readers: a reader bug shows as a
// mismatch. Coordinates are written as doubles, so the meshes must have double coordinates.
#include <zlib.h>

#include <bit>
#include <cstring>
#include <stdexcept>
#include <string>

#include "metree/kernel/mesh.hpp"
#include "../../src/io/vtk_order.hpp"

namespace metree::io::binary_writers {

class Bytes {
 public:
  explicit Bytes(bool big_endian) : swap_(big_endian == (std::endian::native == std::endian::little)) {}
  template <class T>
  void put(T value) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if (swap_)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
    data.append(raw, sizeof(T));
  }
  void text(const std::string& s) { data += s; }
  std::string data;

 private:
  bool swap_;
};

inline double to_double_exactly(const Rational& x) {
  const double d = x.get_d();
  if (Rational(d) != x) throw std::invalid_argument("binary_writers: a coordinate that is not a double");
  return d;
}

/// MSH 4.1 (`v4`) or 2.2 binary in the given byte order: one physical volume per region (tag region + 1,
/// named), nodes 1..N, elements 1..cells.
inline std::string binary_msh(const Mesh& mesh, bool v4, bool big_endian) {
  Bytes out(big_endian);
  out.text(std::string("$MeshFormat\n") + (v4 ? "4.1" : "2.2") + " 1 8\n");
  out.put<std::int32_t>(1);
  out.text("\n$EndMeshFormat\n$PhysicalNames\n" + std::to_string(mesh.region_names.size()) + "\n");
  for (std::size_t r = 0; r < mesh.region_names.size(); ++r) out.text("3 " + std::to_string(r + 1) + " \"" + mesh.region_names[r] + "\"\n");
  out.text("$EndPhysicalNames\n");
  const std::size_t regions = mesh.region_names.size();
  if (v4) {
    out.text("$Entities\n");
    for (std::uint64_t count : {0u, 0u, 0u, static_cast<unsigned>(regions)}) out.put<std::uint64_t>(count);
    for (std::size_t r = 0; r < regions; ++r) {
      out.put<std::int32_t>(static_cast<std::int32_t>(r + 1));
      for (int k = 0; k < 6; ++k) out.put<double>(0);
      out.put<std::uint64_t>(1);
      out.put<std::int32_t>(static_cast<std::int32_t>(r + 1));
      out.put<std::uint64_t>(0);
    }
    out.text("\n$EndEntities\n$Nodes\n");
    const std::uint64_t n = mesh.points.size();
    for (std::uint64_t v : {std::uint64_t{1}, n, std::uint64_t{1}, n}) out.put<std::uint64_t>(v);
    for (std::int32_t v : {3, 1, 0}) out.put<std::int32_t>(v);
    out.put<std::uint64_t>(n);
    for (std::uint64_t i = 1; i <= n; ++i) out.put<std::uint64_t>(i);
    for (const auto& p : mesh.points)
      for (const auto& x : p) out.put<double>(to_double_exactly(x));
    out.text("\n$EndNodes\n$Elements\n");
    // One block per cell: simple, and it exercises many block headers.
    const std::uint64_t m = mesh.cells.size();
    for (std::uint64_t v : {m, m, std::uint64_t{1}, m}) out.put<std::uint64_t>(v);
    for (std::size_t c = 0; c < m; ++c) {
      const Cell& cell = mesh.cells[c];
      for (std::int32_t v : {3, static_cast<std::int32_t>(cell.region + 1), gmsh_element_type(cell.type)}) out.put<std::int32_t>(v);
      out.put<std::uint64_t>(1);
      out.put<std::uint64_t>(c + 1);
      for (std::uint32_t v : cell.vertices) out.put<std::uint64_t>(v + 1);
    }
    out.text("\n$EndElements\n");
    return out.data;
  }
  out.text("$Nodes\n" + std::to_string(mesh.points.size()) + "\n");
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    out.put<std::int32_t>(static_cast<std::int32_t>(i + 1));
    for (const auto& x : mesh.points[i]) out.put<double>(to_double_exactly(x));
  }
  out.text("\n$EndNodes\n$Elements\n" + std::to_string(mesh.cells.size()) + "\n");
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
    const Cell& cell = mesh.cells[c];
    for (std::int32_t v : {gmsh_element_type(cell.type), 1, 2}) out.put<std::int32_t>(v);
    out.put<std::int32_t>(static_cast<std::int32_t>(c + 1));
    out.put<std::int32_t>(static_cast<std::int32_t>(cell.region + 1));  // physical
    out.put<std::int32_t>(static_cast<std::int32_t>(cell.region + 1));  // elementary
    for (std::uint32_t v : cell.vertices) out.put<std::int32_t>(static_cast<std::int32_t>(v + 1));
  }
  out.text("\n$EndElements\n");
  return out.data;
}

struct Vtu_encoding {
  bool appended = false;     ///< else inline base64
  bool base64 = true;        ///< appended only: else raw
  bool zlib = false;
  bool uint64_header = false;
  bool big_endian = false;
  std::size_t block_size = 32;  ///< small, so that arrays take several blocks
};

inline std::string base64(const std::string& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = 0;
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    for (std::size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? alphabet[v >> (18 - 6 * k) & 63] : '=';
  }
  return out;
}

/// A VTU of the mesh with every data array in `encoding`: Float64 points, Int64 connectivity and
/// offsets, UInt8 types, Int32 region, UInt8 region_names.
inline std::string binary_vtu(const Mesh& mesh, const Vtu_encoding& encoding) {
  auto header_field = [&](Bytes& b, std::uint64_t v) {
    if (encoding.uint64_header) b.put<std::uint64_t>(v);
    else b.put<std::uint32_t>(static_cast<std::uint32_t>(v));
  };
  // The header and data of one array, encoded apart (as VTK does) when base64.
  auto encode = [&](const std::string& data) {
    Bytes header(encoding.big_endian);
    std::string body;
    if (!encoding.zlib) {
      header_field(header, data.size());
      body = data;
    } else {
      const std::size_t blocks = data.empty() ? 0 : (data.size() + encoding.block_size - 1) / encoding.block_size;
      std::vector<std::string> compressed;
      for (std::size_t b = 0; b < blocks; ++b) {
        const std::string block = data.substr(b * encoding.block_size, encoding.block_size);
        uLongf length = compressBound(block.size());
        std::string z(length, '\0');
        if (compress2(reinterpret_cast<Bytef*>(z.data()), &length, reinterpret_cast<const Bytef*>(block.data()), block.size(), 6) != Z_OK)
          throw std::runtime_error("compress2");
        z.resize(length);
        compressed.push_back(z);
      }
      header_field(header, blocks);
      header_field(header, encoding.block_size);
      header_field(header, data.size() % encoding.block_size);
      for (const auto& z : compressed) header_field(header, z.size()), body += z;
    }
    const bool text = !encoding.appended || encoding.base64;
    return text ? base64(header.data) + base64(body) : header.data + body;
  };
  Bytes points(encoding.big_endian), connectivity(encoding.big_endian), offsets(encoding.big_endian), types(encoding.big_endian),
      regions(encoding.big_endian), names(encoding.big_endian);
  for (const auto& p : mesh.points)
    for (const auto& x : p) points.put<double>(to_double_exactly(x));
  std::int64_t end = 0;
  for (const Cell& cell : mesh.cells) {
    const auto order = vtk_order(cell.type);
    for (std::size_t i = 0; i < cell.vertices.size(); ++i) connectivity.put<std::int64_t>(cell.vertices[order[i]]);
    offsets.put<std::int64_t>(end += static_cast<std::int64_t>(cell.vertices.size()));
    types.put<std::uint8_t>(static_cast<std::uint8_t>(vtk_cell_type(cell.type)));
    regions.put<std::int32_t>(static_cast<std::int32_t>(cell.region));
  }
  for (const auto& name : mesh.region_names) {
    for (char c : name) names.put<std::uint8_t>(static_cast<std::uint8_t>(c));
    names.put<std::uint8_t>(0);
  }
  std::string appended;
  auto array = [&](const std::string& type, const std::string& name, const std::string& extra, const Bytes& data) {
    const std::string encoded = encode(data.data);
    std::string tag = "<DataArray type=\"" + type + "\" Name=\"" + name + "\"" + extra;
    if (!encoding.appended) return tag + " format=\"binary\">\n" + encoded + "\n</DataArray>\n";
    tag += " format=\"appended\" offset=\"" + std::to_string(appended.size()) + "\"/>\n";
    appended += encoded;
    return tag;
  };
  std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"" +
                    std::string(encoding.big_endian ? "BigEndian" : "LittleEndian") + "\" header_type=\"" +
                    (encoding.uint64_header ? "UInt64" : "UInt32") + "\"" + (encoding.zlib ? " compressor=\"vtkZLibDataCompressor\"" : "") +
                    ">\n<UnstructuredGrid>\n<FieldData>\n" + array("UInt8", "region_names", " NumberOfTuples=\"" + std::to_string(names.data.size()) + "\"", names) +
                    "</FieldData>\n<Piece NumberOfPoints=\"" + std::to_string(mesh.points.size()) + "\" NumberOfCells=\"" +
                    std::to_string(mesh.cells.size()) + "\">\n<Points>\n" + array("Float64", "Points", " NumberOfComponents=\"3\"", points) +
                    "</Points>\n<Cells>\n" + array("Int64", "connectivity", "", connectivity) + array("Int64", "offsets", "", offsets) +
                    array("UInt8", "types", "", types) + "</Cells>\n<CellData>\n" + array("Int32", "region", "", regions) +
                    "</CellData>\n</Piece>\n</UnstructuredGrid>\n";
  if (encoding.appended) xml += "<AppendedData encoding=\"" + std::string(encoding.base64 ? "base64" : "raw") + "\">\n_" + appended + "\n</AppendedData>\n";
  return xml + "</VTKFile>\n";
}

}  // namespace metree::io::binary_writers
