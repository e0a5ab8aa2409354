// Gmsh MSH 4.1 and 2.2 ASCII writers (docs/formats.md, "mesh.msh"). Node tags are point index + 1 and
// volume element tags cell index + 1, so that a reader can restore both orders; surface elements follow.
#include <algorithm>
#include <map>
#include <tuple>

#include "metree/io.hpp"
#include "text.hpp"
#include "text_buffer.hpp"

namespace metree::io {
namespace {

using detail::to_double_text;

/// A physical surface: the boundary of one region or the interface of two.
struct Surface_group {
  Face_kind kind;
  std::uint32_t region, other_region;
  auto key() const { return std::tuple(kind, region, other_region); }
};

/// What both versions write: regions (physical volumes, tags 1..k) and surface groups (tags k+1..).
struct Msh_layout {
  std::uint32_t region_count = 0;
  std::vector<Tagged_face> faces;
  std::vector<Surface_group> groups;
  std::vector<std::size_t> group_of_face;  // index into groups, per face
  std::vector<std::string> names;          // physical names: regions, then groups

  explicit Msh_layout(const Mesh& mesh) : faces(tagged_faces(mesh)) {
    region_count = static_cast<std::uint32_t>(mesh.region_names.size());
    for (const Cell& cell : mesh.cells) region_count = std::max(region_count, cell.region + 1);
    for (std::uint32_t r = 0; r < region_count; ++r) names.push_back(region_name(mesh, r));
    std::map<std::tuple<Face_kind, std::uint32_t, std::uint32_t>, std::size_t> index;
    for (const Tagged_face& f : faces) index.try_emplace(std::tuple(f.kind, f.region, f.other_region), 0);
    for (auto& [key, i] : index) {
      i = groups.size();
      const auto [kind, region, other] = key;
      groups.push_back({kind, region, other});
      names.push_back(kind == Face_kind::boundary ? "boundary:" + region_name(mesh, region)
                                                         : "interface:" + region_name(mesh, region) + ":" + region_name(mesh, other));
    }
    for (const Tagged_face& f : faces) group_of_face.push_back(index.at(std::tuple(f.kind, f.region, f.other_region)));
  }
  std::uint32_t group_tag(std::size_t group) const { return region_count + static_cast<std::uint32_t>(group) + 1; }
};

void write_physical_names(detail::Text_buffer& out, const Msh_layout& layout) {
  out << "$PhysicalNames\n" << layout.names.size() << "\n";
  for (std::size_t i = 0; i < layout.names.size(); ++i)
    out << (i < layout.region_count ? 3 : 2) << " " << i + 1 << " \"" << layout.names[i] << "\"\n";
  out << "$EndPhysicalNames\n";
}

void write_coordinates(detail::Text_buffer& out, const Rational_point& p) {
  out << detail::as_double(p[0]) << " " << detail::as_double(p[1]) << " " << detail::as_double(p[2]) << "\n";
}

void write_face_nodes(detail::Text_buffer& out, const Mesh& mesh, const Tagged_face& face) {
  for (std::uint32_t v : face_vertices(mesh, face.face)) out << " " << v + 1;
  out << "\n";
}

int face_element_type(const Mesh& mesh, const Tagged_face& face) {
  return cell_faces(mesh.cells[face.face.cell].type)[face.face.local_face].size == 3 ? 2 : 3;  // triangle, quadrangle
}

std::string msh_4_1(const Mesh& mesh, const Msh_layout& layout) {
  detail::Text_buffer out(80 * (mesh.points.size() + mesh.cells.size()));
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  write_physical_names(out, layout);
  // Every entity gets the mesh's bounding box: Gmsh reads the boxes, and no reader relies on them.
  std::string box = "0 0 0 0 0 0";
  if (!mesh.points.empty()) {
    Rational_point lo = mesh.points[0], hi = mesh.points[0];
    for (const Rational_point& p : mesh.points)
      for (std::size_t k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    box = to_double_text(lo[0]) + " " + to_double_text(lo[1]) + " " + to_double_text(lo[2]) + " " + to_double_text(hi[0]) + " " +
          to_double_text(hi[1]) + " " + to_double_text(hi[2]);
  }
  out << "$Entities\n0 0 " << layout.groups.size() << " " << layout.region_count << "\n";
  for (std::size_t g = 0; g < layout.groups.size(); ++g) out << g + 1 << " " << box << " 1 " << layout.group_tag(g) << " 0\n";
  for (std::uint32_t r = 0; r < layout.region_count; ++r) out << r + 1 << " " << box << " 1 " << r + 1 << " 0\n";
  out << "$EndEntities\n";

  // All nodes in one block of volume entity 1 (Gmsh accepts nodes of any entity).
  const std::size_t n = mesh.points.size();
  out << "$Nodes\n";
  if (n == 0) {
    out << "0 0 0 0\n";
  } else {
    out << "1 " << n << " 1 " << n << "\n3 1 0 " << n << "\n";
    for (std::size_t i = 0; i < n; ++i) out << i + 1 << "\n";
    for (const Rational_point& p : mesh.points) write_coordinates(out, p);
  }
  out << "$EndNodes\n";

  // One block per (region, type) with the cells in order, then one per (group, face type).
  std::map<std::pair<std::uint32_t, int>, std::vector<std::uint32_t>> cell_blocks;
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c)
    cell_blocks[{mesh.cells[c].region, gmsh_element_type(mesh.cells[c].type)}].push_back(c);
  std::map<std::pair<std::size_t, int>, std::vector<std::size_t>> face_blocks;
  for (std::size_t f = 0; f < layout.faces.size(); ++f)
    face_blocks[{layout.group_of_face[f], face_element_type(mesh, layout.faces[f])}].push_back(f);
  const std::size_t total = mesh.cells.size() + layout.faces.size();
  out << "$Elements\n" << cell_blocks.size() + face_blocks.size() << " " << total << " " << (total ? 1 : 0) << " " << total << "\n";
  for (const auto& [key, cells] : cell_blocks) {
    out << "3 " << key.first + 1 << " " << key.second << " " << cells.size() << "\n";
    for (std::uint32_t c : cells) {
      out << c + 1;
      for (std::uint32_t v : mesh.cells[c].vertices) out << " " << v + 1;
      out << "\n";
    }
  }
  for (const auto& [key, faces] : face_blocks) {
    out << "2 " << key.first + 1 << " " << key.second << " " << faces.size() << "\n";
    for (std::size_t f : faces) {
      out << mesh.cells.size() + f + 1;
      write_face_nodes(out, mesh, layout.faces[f]);
    }
  }
  out << "$EndElements\n";
  return std::move(out).str();
}

std::string msh_2_2(const Mesh& mesh, const Msh_layout& layout) {
  detail::Text_buffer out(80 * (mesh.points.size() + mesh.cells.size()));
  out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  write_physical_names(out, layout);
  out << "$Nodes\n" << mesh.points.size() << "\n";
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    out << i + 1 << " ";
    write_coordinates(out, mesh.points[i]);
  }
  out << "$EndNodes\n$Elements\n" << mesh.cells.size() + layout.faces.size() << "\n";
  // elm-number elm-type number-of-tags physical-tag elementary-tag node-list
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c) {
    const Cell& cell = mesh.cells[c];
    out << c + 1 << " " << gmsh_element_type(cell.type) << " 2 " << cell.region + 1 << " " << cell.region + 1;
    for (std::uint32_t v : cell.vertices) out << " " << v + 1;
    out << "\n";
  }
  for (std::size_t f = 0; f < layout.faces.size(); ++f) {
    const std::size_t g = layout.group_of_face[f];
    out << mesh.cells.size() + f + 1 << " " << face_element_type(mesh, layout.faces[f]) << " 2 " << layout.group_tag(g) << " " << g + 1;
    write_face_nodes(out, mesh, layout.faces[f]);
  }
  out << "$EndElements\n";
  return std::move(out).str();
}

}  // namespace

const char* to_string(Msh_version version) { return version == Msh_version::v2_2 ? "2.2" : "4.1"; }

std::string write_msh(const Mesh& mesh, Msh_version version) {
  validate_mesh(mesh);
  detail::require_writable_names(mesh);
  const Msh_layout layout(mesh);
  return version == Msh_version::v4_1 ? msh_4_1(mesh, layout) : msh_2_2(mesh, layout);
}

}  // namespace metree::io
