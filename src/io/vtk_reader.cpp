// VTK legacy .vtk reader, UNSTRUCTURED_GRID, ASCII and BINARY (docs/formats.md, "Reading VTK legacy").
// The keywords are text in both; a BINARY file's numbers follow their keyword's line as big-endian
// values, then a newline. Both cell layouts are read: VTK 5.1's OFFSETS and CONNECTIVITY arrays, and the
// older CELLS list of (count, vertices...).
#include <limits>
#include <optional>

#include "binary.hpp"
#include "metree/io.hpp"
#include "text.hpp"
#include "vtk_order.hpp"

namespace metree::io {
namespace {

using detail::Token_scanner;

using detail::max_count;

/// A legacy data type's width, and whether it holds integers; nullopt for those metree does not read.
struct Legacy_type {
  std::size_t width;
  bool integral;
  bool is_signed;
};

std::optional<Legacy_type> legacy_type(std::string_view name) {
  if (name == "unsigned_char" || name == "vtktypeuint8") return Legacy_type{1, true, false};
  if (name == "char" || name == "signed_char" || name == "vtktypeint8") return Legacy_type{1, true, true};
  if (name == "unsigned_short" || name == "vtktypeuint16") return Legacy_type{2, true, false};
  if (name == "short" || name == "vtktypeint16") return Legacy_type{2, true, true};
  if (name == "unsigned_int" || name == "vtktypeuint32") return Legacy_type{4, true, false};
  if (name == "int" || name == "vtktypeint32") return Legacy_type{4, true, true};
  if (name == "unsigned_long" || name == "vtktypeuint64") return Legacy_type{8, true, false};
  if (name == "long" || name == "vtktypeint64" || name == "vtkIdType") return Legacy_type{8, true, true};
  if (name == "float") return Legacy_type{4, false, true};
  if (name == "double") return Legacy_type{8, false, true};
  return std::nullopt;
}

class Vtk_reader {
 public:
  Vtk_reader(std::string_view text, const std::string& file) : text_(text), in_(text, file) {}

  Mesh read() {
    read_header();
    bool have_points = false, have_cells = false, have_types = false;
    std::uint64_t file_cells = 0;
    while (!in_.at_end()) {
      const std::string_view keyword = in_.next("a keyword");
      if (keyword == "POINTS") read_points(), have_points = true;
      else if (keyword == "CELLS") read_cells(), have_cells = true;
      else if (keyword == "CELL_TYPES") file_cells = read_cell_types(), have_types = true;
      else if (keyword == "CELL_DATA") read_attributes(in_.unsigned_integer("the number of cells", max_count), true);
      else if (keyword == "POINT_DATA") read_attributes(in_.unsigned_integer("the number of points", max_count), false);
      else if (keyword == "FIELD") dataset_field_ = true, read_field(false), dataset_field_ = false;
      else if (keyword == "METADATA") skip_metadata();
      else in_.fail("E1004", "expected POINTS, CELLS, CELL_TYPES, CELL_DATA, POINT_DATA or FIELD, found " + detail::quoted_token(keyword));
    }
    if (!have_points || !have_cells || !have_types)
      detail::fail(in_.file(), in_.line(), "E1004", "an unstructured grid needs POINTS, CELLS and CELL_TYPES");
    if (cells_.ends.size() != file_cells)
      detail::fail(in_.file(), cells_.types_line, "E1009", "CELL_TYPES gives " + std::to_string(file_cells) + " types for " + std::to_string(cells_.ends.size()) + " cells");
    const std::vector<std::size_t> kept = append_vtk_cells(mesh_, cells_, in_.file());
    if (mesh_.cells.empty()) detail::fail(in_.file(), cells_.types_line, "E1014", "the mesh has no cells of VTK types 10, 12, 13, 14");
    std::vector<std::int64_t> keys(kept.size(), 0);
    if (!region_keys_.empty()) {
      if (region_keys_.size() != file_cells)
        detail::fail(in_.file(), region_line_, "E1009", "the region array has " + std::to_string(region_keys_.size()) + " values for " + std::to_string(file_cells) + " cells");
      for (std::size_t c = 0; c < kept.size(); ++c) keys[c] = region_keys_[kept[c]];
    }
    // Names as in VTU: the dataset's field data region_names, with the cell data `region` (or none).
    if (names_line_ != 0 && (region_keys_.empty() || region_rank_ == 0))
      assign_named_regions(mesh_, keys, region_names_, in_.file(), names_line_, region_keys_.empty() ? names_line_ : region_line_);
    else
      mesh_.region_names = detail::Region_numbering::assign_unnamed(mesh_.cells, keys);
    return std::move(mesh_);
  }

 private:
  void read_header() {
    const std::size_t first_end = text_.find('\n');
    const std::string_view first = text_.substr(0, first_end);
    if (first.substr(0, 22) != "# vtk DataFile Version")
      detail::fail(in_.file(), 1, "E1004", "a legacy VTK file starts with '# vtk DataFile Version', found " + detail::quoted_token(first));
    const std::size_t second_end = first_end == std::string_view::npos ? first_end : text_.find('\n', first_end + 1);
    if (second_end == std::string_view::npos) detail::fail(in_.file(), 2, "E1002", "unexpected end of file: expected the title line");
    in_.seek(second_end + 1);  // the title is any text
    const std::string_view encoding = in_.next("ASCII or BINARY");
    if (encoding != "ASCII" && encoding != "BINARY") in_.fail("E1004", "expected ASCII or BINARY, found " + detail::quoted_token(encoding));
    binary_ = encoding == "BINARY";
    in_.expect("DATASET");
    const std::string_view dataset = in_.next("the dataset type");
    if (dataset != "UNSTRUCTURED_GRID")
      in_.fail("E1004", "the dataset is " + detail::quoted_token(dataset) + "; metree reads UNSTRUCTURED_GRID");
  }

  Legacy_type read_type() {
    const std::string_view name = in_.next("a data type");
    const auto type = legacy_type(name);
    if (!type) in_.fail("E1046", "data type " + detail::quoted_token(name) + " is not read (char to unsigned_long, vtktypeint8 to vtktypeuint64, float, double are)");
    return *type;
  }

  /// `n` values of `width` bytes each following the current line, read by `ascii` or `binary`.
  template <class Value, class Read_ascii, class Read_binary>
  std::vector<Value> values(std::uint64_t n, std::size_t width, Read_ascii ascii, Read_binary binary) {
    std::vector<Value> result;
    if (!binary_) {
      // A value takes two characters at least: a count read from the file allocates no more than that.
      result.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(n, (text_.size() - in_.offset()) / 2 + 1)));
      for (std::uint64_t i = 0; i < n; ++i) result.push_back(ascii());
      return result;
    }
    const std::size_t begin = in_.start_of_next_line();
    detail::Byte_cursor cursor(text_.substr(begin), in_.file(), detail::host_is_little_endian(), begin);
    result.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(n, cursor.remaining() / width)));
    for (std::uint64_t i = 0; i < n; ++i) result.push_back(binary(cursor));
    in_.seek(cursor.file_offset());
    return result;
  }

  std::vector<Rational> reals(std::uint64_t n, Legacy_type type) {
    return values<Rational>(
        n, type.width, [&] { return in_.number("a coordinate"); },
        [&](detail::Byte_cursor& c) {
          if (type.integral) return Rational(binary_integer(c, type));
          return type.width == 4 ? c.exact_float("a coordinate") : c.exact_double("a coordinate");
        });
  }

  static std::int64_t binary_integer(detail::Byte_cursor& c, Legacy_type type) {
    const std::optional<std::int64_t> v = c.read_integer(type.width, type.is_signed, "an integer");
    if (!v) c.fail("E1009", "an unsigned integer beyond 2^63");
    return *v;
  }

  std::vector<std::int64_t> integers(std::uint64_t n, Legacy_type type) {
    if (!type.integral) in_.fail("E1046", "this array must hold integers, its type is not an integer type");
    return values<std::int64_t>(n, type.width, [&] { return in_.integer("an integer"); }, [&](detail::Byte_cursor& c) { return binary_integer(c, type); });
  }

  void read_points() {
    const std::uint64_t n = in_.unsigned_integer("the number of points", max_count);
    const Legacy_type type = read_type();
    const std::vector<Rational> coordinates = reals(3 * n, type);
    mesh_.points.resize(n);
    for (std::uint64_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) mesh_.points[i][k] = coordinates[3 * i + k];
  }

  void read_cells() {
    const std::uint64_t first = in_.unsigned_integer("the number of cells (or offsets)", max_count);
    const std::uint64_t second = in_.unsigned_integer("the size of the cell list (or connectivity)", max_count);
    const std::size_t after = in_.offset();
    if (!in_.at_end() && in_.next("OFFSETS or the cell list") == "OFFSETS") {
      // VTK 5.1: `first` offsets starting at 0, then `second` vertex indices.
      cells_.ends_line = in_.line();
      std::vector<std::int64_t> offsets = integers(first, read_type());
      in_.expect("CONNECTIVITY");
      cells_.connectivity_line = in_.line();
      cells_.connectivity = integers(second, read_type());
      if (offsets.empty() || offsets.front() != 0) in_.fail("E1009", "the OFFSETS must start with 0");
      cells_.ends.assign(offsets.begin() + 1, offsets.end());
      return;
    }
    // The older layout: `first` cells, each its vertex count and its vertices, `second` ints in all.
    in_ = Token_scanner(text_, in_.file());
    in_.seek(after);
    cells_.ends_line = cells_.connectivity_line = in_.line();
    const std::vector<std::int64_t> list = integers(second, Legacy_type{4, true, true});
    for (std::size_t i = 0; i < list.size();) {
      if (list[i] < 0 || static_cast<std::uint64_t>(list[i]) >= list.size() - i)
        in_.fail("E1009", "cell " + std::to_string(cells_.ends.size()) + " of the CELLS list has " + std::to_string(list[i]) + " vertices, more than the list holds");
      cells_.connectivity.insert(cells_.connectivity.end(), list.begin() + static_cast<std::ptrdiff_t>(i) + 1,
                                 list.begin() + static_cast<std::ptrdiff_t>(i) + 1 + list[i]);
      cells_.ends.push_back(static_cast<std::int64_t>(cells_.connectivity.size()));
      i += static_cast<std::size_t>(list[i]) + 1;
    }
    if (cells_.ends.size() != first)
      in_.fail("E1009", "CELLS declares " + std::to_string(first) + " cells, its list holds " + std::to_string(cells_.ends.size()));
  }

  std::uint64_t read_cell_types() {
    const std::uint64_t n = in_.unsigned_integer("the number of cell types", max_count);
    cells_.types_line = in_.line();
    cells_.types = integers(n, Legacy_type{4, true, true});
    return n;
  }

  /// One array of `n` tuples of `components`; kept when it is the cells' region array.
  void read_array(std::string_view name, std::uint64_t components, std::uint64_t n, Legacy_type type, bool cell_data) {
    const int line = in_.line();
    if (components == 0 || components > 9) in_.fail("E1009", "array " + detail::quoted_token(name) + " has " + std::to_string(components) + " components (1 to 9 are read)");
    if (dataset_field_ && name == "region_names" && components == 1 && type.integral) {
      region_names_ = integers(n, type);
      names_line_ = line;
      return;
    }
    const bool region = cell_data && components == 1 && type.integral && is_region_array(name);
    if (region) {
      region_keys_ = integers(n, type);
      region_line_ = line;
      region_rank_ = rank(name);
      return;
    }
    if (type.integral) integers(n * components, type);
    else reals(n * components, type);
  }

  static bool is_region_array(std::string_view name) { return rank(name) < std::size(detail::region_array_names); }
  static std::size_t rank(std::string_view name) {
    std::size_t r = 0;
    while (r < std::size(detail::region_array_names) && name != detail::region_array_names[r]) ++r;
    return r;
  }
  bool better_region(std::string_view name) const { return region_keys_.empty() || rank(name) < region_rank_; }

  void read_field(bool cell_data, std::uint64_t expected_tuples = 0) {
    in_.next("the field's name");
    const std::uint64_t arrays = in_.unsigned_integer("the number of field arrays", 1024);
    for (std::uint64_t a = 0; a < arrays; ++a) {
      std::string name(in_.next("an array name"));
      const std::uint64_t components = in_.unsigned_integer("the number of components", max_count);
      const std::uint64_t tuples = in_.unsigned_integer("the number of tuples", max_count);
      const Legacy_type type = read_type();
      if (cell_data && tuples != expected_tuples) in_.fail("E1009", "cell array " + detail::quoted_token(name) + " has " + std::to_string(tuples) + " tuples, CELL_DATA " + std::to_string(expected_tuples));
      read_array(dataset_field_ || better_region(name) ? name : std::string_view(), components, tuples, type, cell_data);
      skip_array_metadata();
    }
  }

  /// SCALARS, VECTORS, NORMALS, TENSORS and FIELD sections of CELL_DATA or POINT_DATA with `n` tuples.
  void read_attributes(std::uint64_t n, bool cell_data) {
    while (!in_.at_end()) {
      const std::size_t before = in_.offset();
      const std::string_view keyword = in_.next("an attribute keyword");
      if (keyword == "SCALARS") {
        std::string name(in_.next("the scalars' name"));
        const Legacy_type type = read_type();
        std::uint64_t components = 1;
        // An optional component count, then an optional LOOKUP_TABLE line.
        Token_scanner look = in_;
        if (!look.at_end() && look.peek_line() == in_.line()) components = in_.unsigned_integer("the number of components", 4);
        look = in_;
        if (!look.at_end() && look.next("LOOKUP_TABLE") == "LOOKUP_TABLE") in_.next("LOOKUP_TABLE"), in_.next("the lookup table's name");
        read_array(better_region(name) ? name : std::string_view(), components, n, type, cell_data);
      } else if (keyword == "VECTORS" || keyword == "NORMALS") {
        in_.next("the array's name");
        read_array({}, 3, n, read_type(), cell_data);
      } else if (keyword == "TENSORS") {
        in_.next("the array's name");
        read_array({}, 9, n, read_type(), cell_data);
      } else if (keyword == "FIELD") {
        read_field(cell_data, n);
      } else if (keyword == "METADATA") {
        skip_metadata();
      } else if (keyword == "CELL_DATA" || keyword == "POINT_DATA" || keyword == "POINTS" || keyword == "CELLS" || keyword == "CELL_TYPES") {
        in_ = rewound(before);
        return;
      } else {
        in_.fail("E1005", "attribute " + detail::quoted_token(keyword) + " is not read (SCALARS, VECTORS, NORMALS, TENSORS and FIELD are)");
      }
      skip_array_metadata();
    }
  }

  /// VTK 9 may follow an array with METADATA lines, ended by an empty line.
  void skip_array_metadata() {
    Token_scanner look = in_;
    if (!look.at_end() && look.next("METADATA") == "METADATA") in_.next("METADATA"), skip_metadata();
  }

  void skip_metadata() {
    std::size_t at = in_.start_of_next_line();
    while (at < text_.size()) {
      const std::size_t end = text_.find('\n', at);
      std::string_view line = text_.substr(at, end == std::string_view::npos ? std::string_view::npos : end - at);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      at = end == std::string_view::npos ? text_.size() : end + 1;
      if (line.find_first_not_of(" \t") == std::string_view::npos) break;
    }
    in_.seek(at);
  }

  Token_scanner rewound(std::size_t offset) const {
    Token_scanner scanner(text_, in_.file());
    scanner.seek(offset);
    return scanner;
  }

  std::string_view text_;
  Token_scanner in_;
  bool binary_ = false;
  Mesh mesh_;
  Vtk_cells cells_;
  std::vector<std::int64_t> region_keys_;
  int region_line_ = 0;
  std::vector<std::int64_t> region_names_;  // the dataset's field data region_names, bytes
  int names_line_ = 0;
  bool dataset_field_ = false;  // reading the dataset's FIELD, not point or cell data
  std::size_t region_rank_ = 0;
};

}  // namespace

Mesh read_vtk(std::string_view text, const std::string& file) { return Vtk_reader(text, file).read(); }

}  // namespace metree::io
