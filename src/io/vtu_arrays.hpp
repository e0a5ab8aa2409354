#pragma once
// The values of a VTU data array in every encoding VTK writes (docs/formats.md, "Reading VTU"): ASCII
// text, inline base64 ("binary"), or a slice of <AppendedData>, raw or base64; each binary array starts
// with a header of UInt32 or UInt64 fields, and with zlib compression it is a sequence of blocks.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "metree/kernel/number.hpp"

namespace metree::io::detail {

/// How the file encodes its binary arrays: the <VTKFile> attributes and the <AppendedData> payload.
struct Vtu_encoding {
  bool swap = false;              ///< byte_order differs from this machine's
  std::size_t header_width = 4;   ///< header_type UInt32 (4) or UInt64 (8)
  bool zlib = false;              ///< compressor vtkZLibDataCompressor
  std::string_view appended;      ///< the bytes after <AppendedData>'s '_' (empty without it)
  std::size_t appended_offset = 0;  ///< the file offset of appended[0]
  bool appended_base64 = false;   ///< encoding="base64" rather than "raw"
  int appended_line = 0;
};

/// A VTK scalar type by its name in the `type` attribute.
enum class Vtk_scalar { int8, uint8, int16, uint16, int32, uint32, int64, uint64, float32, float64 };
std::optional<Vtk_scalar> vtk_scalar(std::string_view name);
std::size_t size_of(Vtk_scalar type);
bool is_integral(Vtk_scalar type);

/// One data array as the reader found it.
struct Vtu_array {
  std::string format;                ///< "ascii", "binary" or "appended"
  std::string type_name;             ///< the `type` attribute
  std::string_view content;          ///< the element's text (ascii, binary)
  std::optional<std::uint64_t> offset;  ///< the `offset` attribute (appended)
  std::string name;                  ///< for messages
  int line = 0;                      ///< of the <DataArray> tag
  int content_line = 0;              ///< where its text starts
};

/// The array's `count` values as exact numbers (a binary double or float is its exact rational; ascii
/// text is read as exact decimals). `count` empty: as many as there are.
std::vector<Rational> exact_values(const Vtu_array& array, const Vtu_encoding& encoding, std::optional<std::uint64_t> count,
                                   const std::string& file);
/// The same for integers in [min, max]; binary arrays must have an integral type (E1046).
std::vector<std::int64_t> integer_values(const Vtu_array& array, const Vtu_encoding& encoding, std::optional<std::uint64_t> count,
                                         std::int64_t min, std::int64_t max, const std::string& file);

}  // namespace metree::io::detail
