// The WCH CH340/CH341 USB-serial bridge (vendor 0x1a86, product 0x7523) as seen from libusb:
// bulk IN 0x82 and bulk OUT 0x02 carry the serial bytes unchanged; line settings are vendor
// control requests. docs/usb.md lists the requests configure() sends and why.
//
//   auto d = sfc::usb::ch340::baud_divisor(57600);   // prescaler 0x87, divisor 0x30, 57692 Bd
//   sfc::usb::ch340::configure(handle, 57600, "1a86:7523", std::chrono::milliseconds(1000));
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

struct libusb_device_handle;

namespace sfc::usb::ch340 {

inline constexpr uint16_t vendor_id = 0x1a86;
inline constexpr uint16_t product_id = 0x7523;
inline constexpr uint8_t bulk_in = 0x82;
inline constexpr uint8_t bulk_out = 0x02;

inline constexpr uint8_t request_read_version = 0x5F;
inline constexpr uint8_t request_read_register = 0x95;
inline constexpr uint8_t request_write_register = 0x9A;
inline constexpr uint8_t request_serial_init = 0xA1;
inline constexpr uint8_t request_modem_control = 0xA4;
// Register pairs written by one WRITE_REGISTER request (wValue = second << 8 | first).
inline constexpr uint16_t registers_baud = 0x1312;  // 0x12 prescaler, 0x13 divisor
inline constexpr uint16_t registers_line = 0x2518;  // 0x18 line control, 0x25 second line control
inline constexpr uint8_t line_8n1 = 0xC3;           // RX enable | TX enable | 8 data bits, no parity, 1 stop
inline constexpr uint8_t modem_dtr = 0x20, modem_rts = 0x40;  // active low in MODEM_CONTROL's wValue

struct BaudDivisor {
  uint8_t prescaler;  // register 0x12: 0x80 (no FIFO wait) | clock factor << 2 | prescaler 0..3
  uint8_t divisor;    // register 0x13: 256 - clock / baud
  double actual_baud;
};
// The register values for `baud` (from 46 to 2 000 000 Bd), nullopt when it cannot be reached within 2 %.
std::optional<BaudDivisor> baud_divisor(uint32_t baud);

struct ControlRequest {
  uint8_t request_type;  // 0x40 vendor OUT, 0xC0 vendor IN
  uint8_t request;
  uint16_t value;
  uint16_t index;
  uint16_t length;  // bytes read for an IN request
};
// What configure() sends, in order: read version, serial init, baud, line 8N1, DTR+RTS on.
std::vector<ControlRequest> setup_requests(uint32_t baud);

// Sends setup_requests(baud); throws UsbError naming the device and the request that failed.
void configure(libusb_device_handle* handle, uint32_t baud, std::string_view device, std::chrono::milliseconds timeout);

}  // namespace sfc::usb::ch340
