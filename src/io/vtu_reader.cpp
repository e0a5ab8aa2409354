// VTK XML UnstructuredGrid reader (docs/formats.md, "Reading VTU"). A small XML scanner is enough: VTK
// files are elements, attributes and data (vtu_arrays.hpp decodes it), and a raw <AppendedData> payload
// that the scanner does not enter.
#include <limits>
#include <map>
#include <optional>

#include "binary.hpp"
#include "metree/io.hpp"
#include "text.hpp"
#include "vtk_order.hpp"
#include "vtu_arrays.hpp"

namespace metree::io {
namespace {


struct Xml_element {
  std::string path;  // names from the root, joined by '/'
  std::map<std::string, std::string, std::less<>> attributes;
  std::string_view content;  // the text up to the next tag
  std::size_t content_offset = 0;  // where the content starts in the file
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
        element.content_offset = position_;
        if (!closed) {  // a self-closing element has no content
          const std::size_t end = text_.find('<', position_);
          element.content = text_.substr(position_, (end == std::string_view::npos ? text_.size() : end) - position_);
          stack.push_back(name);
        }
        result.push_back(std::move(element));
        // Raw appended data may hold any byte, '<' too: the reader cuts it out (its end is the last
        // </AppendedData>), and nothing after it is XML that matters.
        if (name == "AppendedData" && !closed) return result;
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
  Vtu_reader(std::string_view text, const std::string& file) : text_(text), file_(file), elements_(Xml_scanner(text, file).elements()) {}

  Mesh read() {
    const Xml_element* root = find_path("VTKFile");
    if (!root || attribute(*root, "type") != "UnstructuredGrid")
      detail::fail(file_, root ? root->line : 1, "E1004", "not a VTK UnstructuredGrid file (<VTKFile type=\"UnstructuredGrid\">)");
    read_encoding(*root);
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
    const std::vector<Rational> coordinates = detail::exact_values(data_array(points), encoding_, 3 * n, file_);
    mesh.points.resize(n);
    for (std::uint64_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) mesh.points[i][k] = coordinates[3 * i + k];

    const Xml_element& offsets_array = array(base + "Cells/DataArray", "offsets");
    const Xml_element& types_array = array(base + "Cells/DataArray", "types");
    const Xml_element& connectivity_array = array(base + "Cells/DataArray", "connectivity");
    Vtk_cells cells{integers(connectivity_array, std::nullopt, max_index), integers(offsets_array, m, max_index), integers(types_array, m, 255),
                    connectivity_array.line, offsets_array.line, types_array.line};
    const std::vector<std::size_t> kept = append_vtk_cells(mesh, cells, file_);
    if (mesh.cells.empty()) detail::fail(file_, piece->line, "E1014", "the mesh has no cells");
    read_regions(mesh, base, kept, m);
    return mesh;
  }

 private:
  /// Regions from the cell data `region` (indices into `region_names` when the file has them), or else
  /// from the cell data other tools write: gmsh:physical, medit:ref, CellEntityIds.
  void read_regions(Mesh& mesh, const std::string& base, const std::vector<std::size_t>& kept, std::uint64_t file_cells) {
    std::vector<std::int64_t> keys(mesh.cells.size(), 0);
    const Xml_element* regions = nullptr;
    for (const char* name : detail::region_array_names)
      if (!regions) regions = find_array(base + "CellData/DataArray", name);
    if (regions) {
      const std::vector<std::int64_t> all = detail::integer_values(data_array(*regions), encoding_, file_cells, std::numeric_limits<std::int64_t>::min(),
                                                                   std::numeric_limits<std::int64_t>::max(), file_);
      for (std::size_t c = 0; c < kept.size(); ++c) keys[c] = all[kept[c]];
    }
    const Xml_element* names = find_array("VTKFile/UnstructuredGrid/FieldData/DataArray", "region_names");
    if (!names || (regions && attribute(*regions, "Name") != "region")) {
      mesh.region_names = detail::Region_numbering::assign_unnamed(mesh.cells, keys);
      return;
    }
    assign_named_regions(mesh, keys, integers(*names, std::nullopt, 255), file_, names->line, regions ? regions->line : names->line);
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
    if (!detail::parse_unsigned(attribute(e, name), value, detail::max_count))
      detail::fail(file_, e.line, "E1002", "<Piece> needs " + std::string(name) + " (an integer up to 2^32 - 1)");
    return value;
  }

  /// The data array at `path` named `name` (any name when empty); nullptr when absent.
  const Xml_element* find_array(const std::string& path, std::string_view name) const {
    for (const auto& e : elements_)
      if (e.path == path && (name.empty() || attribute(e, "Name") == name)) {
        const std::string format = attribute(e, "format");
        if (!format.empty() && format != "ascii" && format != "binary" && format != "appended")
          detail::fail(file_, e.line, "E1005", "data array in format " + detail::quoted_token(format) + " (VTK writes ascii, binary and appended)");
        return &e;
      }
    return nullptr;
  }

  const Xml_element& array(const std::string& path, std::string_view name) const {
    const Xml_element* e = find_array(path, name);
    if (!e) detail::fail(file_, 1, "E1012", "the file has no data array " + path + (name.empty() ? "" : " named " + std::string(name)));
    return *e;
  }

  detail::Vtu_array data_array(const Xml_element& e) const {
    detail::Vtu_array a{attribute(e, "format"), attribute(e, "type"), e.content, std::nullopt, attribute(e, "Name"), e.line, e.content_line};
    if (a.name.empty()) {  // Points/DataArray
      a.name = e.path.substr(0, e.path.rfind('/'));
      a.name = a.name.substr(a.name.rfind('/') + 1);
    }
    if (a.format == "appended") {
      std::uint64_t offset = 0;
      if (!detail::parse_unsigned(attribute(e, "offset"), offset)) detail::fail(file_, e.line, "E1012", "appended data array " + a.name + " needs an offset");
      a.offset = offset;
    }
    return a;
  }

  /// All the array's integers in [0, max], exactly `count` of them when given.
  std::vector<std::int64_t> integers(const Xml_element& e, std::optional<std::uint64_t> count, std::int64_t max) const {
    return detail::integer_values(data_array(e), encoding_, count, 0, max, file_);
  }

  /// The <VTKFile> attributes that say how binary data is laid out, and the <AppendedData> payload.
  void read_encoding(const Xml_element& root) {
    const std::string order = attribute(root, "byte_order");
    if (!order.empty() && order != "LittleEndian" && order != "BigEndian")
      detail::fail(file_, root.line, "E1005", "byte_order " + detail::quoted_token(order) + " (LittleEndian or BigEndian)");
    encoding_.swap = (order == "BigEndian") == detail::host_is_little_endian();
    const std::string header = attribute(root, "header_type");
    if (!header.empty() && header != "UInt32" && header != "UInt64")
      detail::fail(file_, root.line, "E1005", "header_type " + detail::quoted_token(header) + " (UInt32 or UInt64)");
    encoding_.header_width = header == "UInt64" ? 8 : 4;
    const std::string compressor = attribute(root, "compressor");
    if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
      detail::fail(file_, root.line, "E1005", "compressor " + detail::quoted_token(compressor) + " is not supported (vtkZLibDataCompressor is)");
    encoding_.zlib = !compressor.empty();
    const Xml_element* appended = find_path("VTKFile/AppendedData");
    if (!appended) return;
    const std::string encoding = attribute(*appended, "encoding");
    if (encoding != "raw" && encoding != "base64")
      detail::fail(file_, appended->line, "E1005", "<AppendedData> encoding " + detail::quoted_token(encoding) + " (raw or base64)");
    encoding_.appended_base64 = encoding == "base64";
    encoding_.appended_line = appended->line;
    const std::size_t underscore = text_.find('_', appended->content_offset);
    const std::size_t end = text_.rfind("</AppendedData>");
    if (underscore == std::string_view::npos || end == std::string_view::npos || end < underscore)
      detail::fail(file_, appended->line, "E1011", "malformed XML: <AppendedData> needs '_' before its data and a closing </AppendedData>");
    encoding_.appended = text_.substr(underscore + 1, end - underscore - 1);
    encoding_.appended_offset = underscore + 1;
  }

  static constexpr std::int64_t max_index = 0xffffffffu;

  std::string_view text_;
  std::string file_;
  std::vector<Xml_element> elements_;
  detail::Vtu_encoding encoding_;
};

}  // namespace

Mesh read_vtu(std::string_view text, const std::string& file) { return Vtu_reader(text, file).read(); }

}  // namespace metree::io
