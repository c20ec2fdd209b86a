// libusb failures as messages a person can act on: which device, which call, what libusb said,
// and what usually fixes it.
//
//   int r = libusb_claim_interface(handle, 0);
//   if (r < 0) throw sfc::usb::UsbError(r, "libusb_claim_interface(interface 0)", "1a86:7523");
//   // -> "USB device 1a86:7523: libusb_claim_interface(interface 0) failed: LIBUSB_ERROR_BUSY
//   //     (Resource busy); another program or kernel driver holds the interface: close it or ..."
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace sfc::usb {

// The message for libusb return code `code` (a negative libusb_error) from `call` on `device`.
std::string usb_error_message(int code, std::string_view call, std::string_view device);
// The message for a failed transfer (a libusb_transfer_status) on endpoint `endpoint`.
std::string transfer_error_message(int status, unsigned endpoint, std::string_view device);

class UsbError : public std::runtime_error {
 public:
  UsbError(int code, std::string_view call, std::string_view device)
      : std::runtime_error(usb_error_message(code, call, device)), code_(code) {}
  // A failure that is not a libusb return code (a device that answers nonsense).
  explicit UsbError(const std::string& message) : std::runtime_error(message), code_(0) {}
  int code() const { return code_; }

 private:
  int code_;
};

}  // namespace sfc::usb
