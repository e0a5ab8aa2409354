// VTK XML UnstructuredGrid reader, ASCII data arrays only (docs/formats.md, "Reading VTU"). A small XML
// scanner is enough: VTK files are elements, attributes and whitespace-separated numbers.
#include <map>
#include <optional>

#include "metree/io.hpp"
#include "text.hpp"
#include "vtk_order.hpp"

namespace metree::io {
namespace {


struct Xml_element {
  std::string path;  // names from the root, joined by '/'
  std::map<std::string, std::string, std::less<>> attributes;
  std::string_view content;  // the text up to the next tag
  int line = 0;
  int content_line = 0;
};

class Xml_scanner {
 public:
  Xml_scanner(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  std::vector<Xml_element> elements() {
    std::vector<Xml_element> result;
    std::vector<std::string> stack;
    while ((position_ = find("<", position_)) != std::string_view::npos) {
      const int line = line_;
      if (starts("<?")) {
        skip_past("?>");
      } else if (starts("<!--")) {
        skip_past("-->");
      } else if (starts("<!")) {
        skip_past(">");
      } else if (starts("</")) {
        position_ += 2;
        const std::string name = read_name();
        if (stack.empty() || stack.back() != name) fail(line, "closing tag </" + name + "> does not match the open element");
        stack.pop_back();
        skip_past(">");
      } else {
        ++position_;
        Xml_element element;
        element.line = line;
        const std::string name = read_name();
        const bool closed = read_attributes(element);
        for (const auto& s : stack) element.path += s + "/";
        element.path += name;
        element.content_line = line_;
        if (!closed) {  // a self-closing element has no content
          const std::size_t end = text_.find('<', position_);
          element.content = text_.substr(position_, (end == std::string_view::npos ? text_.size() : end) - position_);
          stack.push_back(name);
        }
        result.push_back(std::move(element));
      }
    }
    if (!stack.empty()) fail(line_, "element <" + stack.back() + "> is not closed");
    return result;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& message) const { detail::fail(file_, line, "E1011", "malformed XML: " + message); }

  bool starts(std::string_view s) const { return text_.substr(position_, s.size()) == s; }

  std::size_t find(std::string_view s, std::size_t from) {
    const std::size_t at = text_.find(s, from);
    for (std::size_t i = from; i < (at == std::string_view::npos ? text_.size() : at); ++i) line_ += text_[i] == '\n';
    return at;
  }

  void skip_past(std::string_view s) {
    const std::size_t at = find(s, position_);
    if (at == std::string_view::npos) fail(line_, "'" + std::string(s) + "' is missing");
    position_ = at + s.size();
  }

  static bool is_name_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == ':' || c == '-' || c == '.';
  }

  std::string read_name() {
    const std::size_t begin = position_;
    while (position_ < text_.size() && is_name_char(text_[position_])) ++position_;
    if (position_ == begin) fail(line_, "expected a name, found " + detail::quoted_token(text_.substr(position_, 10)));
    return std::string(text_.substr(begin, position_ - begin));
  }

  void skip_space() {
    while (position_ < text_.size() && (text_[position_] == ' ' || text_[position_] == '\t' || text_[position_] == '\r' || text_[position_] == '\n'))
      line_ += text_[position_++] == '\n';
  }

  /// Reads attributes up to '>' or '/>'; true when the element closes itself.
  bool read_attributes(Xml_element& element) {
    for (;;) {
      skip_space();
      if (starts("/>")) return position_ += 2, true;
      if (starts(">")) return ++position_, false;
      if (position_ >= text_.size()) fail(line_, "the tag is not closed");
      const std::string name = read_name();
      skip_space();
      if (!starts("=")) fail(line_, "expected '=' after attribute " + name);
      ++position_;
      skip_space();
      if (position_ >= text_.size() || (text_[position_] != '"' && text_[position_] != '\'')) fail(line_, "expected a quoted value for " + name);
      const char quote = text_[position_++];
      const std::size_t end = find(std::string_view(&quote, 1), position_);
      if (end == std::string_view::npos) fail(line_, "the value of " + name + " is not closed");
      element.attributes[name] = std::string(text_.substr(position_, end - position_));
      position_ = end + 1;
    }
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t position_ = 0;
  int line_ = 1;
};

class Vtu_reader {
 public:
  Vtu_reader(std::string_view text, const std::string& file) : file_(file), elements_(Xml_scanner(text, file).elements()) {}

  Mesh read() {
    const Xml_element* root = find_path("VTKFile");
    if (!root || attribute(*root, "type") != "UnstructuredGrid")
      detail::fail(file_, root ? root->line : 1, "E1004", "not a VTK UnstructuredGrid file (<VTKFile type=\"UnstructuredGrid\">)");
    if (root->attributes.count("compressor")) detail::fail(file_, root->line, "E1005", "compressed VTU is not supported (ASCII data arrays are)");
    int pieces = 0;
    const Xml_element* piece = nullptr;
    for (const auto& e : elements_)
      if (e.path == "VTKFile/UnstructuredGrid/Piece") ++pieces, piece = &e;
    if (pieces != 1) detail::fail(file_, root->line, "E1005", std::to_string(pieces) + " pieces; metree reads exactly one");
    const std::uint64_t n = count_attribute(*piece, "NumberOfPoints");
    const std::uint64_t m = count_attribute(*piece, "NumberOfCells");

    Mesh mesh;
    const std::string base = "VTKFile/UnstructuredGrid/Piece/";
    const Xml_element& points = array(base + "Points/DataArray", {});
    auto scanner = values(points);
    for (std::uint64_t i = 0; i < n; ++i) {
      Rational_point p;
      for (auto& x : p) x = scanner.number("a point coordinate");
      mesh.points.push_back(p);
    }
    expect_end(scanner, points, "3 x NumberOfPoints coordinates");

    const Xml_element& connectivity_array = array(base + "Cells/DataArray", "connectivity");
    const std::vector<std::uint64_t> connectivity = integers(connectivity_array, std::nullopt);
    for (std::uint64_t v : connectivity)
      if (v >= n) detail::fail(file_, connectivity_array.line, "E1006", "the connectivity names point " + std::to_string(v) + " of " + std::to_string(n));
    const Xml_element& offsets_array = array(base + "Cells/DataArray", "offsets");
    const std::vector<std::uint64_t> offsets = integers(offsets_array, m);
    const Xml_element& types_array = array(base + "Cells/DataArray", "types");
    const std::vector<std::uint64_t> types = integers(types_array, m);
    std::uint64_t begin = 0;
    for (std::uint64_t c = 0; c < m; ++c) {
      const auto type = cell_type_of_vtk(static_cast<long>(types[c]));
      if (!type) detail::fail(file_, types_array.line, "E1007", "cell " + std::to_string(c) + " has VTK type " + std::to_string(types[c]) +
                                                           "; metree reads 10 (tetrahedron), 12 (hexahedron), 13 (wedge), 14 (pyramid)");
      if (offsets[c] < begin || offsets[c] - begin != vertex_count(*type) || offsets[c] > connectivity.size())
        detail::fail(file_, offsets_array.line, "E1009", "cell " + std::to_string(c) + ": its offset " + std::to_string(offsets[c]) +
                                                             " does not leave " + std::to_string(vertex_count(*type)) + " vertices for a " + to_string(*type));
      Cell cell{*type, {}, 0};
      const auto order = vtk_order(*type);
      for (std::size_t i = 0; i < vertex_count(*type); ++i) cell.vertices.push_back(static_cast<std::uint32_t>(connectivity[begin + order[i]]));
      mesh.cells.push_back(std::move(cell));
      begin = offsets[c];
    }
    if (begin != connectivity.size())
      detail::fail(file_, offsets_array.line, "E1009", "the connectivity holds " + std::to_string(connectivity.size()) + " entries, the offsets use " + std::to_string(begin));
    if (mesh.cells.empty()) detail::fail(file_, piece->line, "E1014", "the mesh has no cells");
    read_regions(mesh, base);
    return mesh;
  }

 private:
  void read_regions(Mesh& mesh, const std::string& base) {
    std::vector<std::int64_t> keys(mesh.cells.size(), 0);
    const Xml_element* regions = find_array(base + "CellData/DataArray", "region");
    if (regions) {
      auto scanner = values(*regions);
      for (auto& key : keys) key = scanner.integer("a region");
      expect_end(scanner, *regions, "NumberOfCells regions");
    }
    const Xml_element* names = find_array("VTKFile/UnstructuredGrid/FieldData/DataArray", "region_names");
    if (!names) {
      detail::Region_numbering numbering;
      for (std::int64_t key : keys) numbering.add(key);
      mesh.region_names = numbering.assign(mesh.cells, keys);
      return;
    }
    // Each name's bytes, then 0 (VTK's ASCII string arrays; metree writes them typed UInt8).
    std::string name;
    for (std::uint64_t byte : integers(*names, std::nullopt, 255)) {
      if (byte != 0) {
        name += static_cast<char>(byte);
        continue;
      }
      if (!detail::is_writable_name(name))
        detail::fail(file_, names->line, "E1012", "region name " + detail::quoted_token(name) + " is empty or holds a '\"' or a control character");
      mesh.region_names.push_back(name);
      name.clear();
    }
    if (!name.empty()) detail::fail(file_, names->line, "E1012", "region_names does not end with a 0 byte");
    for (std::size_t c = 0; c < keys.size(); ++c) {
      if (keys[c] < 0 || static_cast<std::uint64_t>(keys[c]) >= mesh.region_names.size())
        detail::fail(file_, regions->line, "E1006", "cell " + std::to_string(c) + " has region " + std::to_string(keys[c]) + " but region_names names " +
                                                        std::to_string(mesh.region_names.size()));
      mesh.cells[c].region = static_cast<std::uint32_t>(keys[c]);
    }
  }

  const Xml_element* find_path(std::string_view path) const {
    for (const auto& e : elements_)
      if (e.path == path) return &e;
    return nullptr;
  }

  static std::string attribute(const Xml_element& e, std::string_view name) {
    const auto it = e.attributes.find(name);
    return it == e.attributes.end() ? std::string() : it->second;
  }

  std::uint64_t count_attribute(const Xml_element& e, std::string_view name) const {
    std::uint64_t value = 0;
    if (!detail::parse_unsigned(attribute(e, name), value, 0xffffffffu))
      detail::fail(file_, e.line, "E1002", "<Piece> needs " + std::string(name) + " (an integer up to 2^32 - 1)");
    return value;
  }

  /// The data array at `path` named `name` (any name when empty); nullptr when absent.
  const Xml_element* find_array(const std::string& path, std::string_view name) const {
    for (const auto& e : elements_)
      if (e.path == path && (name.empty() || attribute(e, "Name") == name)) {
        const std::string format = attribute(e, "format");
        if (!format.empty() && format != "ascii")
          detail::fail(file_, e.line, "E1005", "data array in format " + detail::quoted_token(format) + " is not supported (ascii is)");
        return &e;
      }
    return nullptr;
  }

  const Xml_element& array(const std::string& path, std::string_view name) const {
    const Xml_element* e = find_array(path, name);
    if (!e) detail::fail(file_, 1, "E1012", "the file has no data array " + path + (name.empty() ? "" : " named " + std::string(name)));
    return *e;
  }

  detail::Token_scanner values(const Xml_element& e) const { return detail::Token_scanner(e.content, file_, false, e.content_line); }

  void expect_end(detail::Token_scanner& scanner, const Xml_element& e, const char* what) const {
    if (!scanner.at_end()) detail::fail(file_, e.line, "E1009", std::string("the data array holds more than ") + what);
  }

  /// All the array's unsigned integers up to `max`, exactly `count` of them when given.
  std::vector<std::uint64_t> integers(const Xml_element& e, std::optional<std::uint64_t> count, std::uint64_t max = 0xffffffffu) const {
    auto scanner = values(e);
    std::vector<std::uint64_t> result;
    while (!scanner.at_end()) {
      if (count && result.size() == *count) detail::fail(file_, e.line, "E1009", "the data array holds more than " + std::to_string(*count) + " values");
      const std::uint64_t value = scanner.unsigned_integer("an array value", max);
      result.push_back(value);
    }
    if (count && result.size() != *count)
      detail::fail(file_, e.line, "E1009", "the data array holds " + std::to_string(result.size()) + " values, expected " + std::to_string(*count));
    return result;
  }

  std::string file_;
  std::vector<Xml_element> elements_;
};

}  // namespace

Mesh read_vtu(std::string_view text, const std::string& file) { return Vtu_reader(text, file).read(); }

}  // namespace metree::io
