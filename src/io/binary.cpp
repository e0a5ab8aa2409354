#include "binary.hpp"

#include <zlib.h>

#include <cmath>
#include <limits>

namespace metree::io::detail {

static_assert(host_is_little_endian() || std::endian::native == std::endian::big, "mixed-endian hosts are not supported");

Rational Byte_cursor::exact(double value, std::size_t offset, const char* what) const {
  if (!std::isfinite(value)) fail_at_offset(file_, offset, "E1045", std::string(what) + " is not a finite number (NaN or infinity)");
  return Rational(value);  // mpq_set_d: exactly the double's value
}

namespace {

int base64_value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

}  // namespace

bool Base64_reader::decode_group() {
  char group[4];
  int filled = 0;
  for (; position_ < text_.size() && filled < 4; ++position_) {
    const char c = text_[position_];
    if (is_space(c)) continue;
    if (c != '=' && base64_value(c) < 0)
      fail(file_, line_, "E1043", "bad base64 data: character " + quoted_token(std::string_view(&text_[position_], 1)) + " at character " +
                                      std::to_string(position_) + " of the array is not in the base64 alphabet");
    group[filled++] = c;
  }
  if (filled == 0) return false;
  if (filled < 4) fail(file_, line_, "E1043", "bad base64 data: the text ends inside a group of four characters");
  if (group[0] == '=' || group[1] == '=' || (group[2] == '=' && group[3] != '='))
    fail(file_, line_, "E1043", "bad base64 data: misplaced '=' in the group ending at character " + std::to_string(position_ - 1));
  std::uint32_t v = 0;
  for (char c : group) v = v << 6 | static_cast<std::uint32_t>(c == '=' ? 0 : base64_value(c));
  pending_ += static_cast<char>(v >> 16);
  if (group[2] != '=') pending_ += static_cast<char>(v >> 8 & 0xff);
  if (group[3] != '=') pending_ += static_cast<char>(v & 0xff);
  return true;
}

std::string Base64_reader::take(std::size_t n, const char* what) {
  // At most 3 bytes per 4 characters: refuse a size the text cannot hold before allocating it.
  const std::size_t available = pending_.size() - pending_begin_ + (text_.size() - position_) / 4 * 3 + 3;
  if (n > available)
    fail(file_, line_, "E1041", std::string("the base64 data ends before ") + what + ": " + std::to_string(n) + " bytes needed, at most " +
                                    std::to_string(available) + " left");
  while (pending_.size() - pending_begin_ < n)
    if (!decode_group())
      fail(file_, line_, "E1041", std::string("the base64 data ends inside ") + what + ": " + std::to_string(n) + " bytes needed, " +
                                      std::to_string(pending_.size() - pending_begin_) + " left");
  std::string result = pending_.substr(pending_begin_, n);
  pending_begin_ += n;
  if (pending_begin_ == pending_.size()) pending_.clear(), pending_begin_ = 0;
  return result;
}

std::string Base64_reader::rest() {
  while (decode_group()) {
  }
  return take(pending_.size() - pending_begin_, "the rest");
}

std::string inflate_zlib(std::string_view compressed, std::size_t size, const std::string& file, int line, const std::string& where) {
  // The room is allocated before inflating, so a size the compressed bytes cannot give is refused first:
  // a few bytes of a file must not ask for gigabytes.
  if (size > zlib_max_ratio * compressed.size() + 64)
    fail(file, line, "E1044", "bad zlib data in " + where + ": its header declares " + std::to_string(size) + " bytes inflated from " +
                                  std::to_string(compressed.size()) + ", more than zlib can give");
  if (compressed.size() > std::numeric_limits<uLong>::max() || size > std::numeric_limits<uLongf>::max())
    fail(file, line, "E1044", where + " is too large for zlib");
  std::string out(size, '\0');
  uLongf length = static_cast<uLongf>(size);
  // An empty block (size 0) still holds a zlib stream; uncompress wants a non-null buffer.
  unsigned char empty = 0;
  const int status = ::uncompress(size == 0 ? &empty : reinterpret_cast<Bytef*>(out.data()), &length,
                                  reinterpret_cast<const Bytef*>(compressed.data()), static_cast<uLong>(compressed.size()));
  if (status == Z_BUF_ERROR && size == 0) return out;  // a stream that inflates to nothing into no room
  if (status != Z_OK)
    fail(file, line, "E1044", "bad zlib data in " + where + ": " + (status == Z_DATA_ERROR ? "the stream is corrupt" : status == Z_BUF_ERROR ? "it inflates to more than the " + std::to_string(size) + " bytes its header declares" : "zlib error " + std::to_string(status)));
  if (length != size)
    fail(file, line, "E1044", "bad zlib data in " + where + ": it inflates to " + std::to_string(length) + " bytes, its header declares " + std::to_string(size));
  return out;
}

}  // namespace metree::io::detail
