// The serial protocol of the GQ Electronics GMC-300/320 Geiger counters (GQ-RFC1201): ASCII
// commands framed as "<NAME>>", binary replies without framing, so the reader must know what it
// asked for. Pure functions, no I/O: the device layer is sfc/usb/gmc_counter.hpp.
//
//   write(sfc::usb::gmc::command_heartbeat_on);   // device now sends 2 bytes every second
//   sfc::usb::gmc::HeartbeatDecoder d;
//   d.feed(bytes, [](uint16_t cps) { ... });       // counts per second, one call per pair
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace sfc::usb::gmc {

inline constexpr std::string_view command_version = "<GETVER>>";         // reply: 14 ASCII bytes
inline constexpr std::string_view command_cpm = "<GETCPM>>";             // reply: 2 bytes, MSB first
inline constexpr std::string_view command_heartbeat_on = "<HEARTBEAT1>>";  // then 2 bytes per second
inline constexpr std::string_view command_heartbeat_off = "<HEARTBEAT0>>";
inline constexpr std::string_view command_voltage = "<GETVOLT>>";        // reply: 1 byte, volts x 10
inline constexpr std::string_view command_serial = "<GETSERIAL>>";       // reply: 7 bytes
inline constexpr size_t version_reply_bytes = 14;
inline constexpr size_t cpm_reply_bytes = 2;
inline constexpr size_t heartbeat_bytes = 2;
// The two top bits of a heartbeat are reserved by GQ-RFC1201; the count is the low 14.
inline constexpr uint16_t heartbeat_count_mask = 0x3FFF;

// The model and firmware ("GMC-320Re 4.20"), or an error naming what was wrong with the reply.
struct VersionReply {
  std::string model;     // "GMC-320"
  std::string firmware;  // "Re 4.20"
  std::string text;
};
std::optional<VersionReply> parse_version(std::span<const uint8_t> reply, std::string* error = nullptr);
std::optional<uint16_t> parse_cpm(std::span<const uint8_t> reply, std::string* error = nullptr);
inline uint16_t heartbeat_cps(uint8_t high, uint8_t low) {
  return static_cast<uint16_t>(((high << 8) | low) & heartbeat_count_mask);
}

// Pairs heartbeat bytes however the bytes were split across USB transfers.
class HeartbeatDecoder {
 public:
  template <class F>
  void feed(std::span<const uint8_t> bytes, F&& on_cps) {
    for (uint8_t b : bytes) {
      if (!have_high_) {
        high_ = b;
        have_high_ = true;
      } else {
        have_high_ = false;
        on_cps(heartbeat_cps(high_, b));
      }
    }
  }
  void reset() { have_high_ = false; }
  bool mid_sample() const { return have_high_; }

 private:
  uint8_t high_ = 0;
  bool have_high_ = false;
};

}  // namespace sfc::usb::gmc
