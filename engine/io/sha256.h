// SHA-256 (FIPS 180-4) of a byte string, as lowercase hex: the digest of a state file in PNG provenance
// (tools/job/provenance.h), so that an image names exactly the state it was drawn with.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace lampa {

std::string sha256Hex(const uint8_t* data, size_t size);
inline std::string sha256Hex(const std::vector<unsigned char>& bytes) { return sha256Hex(bytes.data(), bytes.size()); }
inline std::string sha256Hex(const std::string& text) {
    return sha256Hex(reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

}  // namespace lampa
