// SHA-256 for the checksums of golden files and run manifests.
#pragma once

#include <string>

namespace rcac {

/// SHA-256 (FIPS 180-4) of bytes, as 64 lowercase hex digits.
std::string sha256_hex(const std::string& bytes);

}  // namespace rcac
