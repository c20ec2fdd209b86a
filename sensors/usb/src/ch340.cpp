#include "sfc/usb/ch340.hpp"

#include <libusb.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "sfc/usb/usb_error.hpp"

namespace sfc::usb::ch340 {

std::optional<BaudDivisor> baud_divisor(uint32_t baud) {
  if (baud == 0) return std::nullopt;
  // The chip divides its 48 MHz clock by 2^(12 - 3 * prescaler - factor), then by the divisor.
  // The fastest base clock whose divisor still fits a byte gives the finest steps.
  for (int ps = 3; ps >= 0; --ps) {
    for (int fact = 1; fact >= 0; --fact) {
      const double base = 48e6 / static_cast<double>(1 << (12 - 3 * ps - fact));
      const long div = std::lround(base / baud);
      if (div < 9 || div > 255) continue;
      const double actual = base / static_cast<double>(div);
      if (std::abs(actual - baud) > 0.02 * baud) return std::nullopt;
      return BaudDivisor{static_cast<uint8_t>(0x80 | (fact << 2) | ps), static_cast<uint8_t>(256 - div), actual};
    }
  }
  return std::nullopt;
}

std::vector<ControlRequest> setup_requests(uint32_t baud) {
  auto d = baud_divisor(baud);
  if (!d) throw std::invalid_argument("CH340 baud rate = " + std::to_string(baud) +
                                      ". Violated constraint: a rate the chip reaches within 2 %, 46 <= baud <= 2000000");
  const uint8_t out = 0x40;  // LIBUSB_REQUEST_TYPE_VENDOR | LIBUSB_RECIPIENT_DEVICE | LIBUSB_ENDPOINT_OUT
  const uint8_t in = 0xC0;   // LIBUSB_REQUEST_TYPE_VENDOR | LIBUSB_RECIPIENT_DEVICE | LIBUSB_ENDPOINT_IN
  return {
      {in, request_read_version, 0, 0, 2},
      {out, request_serial_init, 0, 0, 0},
      {out, request_write_register, registers_baud, static_cast<uint16_t>(d->divisor << 8 | d->prescaler), 0},
      {out, request_write_register, registers_line, line_8n1, 0},
      {out, request_modem_control, static_cast<uint16_t>(~(modem_dtr | modem_rts) & 0xFF), 0, 0},
  };
}

void configure(libusb_device_handle* handle, uint32_t baud, std::string_view device, std::chrono::milliseconds timeout) {
  for (const auto& r : setup_requests(baud)) {
    unsigned char data[8] = {};
    int n = libusb_control_transfer(handle, r.request_type, r.request, r.value, r.index, data, r.length,
                                    static_cast<unsigned>(timeout.count()));
    if (n < 0) {
      char call[96];
      std::snprintf(call, sizeof call, "CH340 control request 0x%02x (wValue 0x%04x, wIndex 0x%04x)", r.request,
                    r.value, r.index);
      throw UsbError(n, call, device);
    }
    if (r.length > 0 && n != r.length)
      throw UsbError("USB device " + std::string(device) + ": CH340 version request returned " + std::to_string(n) +
                     " bytes, expected " + std::to_string(r.length) + "; is this a CH340?");
  }
}

}  // namespace sfc::usb::ch340
