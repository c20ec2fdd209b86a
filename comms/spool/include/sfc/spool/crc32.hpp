// CRC-32 (IEEE 802.3, the zlib/PNG polynomial), for detecting torn or corrupted spool records.
#pragma once

#include <cstdint>
#include <span>

namespace sfc::spool {

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

}  // namespace sfc::spool
