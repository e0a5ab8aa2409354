// SHA-256 through OpenSSL's EVP interface (libcrypto 3, Debian's libssl-dev): a maintained, audited
// implementation rather than one of our own (docs/formats.md, "summary.json").
#include "metree/pipeline.hpp"

#include <openssl/evp.h>

#include "metree/kernel/errors.hpp"

namespace metree::pipeline {

std::string sha256_hex(std::string_view bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr) != 1 || length != 32)
    throw Internal_error("libcrypto could not compute a SHA-256 digest");
  static constexpr char hex[] = "0123456789abcdef";
  std::string text;
  for (unsigned int i = 0; i < length; ++i) text += hex[digest[i] >> 4], text += hex[digest[i] & 15];
  return text;
}

}  // namespace metree::pipeline
