// CRC-32 as used by the scanner framing protocol: the IEEE 802.3 / zlib polynomial (reflected
// 0xEDB88320, initial value and final xor 0xFFFFFFFF), whose check value over "123456789" is
// 0xCBF43926. Table-driven, sixteen bytes per step, so that checking frames is never what limits
// the parser (see tests/sensors/usb/bench_usb_framing.cpp).
//
//   uint32_t c = sfc::usb::crc32(bytes);                 // whole buffer
//   uint32_t r = sfc::usb::crc32(tail, sfc::usb::crc32(head));  // the same, in two pieces
#pragma once

#include <cstdint>
#include <span>

namespace sfc::usb {

// `previous` is the CRC of the bytes before `data` (0 for none), so a CRC can be computed in pieces.
uint32_t crc32(std::span<const uint8_t> data, uint32_t previous = 0);

}  // namespace sfc::usb
