// A GQ GMC-320's firmware behind an emulated CH340, for the tests: the CH340's vendor control
// requests are accepted, commands are collected from bulk OUT 0x02, <GETVER>> is answered on bulk
// IN 0x82, and beat() sends one heartbeat the way the counter does once a second.
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include "emulated_usb_device.hpp"
#include "sfc/usb/ch340.hpp"

namespace sfc::test {

// The counter's firmware, as far as GQ-RFC1201 describes it: commands arrive on bulk OUT 0x02
// (possibly split), replies and heartbeats leave on bulk IN 0x82.
struct GmcFirmware {
  EmulatedUsbDevice& dev;
  std::string version = "GMC-320Re 4.20";
  std::mutex m;
  std::string pending;
  std::vector<std::string> commands;
  bool heartbeat = false;

  explicit GmcFirmware(EmulatedUsbDevice& d) : dev(d) {
    dev.on_control = [](const SetupPacket& s, std::span<const uint8_t>) -> std::optional<std::vector<uint8_t>> {
      if (s.request_type == 0xC0 && s.request == sfc::usb::ch340::request_read_version) return std::vector<uint8_t>{0x30, 0x00};
      if (s.request_type == 0x40) return std::vector<uint8_t>{};
      return std::nullopt;
    };
    dev.on_out = [this](uint8_t, std::vector<uint8_t> data) {
      std::lock_guard lock(m);
      pending.append(data.begin(), data.end());
      for (size_t end; (end = pending.find(">>")) != std::string::npos;) {
        std::string c = pending.substr(0, end + 2);
        pending.erase(0, end + 2);
        commands.push_back(c);
        if (c == "<GETVER>>")
          dev.send(0x82, {reinterpret_cast<const uint8_t*>(version.data()), version.size()});
        else if (c == "<HEARTBEAT1>>")
          heartbeat = true;
        else if (c == "<HEARTBEAT0>>")
          heartbeat = false;
      }
    };
  }
  bool heartbeat_on() {
    std::lock_guard lock(m);
    return heartbeat;
  }
  std::vector<std::string> log() {
    std::lock_guard lock(m);
    return commands;
  }
  void beat(uint16_t raw) {
    const uint8_t b[2] = {static_cast<uint8_t>(raw >> 8), static_cast<uint8_t>(raw)};
    dev.send(0x82, b);
  }
};

}  // namespace sfc::test
