// One USB device streaming over bulk endpoints, kept connected: the libusb layer under every
// USB sensor of the brick.
//
// A BulkDevice owns a libusb context and an event thread. The thread finds the device by vendor
// id, product id and (optionally) serial number, opens it, claims the interface, lets the owner
// initialise it (on_open, e.g. a serial bridge's baud rate), then keeps a ring of IN transfers in
// flight and hands every received byte to on_data, on that thread. Arrival and departure come
// from libusb hotplug where the platform has it; elsewhere the thread polls. After an unplug or a
// failure it reconnects with exponential backoff (reconnect_initial doubling up to
// reconnect_max, reset by a successful connection or a hotplug arrival). A stalled endpoint is
// cleared (CLEAR_FEATURE ENDPOINT_HALT) and its transfer resubmitted. Every libusb failure
// becomes a message naming the device and the call (sfc/usb/usb_error.hpp), kept in stats().
//
//   sfc::usb::BulkDeviceOptions o;
//   o.device = {0x1a86, 0x7523, ""};
//   o.in_endpoint = 0x82;
//   o.out_endpoint = 0x02;
//   sfc::usb::BulkDevice dev(o, {.on_data = [&](std::span<const uint8_t> b) { parser.feed(b); }});
//   dev.write(bytes);            // asynchronous OUT transfer; false while disconnected
//   auto s = dev.stats();        // state, connects, disconnects, stalls, last_error, ...
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>

struct libusb_device_handle;

namespace sfc::usb {

struct DeviceSelector {
  uint16_t vendor_id = 0;
  uint16_t product_id = 0;
  std::string serial;  // empty: the first device with this vendor and product id
  // "1a86:7523" or "1a86:7523 serial 'A1B2'": how messages name the device.
  std::string describe() const;
};

struct BulkDeviceOptions {
  DeviceSelector device;
  int interface_number = 0;
  uint8_t in_endpoint = 0x81;
  uint8_t out_endpoint = 0;  // 0: the device takes no OUT data
  uint32_t transfer_bytes = 16384;
  uint32_t transfers_in_flight = 4;
  std::chrono::milliseconds transfer_timeout{1000};  // an idle IN transfer is resubmitted after this
  std::chrono::milliseconds write_timeout{1000};
  std::chrono::milliseconds reconnect_initial{100};
  std::chrono::milliseconds reconnect_max{5000};
  bool use_hotplug = true;  // false: poll for the device even where hotplug exists
};

// Ceres-style description of the first invalid option, or nullopt when all are valid.
std::optional<std::string> validate(const BulkDeviceOptions& options);

struct BulkDeviceCallbacks {
  // Runs on the event thread after the interface is claimed and before streaming starts; throw
  // (UsbError) to reject the device, which is then retried with backoff.
  std::function<void(libusb_device_handle*)> on_open;
  std::function<void(std::span<const uint8_t>)> on_data;  // event thread
  std::function<void()> on_connect;                       // event thread, streaming started
  std::function<void()> on_disconnect;                    // event thread, after the handle closed
};

enum class DeviceState { searching, streaming, backing_off, stopped };
const char* to_string(DeviceState s);

struct BulkDeviceStats {
  DeviceState state = DeviceState::searching;
  bool hotplug = false;        // libusb hotplug in use (else polling)
  uint64_t connects = 0;
  uint64_t disconnects = 0;
  uint64_t failed_attempts = 0;  // connection attempts that failed (device absent, busy, ...)
  uint64_t bytes_in = 0;
  uint64_t transfers_in = 0;     // completed IN transfers
  uint64_t timeouts = 0;         // IN transfers that timed out (normal on an idle device)
  uint64_t stalls = 0;           // stalled transfers, cleared and resubmitted
  uint64_t errors = 0;           // failed transfers and submits
  uint64_t bytes_out = 0;
  std::string last_error;
  std::chrono::milliseconds next_backoff{0};
};

class BulkDevice {
 public:
  // Throws std::invalid_argument for invalid options and UsbError when libusb cannot start; the
  // device itself need not be present.
  BulkDevice(BulkDeviceOptions options, BulkDeviceCallbacks callbacks);
  ~BulkDevice();  // stop()
  BulkDevice(const BulkDevice&) = delete;
  BulkDevice& operator=(const BulkDevice&) = delete;

  // Cancels the transfers, closes the device and joins the event thread. Idempotent.
  void stop();
  // Queues an asynchronous OUT transfer of a copy of `bytes`. False while not streaming.
  bool write(std::span<const uint8_t> bytes);
  bool streaming() const;
  // Waits until the device is streaming and has connected at least `connects` times.
  bool wait_streaming(std::chrono::milliseconds timeout, uint64_t connects = 1) const;
  BulkDeviceStats stats() const;
  const BulkDeviceOptions& options() const { return options_; }

  struct Impl;

 private:
  BulkDeviceOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sfc::usb
