#pragma once
/// \file sha256.hpp
/// SHA-256 (FIPS 180-4) of a byte string, for the input-file hash recorded in results.json
/// (computed by OpenSSL's libcrypto).
#include <string>

namespace pkmfe {

/// SHA-256 digest of `data` as 64 lower-case hexadecimal characters.
std::string sha256_hex(const std::string& data);

}  // namespace pkmfe
