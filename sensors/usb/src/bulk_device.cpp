#include "sfc/usb/bulk_device.hpp"

#include <libusb.h>

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "sfc/usb/usb_error.hpp"

namespace sfc::usb {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

std::string DeviceSelector::describe() const {
  char id[16];
  std::snprintf(id, sizeof id, "%04x:%04x", vendor_id, product_id);
  return serial.empty() ? std::string(id) : std::string(id) + " serial '" + serial + "'";
}

const char* to_string(DeviceState s) {
  switch (s) {
    case DeviceState::searching: return "searching";
    case DeviceState::streaming: return "streaming";
    case DeviceState::backing_off: return "backing_off";
    case DeviceState::stopped: return "stopped";
  }
  return "unknown";
}

std::optional<std::string> validate(const BulkDeviceOptions& o) {
  auto bad = [](const std::string& what, long long v, const std::string& constraint) {
    return "invalid USB device options: " + what + " = " + std::to_string(v) + ". Violated constraint: " + constraint;
  };
  if (o.device.vendor_id == 0) return bad("vendor_id", 0, "1 <= vendor_id <= 0xffff");
  if (o.interface_number < 0 || o.interface_number > 255)
    return bad("interface", o.interface_number, "0 <= interface <= 255");
  if (!(o.in_endpoint & 0x80) || (o.in_endpoint & 0x70))
    return bad("in_endpoint", o.in_endpoint, "an IN endpoint address, 0x81 <= in_endpoint <= 0x8f");
  if (o.out_endpoint != 0 && ((o.out_endpoint & 0x80) || o.out_endpoint > 0x0f))
    return bad("out_endpoint", o.out_endpoint, "0 (none) or an OUT endpoint address, 0x01 <= out_endpoint <= 0x0f");
  if (o.transfer_bytes < 1 || o.transfer_bytes > (1u << 20))
    return bad("transfer_bytes", o.transfer_bytes, "1 <= transfer_bytes <= 1048576");
  if (o.transfers_in_flight < 1 || o.transfers_in_flight > 64)
    return bad("transfers_in_flight", o.transfers_in_flight, "1 <= transfers_in_flight <= 64");
  if (o.transfer_timeout.count() < 1) return bad("transfer_timeout_ms", o.transfer_timeout.count(), "transfer_timeout_ms >= 1");
  if (o.write_timeout.count() < 1) return bad("write_timeout_ms", o.write_timeout.count(), "write_timeout_ms >= 1");
  if (o.reconnect_initial.count() < 1)
    return bad("reconnect_initial_ms", o.reconnect_initial.count(), "reconnect_initial_ms >= 1");
  if (o.reconnect_max < o.reconnect_initial)
    return bad("reconnect_max_ms", o.reconnect_max.count(),
               "reconnect_max_ms >= reconnect_initial_ms = " + std::to_string(o.reconnect_initial.count()));
  return std::nullopt;
}

struct BulkDevice::Impl {
  BulkDeviceOptions o;
  BulkDeviceCallbacks cb;
  std::string name;
  libusb_context* ctx = nullptr;
  bool hotplug = false;
  libusb_hotplug_callback_handle hotplug_handle{};
  std::thread thread;
  std::atomic<bool> stop_requested{false};

  mutable std::mutex m;
  mutable std::condition_variable cv;
  BulkDeviceStats stats;                 // guarded by m
  libusb_device_handle* handle = nullptr;  // written by the event thread under m
  bool accepting_writes = false;           // guarded by m
  std::set<libusb_transfer*> writes;       // guarded by m

  // Event thread only.
  std::vector<libusb_transfer*> ring;
  std::vector<libusb_transfer*> stalled;
  std::atomic<int> in_flight{0};
  bool claimed = false;
  bool lost = false;
  Clock::time_point next_attempt = Clock::now();
  milliseconds backoff{0};

  void set_state(DeviceState s) {
    {
      std::lock_guard lock(m);
      stats.state = s;
    }
    cv.notify_all();
  }
  void record_error(const std::string& message, bool counts_as_error = true) {
    std::lock_guard lock(m);
    stats.last_error = message;
    if (counts_as_error) ++stats.errors;
  }

  void run() {
    while (!stop_requested) {
      auto now = Clock::now();
      if (!handle && now >= next_attempt) attempt();
      if (handle && !lost && !stalled.empty()) clear_stalls();
      if (handle && lost) disconnect();
      milliseconds wait{50};
      if (!handle) {
        auto until = std::chrono::duration_cast<milliseconds>(next_attempt - Clock::now());
        wait = std::clamp(until, milliseconds{1}, milliseconds{50});
      }
      timeval tv{0, static_cast<suseconds_t>(wait.count() * 1000)};
      libusb_handle_events_timeout_completed(ctx, &tv, nullptr);
    }
    if (handle) disconnect();
    set_state(DeviceState::stopped);
  }

  // Finds, opens and claims the device; on failure leaves nothing open and schedules a retry.
  void attempt() {
    libusb_device_handle* h = nullptr;
    try {
      h = find_and_open();
      int r = libusb_set_auto_detach_kernel_driver(h, 1);
      if (r < 0 && r != LIBUSB_ERROR_NOT_SUPPORTED) throw UsbError(r, "libusb_set_auto_detach_kernel_driver", name);
      r = libusb_claim_interface(h, o.interface_number);
      if (r < 0)
        throw UsbError(r, "libusb_claim_interface(interface " + std::to_string(o.interface_number) + ")", name);
      claimed = true;
      {
        std::lock_guard lock(m);
        handle = h;
      }
      if (cb.on_open) cb.on_open(h);
      start_ring();
    } catch (const std::exception& e) {
      abandon(h);
      std::lock_guard lock(m);
      ++stats.failed_attempts;
      stats.last_error = e.what();
      stats.state = DeviceState::backing_off;
      schedule_retry_locked();
      return;
    }
    {
      std::lock_guard lock(m);
      accepting_writes = true;
      ++stats.connects;
      stats.state = DeviceState::streaming;
      backoff = o.reconnect_initial;
      stats.next_backoff = backoff;
    }
    cv.notify_all();
    if (cb.on_connect) cb.on_connect();
  }

  void schedule_retry_locked() {
    backoff = backoff.count() == 0 ? o.reconnect_initial : std::min(backoff * 2, o.reconnect_max);
    next_attempt = Clock::now() + backoff;
    stats.next_backoff = backoff;
  }

  libusb_device_handle* find_and_open() {
    libusb_device** list = nullptr;
    ssize_t n = libusb_get_device_list(ctx, &list);
    if (n < 0) throw UsbError(static_cast<int>(n), "libusb_get_device_list", name);
    libusb_device_handle* found = nullptr;
    int open_error = 0;
    std::string seen_serials;
    for (ssize_t i = 0; i < n && !found; ++i) {
      libusb_device_descriptor d{};
      if (libusb_get_device_descriptor(list[i], &d) < 0) continue;
      if (d.idVendor != o.device.vendor_id || d.idProduct != o.device.product_id) continue;
      libusb_device_handle* h = nullptr;
      int r = libusb_open(list[i], &h);
      if (r < 0) {
        open_error = r;
        continue;
      }
      if (!o.device.serial.empty()) {
        unsigned char serial[256] = {};
        int len = d.iSerialNumber ? libusb_get_string_descriptor_ascii(h, d.iSerialNumber, serial, sizeof serial - 1) : 0;
        std::string s = len > 0 ? std::string(reinterpret_cast<char*>(serial), static_cast<size_t>(len)) : "";
        if (s != o.device.serial) {
          seen_serials += (seen_serials.empty() ? "'" : ", '") + s + "'";
          libusb_close(h);
          continue;
        }
      }
      found = h;
    }
    libusb_free_device_list(list, 1);
    if (found) return found;
    if (open_error) throw UsbError(open_error, "libusb_open", name);
    if (!seen_serials.empty())
      throw UsbError("USB device " + name + " is not connected; devices with this vendor and product id have serial " +
                     seen_serials);
    throw UsbError("USB device " + name + " is not connected (" + std::to_string(n) +
                   " USB devices present); waiting for it to be plugged in");
  }

  void start_ring() {
    for (uint32_t i = 0; i < o.transfers_in_flight; ++i) {
      libusb_transfer* t = libusb_alloc_transfer(0);
      if (!t) throw UsbError(LIBUSB_ERROR_NO_MEM, "libusb_alloc_transfer", name);
      auto* buffer = static_cast<unsigned char*>(std::malloc(o.transfer_bytes));
      if (!buffer) {
        libusb_free_transfer(t);
        throw UsbError(LIBUSB_ERROR_NO_MEM, "allocating a transfer buffer", name);
      }
      libusb_fill_bulk_transfer(t, handle, o.in_endpoint, buffer, static_cast<int>(o.transfer_bytes), &Impl::on_in,
                                this, static_cast<unsigned>(o.transfer_timeout.count()));
      ring.push_back(t);
      if (int r = submit(t); r < 0) throw UsbError(r, submit_call(), name);
    }
  }

  std::string submit_call() const {
    char ep[8];
    std::snprintf(ep, sizeof ep, "0x%02x", o.in_endpoint);
    return std::string("libusb_submit_transfer(bulk IN endpoint ") + ep + ")";
  }

  int submit(libusb_transfer* t) {
    ++in_flight;
    int r = libusb_submit_transfer(t);
    if (r < 0) --in_flight;
    return r;
  }

  void resubmit(libusb_transfer* t) {
    if (lost || stop_requested) return;
    if (int r = submit(t); r < 0) {
      record_error(usb_error_message(r, submit_call(), name), r != LIBUSB_ERROR_NO_DEVICE);
      lost = true;
    }
  }

  static void LIBUSB_CALL on_in(libusb_transfer* t) {
    auto* self = static_cast<Impl*>(t->user_data);
    --self->in_flight;
    switch (t->status) {
      case LIBUSB_TRANSFER_COMPLETED:
      case LIBUSB_TRANSFER_TIMED_OUT: {
        {
          std::lock_guard lock(self->m);
          self->stats.bytes_in += static_cast<uint64_t>(t->actual_length);
          if (t->status == LIBUSB_TRANSFER_COMPLETED)
            ++self->stats.transfers_in;
          else
            ++self->stats.timeouts;
        }
        if (t->actual_length > 0 && self->cb.on_data)
          self->cb.on_data({t->buffer, static_cast<size_t>(t->actual_length)});
        self->resubmit(t);
        break;
      }
      case LIBUSB_TRANSFER_STALL: {
        std::lock_guard lock(self->m);
        ++self->stats.stalls;
        self->stats.last_error = transfer_error_message(t->status, self->o.in_endpoint, self->name) +
                                 "; clearing the halt and resubmitting";
        self->stalled.push_back(t);
        break;
      }
      case LIBUSB_TRANSFER_CANCELLED: break;
      case LIBUSB_TRANSFER_NO_DEVICE:
        self->record_error(transfer_error_message(t->status, self->o.in_endpoint, self->name), false);
        self->lost = true;
        break;
      default:  // ERROR, OVERFLOW: the session is no longer trustworthy; reconnect
        self->record_error(transfer_error_message(t->status, self->o.in_endpoint, self->name));
        self->lost = true;
        break;
    }
  }

  static void LIBUSB_CALL on_out(libusb_transfer* t) {
    auto* self = static_cast<Impl*>(t->user_data);
    {
      std::lock_guard lock(self->m);
      self->writes.erase(t);
      if (t->status == LIBUSB_TRANSFER_COMPLETED) {
        self->stats.bytes_out += static_cast<uint64_t>(t->actual_length);
      } else if (t->status != LIBUSB_TRANSFER_CANCELLED) {
        ++self->stats.errors;
        self->stats.last_error = transfer_error_message(t->status, t->endpoint, self->name);
      }
    }
    if (t->status == LIBUSB_TRANSFER_NO_DEVICE) self->lost = true;
    --self->in_flight;  // FREE_TRANSFER | FREE_BUFFER: libusb frees it after this returns
  }

  static int LIBUSB_CALL on_hotplug(libusb_context*, libusb_device* device, libusb_hotplug_event event, void* user) {
    auto* self = static_cast<Impl*>(user);
    if (event == LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED) {
      if (!self->handle) {  // try now, not at the end of the backoff
        std::lock_guard lock(self->m);
        self->backoff = milliseconds{0};
        self->next_attempt = Clock::now();
      }
    } else if (self->handle && libusb_get_device(self->handle) == device) {
      self->lost = true;
    }
    return 0;
  }

  void clear_stalls() {
    int r = libusb_clear_halt(handle, o.in_endpoint);
    if (r < 0) {
      char ep[8];
      std::snprintf(ep, sizeof ep, "0x%02x", o.in_endpoint);
      record_error(usb_error_message(r, std::string("libusb_clear_halt(endpoint ") + ep + ")", name),
                   r != LIBUSB_ERROR_NO_DEVICE);
      lost = true;
      return;
    }
    auto pending = std::move(stalled);
    stalled.clear();
    for (auto* t : pending) resubmit(t);
  }

  // Ends the session: cancels what is in flight, waits for it, closes the handle.
  void disconnect() {
    {
      std::lock_guard lock(m);
      accepting_writes = false;
      for (auto* t : writes) libusb_cancel_transfer(t);
    }
    for (auto* t : ring) libusb_cancel_transfer(t);
    auto deadline = Clock::now() + std::max(milliseconds{2000}, o.write_timeout * 2);
    while (in_flight > 0 && Clock::now() < deadline) {
      timeval tv{0, 10000};
      libusb_handle_events_timeout_completed(ctx, &tv, nullptr);
    }
    const bool drained = in_flight == 0;
    libusb_device_handle* h = handle;
    {
      std::lock_guard lock(m);
      handle = nullptr;
    }
    if (claimed && !lost) libusb_release_interface(h, o.interface_number);
    claimed = false;
    libusb_close(h);
    if (drained) {
      for (auto* t : ring) {
        std::free(t->buffer);
        libusb_free_transfer(t);
      }
    }  // else libusb still owns them: leaking beats freeing memory a completion may touch
    ring.clear();
    stalled.clear();
    lost = false;
    {
      std::lock_guard lock(m);
      ++stats.disconnects;
      stats.state = stop_requested ? DeviceState::stopped : DeviceState::backing_off;
      backoff = milliseconds{0};
      schedule_retry_locked();
    }
    cv.notify_all();
    if (cb.on_disconnect) cb.on_disconnect();
  }

  // Undoes a partial attempt.
  void abandon(libusb_device_handle* h) {
    if (!h) return;
    if (!ring.empty()) {
      lost = true;
      disconnect();
      std::lock_guard lock(m);
      --stats.disconnects;  // it never counted as connected
      return;
    }
    if (claimed) libusb_release_interface(h, o.interface_number);
    claimed = false;
    libusb_close(h);
    std::lock_guard lock(m);
    handle = nullptr;
  }
};

BulkDevice::BulkDevice(BulkDeviceOptions options, BulkDeviceCallbacks callbacks)
    : options_(std::move(options)), impl_(std::make_unique<Impl>()) {
  if (auto err = validate(options_)) throw std::invalid_argument(*err);
  auto& i = *impl_;
  i.o = options_;
  i.cb = std::move(callbacks);
  i.name = options_.device.describe();
  if (int r = libusb_init(&i.ctx); r < 0) throw UsbError(r, "libusb_init", i.name);
  if (options_.use_hotplug && libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG)) {
    int r = libusb_hotplug_register_callback(
        i.ctx, static_cast<libusb_hotplug_event>(LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED | LIBUSB_HOTPLUG_EVENT_DEVICE_LEFT),
        static_cast<libusb_hotplug_flag>(0), options_.device.vendor_id, options_.device.product_id,
        LIBUSB_HOTPLUG_MATCH_ANY, &Impl::on_hotplug, &i, &i.hotplug_handle);
    i.hotplug = r == LIBUSB_SUCCESS;  // otherwise fall back to polling
  }
  i.stats.hotplug = i.hotplug;
  i.thread = std::thread([&i] { i.run(); });
}

BulkDevice::~BulkDevice() { stop(); }

void BulkDevice::stop() {
  auto& i = *impl_;
  if (!i.ctx) return;
  i.stop_requested = true;
  libusb_interrupt_event_handler(i.ctx);
  if (i.thread.joinable()) i.thread.join();
  if (i.hotplug) libusb_hotplug_deregister_callback(i.ctx, i.hotplug_handle);
  libusb_exit(i.ctx);
  i.ctx = nullptr;
}

bool BulkDevice::write(std::span<const uint8_t> bytes) {
  auto& i = *impl_;
  if (options_.out_endpoint == 0 || bytes.empty()) return false;
  std::lock_guard lock(i.m);
  if (!i.accepting_writes || !i.handle) return false;
  libusb_transfer* t = libusb_alloc_transfer(0);
  auto* buffer = static_cast<unsigned char*>(std::malloc(bytes.size()));
  if (!t || !buffer) {
    std::free(buffer);
    if (t) libusb_free_transfer(t);
    return false;
  }
  std::memcpy(buffer, bytes.data(), bytes.size());
  libusb_fill_bulk_transfer(t, i.handle, options_.out_endpoint, buffer, static_cast<int>(bytes.size()), &Impl::on_out,
                            &i, static_cast<unsigned>(options_.write_timeout.count()));
  t->flags = LIBUSB_TRANSFER_FREE_BUFFER | LIBUSB_TRANSFER_FREE_TRANSFER;
  ++i.in_flight;
  int r = libusb_submit_transfer(t);
  if (r < 0) {
    --i.in_flight;
    char ep[8];
    std::snprintf(ep, sizeof ep, "0x%02x", options_.out_endpoint);
    ++i.stats.errors;
    i.stats.last_error = usb_error_message(r, std::string("libusb_submit_transfer(bulk OUT endpoint ") + ep + ")", i.name);
    libusb_free_transfer(t);  // FREE_BUFFER frees the buffer too
    return false;
  }
  i.writes.insert(t);
  return true;
}

bool BulkDevice::streaming() const {
  std::lock_guard lock(impl_->m);
  return impl_->stats.state == DeviceState::streaming;
}

bool BulkDevice::wait_streaming(std::chrono::milliseconds timeout, uint64_t connects) const {
  std::unique_lock lock(impl_->m);
  return impl_->cv.wait_for(lock, timeout, [&] {
    return impl_->stats.state == DeviceState::streaming && impl_->stats.connects >= connects;
  });
}

BulkDeviceStats BulkDevice::stats() const {
  std::lock_guard lock(impl_->m);
  return impl_->stats;
}

}  // namespace sfc::usb
