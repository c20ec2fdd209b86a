// A USB device emulated with umockdev for the USB tests: its sysfs description comes from a
// hand-written .umockdev file (devices/), its usbdevfs traffic is answered here, in-process,
// through umockdev's ioctl handler API, so libusb runs unmodified against it.
//
// The device side is scripted by the test: send() queues bytes the device returns on a bulk IN
// endpoint (split over the host's IN URBs as a real device's packets would be), stall() makes
// the next IN URB on an endpoint fail with EPIPE, on_out sees bulk OUT data, on_control answers
// vendor control requests. unplug() makes every further ioctl fail with ENODEV and sends the
// udev "remove" event; plug() again brings the device back under the next device number, as a
// real replug does.
//
// The test binary must run with libumockdev-preload.so loaded (umockdev_main.cpp re-executes
// itself with it).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

typedef struct _UMockdevTestbed UMockdevTestbed;

namespace sfc::test {

struct SetupPacket {
  uint8_t request_type;
  uint8_t request;
  uint16_t value;
  uint16_t index;
  uint16_t length;
};

// One umockdev testbed: a private /sys and /dev for this process while it lives.
class UsbTestbed {
 public:
  UsbTestbed();
  ~UsbTestbed();
  UsbTestbed(const UsbTestbed&) = delete;
  UsbTestbed& operator=(const UsbTestbed&) = delete;
  UMockdevTestbed* raw() const { return testbed_; }

 private:
  UMockdevTestbed* testbed_;
};

class EmulatedUsbDevice {
 public:
  // description: path of a .umockdev file with one USB device (P:, N:, E: and A: DEVNUM/devnum).
  EmulatedUsbDevice(UsbTestbed& testbed, const std::string& description);
  ~EmulatedUsbDevice();

  void plug();
  void unplug();
  bool plugged() const;

  // Device -> host bytes on bulk IN endpoint `ep`.
  void send(uint8_t ep, std::span<const uint8_t> bytes);
  // The next IN URB on `ep` completes with EPIPE (a stalled endpoint) until CLEAR_HALT.
  void stall(uint8_t ep);
  // Bytes queued by send() that no IN URB has taken yet.
  size_t queued(uint8_t ep) const;
  // Waits until the host has an IN URB waiting on `ep` and nothing queued is left.
  bool wait_drained(uint8_t ep, std::chrono::milliseconds timeout) const;

  // Host -> device: bulk OUT data, and vendor control requests (return the IN data, or nullopt
  // to stall the request). Standard GET_DESCRIPTOR(string) is answered from strings.
  std::function<void(uint8_t ep, std::vector<uint8_t> data)> on_out;
  std::function<std::optional<std::vector<uint8_t>>(const SetupPacket&, std::span<const uint8_t> out_data)> on_control;
  std::map<uint8_t, std::string> strings;  // string descriptor index -> ASCII text

  // What the host did.
  int clear_halts(uint8_t ep) const;
  int claims() const;
  std::vector<SetupPacket> control_log() const;
  int plugs() const { return plugs_; }

  struct Session;

 private:
  friend struct Session;
  std::string description_text(int devnum) const;

  UsbTestbed& testbed_;
  std::string text_;
  std::string syspath_;
  int base_devnum_ = 0;
  int plugs_ = 0;
  bool stale_sysfs_ = false;
  std::shared_ptr<Session> session_;
  std::vector<std::shared_ptr<Session>> old_sessions_;
  // Device state shared by all sessions.
  mutable std::mutex m_;
  mutable std::condition_variable cv_;
  std::map<uint8_t, std::deque<uint8_t>> queued_;
  std::map<uint8_t, bool> stalled_;
  std::map<uint8_t, int> clear_halts_;
  int claims_ = 0;
  std::vector<SetupPacket> control_log_;
};

}  // namespace sfc::test
