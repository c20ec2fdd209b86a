// The libusb device layer against devices emulated by umockdev: selection, streaming through the
// ring of bulk transfers, unplug and reconnect, a stalled endpoint, error messages.
#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <thread>

#include "emulated_usb_device.hpp"
#include "sfc/usb/bulk_device.hpp"
#include "sfc/usb/framing_parser.hpp"

namespace {

using namespace std::chrono_literals;
using sfc::test::EmulatedUsbDevice;
using sfc::test::UsbTestbed;

const std::string scanner_description = std::string(SFC_USB_DEVICES_DIR) + "/sfcp-scanner.umockdev";

sfc::usb::BulkDeviceOptions scanner_options() {
  sfc::usb::BulkDeviceOptions o;
  o.device = {0x1209, 0x0001, ""};
  o.in_endpoint = 0x81;
  o.transfer_bytes = 4096;
  o.transfers_in_flight = 4;
  o.reconnect_initial = 20ms;
  o.reconnect_max = 200ms;
  return o;
}

struct Received {
  std::mutex m;
  std::vector<uint8_t> bytes;
  void add(std::span<const uint8_t> b) {
    std::lock_guard lock(m);
    bytes.insert(bytes.end(), b.begin(), b.end());
  }
  size_t size() {
    std::lock_guard lock(m);
    return bytes.size();
  }
  bool wait_for_size(size_t n, std::chrono::milliseconds timeout) {
    auto end = std::chrono::steady_clock::now() + timeout;
    while (size() < n) {
      if (std::chrono::steady_clock::now() > end) return false;
      std::this_thread::sleep_for(2ms);
    }
    return true;
  }
};

sfc::usb::BulkDeviceCallbacks on_data(std::function<void(std::span<const uint8_t>)> f) {
  sfc::usb::BulkDeviceCallbacks cb;
  cb.on_data = std::move(f);
  return cb;
}

template <class F>
bool eventually(F&& f, std::chrono::milliseconds timeout = 3s) {
  auto end = std::chrono::steady_clock::now() + timeout;
  while (!f()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(2ms);
  }
  return true;
}

std::vector<uint8_t> pattern(size_t n, uint8_t seed) {
  std::vector<uint8_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = static_cast<uint8_t>(seed + i * 31);
  return v;
}

TEST(UsbDevice, StreamsBulkDataFromAnEmulatedDevice) {
  UsbTestbed bed;
  EmulatedUsbDevice dev(bed, scanner_description);
  dev.plug();
  Received got;
  sfc::usb::BulkDevice usb(scanner_options(), on_data([&](auto b) { got.add(b); }));
  ASSERT_TRUE(usb.wait_streaming(3s)) << usb.stats().last_error;
  EXPECT_EQ(dev.claims(), 1);
  auto data = pattern(100000, 1);
  dev.send(0x81, data);
  ASSERT_TRUE(got.wait_for_size(data.size(), 3s)) << got.size();
  EXPECT_EQ(got.bytes, data);
  auto s = usb.stats();
  EXPECT_EQ(s.bytes_in, data.size());
  EXPECT_GE(s.transfers_in, data.size() / 4096);
  EXPECT_EQ(s.connects, 1u);
}

}  // namespace

namespace {

std::vector<uint8_t> frames(uint32_t first, uint32_t count, uint16_t columns = 64) {
  std::vector<uint8_t> wire;
  std::vector<uint16_t> range(columns);
  for (uint32_t s = first; s < first + count; ++s) {
    for (uint16_t c = 0; c < columns; ++c) range[c] = static_cast<uint16_t>((s + c) % 256);
    sfc::usb::ProfileHeader h;
    h.sequence = s;
    sfc::usb::encode_profile_frame(h, range, wire);
  }
  return wire;
}

// A scanner session: the device layer feeding the framing parser, as the usb-scanner plugin does.
struct ScannerClient {
  std::mutex m;
  std::vector<uint32_t> sequences;
  std::unique_ptr<sfc::usb::FramingParser> parser;
  std::unique_ptr<sfc::usb::BulkDevice> usb;
  explicit ScannerClient(sfc::usb::BulkDeviceOptions o) {
    parser = std::make_unique<sfc::usb::FramingParser>([this](const sfc::usb::ProfileFrame& f) {
      std::lock_guard lock(m);
      sequences.push_back(f.header.sequence);
    });
    sfc::usb::BulkDeviceCallbacks cb;
    cb.on_data = [this](std::span<const uint8_t> b) { parser->feed(b); };
    cb.on_connect = [this] { parser->restart_sequence(); };
    cb.on_disconnect = [this] { parser->finish(); };
    usb = std::make_unique<sfc::usb::BulkDevice>(o, std::move(cb));
  }
  size_t count() {
    std::lock_guard lock(m);
    return sequences.size();
  }
  sfc::usb::FramingStats stats() {
    usb->stop();  // the parser belongs to the event thread until then
    return parser->stats();
  }
};

TEST(UsbDevice, SelectsTheDeviceBySerialNumber) {
  UsbTestbed bed;
  EmulatedUsbDevice dev(bed, scanner_description);
  dev.strings = {{1, "pid.codes"}, {2, "SFC profile scanner"}, {3, "SCN-0042"}};
  dev.plug();
  auto o = scanner_options();
  o.device.serial = "SCN-0042";
  sfc::usb::BulkDevice right(o, {});
  EXPECT_TRUE(right.wait_streaming(3s)) << right.stats().last_error;
  right.stop();

  o.device.serial = "SCN-0007";
  sfc::usb::BulkDevice wrong(o, {});
  EXPECT_TRUE(eventually([&] { return wrong.stats().failed_attempts >= 1; }));
  EXPECT_FALSE(wrong.streaming());
  EXPECT_EQ(wrong.stats().last_error,
            "USB device 1209:0001 serial 'SCN-0007' is not connected; devices with this vendor and product id have "
            "serial 'SCN-0042'");
}

TEST(UsbDevice, AnAbsentDeviceIsReportedAndRetriedWithExponentialBackoff) {
  UsbTestbed bed;
  auto o = scanner_options();
  o.reconnect_initial = 10ms;
  o.reconnect_max = 80ms;
  sfc::usb::BulkDevice usb(o, {});
  EXPECT_TRUE(eventually([&] { return usb.stats().failed_attempts >= 5; }));
  auto s = usb.stats();
  EXPECT_EQ(s.next_backoff, 80ms) << "10, 20, 40, 80, then capped at reconnect_max";
  EXPECT_EQ(s.connects, 0u);
  EXPECT_NE(s.last_error.find("USB device 1209:0001 is not connected"), std::string::npos) << s.last_error;
}

TEST(UsbDevice, InvalidOptionsAreRejectedWithTheViolatedConstraint) {
  auto o = scanner_options();
  o.in_endpoint = 0x01;
  try {
    sfc::usb::BulkDevice usb(o, {});
    FAIL() << "accepted an OUT address as in_endpoint";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "invalid USB device options: in_endpoint = 1. Violated constraint: an IN endpoint address, 0x81 <= "
                 "in_endpoint <= 0x8f");
  }
}

TEST(UsbDevice, NormalStreamingDeliversEveryFrame) {
  UsbTestbed bed;
  EmulatedUsbDevice dev(bed, scanner_description);
  dev.plug();
  ScannerClient client(scanner_options());
  ASSERT_TRUE(client.usb->wait_streaming(3s)) << client.usb->stats().last_error;
  for (uint32_t batch = 0; batch < 20; ++batch) dev.send(0x81, frames(batch * 50, 50, 512));
  ASSERT_TRUE(eventually([&] { return client.count() == 1000; })) << client.count();
  auto s = client.stats();
  EXPECT_EQ(s.frames, 1000u);
  EXPECT_EQ(s.bytes_skipped + s.bad_crc + s.truncated + s.frames_missing, 0u);
}

TEST(UsbDevice, CorruptCrcAndTruncatedFramesAreCountedAndSkipped) {
  UsbTestbed bed;
  EmulatedUsbDevice dev(bed, scanner_description);
  dev.plug();
  ScannerClient client(scanner_options());
  ASSERT_TRUE(client.usb->wait_streaming(3s));
  auto good = frames(0, 10);
  dev.send(0x81, good);
  auto bad = frames(10, 1);
  bad[40] ^= 0xFF;  // corrupt CRC
  dev.send(0x81, bad);
  auto cut = frames(11, 1);
  cut.resize(cut.size() / 2);  // truncated: the device restarted its frame
  dev.send(0x81, cut);
  dev.send(0x81, frames(12, 10));
  ASSERT_TRUE(eventually([&] { return client.count() == 20; })) << client.count();
  auto s = client.stats();
  EXPECT_EQ(s.bad_crc, 1u);
  EXPECT_EQ(s.truncated, 1u);
  EXPECT_EQ(s.sequence_gaps, 1u);
  EXPECT_EQ(s.frames_missing, 2u);
}

TEST(UsbDevice, UnplugMidStreamAndReconnect) {
  UsbTestbed bed;
  EmulatedUsbDevice dev(bed, scanner_description);
  dev.plug();
  auto o = scanner_options();
  ScannerClient client(o);
  ASSERT_TRUE(client.usb->wait_streaming(3s));
  EXPECT_TRUE(client.usb->stats().hotplug) << "libusb hotplug over umockdev's udev events";
  auto first = frames(0, 30);
  dev.send(0x81, first);
  ASSERT_TRUE(eventually([&] { return client.count() == 30; }));
  auto partial = frames(30, 1);
  partial.resize(100);
  dev.send(0x81, partial);  // the cable is pulled in the middle of frame 30
  ASSERT_TRUE(dev.wait_drained(0x81, 2s));
  dev.unplug();
  ASSERT_TRUE(eventually([&] { return client.usb->stats().disconnects == 1; })) << client.usb->stats().last_error;
  EXPECT_FALSE(client.usb->streaming());
  dev.plug();  // back, as device 001/003
  ASSERT_TRUE(client.usb->wait_streaming(3s, 2)) << client.usb->stats().last_error;
  dev.send(0x81, frames(0, 30));  // the device restarted its sequence
  ASSERT_TRUE(eventually([&] { return client.count() == 60; })) << client.count();
  auto usb_stats = client.usb->stats();
  EXPECT_EQ(usb_stats.connects, 2u);
  EXPECT_EQ(usb_stats.disconnects, 1u);
  auto s = client.stats();
  EXPECT_EQ(s.truncated, 1u) << "the frame cut by the unplug";
  EXPECT_EQ(s.sequence_restarts + s.sequence_gaps, 0u) << "a new session starts a new sequence";
  EXPECT_EQ(dev.plugs(), 2);
}

TEST(UsbDevice, ReconnectsByPollingWhenHotplugIsOff) {
  UsbTestbed bed;
  EmulatedUsbDevice dev(bed, scanner_description);
  dev.plug();
  auto o = scanner_options();
  o.use_hotplug = false;
  ScannerClient client(o);
  ASSERT_TRUE(client.usb->wait_streaming(3s));
  EXPECT_FALSE(client.usb->stats().hotplug);
  dev.send(0x81, frames(0, 5));
  ASSERT_TRUE(eventually([&] { return client.count() == 5; }));
  ASSERT_TRUE(dev.wait_drained(0x81, 2s));
  dev.unplug();
  ASSERT_TRUE(eventually([&] { return client.usb->stats().disconnects == 1; }));
  dev.plug();
  ASSERT_TRUE(client.usb->wait_streaming(3s, 2)) << client.usb->stats().last_error;
  dev.send(0x81, frames(0, 5));
  ASSERT_TRUE(eventually([&] { return client.count() == 10; }));
}

TEST(UsbDevice, AStalledEndpointIsClearedAndStreamingResumes) {
  UsbTestbed bed;
  EmulatedUsbDevice dev(bed, scanner_description);
  dev.plug();
  ScannerClient client(scanner_options());
  ASSERT_TRUE(client.usb->wait_streaming(3s));
  dev.send(0x81, frames(0, 10));
  ASSERT_TRUE(eventually([&] { return client.count() == 10; }));
  dev.stall(0x81);
  ASSERT_TRUE(eventually([&] { return dev.clear_halts(0x81) >= 1; })) << client.usb->stats().last_error;
  dev.send(0x81, frames(10, 10));
  ASSERT_TRUE(eventually([&] { return client.count() == 20; })) << client.count();
  auto st = client.usb->stats();
  EXPECT_GE(st.stalls, 1u);
  EXPECT_EQ(st.connects, 1u) << "a stall is cleared in place, not by reconnecting";
  EXPECT_NE(st.last_error.find("bulk transfer on endpoint 0x81 stalled"), std::string::npos) << st.last_error;
  EXPECT_EQ(client.stats().frames_missing, 0u);
}

}  // namespace
