// The GMC-300/320 Geiger counter behind an emulated CH340: the CH340 line setup, a scripted
// command exchange, counts per second, and the handshake again after a replug.
#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <string>
#include <thread>

#include "emulated_usb_device.hpp"
#include "gmc_firmware.hpp"
#include "sfc/usb/ch340.hpp"
#include "sfc/usb/gmc_counter.hpp"
#include "sfc/usb/usb_error.hpp"

namespace {

using namespace std::chrono_literals;
using sfc::test::EmulatedUsbDevice;
using sfc::test::GmcFirmware;
using sfc::test::UsbTestbed;

const std::string gmc_description = std::string(SFC_USB_DEVICES_DIR) + "/gmc320-ch340.umockdev";

template <class F>
bool eventually(F&& f, std::chrono::milliseconds timeout = 3s) {
  auto end = std::chrono::steady_clock::now() + timeout;
  while (!f()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(2ms);
  }
  return true;
}

sfc::usb::GmcOptions fast_options() {
  sfc::usb::GmcOptions o;
  o.settle = 20ms;
  o.reply_timeout = 500ms;
  o.usb.reconnect_initial = 20ms;
  o.usb.reconnect_max = 100ms;
  return o;
}

// Pulls samples until the firmware's heartbeat is on (next_sample runs the handshake).
bool handshake(sfc::usb::GmcCounter& counter, GmcFirmware& fw) {
  return eventually([&] {
    counter.next_sample(10ms);
    return fw.heartbeat_on();
  });
}

TEST(UsbGmcDevice, ScriptedExchangeYieldsCountsPerSecond) {
  UsbTestbed bed;
  EmulatedUsbDevice dev(bed, gmc_description);
  GmcFirmware fw(dev);
  dev.plug();
  sfc::usb::GmcCounter counter(fast_options());
  ASSERT_TRUE(handshake(counter, fw)) << counter.stats().last_error << counter.stats().usb.last_error;
  EXPECT_EQ(fw.log(), (std::vector<std::string>{"<HEARTBEAT0>>", "<GETVER>>", "<HEARTBEAT1>>"}));
  EXPECT_EQ(counter.stats().version, "GMC-320Re 4.20");

  std::vector<sfc::usb::ch340::ControlRequest> vendor;
  for (const auto& s : dev.control_log())
    if ((s.request_type & 0x60) == 0x40) vendor.push_back({s.request_type, s.request, s.value, s.index, s.length});
  const auto expected = sfc::usb::ch340::setup_requests(57600);
  ASSERT_EQ(vendor.size(), expected.size());
  for (size_t i = 0; i < vendor.size(); ++i) {
    EXPECT_EQ(vendor[i].request, expected[i].request) << i;
    EXPECT_EQ(vendor[i].value, expected[i].value) << i;
    EXPECT_EQ(vendor[i].index, expected[i].index) << i;
  }
  EXPECT_EQ(vendor[2].index, 0x3087) << "57600 Bd: divisor 0x30, prescaler 0x87";

  for (uint16_t raw : {5, 7, 0xC003, 120}) fw.beat(raw);
  std::vector<uint16_t> cps;
  while (cps.size() < 4) {
    auto s = counter.next_sample(2s);
    ASSERT_TRUE(s) << "heartbeat " << cps.size() << " missing";
    EXPECT_EQ(s->session, 1u);
    cps.push_back(s->cps);
  }
  EXPECT_EQ(cps, (std::vector<uint16_t>{5, 7, 3, 120})) << "the two reserved top bits are masked";
  EXPECT_EQ(counter.stats().samples, 4u);
}

TEST(UsbGmcDevice, ReplugRedoesTheHandshake) {
  UsbTestbed bed;
  EmulatedUsbDevice dev(bed, gmc_description);
  GmcFirmware fw(dev);
  dev.plug();
  sfc::usb::GmcCounter counter(fast_options());
  ASSERT_TRUE(handshake(counter, fw));
  fw.beat(10);
  auto a = counter.next_sample(2s);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->cps, 10);
  dev.unplug();
  {
    std::lock_guard lock(fw.m);
    fw.heartbeat = false;  // a counter that lost USB power forgets its heartbeat
  }
  ASSERT_TRUE(eventually([&] { return counter.stats().usb.disconnects == 1; }));
  dev.plug();
  ASSERT_TRUE(handshake(counter, fw)) << counter.stats().last_error;
  fw.beat(11);
  auto b = counter.next_sample(2s);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->cps, 11);
  EXPECT_EQ(b->session, 2u);
  EXPECT_EQ(counter.stats().usb.connects, 2u);
  EXPECT_EQ(fw.log().size(), 6u) << "HEARTBEAT0, GETVER, HEARTBEAT1 on each connection";
}

TEST(UsbGmcDevice, ANonGmcReplyIsReportedAndNoSamplesFollow) {
  UsbTestbed bed;
  EmulatedUsbDevice dev(bed, gmc_description);
  GmcFirmware fw(dev);
  fw.version = "HELLO-WORLD!!!";
  dev.plug();
  sfc::usb::GmcCounter counter(fast_options());
  ASSERT_TRUE(eventually([&] {
    counter.next_sample(10ms);
    return counter.stats().handshake_failures >= 1;
  }));
  EXPECT_EQ(counter.stats().last_error,
            "GMC counter 1a86:7523: GMC version reply 'HELLO-WORLD!!!' does not start with 'GMC-'; is this a GQ GMC "
            "counter?");
  EXPECT_FALSE(fw.heartbeat_on());
}

TEST(UsbGmcDevice, ARejectedControlRequestNamesTheRequest) {
  UsbTestbed bed;
  EmulatedUsbDevice dev(bed, gmc_description);
  GmcFirmware fw(dev);
  dev.on_control = [](const sfc::test::SetupPacket& s, std::span<const uint8_t>) -> std::optional<std::vector<uint8_t>> {
    if (s.request == sfc::usb::ch340::request_read_version) return std::vector<uint8_t>{0x30, 0x00};
    return std::nullopt;  // a chip that refuses SERIAL_INIT
  };
  dev.plug();
  sfc::usb::GmcCounter counter(fast_options());
  ASSERT_TRUE(eventually([&] { return counter.stats().usb.failed_attempts >= 1; }));
  EXPECT_EQ(counter.stats().usb.last_error,
            "USB device 1a86:7523: CH340 control request 0xa1 (wValue 0x0000, wIndex 0x0000) failed: LIBUSB_ERROR_PIPE "
            "(Pipe error); the endpoint stalled or the device rejected the request");
}

}  // namespace
