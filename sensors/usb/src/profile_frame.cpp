#include "sfc/usb/profile_frame.hpp"

#include <cassert>
#include <cstring>

#include "sfc/usb/crc32.hpp"

namespace sfc::usb {
namespace {
void put16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
void put32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
void put64(uint8_t* p, uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
}  // namespace

void encode_profile_frame(ProfileHeader h, std::span<const uint16_t> range, std::vector<uint8_t>& out) {
  assert(!range.empty() && range.size() <= profile_max_columns);
  assert(h.bins >= 1 && h.bins <= profile_max_bins);
  h.columns = static_cast<uint16_t>(range.size());
  h.payload_bytes = 2u * h.columns;
  const size_t start = out.size();
  out.resize(start + profile_frame_bytes(h.columns));
  uint8_t* p = out.data() + start;
  std::memcpy(p, profile_magic.data(), 4);
  p[4] = h.version;
  p[5] = h.flags;
  put16(p + 6, h.columns);
  put32(p + 8, h.sequence);
  put64(p + 12, h.timestamp_ns);
  put16(p + 20, h.bins);
  put16(p + 22, h.no_measurement);
  put32(p + 24, h.payload_bytes);
  for (size_t i = 0; i < range.size(); ++i) put16(p + profile_header_bytes + 2 * i, range[i]);
  const size_t covered = profile_header_bytes + h.payload_bytes;
  put32(p + covered, crc32({p, covered}));
}

}  // namespace sfc::usb
