// Fuzz harness: the USB range scanner's framing (FramingParser), bytes fed in chunks whose sizes the
// input chooses, as USB transfers split them. The parser must never fail: every frame it hands out is
// one it checked (header plausible, payload inside the frame, CRC good), and its counters add up.
#include <cstdint>
#include <span>

#include "sfc/usb/framing_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  // The first byte seeds the chunk sizes: 1..256 bytes, varied so frames straddle transfers.
  std::uint32_t state = data[0] * 2654435761u + 1;
  const std::span<const std::uint8_t> stream(data + 1, size - 1);
  std::uint64_t accepted = 0, payload_bytes = 0;
  sfc::usb::FramingParser parser([&](const sfc::usb::ProfileFrame& frame) {
    const auto& h = frame.header;
    if (h.columns < 1 || h.columns > sfc::usb::profile_max_columns || frame.payload.size() != 2u * h.columns)
      __builtin_trap();
    std::uint16_t range[sfc::usb::profile_max_columns];
    frame.copy_range(std::span<std::uint16_t>(range, h.columns));
    if (range[h.columns - 1] != frame.range(h.columns - 1)) __builtin_trap();
    ++accepted;
    payload_bytes += frame.payload.size();
  });
  std::size_t at = 0;
  while (at < stream.size()) {
    state = state * 1103515245u + 12345u;
    const std::size_t n = std::min<std::size_t>(stream.size() - at, 1 + (state >> 16) % 256);
    parser.feed(stream.subspan(at, n));
    at += n;
    if (parser.buffered_bytes() > sfc::usb::profile_max_frame_bytes + 256) __builtin_trap();  // bounded buffer
  }
  parser.finish();
  const auto& s = parser.stats();
  if (s.frames != accepted || s.bytes_in != stream.size() || s.bytes_skipped > s.bytes_in ||
      payload_bytes > s.bytes_in - s.bytes_skipped)
    __builtin_trap();
  return 0;
}
