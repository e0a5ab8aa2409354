// Gmsh MSH 4.1 and 2.2 ASCII reader (docs/formats.md, "Reading MSH"). Sections it does not need are
// skipped; volume elements become cells in element-tag order, with regions from their physical tags.
#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "metree/io.hpp"
#include "text.hpp"

namespace metree::io {
namespace {

using detail::Token_scanner;

constexpr std::uint64_t max_count = 0xffffffffu;

/// Node count of Gmsh element types: the volume types metree reads, and the lower-dimensional and
/// higher-order ones it skips (nothing: an unknown type, E1007).
std::optional<std::size_t> gmsh_node_count(std::int64_t type) {
  switch (type) {
    case 15: return 1;    // point
    case 1: return 2;     // line
    case 2: return 3;     // triangle
    case 3: return 4;     // quadrangle
    case 4: return 4;     // tetrahedron
    case 5: return 8;     // hexahedron
    case 6: return 6;     // prism
    case 7: return 5;     // pyramid
    case 8: return 3;     // second-order line
    case 9: return 6;     // second-order triangle
    case 10: return 9;    // second-order quadrangle
    case 16: return 8;    // 8-node quadrangle
    default: return std::nullopt;
  }
}

std::optional<Cell_type> volume_type(std::int64_t type) {
  for (Cell_type t : all_cell_types)
    if (gmsh_element_type(t) == type) return t;
  return std::nullopt;
}

struct Element {
  std::uint64_t tag;
  Cell cell;
  std::int64_t region_key;
  int line;
};

class Msh_reader {
 public:
  Msh_reader(std::string_view text, const std::string& file) : in_(text, file) {}

  Mesh read() {
    in_.expect("$MeshFormat");
    read_format();
    bool have_nodes = false, have_elements = false;
    while (!in_.at_end()) {
      const std::string_view section = in_.next("a section");
      if (section == "$PhysicalNames") read_physical_names();
      else if (section == "$Entities" && version_4_) read_entities();
      else if (section == "$Nodes") read_nodes(), have_nodes = true;
      else if (section == "$Elements") read_elements(), have_elements = true;
      else if (section.size() > 1 && section[0] == '$') skip_section(section);
      else in_.fail("E1004", "expected a section such as $Nodes, found " + detail::quoted_token(section));
    }
    if (!have_nodes || !have_elements) detail::fail(in_.file(), in_.line(), "E1004", "the file has no $Nodes or no $Elements section");
    return assemble();
  }

 private:
  void read_format() {
    const std::string_view version = in_.next("the MSH version");
    if (version != "4.1" && version != "2.2")
      in_.fail("E1005", "MSH version " + detail::quoted_token(version) + " is not supported (4.1 and 2.2 are)");
    version_4_ = version == "4.1";
    if (in_.next("the file type") != "0") in_.fail("E1005", "binary MSH is not supported (file type 0, ASCII, is)");
    in_.next("the data size");
    in_.expect("$EndMeshFormat");
  }

  void read_physical_names() {
    const std::uint64_t n = in_.unsigned_integer("the number of physical names", max_count);
    for (std::uint64_t i = 0; i < n; ++i) {
      const std::int64_t dimension = in_.integer("a physical dimension");
      const std::int64_t tag = in_.integer("a physical tag");
      std::string_view name = in_.rest_of_line("a quoted physical name");
      if (name.size() < 2 || name.front() != '"' || name.back() != '"')
        in_.fail("E1010", "a physical name must be in double quotes, found " + detail::quoted_token(name));
      name = name.substr(1, name.size() - 2);
      if (!detail::is_writable_name(name))
        in_.fail("E1010", "a physical name must not be empty nor hold a quote or a control character: " + detail::quoted_token(name));
      if (dimension == 3) regions_.add(tag, std::string(name));
    }
    in_.expect("$EndPhysicalNames");
  }

  void read_entities() {
    std::uint64_t counts[4];
    for (auto& count : counts) count = in_.unsigned_integer("an entity count", max_count);
    for (int dimension = 0; dimension < 4; ++dimension)
      for (std::uint64_t i = 0; i < counts[dimension]; ++i) {
        const std::int64_t tag = in_.integer("an entity tag");
        for (int k = 0; k < (dimension == 0 ? 3 : 6); ++k) in_.number("a bounding box coordinate");
        const std::uint64_t physicals = in_.unsigned_integer("the number of physical tags", max_count);
        for (std::uint64_t p = 0; p < physicals; ++p) {
          const std::int64_t physical = in_.integer("a physical tag");
          if (dimension == 3 && p == 0) volume_physical_[tag] = physical;
        }
        if (dimension == 0) continue;
        const std::uint64_t bounding = in_.unsigned_integer("the number of bounding entities", max_count);
        for (std::uint64_t b = 0; b < bounding; ++b) in_.integer("a bounding entity tag");
      }
    in_.expect("$EndEntities");
  }

  void add_node(std::uint64_t tag) {
    if (!node_index_.emplace(tag, node_tags_.size()).second) in_.fail("E1008", "node " + std::to_string(tag) + " is defined twice");
    node_tags_.push_back(tag);
  }

  Rational_point read_point() {
    Rational_point p;
    for (auto& x : p) x = in_.number("a coordinate");
    return p;
  }

  void read_nodes() {
    if (version_4_) {
      const std::uint64_t blocks = in_.unsigned_integer("the number of node blocks", max_count);
      const std::uint64_t declared = in_.unsigned_integer("the number of nodes", max_count);
      in_.unsigned_integer("the smallest node tag");
      in_.unsigned_integer("the largest node tag");
      for (std::uint64_t b = 0; b < blocks; ++b) {
        const std::uint64_t dimension = in_.unsigned_integer("the entity dimension", 3);
        in_.integer("the entity tag");
        const std::uint64_t parametric = in_.unsigned_integer("the parametric flag (0 or 1)", 1);
        const std::uint64_t n = in_.unsigned_integer("the number of nodes in the block", max_count);
        for (std::uint64_t i = 0; i < n; ++i) add_node(in_.unsigned_integer("a node tag"));
        for (std::uint64_t i = 0; i < n; ++i) {
          points_.push_back(read_point());
          for (std::uint64_t k = 0; parametric == 1 && k < dimension; ++k) in_.number("a parametric coordinate");
        }
      }
      if (node_tags_.size() != declared)
        in_.fail("E1009", "$Nodes declares " + std::to_string(declared) + " nodes but its blocks hold " + std::to_string(node_tags_.size()));
    } else {
      const std::uint64_t n = in_.unsigned_integer("the number of nodes", max_count);
      for (std::uint64_t i = 0; i < n; ++i) {
        add_node(in_.unsigned_integer("a node tag"));
        points_.push_back(read_point());
      }
    }
    in_.expect("$EndNodes");
  }

  /// Reads one element's nodes; keeps it when it is a volume element.
  void read_element(std::uint64_t tag, std::int64_t type, std::int64_t region_key) {
    const int line = in_.line();
    const auto count = gmsh_node_count(type);
    const auto cell_type = volume_type(type);
    if (!count && !cell_type)
      in_.fail("E1007", "element type " + std::to_string(type) + " is not supported (volume elements 4, 5, 6, 7 are read; "
                        "points, lines, triangles and quadrangles are skipped)");
    std::vector<std::uint32_t> vertices;
    const std::size_t n = cell_type ? vertex_count(*cell_type) : *count;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t node = in_.unsigned_integer("a node tag");
      if (!cell_type) continue;
      const auto it = node_index_.find(node);
      if (it == node_index_.end()) in_.fail("E1006", "element " + std::to_string(tag) + " uses node " + std::to_string(node) + ", which $Nodes does not define");
      vertices.push_back(static_cast<std::uint32_t>(it->second));
    }
    if (!cell_type) return;
    if (!element_tags_.insert(tag).second) in_.fail("E1008", "element " + std::to_string(tag) + " is defined twice");
    regions_.add(region_key);
    elements_.push_back({tag, Cell{*cell_type, std::move(vertices), 0}, region_key, line});
  }

  void read_elements() {
    std::uint64_t read = 0, declared = 0;
    if (version_4_) {
      const std::uint64_t blocks = in_.unsigned_integer("the number of element blocks", max_count);
      declared = in_.unsigned_integer("the number of elements", max_count);
      in_.unsigned_integer("the smallest element tag");
      in_.unsigned_integer("the largest element tag");
      for (std::uint64_t b = 0; b < blocks; ++b) {
        const std::uint64_t dimension = in_.unsigned_integer("the entity dimension", 3);
        const std::int64_t entity = in_.integer("the entity tag");
        const std::int64_t type = in_.integer("the element type");
        const std::uint64_t n = in_.unsigned_integer("the number of elements in the block", max_count);
        // A volume without a physical tag is its own region, keyed by its entity tag.
        const auto physical = volume_physical_.find(entity);
        const std::int64_t key = dimension == 3 && physical != volume_physical_.end() ? physical->second : entity;
        for (std::uint64_t i = 0; i < n; ++i, ++read) read_element(in_.unsigned_integer("an element tag"), type, key);
      }
    } else {
      declared = in_.unsigned_integer("the number of elements", max_count);
      for (; read < declared; ++read) {
        const std::uint64_t tag = in_.unsigned_integer("an element tag");
        const std::int64_t type = in_.integer("the element type");
        const std::uint64_t tags = in_.unsigned_integer("the number of tags", 64);
        std::int64_t physical = 0, elementary = 0;
        for (std::uint64_t t = 0; t < tags; ++t) {
          const std::int64_t value = in_.integer("an element tag value");
          if (t == 0) physical = value;
          if (t == 1) elementary = value;
        }
        read_element(tag, type, physical != 0 ? physical : elementary);
      }
    }
    if (read != declared)
      in_.fail("E1009", "$Elements declares " + std::to_string(declared) + " elements but its blocks hold " + std::to_string(read));
    in_.expect("$EndElements");
  }

  void skip_section(std::string_view section) {
    const std::string end = "$End" + std::string(section.substr(1));
    while (in_.next(end.c_str()) != end) {
    }
  }

  Mesh assemble() {
    Mesh mesh;
    // Points in node-tag order, so that nodes 1..N written in point order read back in that order.
    std::vector<std::size_t> order(node_tags_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return node_tags_[a] < node_tags_[b]; });
    std::vector<std::uint32_t> position(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      position[order[i]] = static_cast<std::uint32_t>(i);
      mesh.points.push_back(points_[order[i]]);
    }
    std::stable_sort(elements_.begin(), elements_.end(), [](const Element& a, const Element& b) { return a.tag < b.tag; });
    std::vector<std::int64_t> keys;
    for (Element& e : elements_) {
      for (auto& v : e.cell.vertices) v = position[v];
      mesh.cells.push_back(std::move(e.cell));
      keys.push_back(e.region_key);
    }
    if (mesh.cells.empty()) detail::fail(in_.file(), in_.line(), "E1014", "the mesh has no volume elements (types 4, 5, 6, 7)");
    mesh.region_names = regions_.assign(mesh.cells, keys);
    return mesh;
  }

  Token_scanner in_;
  bool version_4_ = true;
  detail::Region_numbering regions_;
  std::map<std::int64_t, std::int64_t> volume_physical_;  // volume entity -> its first physical tag
  std::map<std::uint64_t, std::size_t> node_index_;        // node tag -> position in node_tags_
  std::vector<std::uint64_t> node_tags_;
  std::vector<Rational_point> points_;
  std::set<std::uint64_t> element_tags_;
  std::vector<Element> elements_;
};

}  // namespace

Mesh read_msh(std::string_view text, const std::string& file) { return Msh_reader(text, file).read(); }

}  // namespace metree::io
