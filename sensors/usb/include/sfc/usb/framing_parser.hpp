// Streaming parser for the scanner framing protocol (sfc/usb/profile_frame.hpp): bytes go in as
// they arrive from USB, in chunks of any size; every valid frame comes out once, in order.
//
// It never trusts a length it has not checked: a frame is accepted only when its header is
// plausible and its CRC matches. Anything else is skipped one byte at a time until the next
// magic, so a corrupt length field costs at most that one frame and never stalls the stream.
// What it skipped is counted: bad CRCs, bad headers, truncated frames (a frame cut short by the
// start of the next one, or by the end of the stream), sequence gaps and the frames they lost.
//
//   sfc::usb::FramingParser parser([&](const sfc::usb::ProfileFrame& f) { use(f.header, f.range(0)); });
//   parser.feed(chunk);            // any number of times
//   parser.finish();               // device gone: a partial frame counts as truncated
//   auto s = parser.stats();       // s.frames, s.bad_crc, s.truncated, s.frames_missing, ...
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <span>
#include <vector>

#include "sfc/usb/profile_frame.hpp"

namespace sfc::usb {

// A parsed frame, valid only during the handler call.
struct ProfileFrame {
  ProfileHeader header;
  std::span<const uint8_t> payload;  // columns x uint16, little-endian

  uint16_t range(size_t column) const {
    return static_cast<uint16_t>(payload[2 * column] | (payload[2 * column + 1] << 8));
  }
  // Copies the range values into out (out.size() >= header.columns) in host byte order.
  void copy_range(std::span<uint16_t> out) const;
};

struct FramingStats {
  uint64_t frames = 0;          // accepted frames
  uint64_t bytes_in = 0;        // every byte fed
  uint64_t bytes_skipped = 0;   // bytes that were not part of an accepted frame
  uint64_t bad_crc = 0;         // complete frame, CRC mismatch
  uint64_t bad_header = 0;      // magic followed by an impossible header
  uint64_t truncated = 0;       // frame cut short by the next magic or the end of the stream
  uint64_t sequence_gaps = 0;   // times the sequence number jumped forward
  uint64_t frames_missing = 0;  // frames those jumps skipped
  uint64_t sequence_restarts = 0;  // sequence went backwards (device restarted)
};

class FramingParser {
 public:
  using Handler = std::function<void(const ProfileFrame&)>;
  explicit FramingParser(Handler handler) : handler_(std::move(handler)) {}

  void feed(std::span<const uint8_t> bytes);
  // End of a byte stream (unplug, stop): bytes of an incomplete frame count as truncated.
  void finish();
  // A new session (the device reconnected): the next sequence number is not checked against the last.
  void restart_sequence() { have_sequence_ = false; }

  const FramingStats& stats() const { return stats_; }
  size_t buffered_bytes() const { return pending_.size(); }

 private:
  // Parses complete frames in [p, p+n); returns the offset of the first byte it must keep
  // (the start of an incomplete candidate), everything before it is consumed.
  size_t parse(const uint8_t* p, size_t n);
  void accept(const ProfileFrame& f);

  Handler handler_;
  std::vector<uint8_t> pending_;
  FramingStats stats_;
  bool have_sequence_ = false;
  uint32_t next_sequence_ = 0;
};

}  // namespace sfc::usb
