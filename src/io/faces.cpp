// Boundary and interface faces (docs/io.md): the faces that the MSH writer tags as physical surfaces.
#include <algorithm>
#include <array>
#include <numeric>
#include <string>

#include "metree/io.hpp"
#include "metree/kernel/errors.hpp"

namespace metree::io {

namespace {

// A face as its vertex count and sorted vertices (zero-padded): faces are identified by their vertex
// sets, as the checkers identify them (docs/check.md). `appearance` numbers the faces in the order of the
// cells and their local faces.
struct Face_entry {
  std::array<std::uint32_t, 5> key;
  std::size_t appearance;
  Face_ref face;
};

std::vector<Face_entry> face_entries(const Mesh& mesh) {
  std::vector<Face_entry> entries;
  entries.reserve(6 * mesh.cells.size());
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c) {
    const Cell& cell = mesh.cells[c];
    if (cell.vertices.size() != vertex_count(cell.type))
      throw Input_error("cell " + std::to_string(c) + " has the wrong number of vertices for its type");
    const auto faces = cell_faces(cell.type);
    for (std::uint8_t f = 0; f < faces.size(); ++f) {
      std::array<std::uint32_t, 5> key{faces[f].size, 0, 0, 0, 0};
      // Insertion sort of at most four vertices into key[1..size].
      for (std::size_t i = 0; i < faces[f].size; ++i) {
        const std::uint32_t v = cell.vertices[faces[f].vertices[i]];
        std::size_t j = i + 1;
        for (; j > 1 && key[j - 1] > v; --j) key[j] = key[j - 1];
        key[j] = v;
      }
      entries.push_back({key, entries.size(), {c, f}});
    }
  }
  return entries;
}

// The entries grouped by vertex set, each group in order of appearance: bucketed by their smallest
// vertex (a counting sort, which keeps the order of appearance), then each bucket, a few faces around
// one vertex, sorted. The groups come in another order than a sort of all entries would give them; the
// tagged faces are put in order of appearance afterwards.
std::vector<Face_entry> grouped(const std::vector<Face_entry>& entries) {
  std::uint32_t buckets = 0;
  for (const Face_entry& e : entries) buckets = std::max(buckets, e.key[1] + 1);  // key[1]: the smallest vertex
  std::vector<std::size_t> start(std::size_t{buckets} + 1, 0);
  for (const Face_entry& e : entries) ++start[e.key[1] + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<Face_entry> result(entries.size());
  std::vector<std::size_t> next(start.begin(), start.end() - 1);
  for (const Face_entry& e : entries) result[next[e.key[1]]++] = e;
  for (std::size_t b = 0; b < buckets; ++b)
    std::sort(result.begin() + static_cast<std::ptrdiff_t>(start[b]), result.begin() + static_cast<std::ptrdiff_t>(start[b + 1]),
              [](const Face_entry& x, const Face_entry& y) { return std::tie(x.key, x.appearance) < std::tie(y.key, y.appearance); });
  return result;
}

}  // namespace

std::vector<Tagged_face> tagged_faces(const Mesh& mesh) {
  const std::vector<Face_entry> entries = grouped(face_entries(mesh));
  // Each vertex set once, by the appearance of its first face; a set of more than two faces is tagged
  // nowhere (the mesh does not conform there, which the checkers report).
  std::vector<std::pair<std::size_t, Tagged_face>> found;
  for (std::size_t first = 0, end = 0; first < entries.size(); first = end) {
    end = first + 1;
    while (end < entries.size() && entries[end].key == entries[first].key) ++end;
    const Face_ref a = entries[first].face;
    if (end - first == 1) {
      found.emplace_back(entries[first].appearance, Tagged_face{a, Face_kind::boundary, mesh.cells[a.cell].region, 0});
    } else if (end - first == 2) {
      const Face_ref b = entries[first + 1].face;
      const std::uint32_t ra = mesh.cells[a.cell].region, rb = mesh.cells[b.cell].region;
      if (ra == rb) continue;
      found.emplace_back(entries[first].appearance,
                         Tagged_face{ra < rb ? a : b, Face_kind::interface, std::min(ra, rb), std::max(ra, rb)});
    }
  }
  std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<Tagged_face> faces;
  faces.reserve(found.size());
  for (const auto& [appearance, face] : found) faces.push_back(face);
  return faces;
}

}  // namespace metree::io
