// Gmsh MSH 4.1 and 2.2 reader, ASCII and binary (docs/formats.md, "Reading MSH"). Sections it does not
// need are skipped; volume elements become cells in element-tag order, with regions from their physical
// tags. The 4.1 sections are read by one template over two sources of values: ASCII tokens, or the binary
// fields Gmsh writes (int, size_t of the header's data size, double) in the file's byte order.
#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "metree/io.hpp"
#include "binary.hpp"
#include "text.hpp"

namespace metree::io {
namespace {

using detail::Token_scanner;

using detail::max_count;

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

/// The fields of an ASCII section: every value is a token.
class Ascii_values {
 public:
  explicit Ascii_values(Token_scanner& in) : in_(in) {}
  std::uint64_t size(const char* what) { return in_.unsigned_integer(what, max_count); }
  std::int64_t integer(const char* what) { return in_.integer(what); }
  std::uint64_t tag(const char* what) { return in_.unsigned_integer(what); }
  Rational real(const char* what) { return in_.number(what); }
  [[noreturn]] void fail(const char* code, const std::string& message) const { in_.fail(code, message); }

 private:
  Token_scanner& in_;
};

/// The fields of a binary section: int is 4 bytes, size_t `size_width` bytes, reals are doubles.
class Binary_values {
 public:
  Binary_values(detail::Byte_cursor& cursor, std::size_t size_width) : cursor_(cursor), size_width_(size_width) {}
  std::uint64_t size(const char* what) {
    const std::uint64_t value = cursor_.read_unsigned(size_width_, what);
    if (value > max_count) cursor_.fail("E1009", std::string(what) + " is " + std::to_string(value) + ", more than metree reads (2^32 - 1)");
    return value;
  }
  std::int64_t integer(const char* what) { return cursor_.read<std::int32_t>(what); }
  std::uint64_t tag(const char* what) { return cursor_.read_unsigned(size_width_, what); }
  Rational real(const char* what) { return cursor_.exact_double(what); }
  [[noreturn]] void fail(const char* code, const std::string& message) const { cursor_.fail(code, message); }

 private:
  detail::Byte_cursor& cursor_;
  std::size_t size_width_;
};

struct Element {
  std::uint64_t tag;
  Cell cell;
  std::int64_t region_key;
  int line;
};

class Msh_reader {
 public:
  Msh_reader(std::string_view text, const std::string& file) : text_(text), in_(text, file) {}

  Mesh read() {
    in_.expect("$MeshFormat");
    read_format();
    bool have_nodes = false, have_elements = false;
    while (!in_.at_end()) {
      const std::string_view section = in_.next("a section");
      if (section == "$PhysicalNames") read_physical_names();
      else if (section == "$Entities" && version_4_) read_section("$EndEntities", [this](auto& values) { read_entities(values); });
      else if (section == "$PartitionedEntities" && version_4_) read_section("$EndPartitionedEntities", [this](auto& values) { read_partitioned_entities(values); });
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
    const std::string_view type = in_.next("the file type (0 ASCII, 1 binary)");
    if (type != "0" && type != "1") in_.fail("E1005", "file type " + detail::quoted_token(type) + " is neither 0 (ASCII) nor 1 (binary)");
    binary_ = type == "1";
    const std::string_view data_size = in_.next("the data size");
    if (binary_) {
      if (data_size != "4" && data_size != "8") in_.fail("E1005", "binary MSH with data size " + detail::quoted_token(data_size) + " (sizeof(size_t): 4 or 8)");
      size_width_ = data_size == "4" ? 4 : 8;
      // The integer 1 in the writer's byte order tells it.
      detail::Byte_cursor cursor = binary_cursor();
      const std::uint32_t one = cursor.read<std::uint32_t>("the byte order integer 1");
      if (one == 0x01000000u) swap_ = true;
      else if (one != 1) cursor.fail("E1005", "the byte order integer after the binary header is " + std::to_string(one) + ", not 1 in either byte order");
      finish(cursor);
    }
    in_.expect("$EndMeshFormat");
  }

  /// A cursor over the bytes from the line after the current token on.
  detail::Byte_cursor binary_cursor() {
    const std::size_t begin = in_.start_of_next_line();
    return detail::Byte_cursor(text_.substr(begin), in_.file(), swap_, begin);
  }
  void finish(const detail::Byte_cursor& cursor) { in_.seek(cursor.file_offset()); }

  /// Reads a section of the 4.1 layout from ASCII tokens or binary fields, then its end keyword.
  template <class Read>
  void read_section(const char* end, Read read) {
    if (binary_) {
      detail::Byte_cursor cursor = binary_cursor();
      Binary_values values(cursor, size_width_);
      read(values);
      finish(cursor);
    } else {
      Ascii_values values(in_);
      read(values);
    }
    in_.expect(end);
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

  /// An entity's bounding box (a point's coordinates), physical tags and bounding entities; returns its
  /// first physical tag.
  template <class Values>
  std::optional<std::int64_t> read_entity_rest(Values& in, int dimension) {
    for (int k = 0; k < (dimension == 0 ? 3 : 6); ++k) in.real("a bounding box coordinate");
    std::optional<std::int64_t> first;
    const std::uint64_t physicals = in.size("the number of physical tags");
    for (std::uint64_t p = 0; p < physicals; ++p) {
      const std::int64_t physical = in.integer("a physical tag");
      if (p == 0) first = physical;
    }
    if (dimension == 0) return first;
    const std::uint64_t bounding = in.size("the number of bounding entities");
    for (std::uint64_t b = 0; b < bounding; ++b) in.integer("a bounding entity tag");
    return first;
  }

  template <class Values>
  void read_entities(Values& in) {
    std::uint64_t counts[4];
    for (auto& count : counts) count = in.size("an entity count");
    for (int dimension = 0; dimension < 4; ++dimension)
      for (std::uint64_t i = 0; i < counts[dimension]; ++i) {
        const std::int64_t tag = in.integer("an entity tag");
        const auto physical = read_entity_rest(in, dimension);
        // A volume without a physical tag is its own region, keyed by its entity tag.
        if (dimension == 3) volume_key_[tag] = physical.value_or(tag);
      }
  }

  /// Gmsh -part: the elements sit on partitioned entities, each a piece of a model entity (its parent).
  /// A partitioned volume belongs to its own physical volume, or else to its parent's region.
  template <class Values>
  void read_partitioned_entities(Values& in) {
    in.size("the number of partitions");
    const std::uint64_t ghosts = in.size("the number of ghost entities");
    for (std::uint64_t g = 0; g < 2 * ghosts; ++g) in.integer("a ghost entity tag or partition");
    std::uint64_t counts[4];
    for (auto& count : counts) count = in.size("an entity count");
    for (int dimension = 0; dimension < 4; ++dimension)
      for (std::uint64_t i = 0; i < counts[dimension]; ++i) {
        const std::int64_t tag = in.integer("an entity tag");
        const std::int64_t parent_dimension = in.integer("the parent dimension");
        const std::int64_t parent = in.integer("the parent tag");
        const std::uint64_t partitions = in.size("the number of partitions");
        for (std::uint64_t p = 0; p < partitions; ++p) in.integer("a partition tag");
        const auto physical = read_entity_rest(in, dimension);
        if (dimension != 3) continue;
        const auto parent_key = volume_key_.find(parent);
        volume_key_[tag] = physical ? *physical : parent_dimension == 3 && parent_key != volume_key_.end() ? parent_key->second : parent;
      }
  }

  template <class Values>
  void add_node(Values& in, std::uint64_t tag) {
    if (!node_index_.emplace(tag, node_tags_.size()).second) in.fail("E1008", "node " + std::to_string(tag) + " is defined twice");
    node_tags_.push_back(tag);
  }

  template <class Values>
  Rational_point read_point(Values& in) {
    Rational_point p;
    for (auto& x : p) x = in.real("a coordinate");
    return p;
  }

  template <class Values>
  void read_nodes_4(Values& in) {
    const std::uint64_t blocks = in.size("the number of node blocks");
    const std::uint64_t declared = in.size("the number of nodes");
    in.tag("the smallest node tag");
    in.tag("the largest node tag");
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const std::int64_t dimension = in.integer("the entity dimension");
      in.integer("the entity tag");
      const std::int64_t parametric = in.integer("the parametric flag (0 or 1)");
      if (dimension < 0 || dimension > 3 || parametric < 0 || parametric > 1)
        in.fail("E1004", "a node block of dimension " + std::to_string(dimension) + " with parametric flag " + std::to_string(parametric));
      const std::uint64_t n = in.size("the number of nodes in the block");
      if (node_tags_.size() + n > declared)
        in.fail("E1009", "$Nodes declares " + std::to_string(declared) + " nodes but its blocks hold more");
      for (std::uint64_t i = 0; i < n; ++i) add_node(in, in.tag("a node tag"));
      for (std::uint64_t i = 0; i < n; ++i) {
        points_.push_back(read_point(in));
        for (std::int64_t k = 0; parametric == 1 && k < dimension; ++k) in.real("a parametric coordinate");
      }
    }
    if (node_tags_.size() != declared)
      in.fail("E1009", "$Nodes declares " + std::to_string(declared) + " nodes but its blocks hold " + std::to_string(node_tags_.size()));
  }

  /// MSH 2.2 binary nodes: the count in ASCII, then per node an int tag and three doubles.
  void read_nodes_2_binary(std::uint64_t n) {
    detail::Byte_cursor cursor = binary_cursor();
    Binary_values values(cursor, size_width_);
    for (std::uint64_t i = 0; i < n; ++i) {
      add_node(values, static_cast<std::uint64_t>(cursor.read<std::int32_t>("a node tag")));
      points_.push_back(read_point(values));
    }
    finish(cursor);
  }

  void read_nodes() {
    if (version_4_) {
      read_section("$EndNodes", [this](auto& values) { read_nodes_4(values); });
      return;
    }
    const std::uint64_t n = in_.unsigned_integer("the number of nodes", max_count);
    if (binary_) {
      read_nodes_2_binary(n);
    } else {
      Ascii_values values(in_);
      for (std::uint64_t i = 0; i < n; ++i) {
        add_node(values, in_.unsigned_integer("a node tag"));
        points_.push_back(read_point(values));
      }
    }
    in_.expect("$EndNodes");
  }

  /// Reads one element's nodes; keeps it when it is a volume element.
  template <class Values>
  void read_element(Values& in, std::uint64_t tag, std::int64_t type, std::int64_t region_key, int line) {
    const auto count = gmsh_node_count(type);
    const auto cell_type = volume_type(type);
    if (!count && !cell_type)
      in.fail("E1007", "element type " + std::to_string(type) + " is not supported (volume elements 4, 5, 6, 7 are read; "
                       "points, lines, triangles and quadrangles are skipped)");
    std::vector<std::uint32_t> vertices;
    const std::size_t n = cell_type ? vertex_count(*cell_type) : *count;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t node = in.tag("a node tag");
      if (!cell_type) continue;
      const auto it = node_index_.find(node);
      if (it == node_index_.end()) in.fail("E1006", "element " + std::to_string(tag) + " uses node " + std::to_string(node) + ", which $Nodes does not define");
      vertices.push_back(static_cast<std::uint32_t>(it->second));
    }
    if (!cell_type) return;
    if (!element_tags_.insert(tag).second) in.fail("E1008", "element " + std::to_string(tag) + " is defined twice");
    regions_.add(region_key);
    elements_.push_back({tag, Cell{*cell_type, std::move(vertices), 0}, region_key, line});
  }

  template <class Values>
  void read_elements_4(Values& in) {
    const std::uint64_t blocks = in.size("the number of element blocks");
    const std::uint64_t declared = in.size("the number of elements");
    in.tag("the smallest element tag");
    in.tag("the largest element tag");
    std::uint64_t read = 0;
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const std::int64_t dimension = in.integer("the entity dimension");
      const std::int64_t entity = in.integer("the entity tag");
      const std::int64_t type = in.integer("the element type");
      const std::uint64_t n = in.size("the number of elements in the block");
      if (dimension < 0 || dimension > 3) in.fail("E1004", "an element block of dimension " + std::to_string(dimension));
      if (read + n > declared) in.fail("E1009", "$Elements declares " + std::to_string(declared) + " elements but its blocks hold more");
      const auto key = volume_key_.find(entity);
      const std::int64_t region_key = dimension == 3 && key != volume_key_.end() ? key->second : entity;
      for (std::uint64_t i = 0; i < n; ++i, ++read) read_element(in, in.tag("an element tag"), type, region_key, in_.line());
    }
    if (read != declared)
      in.fail("E1009", "$Elements declares " + std::to_string(declared) + " elements but its blocks hold " + std::to_string(read));
  }

  /// An MSH 2.2 element's tags: the physical tag is its region, or the elementary one without it.
  template <class Values>
  static std::int64_t region_key_of_tags(Values& in, std::uint64_t tags) {
    std::int64_t physical = 0, elementary = 0;
    for (std::uint64_t t = 0; t < tags; ++t) {
      const std::int64_t value = in.integer("an element tag value");
      if (t == 0) physical = value;
      if (t == 1) elementary = value;
    }
    return physical != 0 ? physical : elementary;
  }

  /// MSH 2.2 binary elements: the count in ASCII, then blocks of a header (type, count, number of tags)
  /// and per element an int tag, the tags and the nodes, all int.
  void read_elements_2_binary(std::uint64_t declared) {
    detail::Byte_cursor cursor = binary_cursor();
    Binary_values values(cursor, 4);  // every field of 2.2 binary elements is an int
    for (std::uint64_t read = 0; read < declared;) {
      const std::int64_t type = cursor.read<std::int32_t>("the element type");
      const std::int64_t n = cursor.read<std::int32_t>("the number of elements that follow");
      const std::int64_t tags = cursor.read<std::int32_t>("the number of tags");
      if (n < 0 || static_cast<std::uint64_t>(n) > declared - read || tags < 0 || tags > 64)
        cursor.fail("E1009", "an element block of " + std::to_string(n) + " elements with " + std::to_string(tags) + " tags, " +
                                 std::to_string(declared - read) + " elements left to read");
      for (std::int64_t e = 0; e < n; ++e, ++read) {
        const std::uint64_t tag = static_cast<std::uint32_t>(cursor.read<std::int32_t>("an element tag"));
        read_element(values, tag, type, region_key_of_tags(values, static_cast<std::uint64_t>(tags)), in_.line());
      }
    }
    finish(cursor);
  }

  void read_elements_2_ascii(std::uint64_t declared) {
    Ascii_values values(in_);
    for (std::uint64_t read = 0; read < declared; ++read) {
      const std::uint64_t tag = in_.unsigned_integer("an element tag");
      const int line = in_.line();
      const std::int64_t type = in_.integer("the element type");
      const std::uint64_t tags = in_.unsigned_integer("the number of tags", 64);
      read_element(values, tag, type, region_key_of_tags(values, tags), line);
    }
  }

  void read_elements() {
    if (version_4_) {
      read_section("$EndElements", [this](auto& values) { read_elements_4(values); });
      return;
    }
    const std::uint64_t declared = in_.unsigned_integer("the number of elements", max_count);
    if (binary_) read_elements_2_binary(declared);
    else read_elements_2_ascii(declared);
    in_.expect("$EndElements");
  }

  /// Skips to the section's end keyword. In a binary file the bytes are searched for it (Gmsh's binary
  /// data sections, $NodeData and the like, hold no newline-led "$End" keyword by chance often enough to
  /// matter; a false match fails at the next keyword with a message).
  void skip_section(std::string_view section) {
    const std::string end = "$End" + std::string(section.substr(1));
    if (binary_) {
      const std::size_t at = text_.find(end, in_.offset());
      if (at == std::string_view::npos) detail::fail(in_.file(), in_.line(), "E1004", "section " + std::string(section) + " has no " + end);
      in_.seek(at);
      in_.expect(end);
      return;
    }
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

  std::string_view text_;
  Token_scanner in_;
  bool version_4_ = true;
  bool binary_ = false;
  bool swap_ = false;           // the file's byte order is not this machine's
  std::size_t size_width_ = 8;  // sizeof(size_t) of the writer (binary 4.1)
  detail::Region_numbering regions_;
  std::map<std::int64_t, std::int64_t> volume_key_;  // volume entity (or partitioned volume) -> its region key
  std::map<std::uint64_t, std::size_t> node_index_;  // node tag -> position in node_tags_
  std::vector<std::uint64_t> node_tags_;
  std::vector<Rational_point> points_;
  std::set<std::uint64_t> element_tags_;
  std::vector<Element> elements_;
};

}  // namespace

Mesh read_msh(std::string_view text, const std::string& file) { return Msh_reader(text, file).read(); }

}  // namespace metree::io
