#include "sfc/usb/gmc_counter.hpp"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

#include "sfc/usb/ch340.hpp"
#include "sfc/usb/gmc_protocol.hpp"
#include "sfc/usb/usb_error.hpp"

namespace sfc::usb {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

GmcOptions::GmcOptions() {
  usb.device = {ch340::vendor_id, ch340::product_id, ""};
  usb.in_endpoint = ch340::bulk_in;
  usb.out_endpoint = ch340::bulk_out;
  usb.transfer_bytes = 64;  // a few serial bytes per second: small transfers complete promptly
  usb.transfers_in_flight = 2;
}

struct GmcCounter::Impl {
  GmcOptions o;
  std::unique_ptr<BulkDevice> device;

  mutable std::mutex m;
  std::condition_variable cv;
  std::deque<uint8_t> input;  // guarded by m
  uint64_t connection = 0;    // guarded by m: bumped on every connect and disconnect
  GmcStats stats;             // guarded by m (usb filled in on demand)

  // Consumer thread only.
  uint64_t handled_connection = 0;
  bool ready = false;
  gmc::HeartbeatDecoder decoder;
  std::deque<GmcSample> samples;
  Clock::time_point last_heartbeat{}, next_handshake{};
  uint64_t session = 0;

  void fail(const std::string& why) {
    std::lock_guard lock(m);
    ++stats.handshake_failures;
    stats.last_error = why;
  }

  bool send(std::string_view command) {
    return device->write({reinterpret_cast<const uint8_t*>(command.data()), command.size()});
  }

  // Reads exactly n bytes or gives up at the deadline.
  std::optional<std::vector<uint8_t>> read_exactly(size_t n, Clock::time_point deadline) {
    std::unique_lock lock(m);
    if (!cv.wait_until(lock, deadline, [&] { return input.size() >= n; })) return std::nullopt;
    std::vector<uint8_t> out(input.begin(), input.begin() + static_cast<std::ptrdiff_t>(n));
    input.erase(input.begin(), input.begin() + static_cast<std::ptrdiff_t>(n));
    return out;
  }

  void handshake(uint64_t current) {
    const std::string name = o.usb.device.describe();
    ready = false;
    next_handshake = Clock::now() + o.reply_timeout;
    {
      std::lock_guard lock(m);
      ++stats.handshakes;
    }
    if (!send(gmc::command_heartbeat_off)) return fail("GMC counter " + name + ": cannot send <HEARTBEAT0>>: not connected");
    std::this_thread::sleep_for(o.settle);  // a heartbeat already on its way must not pass for a reply
    {
      std::lock_guard lock(m);
      input.clear();
    }
    if (!send(gmc::command_version)) return fail("GMC counter " + name + ": cannot send <GETVER>>: not connected");
    auto reply = read_exactly(gmc::version_reply_bytes, Clock::now() + o.reply_timeout);
    if (!reply)
      return fail("GMC counter " + name + ": no reply to <GETVER>> within " + std::to_string(o.reply_timeout.count()) +
                  " ms; check the baud rate (configured " + std::to_string(o.baud) + ")");
    std::string why;
    auto version = gmc::parse_version(*reply, &why);
    if (!version) return fail("GMC counter " + name + ": " + why);
    if (!send(gmc::command_heartbeat_on)) return fail("GMC counter " + name + ": cannot send <HEARTBEAT1>>: not connected");
    {
      std::lock_guard lock(m);
      stats.version = version->text;
    }
    decoder.reset();
    handled_connection = current;
    ++session;
    ready = true;
    last_heartbeat = Clock::now();
  }

  std::optional<GmcSample> next(milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    for (;;) {
      if (!samples.empty()) {
        auto s = samples.front();
        samples.pop_front();
        return s;
      }
      uint64_t current;
      bool streaming = device->streaming();
      {
        std::lock_guard lock(m);
        current = connection;
      }
      const auto now = Clock::now();
      if (ready && current != handled_connection) {
        ready = false;  // the device went away or came back: its heartbeat must be switched on again
        samples.clear();
      }
      if (ready && now - last_heartbeat > o.heartbeat_timeout) {
        fail("GMC counter " + o.usb.device.describe() + ": no heartbeat for " +
             std::to_string(o.heartbeat_timeout.count()) + " ms; restarting the handshake");
        ready = false;
      }
      if (!ready && streaming && now >= next_handshake) {
        handshake(current);
        continue;
      }
      std::vector<uint8_t> bytes;
      {
        std::unique_lock lock(m);
        const auto until = ready ? deadline : std::min(deadline, std::max(next_handshake, now + milliseconds{10}));
        cv.wait_until(lock, until, [&] { return !input.empty() || connection != current; });
        if (ready && connection == current) {
          bytes.assign(input.begin(), input.end());
          input.clear();
        }
      }
      if (!bytes.empty()) {
        const int64_t t = std::chrono::duration_cast<std::chrono::nanoseconds>(
                              std::chrono::system_clock::now().time_since_epoch()).count();
        decoder.feed(bytes, [&](uint16_t cps) { samples.push_back({cps, t, session}); });
        if (!samples.empty()) {
          last_heartbeat = Clock::now();
          std::lock_guard lock(m);
          stats.samples += samples.size();
        }
        continue;
      }
      if (Clock::now() >= deadline) return std::nullopt;
    }
  }
};

GmcCounter::GmcCounter(GmcOptions options) : impl_(std::make_unique<Impl>()) {
  auto& i = *impl_;
  i.o = std::move(options);
  ch340::setup_requests(i.o.baud);  // throws std::invalid_argument for an unreachable rate
  BulkDeviceCallbacks cb;
  const uint32_t baud = i.o.baud;
  const auto timeout = i.o.reply_timeout;
  const std::string name = i.o.usb.device.describe();
  cb.on_open = [baud, timeout, name](libusb_device_handle* h) { ch340::configure(h, baud, name, timeout); };
  cb.on_data = [&i](std::span<const uint8_t> bytes) {
    {
      std::lock_guard lock(i.m);
      i.input.insert(i.input.end(), bytes.begin(), bytes.end());
    }
    i.cv.notify_all();
  };
  auto bump = [&i] {
    {
      std::lock_guard lock(i.m);
      ++i.connection;
      i.input.clear();
    }
    i.cv.notify_all();
  };
  cb.on_connect = bump;
  cb.on_disconnect = bump;
  i.device = std::make_unique<BulkDevice>(i.o.usb, std::move(cb));
}

GmcCounter::~GmcCounter() { stop(); }

void GmcCounter::stop() {
  if (impl_->device) impl_->device->stop();
}

std::optional<GmcSample> GmcCounter::next_sample(milliseconds timeout) { return impl_->next(timeout); }

GmcStats GmcCounter::stats() const {
  auto usb = impl_->device->stats();
  std::lock_guard lock(impl_->m);
  GmcStats s = impl_->stats;
  s.usb = std::move(usb);
  return s;
}

}  // namespace sfc::usb
