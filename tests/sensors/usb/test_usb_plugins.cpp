// The usb-scanner and gmc-geiger plugins in a running brick, against umockdev-emulated devices:
// what reaches a sink, frame by frame.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "emulated_usb_device.hpp"
#include "gmc_firmware.hpp"
#include "sfc/core/brick.hpp"
#include "sfc/manifest/manifest.hpp"
#include "sfc/usb/profile_frame.hpp"

namespace {

using namespace std::chrono_literals;
using sfc::test::EmulatedUsbDevice;
using sfc::test::UsbTestbed;

struct Scratch {
  std::filesystem::path dir;
  Scratch() {
    std::string t = (std::filesystem::temp_directory_path() / "sfc-usb-XXXXXX").string();
    dir = ::mkdtemp(t.data());
  }
  ~Scratch() { std::filesystem::remove_all(dir); }
};

template <class F>
bool eventually(F&& f, std::chrono::milliseconds timeout = 5s) {
  auto end = std::chrono::steady_clock::now() + timeout;
  while (!f()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

std::vector<uint8_t> frames(uint32_t first, uint32_t count, uint16_t columns, uint32_t skip = ~0u) {
  std::vector<uint8_t> wire;
  std::vector<uint16_t> range(columns);
  for (uint32_t s = first; s < first + count; ++s) {
    for (uint16_t c = 0; c < columns; ++c) range[c] = static_cast<uint16_t>((s + c) % 256);
    sfc::usb::ProfileHeader h;
    h.sequence = s;
    h.timestamp_ns = 1'000'000'000ull + 2'000'000ull * s;
    const size_t start = wire.size();
    sfc::usb::encode_profile_frame(h, range, wire);
    if (s == skip) wire[start + 30] ^= 0x55;  // corrupt: the parser drops it, a gap follows
  }
  return wire;
}

uint64_t frames_out(sfc::core::Brick& brick, const std::string& module) {
  for (auto& h : brick.health())
    if (h.module == module) return h.frames_out;
  return 0;
}

nlohmann::json run_brick(const Scratch& s, const std::string& modules, const std::string& sink_inputs,
                         const std::function<void(sfc::core::Brick&)>& drive) {
  auto manifest = s.dir / "brick.yaml";
  std::ofstream(manifest) << "brick: usb-test\nplugin_paths: [" << SFC_BRICK_PLUGIN_DIR << ", " << SFC_USB_TEST_PLUGIN_DIR
                          << "]\nmodules:\n"
                          << modules << "  - name: sink\n    kind: comms\n    plugin: usb-test-sink\n    inputs: " << sink_inputs
                          << "\n    config: {report: "
                          << (s.dir / "sink.json").string() << "}\n";
  auto brick = sfc::core::Brick::build(sfc::manifest::parse_manifest_file(manifest));
  auto err = brick->start();
  EXPECT_FALSE(err) << *err;
  drive(*brick);
  brick->request_stop();
  EXPECT_TRUE(brick->wait(10s));
  brick.reset();
  std::ifstream in(s.dir / "sink.json");
  if (!in) return nullptr;
  return nlohmann::json::parse(in);
}

TEST(UsbPlugins, ScannerEmitsProfilesAndImagesAndSkipsACorruptFrame) {
  UsbTestbed bed;
  EmulatedUsbDevice dev(bed, std::string(SFC_USB_DEVICES_DIR) + "/sfcp-scanner.umockdev");
  dev.plug();
  Scratch s;
  auto report = run_brick(s,
                          "  - name: scanner\n    kind: sensor\n    plugin: usb-scanner\n"
                          "    config: {vendor_id: 4617, product_id: 1, image_profiles: 4, transfer_bytes: 4096,"
                          " reconnect_initial_ms: 20}\n",
                          "{profiles: scanner.profiles, images: scanner.images}", [&](sfc::core::Brick& brick) {
                            ASSERT_TRUE(eventually([&] { return dev.claims() == 1; }));
                            dev.send(0x81, frames(0, 10, 128, 5));
                            // 9 profiles and 2 complete images; the third image is flushed at stop.
                            ASSERT_TRUE(eventually([&] { return frames_out(brick, "scanner") == 11; }))
                                << frames_out(brick, "scanner");
                          });
  ASSERT_TRUE(report.is_object());
  const auto& p = report["profiles"];
  ASSERT_EQ(p.size(), 9u);
  std::vector<uint32_t> indices;
  for (const auto& f : p) {
    indices.push_back(f["index"]);
    EXPECT_TRUE(f["values_ok"].get<bool>());
    EXPECT_EQ(f["columns"], 128);
    EXPECT_EQ(f["bins"], 256);
  }
  EXPECT_EQ(indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 6, 7, 8, 9})) << "index 5 lost, and its place kept";
  EXPECT_EQ(p[1]["time"].get<int64_t>() - p[0]["time"].get<int64_t>(), 2'000'000) << "device clock spacing";
  const auto& img = report["images"];
  ASSERT_EQ(img.size(), 3u);
  EXPECT_EQ(img[0]["first_column"], nlohmann::json({0, 1, 2, 3}));
  EXPECT_EQ(img[1]["first_column"], nlohmann::json({4, 0xFFFF, 6, 7})) << "the lost profile's row is no_measurement";
  EXPECT_EQ(img[2]["first_column"], nlohmann::json({8, 9, 0xFFFF, 0xFFFF})) << "partial image flushed at stop";
  EXPECT_EQ(img[0]["width"], 128);
}

TEST(UsbPlugins, ScannerKeepsStreamingAcrossAnUnplug) {
  UsbTestbed bed;
  EmulatedUsbDevice dev(bed, std::string(SFC_USB_DEVICES_DIR) + "/sfcp-scanner.umockdev");
  dev.plug();
  Scratch s;
  auto report = run_brick(s,
                          "  - name: scanner\n    kind: sensor\n    plugin: usb-scanner\n"
                          "    config: {vendor_id: 4617, product_id: 1, transfer_bytes: 4096, reconnect_initial_ms: 20}\n",
                          "{profiles: scanner.profiles}", [&](sfc::core::Brick& brick) {
                            ASSERT_TRUE(eventually([&] { return dev.claims() == 1; }));
                            dev.send(0x81, frames(0, 5, 32));
                            ASSERT_TRUE(eventually([&] { return frames_out(brick, "scanner") == 5; }));
                            ASSERT_TRUE(dev.wait_drained(0x81, 2s));
                            dev.unplug();
                            std::this_thread::sleep_for(100ms);
                            dev.plug();
                            ASSERT_TRUE(eventually([&] { return dev.claims() == 2; }));
                            dev.send(0x81, frames(0, 5, 32));
                            ASSERT_TRUE(eventually([&] { return frames_out(brick, "scanner") == 10; }));
                          });
  ASSERT_TRUE(report.is_object());
  EXPECT_EQ(report["profiles"].size(), 10u);
}

TEST(UsbPlugins, GeigerEmitsCountsPerSecond) {
  UsbTestbed bed;
  EmulatedUsbDevice dev(bed, std::string(SFC_USB_DEVICES_DIR) + "/gmc320-ch340.umockdev");
  sfc::test::GmcFirmware fw(dev);
  dev.plug();
  Scratch s;
  auto report = run_brick(s,
                          "  - name: geiger\n    kind: sensor\n    plugin: gmc-geiger\n"
                          "    config: {settle_ms: 20, reply_timeout_ms: 500, reconnect_initial_ms: 20}\n",
                          "{signal: geiger.cps}", [&](sfc::core::Brick& brick) {
                            ASSERT_TRUE(eventually([&] { return fw.heartbeat_on(); }));
                            for (uint16_t cps : {3, 0, 17}) fw.beat(cps);
                            ASSERT_TRUE(eventually([&] { return frames_out(brick, "geiger") == 3; }));
                          });
  ASSERT_TRUE(report.is_object());
  EXPECT_EQ(report["samples"], nlohmann::json({3.0, 0.0, 17.0}));
  EXPECT_EQ(report["unit"], "cps");
  EXPECT_EQ(report["rate"], 1.0);
}

TEST(UsbPlugins, AMisspeltConfigKeyIsRefusedBeforeAnythingRuns) {
  Scratch s;
  auto manifest = s.dir / "brick.yaml";
  std::ofstream(manifest) << "brick: usb-test\nplugin_paths: [" << SFC_BRICK_PLUGIN_DIR << "]\nmodules:\n"
                          << "  - name: geiger\n    kind: sensor\n    plugin: gmc-geiger\n    config: {baudrate: 57600}\n";
  try {
    sfc::core::Brick::build(sfc::manifest::parse_manifest_file(manifest));
    FAIL() << "accepted an unknown key";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("baudrate"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("baud"), std::string::npos) << e.what();
  }
}

}  // namespace
