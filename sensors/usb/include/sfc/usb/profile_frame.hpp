// The wire format of one laser profile sent by the USB range scanner front end (version 1), and
// an encoder for it. docs/usb-scanner-protocol.md is the specification; this header is its code.
//
// Little-endian, 32 bytes of framing around the payload:
//
//   offset  size  field
//        0     4  magic "SFCP" (0x53 0x46 0x43 0x50)
//        4     1  version = 1
//        5     1  flags: bit 0 = first profile of a scan, bits 1..7 zero
//        6     2  columns, 1..4096
//        8     4  sequence number, +1 per frame, wraps at 2^32
//       12     8  timestamp, nanoseconds of the device clock
//       20     2  bins: range values are 0..bins-1, or no_measurement
//       22     2  no_measurement
//       24     4  payload bytes = 2 * columns
//       28     n  payload: columns x uint16 range bins
//     28+n     4  CRC-32 (sfc/usb/crc32.hpp) of bytes 0 .. 28+n-1
//
//   std::vector<uint8_t> wire;
//   sfc::usb::ProfileHeader h{.columns = 512, .sequence = 7, .timestamp_ns = t, .bins = 256};
//   sfc::usb::encode_profile_frame(h, range, wire);   // appends 1056 bytes
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace sfc::usb {

inline constexpr std::array<uint8_t, 4> profile_magic = {'S', 'F', 'C', 'P'};
inline constexpr uint8_t profile_version = 1;
inline constexpr size_t profile_header_bytes = 28;
inline constexpr size_t profile_crc_bytes = 4;
inline constexpr uint16_t profile_max_columns = 4096;
inline constexpr uint16_t profile_max_bins = 4096;
inline constexpr uint8_t profile_flag_scan_start = 0x01;
inline constexpr size_t profile_max_frame_bytes = profile_header_bytes + 2 * profile_max_columns + profile_crc_bytes;

struct ProfileHeader {
  uint8_t version = profile_version;
  uint8_t flags = 0;
  uint16_t columns = 0;
  uint32_t sequence = 0;
  uint64_t timestamp_ns = 0;
  uint16_t bins = 256;
  uint16_t no_measurement = 0xFFFF;
  uint32_t payload_bytes = 0;  // encode_profile_frame fills it in
};

constexpr size_t profile_frame_bytes(uint16_t columns) {
  return profile_header_bytes + 2 * size_t{columns} + profile_crc_bytes;
}

// Appends the encoded frame to `out`; header.columns is taken from range.size(). Asserts that
// the header is one a version 1 parser accepts (a programming error otherwise).
void encode_profile_frame(ProfileHeader header, std::span<const uint16_t> range, std::vector<uint8_t>& out);

}  // namespace sfc::usb
