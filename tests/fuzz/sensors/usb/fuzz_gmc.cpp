// Fuzz harness: the GMC Geiger counter's replies (parse_version, parse_cpm) and its heartbeat stream
// (HeartbeatDecoder), split wherever the input says. Bad replies are nullopt with an error text;
// nothing may fail.
#include <cstdint>
#include <span>
#include <string>

#include "sfc/usb/gmc_protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  std::string error;
  if (auto version = sfc::usb::gmc::parse_version(bytes, &error)) {
    if (version->model.empty() && version->text.empty()) __builtin_trap();
  } else if (error.empty()) {
    __builtin_trap();  // a refused reply says why
  }
  error.clear();
  if (!sfc::usb::gmc::parse_cpm(bytes, &error) && error.empty()) __builtin_trap();
  sfc::usb::gmc::HeartbeatDecoder decoder;
  std::size_t samples = 0;
  const std::size_t split = size ? data[0] % (size + 1) : 0;
  for (auto part : {bytes.first(split), bytes.subspan(split)})
    decoder.feed(part, [&](std::uint16_t cps) {
      if (cps > sfc::usb::gmc::heartbeat_count_mask) __builtin_trap();
      ++samples;
    });
  if (samples != size / 2 || decoder.mid_sample() != (size % 2 == 1)) __builtin_trap();
  return 0;
}
