#include "sfc/usb/usb_error.hpp"

#include <libusb.h>

#include <cstdio>

namespace sfc::usb {
namespace {

const char* hint(int code) {
  switch (code) {
    case LIBUSB_ERROR_IO: return "the transfer failed on the bus: check the cable and the hub's power";
    case LIBUSB_ERROR_INVALID_PARAM: return "a parameter was out of range (endpoint, interface or length)";
    case LIBUSB_ERROR_ACCESS:
      return "permission denied: add a udev rule giving the brick's user access to the device "
             "(MODE=\"0660\", GROUP=\"plugdev\")";
    case LIBUSB_ERROR_NO_DEVICE: return "the device was unplugged or reset";
    case LIBUSB_ERROR_NOT_FOUND: return "no such interface or endpoint on this device: check the configured numbers";
    case LIBUSB_ERROR_BUSY:
      return "another program or kernel driver holds the interface: close it or unbind the driver";
    case LIBUSB_ERROR_TIMEOUT: return "the device did not answer within the configured timeout";
    case LIBUSB_ERROR_OVERFLOW: return "the device sent more data than the transfer buffer holds";
    case LIBUSB_ERROR_PIPE: return "the endpoint stalled or the device rejected the request";
    case LIBUSB_ERROR_INTERRUPTED: return "the call was interrupted";
    case LIBUSB_ERROR_NO_MEM: return "out of memory";
    case LIBUSB_ERROR_NOT_SUPPORTED: return "this platform or device does not support the operation";
    default: return "unexpected libusb error";
  }
}

}  // namespace

std::string usb_error_message(int code, std::string_view call, std::string_view device) {
  return "USB device " + std::string(device) + ": " + std::string(call) + " failed: " + libusb_error_name(code) +
         " (" + libusb_strerror(code) + "); " + hint(code);
}

std::string transfer_error_message(int status, unsigned endpoint, std::string_view device) {
  char ep[8];
  std::snprintf(ep, sizeof ep, "0x%02x", endpoint & 0xFF);
  const char* what = "failed";
  int code = LIBUSB_ERROR_OTHER;
  switch (status) {
    case LIBUSB_TRANSFER_ERROR: what = "failed"; code = LIBUSB_ERROR_IO; break;
    case LIBUSB_TRANSFER_TIMED_OUT: what = "timed out"; code = LIBUSB_ERROR_TIMEOUT; break;
    case LIBUSB_TRANSFER_STALL: what = "stalled"; code = LIBUSB_ERROR_PIPE; break;
    case LIBUSB_TRANSFER_NO_DEVICE: what = "lost its device"; code = LIBUSB_ERROR_NO_DEVICE; break;
    case LIBUSB_TRANSFER_OVERFLOW: what = "overflowed"; code = LIBUSB_ERROR_OVERFLOW; break;
    case LIBUSB_TRANSFER_CANCELLED: what = "was cancelled"; code = LIBUSB_ERROR_INTERRUPTED; break;
    default: break;
  }
  return "USB device " + std::string(device) + ": bulk transfer on endpoint " + ep + " " + what + " (" +
         libusb_error_name(code) + "); " + hint(code);
}

}  // namespace sfc::usb
