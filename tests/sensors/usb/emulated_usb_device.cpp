#include "emulated_usb_device.hpp"

#include <linux/usbdevice_fs.h>
#include <sys/ioctl.h>
#include <umockdev.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace sfc::test {

UsbTestbed::UsbTestbed() : testbed_(umockdev_testbed_new()) {
  if (!umockdev_in_mock_environment())
    throw std::runtime_error("the USB tests must run with libumockdev-preload.so loaded (umockdev-wrapper)");
}
UsbTestbed::~UsbTestbed() { g_object_unref(testbed_); }

namespace {

struct Urb {
  UMockdevIoctlData* urb = nullptr;     // the client's struct usbdevfs_urb, resolved
  UMockdevIoctlData* buffer = nullptr;  // its buffer, resolved
  usbdevfs_urb* view() const { return reinterpret_cast<usbdevfs_urb*>(urb->data); }
};

void release(Urb& u) {
  if (u.buffer) umockdev_ioctl_data_unref(u.buffer);
  if (u.urb) umockdev_ioctl_data_unref(u.urb);
  u = {};
}

}  // namespace

struct EmulatedUsbDevice::Session {
  EmulatedUsbDevice* device;
  std::string devnode;
  UMockdevIoctlBase* handler = nullptr;
  bool unplugged = false;                   // guarded by device->m_
  std::map<uint8_t, std::deque<Urb>> waiting;  // IN URBs the device has not answered
  std::deque<Urb> done;                      // answered, for the host to reap

  ~Session() {
    for (auto& [ep, q] : waiting)
      for (auto& u : q) release(u);
    for (auto& u : done) release(u);
    if (handler) g_object_unref(handler);
  }

  void finish(Urb u, int status, std::span<const uint8_t> data, size_t data_offset = 0) {
    if (!data.empty()) umockdev_ioctl_data_update(u.buffer, data_offset, const_cast<guint8*>(data.data()), static_cast<gint>(data.size()));
    u.view()->status = status;
    u.view()->actual_length = static_cast<int>(data.size());
    done.push_back(u);
  }

  // With device->m_ held: answer waiting IN URBs from the queued bytes or the stall flag.
  void serve(uint8_t ep) {
    auto& q = waiting[ep];
    auto& bytes = device->queued_[ep];
    while (!q.empty()) {
      if (device->stalled_[ep]) {
        finish(q.front(), -EPIPE, {});
        q.pop_front();
        continue;
      }
      if (bytes.empty()) break;
      Urb u = q.front();
      q.pop_front();
      const size_t n = std::min<size_t>(bytes.size(), static_cast<size_t>(u.view()->buffer_length));
      std::vector<uint8_t> chunk(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
      bytes.erase(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
      finish(u, 0, chunk);
    }
    device->cv_.notify_all();
  }

  std::optional<std::vector<uint8_t>> control(const SetupPacket& s, std::span<const uint8_t> out_data) {
    device->control_log_.push_back(s);
    const bool standard = (s.request_type & 0x60) == 0;
    if (standard && s.request == 0x06 && (s.value >> 8) == 0x03) {  // GET_DESCRIPTOR(string)
      const uint8_t index = s.value & 0xFF;
      std::vector<uint8_t> d;
      if (index == 0) {
        d = {4, 3, 0x09, 0x04};  // LANGID en-US
      } else {
        auto it = device->strings.find(index);
        if (it == device->strings.end()) return std::nullopt;
        d = {static_cast<uint8_t>(2 + 2 * it->second.size()), 3};
        for (char c : it->second) d.insert(d.end(), {static_cast<uint8_t>(c), 0});
      }
      if (d.size() > s.length) d.resize(s.length);
      return d;
    }
    if (standard) return std::vector<uint8_t>{};  // SET_CONFIGURATION and friends: accept
    if (!device->on_control) return std::nullopt;
    return device->on_control(s, out_data);
  }

  gboolean handle(UMockdevIoctlClient* client) {
    const gulong request = umockdev_ioctl_client_get_request(client);
    UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
    std::unique_lock lock(device->m_);
    if (unplugged) return gone(client, request, arg);
    switch (request) {
      case USBDEVFS_GET_CAPABILITIES: {
        UMockdevIoctlData* d = umockdev_ioctl_data_resolve(arg, 0, sizeof(guint32), nullptr);
        *reinterpret_cast<guint32*>(d->data) = USBDEVFS_CAP_BULK_CONTINUATION | USBDEVFS_CAP_NO_PACKET_SIZE_LIM |
                                               USBDEVFS_CAP_REAP_AFTER_DISCONNECT | USBDEVFS_CAP_ZERO_PACKET;
        umockdev_ioctl_data_unref(d);
        umockdev_ioctl_client_complete(client, 0, 0);
        return TRUE;
      }
      case USBDEVFS_CLAIMINTERFACE:
      case USBDEVFS_DISCONNECT_CLAIM:
        ++device->claims_;
        umockdev_ioctl_client_complete(client, 0, 0);
        return TRUE;
      case USBDEVFS_RELEASEINTERFACE:
      case USBDEVFS_RESET:
      case USBDEVFS_RESETEP:
      case USBDEVFS_SETCONFIGURATION:
        umockdev_ioctl_client_complete(client, 0, 0);
        return TRUE;
      case USBDEVFS_GETDRIVER:
        umockdev_ioctl_client_complete(client, -1, ENODATA);  // no kernel driver bound
        return TRUE;
      case USBDEVFS_CLEAR_HALT: {
        UMockdevIoctlData* d = umockdev_ioctl_data_resolve(arg, 0, sizeof(unsigned int), nullptr);
        const uint8_t ep = static_cast<uint8_t>(*reinterpret_cast<unsigned int*>(d->data));
        umockdev_ioctl_data_unref(d);
        ++device->clear_halts_[ep];
        device->stalled_[ep] = false;
        umockdev_ioctl_client_complete(client, 0, 0);
        return TRUE;
      }
      case USBDEVFS_SUBMITURB: {
        Urb u;
        u.urb = umockdev_ioctl_data_resolve(arg, 0, sizeof(usbdevfs_urb), nullptr);
        u.buffer = umockdev_ioctl_data_resolve(u.urb, offsetof(usbdevfs_urb, buffer),
                                               static_cast<gsize>(u.view()->buffer_length), nullptr);
        const auto* urb = u.view();
        if (urb->type == USBDEVFS_URB_TYPE_CONTROL) {
          const uint8_t* b = u.buffer->data;
          SetupPacket s{b[0], b[1], static_cast<uint16_t>(b[2] | b[3] << 8), static_cast<uint16_t>(b[4] | b[5] << 8),
                        static_cast<uint16_t>(b[6] | b[7] << 8)};
          auto reply = control(s, std::span<const uint8_t>(b + 8, (s.request_type & 0x80) ? 0 : s.length));
          if (!reply) {
            finish(u, -EPIPE, {});
          } else if (s.request_type & 0x80) {
            finish(u, 0, *reply, 8);
          } else {
            finish(u, 0, {});
            done.back().view()->actual_length = s.length;
          }
        } else if (urb->type == USBDEVFS_URB_TYPE_BULK && (urb->endpoint & 0x80)) {
          waiting[urb->endpoint].push_back(u);
          serve(urb->endpoint);
        } else if (urb->type == USBDEVFS_URB_TYPE_BULK) {
          std::vector<uint8_t> data(u.buffer->data, u.buffer->data + urb->buffer_length);
          const uint8_t ep = urb->endpoint;
          finish(u, 0, {});
          done.back().view()->actual_length = static_cast<int>(data.size());
          if (device->on_out) {
            lock.unlock();  // the script may call send() in reply
            device->on_out(ep, std::move(data));
            lock.lock();
          }
        } else {
          release(u);
          umockdev_ioctl_client_complete(client, -1, EINVAL);
          return TRUE;
        }
        umockdev_ioctl_client_complete(client, 0, 0);
        return TRUE;
      }
      case USBDEVFS_REAPURB:
      case USBDEVFS_REAPURBNDELAY: {
        if (done.empty()) {
          umockdev_ioctl_client_complete(client, -1, EAGAIN);
          return TRUE;
        }
        Urb u = done.front();
        done.pop_front();
        UMockdevIoctlData* ptr = umockdev_ioctl_data_resolve(arg, 0, sizeof(void*), nullptr);
        umockdev_ioctl_data_set_ptr(ptr, 0, u.urb);
        umockdev_ioctl_data_unref(ptr);
        umockdev_ioctl_client_complete(client, 0, 0);
        release(u);
        return TRUE;
      }
      case USBDEVFS_DISCARDURB: {
        const gulong addr = *reinterpret_cast<gulong*>(arg->data);
        for (auto& [ep, q] : waiting) {
          for (auto it = q.begin(); it != q.end(); ++it) {
            if (it->urb->client_addr == addr) {
              Urb u = *it;
              q.erase(it);
              finish(u, -ENOENT, {});
              umockdev_ioctl_client_complete(client, 0, 0);
              return TRUE;
            }
          }
        }
        umockdev_ioctl_client_complete(client, -1, EINVAL);
        return TRUE;
      }
      default:
        return FALSE;
    }
  }

  // As the kernel after a disconnect: the URBs in flight were completed with ESHUTDOWN and can
  // still be reaped (USBDEVFS_CAP_REAP_AFTER_DISCONNECT); everything else fails with ENODEV.
  gboolean gone(UMockdevIoctlClient* client, gulong request, UMockdevIoctlData* arg) {
    if ((request == USBDEVFS_REAPURB || request == USBDEVFS_REAPURBNDELAY) && !done.empty()) {
      Urb u = done.front();
      done.pop_front();
      UMockdevIoctlData* ptr = umockdev_ioctl_data_resolve(arg, 0, sizeof(void*), nullptr);
      umockdev_ioctl_data_set_ptr(ptr, 0, u.urb);
      umockdev_ioctl_data_unref(ptr);
      umockdev_ioctl_client_complete(client, 0, 0);
      release(u);
      return TRUE;
    }
    umockdev_ioctl_client_complete(client, -1, request == USBDEVFS_DISCARDURB ? EINVAL : ENODEV);
    return TRUE;
  }

  // With device->m_ held.
  void disconnect() {
    unplugged = true;
    for (auto& [ep, q] : waiting) {
      while (!q.empty()) {
        finish(q.front(), -ESHUTDOWN, {});
        q.pop_front();
      }
    }
  }

  static gboolean on_ioctl(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer self) {
    return static_cast<Session*>(self)->handle(client);
  }
};

EmulatedUsbDevice::EmulatedUsbDevice(UsbTestbed& testbed, const std::string& description) : testbed_(testbed) {
  std::ifstream in(description);
  if (!in) throw std::runtime_error("cannot read device description " + description);
  std::stringstream ss;
  ss << in.rdbuf();
  text_ = ss.str();
  std::smatch m;
  if (!std::regex_search(text_, m, std::regex("^P: (\\S+)", std::regex::multiline)))
    throw std::runtime_error(description + ": no 'P:' line");
  syspath_ = "/sys" + m[1].str();
  if (!std::regex_search(text_, m, std::regex("^E: DEVNUM=(\\d+)", std::regex::multiline)))
    throw std::runtime_error(description + ": no 'E: DEVNUM=' line");
  base_devnum_ = std::stoi(m[1].str());
}

EmulatedUsbDevice::~EmulatedUsbDevice() {
  if (plugged()) unplug();
  for (auto& s : old_sessions_) umockdev_testbed_detach_ioctl(testbed_.raw(), s->devnode.c_str(), nullptr);
}

std::string EmulatedUsbDevice::description_text(int devnum) const {
  char three[8];
  std::snprintf(three, sizeof three, "%03d", devnum);
  std::string t = std::regex_replace(text_, std::regex("bus/usb/(\\d+)/\\d+"), std::string("bus/usb/$1/") + three);
  t = std::regex_replace(t, std::regex("DEVNUM=\\d+"), std::string("DEVNUM=") + three);
  t = std::regex_replace(t, std::regex("A: devnum=\\d+"), "A: devnum=" + std::to_string(devnum));
  return t;
}

void EmulatedUsbDevice::plug() {
  if (stale_sysfs_) umockdev_testbed_remove_device(testbed_.raw(), syspath_.c_str());
  stale_sysfs_ = false;
  const int devnum = base_devnum_ + plugs_;
  auto s = std::make_shared<Session>();
  s->device = this;
  char node[64];
  std::snprintf(node, sizeof node, "/dev/bus/usb/001/%03d", devnum);
  s->devnode = node;
  s->handler = umockdev_ioctl_base_new();
  g_signal_connect_after(s->handler, "handle-ioctl", G_CALLBACK(&Session::on_ioctl), s.get());
  GError* error = nullptr;
  if (!umockdev_testbed_attach_ioctl(testbed_.raw(), node, s->handler, &error)) {
    std::string why = error ? error->message : "unknown";
    if (error) g_error_free(error);
    throw std::runtime_error("umockdev_testbed_attach_ioctl(" + std::string(node) + "): " + why);
  }
  {
    std::lock_guard lock(m_);
    session_ = s;
    ++plugs_;
  }
  if (!umockdev_testbed_add_from_string(testbed_.raw(), description_text(devnum).c_str(), &error)) {
    std::string why = error ? error->message : "unknown";
    if (error) g_error_free(error);
    throw std::runtime_error("umockdev_testbed_add_from_string: " + why);
  }
}

void EmulatedUsbDevice::unplug() {
  std::shared_ptr<Session> s;
  {
    std::lock_guard lock(m_);
    s = std::move(session_);
    if (!s) return;
    s->disconnect();
  }
  // The sysfs entry stays until the next plug(): libudev in the host reads it for the event.
  umockdev_testbed_uevent(testbed_.raw(), syspath_.c_str(), "remove");
  stale_sysfs_ = true;
  old_sessions_.push_back(std::move(s));
}

bool EmulatedUsbDevice::plugged() const {
  std::lock_guard lock(m_);
  return session_ != nullptr;
}

void EmulatedUsbDevice::send(uint8_t ep, std::span<const uint8_t> bytes) {
  std::lock_guard lock(m_);
  auto& q = queued_[ep];
  q.insert(q.end(), bytes.begin(), bytes.end());
  if (session_) session_->serve(ep);
}

void EmulatedUsbDevice::stall(uint8_t ep) {
  std::lock_guard lock(m_);
  stalled_[ep] = true;
  if (session_) session_->serve(ep);
}

size_t EmulatedUsbDevice::queued(uint8_t ep) const {
  std::lock_guard lock(m_);
  auto it = queued_.find(ep);
  return it == queued_.end() ? 0 : it->second.size();
}

bool EmulatedUsbDevice::wait_drained(uint8_t ep, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(m_);
  return cv_.wait_for(lock, timeout, [&] {
    auto it = queued_.find(ep);
    return (it == queued_.end() || it->second.empty()) && session_ && !session_->waiting[ep].empty();
  });
}

int EmulatedUsbDevice::clear_halts(uint8_t ep) const {
  std::lock_guard lock(m_);
  auto it = clear_halts_.find(ep);
  return it == clear_halts_.end() ? 0 : it->second;
}

int EmulatedUsbDevice::claims() const {
  std::lock_guard lock(m_);
  return claims_;
}

std::vector<SetupPacket> EmulatedUsbDevice::control_log() const {
  std::lock_guard lock(m_);
  return control_log_;
}

}  // namespace sfc::test
