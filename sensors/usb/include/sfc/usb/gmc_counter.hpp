// A GQ GMC-300/320 Geiger counter on a CH340 USB-serial bridge, as a source of counts-per-second
// samples that survives unplugging.
//
// Each time the device (re)connects, the bridge is set to the configured baud rate (8N1), the
// counter is told to stop any running heartbeat, the input is drained, its version is asked
// (<GETVER>>, checked to be a GMC), and the heartbeat is switched on (<HEARTBEAT1>>): from then
// on the counter sends its count of the last second every second. A heartbeat silent for
// heartbeat_timeout restarts the handshake.
//
//   sfc::usb::GmcCounter counter(options);
//   while (running)
//     if (auto s = counter.next_sample(std::chrono::milliseconds(100))) publish(s->cps, s->time_ns);
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "sfc/usb/bulk_device.hpp"

namespace sfc::usb {

struct GmcOptions {
  BulkDeviceOptions usb;  // defaults below: CH340 ids and endpoints, small transfers
  uint32_t baud = 57600;
  std::chrono::milliseconds reply_timeout{2000};
  std::chrono::milliseconds settle{100};  // input drained this long after <HEARTBEAT0>>
  std::chrono::milliseconds heartbeat_timeout{5000};
  GmcOptions();
};

struct GmcSample {
  uint16_t cps;
  int64_t time_ns;   // host clock (system_clock) when the heartbeat arrived
  uint64_t session;  // connection number, from 1
};

struct GmcStats {
  BulkDeviceStats usb;
  std::string version;  // of the connected counter, e.g. "GMC-320Re 4.20"
  uint64_t samples = 0;
  uint64_t handshakes = 0;
  uint64_t handshake_failures = 0;
  std::string last_error;
};

class GmcCounter {
 public:
  explicit GmcCounter(GmcOptions options);  // throws std::invalid_argument, UsbError
  ~GmcCounter();
  // Runs the handshake when needed, then waits up to `timeout` for the next heartbeat.
  std::optional<GmcSample> next_sample(std::chrono::milliseconds timeout);
  GmcStats stats() const;
  void stop();

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace sfc::usb
