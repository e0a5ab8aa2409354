#pragma once
// SHA-256 of a byte string, for summary.json's record of the input (OpenSSL's libcrypto).
#include <string>
#include <string_view>

namespace metree::cli {

/// The SHA-256 digest of `bytes` as 64 lowercase hexadecimal digits (FIPS 180-4; the digest `sha256sum`
/// prints). \throws Internal_error when libcrypto fails.
std::string sha256_hex(std::string_view bytes);

}  // namespace metree::cli
