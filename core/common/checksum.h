#pragma once
// CRC-32 (zlib's, the polynomial of PNG and zip) of a byte range, as the
// 8-digit lowercase hex string written into manifests.
#include <cstdint>
#include <span>
#include <string>

namespace openfab {

std::uint32_t crc32Of(std::span<const std::uint8_t> bytes);
std::string crc32Hex(std::uint32_t crc);

}  // namespace openfab
