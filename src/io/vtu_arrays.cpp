#include "vtu_arrays.hpp"

#include <cmath>
#include <functional>
#include <limits>

#include "binary.hpp"
#include "text.hpp"

namespace metree::io::detail {

std::optional<Vtk_scalar> vtk_scalar(std::string_view name) {
  static const std::pair<std::string_view, Vtk_scalar> names[] = {
      {"Int8", Vtk_scalar::int8},     {"UInt8", Vtk_scalar::uint8},     {"Int16", Vtk_scalar::int16},     {"UInt16", Vtk_scalar::uint16},
      {"Int32", Vtk_scalar::int32},   {"UInt32", Vtk_scalar::uint32},   {"Int64", Vtk_scalar::int64},     {"UInt64", Vtk_scalar::uint64},
      {"Float32", Vtk_scalar::float32}, {"Float64", Vtk_scalar::float64}};
  for (const auto& [n, type] : names)
    if (n == name) return type;
  return std::nullopt;
}

std::size_t size_of(Vtk_scalar type) {
  switch (type) {
    case Vtk_scalar::int8: case Vtk_scalar::uint8: return 1;
    case Vtk_scalar::int16: case Vtk_scalar::uint16: return 2;
    case Vtk_scalar::int32: case Vtk_scalar::uint32: case Vtk_scalar::float32: return 4;
    default: return 8;
  }
}

bool is_integral(Vtk_scalar type) { return type != Vtk_scalar::float32 && type != Vtk_scalar::float64; }

namespace {

using Take = std::function<std::string(std::size_t, const char*)>;

std::uint64_t header_field(const Take& take, const Vtu_encoding& encoding, const std::string& file, const char* what) {
  const std::string bytes = take(encoding.header_width, what);
  Byte_cursor cursor(bytes, file, encoding.swap);
  return cursor.read_unsigned(encoding.header_width, what);
}

/// The array's bytes after its header: one size and the data, or the zlib blocks inflated.
std::string payload(const Take& take, const Vtu_encoding& encoding, const Vtu_array& array, const std::string& file) {
  const std::string where = "data array " + array.name;
  if (!encoding.zlib) {
    const std::uint64_t size = header_field(take, encoding, file, "the data array's byte count");
    return take(static_cast<std::size_t>(std::min<std::uint64_t>(size, std::numeric_limits<std::size_t>::max())), "the data array");
  }
  const std::uint64_t blocks = header_field(take, encoding, file, "the number of compressed blocks");
  const std::uint64_t block_size = header_field(take, encoding, file, "the block size");
  const std::uint64_t last_size = header_field(take, encoding, file, "the last block's size");
  if (last_size > block_size)
    fail(file, array.line, "E1042", where + ": a compression header of " + std::to_string(blocks) + " blocks of " + std::to_string(block_size) +
                                        " bytes, the last " + std::to_string(last_size) + ", is not one VTK writes");
  // One size per block follows: a block count the data cannot hold fails when the data ends (no
  // allocation by a count read from the file).
  std::vector<std::uint64_t> compressed;
  std::uint64_t total_compressed = 0, total = 0;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    compressed.push_back(header_field(take, encoding, file, "a compressed block size"));
    total_compressed += compressed[b];
    total += b + 1 == blocks && last_size != 0 ? last_size : block_size;
    if (total_compressed > (std::uint64_t{1} << 62) || total > (std::uint64_t{1} << 62))
      fail(file, array.line, "E1042", where + ": its compression header declares more than 2^62 bytes");
  }
  if (total > zlib_max_ratio * total_compressed + 64)
    fail(file, array.line, "E1042", where + ": its header declares " + std::to_string(total) + " bytes inflated from " + std::to_string(total_compressed) +
                                        ", more than zlib can give");
  std::string bytes;  // not reserved: `total` is the file's claim, the blocks are the evidence
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t size = b + 1 == blocks && last_size != 0 ? last_size : block_size;
    bytes += inflate_zlib(take(static_cast<std::size_t>(compressed[b]), "a compressed block"), static_cast<std::size_t>(size), file, array.line,
                          where + ", block " + std::to_string(b + 1) + " of " + std::to_string(blocks));
  }
  return bytes;
}

/// The decoded bytes of a binary or appended array.
std::string array_bytes(const Vtu_array& array, const Vtu_encoding& encoding, const std::string& file) {
  if (array.format == "binary") {
    Base64_reader reader(array.content, file, array.line);
    return payload([&](std::size_t n, const char* what) { return reader.take(n, what); }, encoding, array, file);
  }
  if (!array.offset) fail(file, array.line, "E1012", "appended data array " + array.name + " has no offset attribute");
  if (encoding.appended_line == 0) fail(file, array.line, "E1012", "data array " + array.name + " is appended but the file has no <AppendedData>");
  if (*array.offset > encoding.appended.size())
    fail(file, array.line, "E1041", "data array " + array.name + " starts at offset " + std::to_string(*array.offset) + " of <AppendedData>, which holds " +
                                        std::to_string(encoding.appended.size()) + " bytes");
  const std::string_view slice = encoding.appended.substr(static_cast<std::size_t>(*array.offset));
  if (encoding.appended_base64) {
    Base64_reader reader(slice, file, encoding.appended_line);
    return payload([&](std::size_t n, const char* what) { return reader.take(n, what); }, encoding, array, file);
  }
  Byte_cursor cursor(slice, file, false, encoding.appended_offset + static_cast<std::size_t>(*array.offset));
  return payload([&](std::size_t n, const char* what) { return std::string(cursor.bytes(n, what)); }, encoding, array, file);
}

Vtk_scalar binary_type(const Vtu_array& array, const std::string& file) {
  const auto type = vtk_scalar(array.type_name);
  if (!type)
    fail(file, array.line, "E1046", "data array " + array.name + " has type " + quoted_token(array.type_name) +
                                        "; metree reads Int8 to UInt64, Float32 and Float64");
  return *type;
}

/// Checks that the bytes hold `count` values of `type` (all whole values when `count` is empty).
std::size_t value_count(const std::string& bytes, Vtk_scalar type, std::optional<std::uint64_t> count, const Vtu_array& array, const std::string& file) {
  const std::size_t size = size_of(type);
  if (bytes.size() % size != 0 || (count && bytes.size() / size != *count))
    fail(file, array.line, "E1042", "data array " + array.name + ": its header declares " + std::to_string(bytes.size()) + " bytes, " +
                                        (count ? "the array needs " + std::to_string(*count * size) + " (" + std::to_string(*count) + " values of " +
                                                     std::to_string(size) + " bytes)"
                                               : "not a whole number of " + std::to_string(size) + "-byte values"));
  return bytes.size() / size;
}

bool is_ascii(const Vtu_array& array) { return array.format == "ascii" || array.format.empty(); }

/// The tokens of an ASCII array, each taken by `read(scanner)`; at most `count` of them.
template <class Read>
void for_each_ascii_value(const Vtu_array& array, std::optional<std::uint64_t> count, const std::string& file, Read read) {
  Token_scanner scanner(array.content, file, false, array.content_line);
  for (std::uint64_t n = 0; !scanner.at_end(); ++n) {
    if (count && n == *count) fail(file, array.line, "E1009", "data array " + array.name + " holds more than " + std::to_string(*count) + " values");
    read(scanner);
  }
}

void expect_count(std::size_t held, std::optional<std::uint64_t> count, const Vtu_array& array, const std::string& file) {
  if (count && held != *count)
    fail(file, array.line, "E1009", "data array " + array.name + " holds " + std::to_string(held) + " values, expected " + std::to_string(*count));
}

}  // namespace

std::vector<Rational> exact_values(const Vtu_array& array, const Vtu_encoding& encoding, std::optional<std::uint64_t> count, const std::string& file) {
  std::vector<Rational> values;
  if (is_ascii(array)) {
    for_each_ascii_value(array, count, file, [&](Token_scanner& scanner) { values.push_back(scanner.number("a value")); });
  } else {
    const Vtk_scalar type = binary_type(array, file);
    if (is_integral(type)) {
      const auto v = integer_values(array, encoding, count, std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max(), file);
      return {v.begin(), v.end()};
    }
    const std::string bytes = array_bytes(array, encoding, file);
    const std::size_t n = value_count(bytes, type, count, array, file);
    Byte_cursor cursor(bytes, file, encoding.swap);
    values.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      // Offsets into decoded (base64, inflated) bytes mean nothing in the file: the array and the value's
      // index say where.
      const double value = type == Vtk_scalar::float32 ? double{cursor.read<float>("a value")} : cursor.read<double>("a value");
      if (!std::isfinite(value))
        fail(file, array.line, "E1045", "data array " + array.name + ": value " + std::to_string(i) + " is not a finite number (NaN or infinity)");
      values.emplace_back(value);
    }
  }
  expect_count(values.size(), count, array, file);
  return values;
}

std::vector<std::int64_t> integer_values(const Vtu_array& array, const Vtu_encoding& encoding, std::optional<std::uint64_t> count, std::int64_t min,
                                         std::int64_t max, const std::string& file) {
  std::vector<std::int64_t> values;
  auto check = [&](std::int64_t v, bool in_range) {
    if (!in_range || v < min || v > max)
      fail(file, array.line, "E1009", "data array " + array.name + " holds the value " + (in_range ? std::to_string(v) : std::string("beyond 2^63")) +
                                          ", outside [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    values.push_back(v);
  };
  if (is_ascii(array)) {
    for_each_ascii_value(array, count, file, [&](Token_scanner& scanner) { check(scanner.integer("an integer"), true); });
  } else {
    const Vtk_scalar type = binary_type(array, file);
    if (!is_integral(type)) fail(file, array.line, "E1046", "data array " + array.name + " must hold integers, its type is " + array.type_name);
    const std::string bytes = array_bytes(array, encoding, file);
    const std::size_t n = value_count(bytes, type, count, array, file);
    Byte_cursor cursor(bytes, file, encoding.swap);
    values.reserve(n);
    const bool is_signed = type == Vtk_scalar::int8 || type == Vtk_scalar::int16 || type == Vtk_scalar::int32 || type == Vtk_scalar::int64;
    for (std::size_t i = 0; i < n; ++i) {
      const std::optional<std::int64_t> v = cursor.read_integer(size_of(type), is_signed, "a value");
      check(v.value_or(0), v.has_value());
    }
  }
  expect_count(values.size(), count, array, file);
  return values;
}

}  // namespace metree::io::detail
