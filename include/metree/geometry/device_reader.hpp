#pragma once
// Reading a device file (Algorithm 1's Read_Device_Geometry, Section 4.2): the TOML format of
// docs/geometry.md, read with toml++ and converted to exact rationals without ever passing through a
// double. Every problem found - syntax, keys, types, numbers and everything validate_device checks - is
// collected and thrown at once as one Device_error.
#include <string>
#include <string_view>

#include "metree/geometry/device.hpp"
#include "metree/geometry/poly_reader.hpp"

namespace metree::geometry {

/// The top-level keys reserved for later stages ([refinement], [[doping]], [[contact]]): accepted when
/// they have the right TOML type (table, array of tables), their contents are not read here.
inline constexpr std::string_view reserved_device_keys[] = {"refinement", "doping", "contact"};

/// Reads a device from TOML text; `file_name` only names the input in diagnostics.
///
/// Numbers: TOML integers are exact; a TOML float is re-read exactly from its source text with
/// parse_rational (underscores removed; `inf` and `nan` refused); a string is read with parse_rational
/// (`"1/3"`). The result has passed validate_device.
/// \throws Device_error with every diagnostic found (never stops at the first), sorted by line.
Device read_device_toml(std::string_view text, const std::string& file_name);

/// \throws Device_error (code E0110) unless a reader takes files of this name: `.toml` and `.poly`.
void require_device_file_name(const std::string& file_name);

/// Reads a device from the text of a file by the file's extension: `.toml` with read_device_toml, `.poly`
/// (TetGen) with read_device_poly (poly_reader.hpp) and `poly`.
/// \throws Device_error (code E0110) for another extension, and everything read_device_toml or
///         read_device_poly throws.
Device read_device(std::string_view text, const std::string& file_name, const Poly_options& poly = {});

/// read_device on the contents of a file.
/// \throws Device_error (code E0110) when the file cannot be read or has another extension, and
///         everything read_device throws.
Device read_device_file(const std::string& path, const Poly_options& poly = {});

/// The contents of an input file (device, field). \throws Device_error (E0110) naming the file when it
/// cannot be opened or read.
std::string read_text_file(const std::string& path);

}  // namespace metree::geometry
