#pragma once
// What the binary readers share (docs/formats.md, "Binary and compressed data"): a bounds-checked cursor
// over bytes of either byte order, exact numbers from binary doubles, base64 and zlib. Every failure is an
// Input_error naming the file and the byte offset where it happened; nothing reads past a buffer.
#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "metree/kernel/number.hpp"
#include "text.hpp"

namespace metree::io::detail {

/// Reads fixed-width values from `bytes`, swapping their byte order when `swap`. `base` is the offset of
/// bytes[0] in the file, so that messages give file offsets.
class Byte_cursor {
 public:
  Byte_cursor(std::string_view bytes, std::string file, bool swap, std::size_t base = 0)
      : bytes_(bytes), file_(std::move(file)), swap_(swap), base_(base) {}

  template <class T>
  T read(const char* what) {
    static_assert(std::is_arithmetic_v<T>);
    require(sizeof(T), what);
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, bytes_.data() + position_, sizeof(T));
    if (swap_)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
    position_ += sizeof(T);
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return value;
  }

  /// An unsigned value `width` bytes wide (4 or 8: MSH's size_t, VTK's header types).
  std::uint64_t read_unsigned(std::size_t width, const char* what) {
    return width == 4 ? read<std::uint32_t>(what) : read<std::uint64_t>(what);
  }

  /// A signed or unsigned integer `width` bytes wide (1, 2, 4 or 8); nullopt for an unsigned 8-byte
  /// value beyond the range of int64 (the caller says what that breaks).
  std::optional<std::int64_t> read_integer(std::size_t width, bool is_signed, const char* what) {
    switch (width) {
      case 1: return is_signed ? std::int64_t{read<std::int8_t>(what)} : std::int64_t{read<std::uint8_t>(what)};
      case 2: return is_signed ? std::int64_t{read<std::int16_t>(what)} : std::int64_t{read<std::uint16_t>(what)};
      case 4: return is_signed ? std::int64_t{read<std::int32_t>(what)} : std::int64_t{read<std::uint32_t>(what)};
      default: {
        const std::uint64_t v = read<std::uint64_t>(what);
        if (!is_signed && v > static_cast<std::uint64_t>(INT64_MAX)) return std::nullopt;
        return static_cast<std::int64_t>(v);
      }
    }
  }

  /// `n` raw bytes.
  std::string_view bytes(std::size_t n, const char* what) {
    require(n, what);
    const std::string_view result = bytes_.substr(position_, n);
    position_ += n;
    return result;
  }

  /// A binary double as its exact rational; E1045 for NaN or infinity.
  Rational exact_double(const char* what) {
    const std::size_t at = file_offset();
    return exact(read<double>(what), at, what);
  }
  Rational exact_float(const char* what) {
    const std::size_t at = file_offset();
    return exact(static_cast<double>(read<float>(what)), at, what);
  }

  /// Fails (E1041) unless `n` more bytes are there.
  void require(std::size_t n, const char* what) const {
    if (bytes_.size() - position_ < n)
      fail("E1041", "the data ends " + std::string(n > 1 ? "inside " : "before ") + what + ": " + std::to_string(n) + " bytes needed, " +
                        std::to_string(bytes_.size() - position_) + " left");
  }

  std::size_t position() const { return position_; }
  std::size_t remaining() const { return bytes_.size() - position_; }
  std::size_t file_offset() const { return base_ + position_; }
  const std::string& file() const { return file_; }
  [[noreturn]] void fail(const char* code, const std::string& message) const { fail_at_offset(file_, base_ + position_, code, message); }

 private:
  Rational exact(double value, std::size_t offset, const char* what) const;

  std::string_view bytes_;
  std::string file_;
  bool swap_;
  std::size_t base_;
  std::size_t position_ = 0;
};

/// True when this machine stores integers little-endian (every machine metree is built for, checked).
constexpr bool host_is_little_endian() { return std::endian::native == std::endian::little; }

/// Decodes base64 text on demand (white space skipped). Padded segments may follow one another, as VTK
/// writes a header and its data encoded apart: each group of four characters decodes on its own. E1043
/// for a character outside the alphabet, a misplaced '=' or a group cut short, E1041 when the text ends
/// before the bytes asked for; `line` places the text in messages.
class Base64_reader {
 public:
  Base64_reader(std::string_view text, std::string file, int line) : text_(text), file_(std::move(file)), line_(line) {}
  /// The next `n` decoded bytes; `what` names them in messages.
  std::string take(std::size_t n, const char* what);
  /// Everything left.
  std::string rest();

 private:
  bool decode_group();  // appends one group's bytes to pending_; false at the end of the text
  std::string_view text_;
  std::string file_;
  int line_;
  std::size_t position_ = 0;
  std::string pending_;
  std::size_t pending_begin_ = 0;
};

/// zlib inflates at most 1032 bytes from one: a header declaring more than that is lying.
inline constexpr std::uint64_t zlib_max_ratio = 1032;

/// Inflates one zlib stream into exactly `size` bytes; E1044 when the stream is bad or yields another
/// number of bytes, or when `size` is more than zlib_max_ratio times the compressed bytes (checked before
/// the room is allocated). `where` names the block in messages.
std::string inflate_zlib(std::string_view compressed, std::size_t size, const std::string& file, int line, const std::string& where);

}  // namespace metree::io::detail
