// usb-scanner: a profile-streaming range scanner front end on USB (docs/usb-scanner-protocol.md).
// Bulk IN bytes are parsed on the USB event thread; accepted profiles wait in a bounded queue
// (oldest dropped and counted when the brick falls behind) and are emitted from tick() as range
// profiles and, when image_profiles > 0, stacked into range images of that many profiles.
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>

#include "sfc/plugin.hpp"
#include "sfc/usb/bulk_device.hpp"
#include "sfc/usb/framing_parser.hpp"

namespace {

using namespace std::chrono_literals;

int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

struct Profile {
  sfc::usb::ProfileHeader header;
  std::vector<uint16_t> range;
  int64_t time_ns;
  uint64_t missing_before;  // frames lost just before this one (sequence gap)
  bool session_start;
};

class UsbScanner : public sfc::Module {
 public:
  UsbScanner(sfc::Host& host, const nlohmann::json& c)
      : Module(host),
        image_profiles_(c.at("image_profiles")),
        emit_profiles_(c.at("emit_profiles")),
        queue_limit_(c.at("queue_profiles")),
        device_clock_(c.at("timestamps") == "device") {
    options_.device = {c.at("vendor_id").get<uint16_t>(), c.at("product_id").get<uint16_t>(),
                       c.at("serial").get<std::string>()};
    options_.interface_number = c.at("interface");
    options_.in_endpoint = c.at("in_endpoint").get<uint8_t>();
    options_.transfer_bytes = c.at("transfer_bytes");
    options_.transfers_in_flight = c.at("transfers_in_flight");
    options_.transfer_timeout = std::chrono::milliseconds(c.at("transfer_timeout_ms").get<int64_t>());
    options_.reconnect_initial = std::chrono::milliseconds(c.at("reconnect_initial_ms").get<int64_t>());
    options_.reconnect_max = std::chrono::milliseconds(c.at("reconnect_max_ms").get<int64_t>());
    options_.use_hotplug = c.at("use_hotplug");
    if (auto err = sfc::usb::validate(options_)) throw sfc::FatalError(*err);
  }

  void start() override {
    parser_ = std::make_unique<sfc::usb::FramingParser>([this](const sfc::usb::ProfileFrame& f) { on_frame(f); });
    sfc::usb::BulkDeviceCallbacks cb;
    cb.on_data = [this](std::span<const uint8_t> b) { parser_->feed(b); };
    cb.on_connect = [this] {
      parser_->restart_sequence();
      last_missing_ = parser_->stats().frames_missing;
      session_start_ = true;
      host().info("scanner " + options_.device.describe() + " streaming");
    };
    cb.on_disconnect = [this] {
      parser_->finish();
      host().warn("scanner " + options_.device.describe() + " disconnected: " + device_->stats().last_error);
    };
    device_ = std::make_unique<sfc::usb::BulkDevice>(options_, std::move(cb));
  }

  bool tick() override {
    std::deque<Profile> ready;
    {
      std::unique_lock lock(m_);
      cv_.wait_for(lock, 100ms, [&] { return !queue_.empty(); });
      ready.swap(queue_);
    }
    for (auto& p : ready) emit(p);
    report_problems();
    return true;
  }

  void stop() override {
    if (device_) device_->stop();
    if (image_rows_ > 0) flush_image();
    if (parser_) {
      const auto& s = parser_->stats();
      host().info("scanner " + options_.device.describe() + ": " + std::to_string(s.frames) + " frames, " +
                  std::to_string(s.bad_crc) + " bad CRC, " + std::to_string(s.truncated) + " truncated, " +
                  std::to_string(s.frames_missing) + " missing, " + std::to_string(dropped_) + " dropped");
    }
    device_.reset();
  }

 private:
  // USB event thread.
  void on_frame(const sfc::usb::ProfileFrame& f) {
    Profile p{f.header, std::vector<uint16_t>(f.header.columns), wall_ns(), parser_->stats().frames_missing - last_missing_,
              session_start_};
    last_missing_ = parser_->stats().frames_missing;
    session_start_ = false;
    f.copy_range(p.range);
    if (device_clock_) {
      if (p.session_start) clock_offset_ = p.time_ns - static_cast<int64_t>(f.header.timestamp_ns);
      p.time_ns = static_cast<int64_t>(f.header.timestamp_ns) + clock_offset_;
    }
    {
      std::lock_guard lock(m_);
      queue_.push_back(std::move(p));
      while (queue_.size() > queue_limit_) {
        queue_.pop_front();
        ++dropped_;
      }
    }
    cv_.notify_one();
  }

  void emit(const Profile& p) {
    if (p.header.flags & sfc::usb::profile_flag_scan_start) {
      ++scan_;
      profile_in_scan_ = 0;
      if (image_rows_ > 0) flush_image();
    }
    profile_in_scan_ += p.missing_before;
    if (emit_profiles_) {
      auto out = host().make_range_profile(p.header.columns, p.header.bins, p.header.no_measurement,
                                           static_cast<uint32_t>(profile_in_scan_));
      std::copy(p.range.begin(), p.range.end(), out.range().begin());
      out.set_timestamp_ns(p.time_ns);
      out.set_frame_id(scan_);
      host().emit(0, std::move(out));
    }
    ++profile_in_scan_;
    if (image_profiles_ > 0) stack(p);
  }

  // Rows of lost profiles stay no_measurement, so an image keeps its geometry across gaps.
  void stack(const Profile& p) {
    if (image_rows_ > 0 && (p.header.columns != image_columns_ || p.session_start)) flush_image();
    if (image_rows_ == 0) {
      image_columns_ = p.header.columns;
      image_bins_ = p.header.bins;
      image_no_measurement_ = p.header.no_measurement;
      image_.assign(size_t{image_columns_} * image_profiles_, p.header.no_measurement);
      image_time_ = p.time_ns;
    } else {
      image_rows_ = std::min<uint64_t>(image_rows_ + p.missing_before, image_profiles_);
    }
    if (image_rows_ < image_profiles_) {
      std::copy(p.range.begin(), p.range.end(), image_.begin() + static_cast<std::ptrdiff_t>(image_rows_ * image_columns_));
      ++image_rows_;
    }
    if (image_rows_ >= image_profiles_) flush_image();
  }

  void flush_image() {
    auto out = host().make_range_image(image_columns_, image_profiles_, image_bins_, image_no_measurement_, false);
    std::copy(image_.begin(), image_.end(), out.range().begin());
    out.set_timestamp_ns(image_time_);
    out.set_frame_id(++images_);
    host().emit(1, std::move(out));
    image_rows_ = 0;
  }

  void report_problems() {
    auto now = std::chrono::steady_clock::now();
    if (now < next_report_) return;
    next_report_ = now + 1s;
    const auto& s = parser_->stats();  // counters only grow; a torn read is harmless here
    uint64_t bad = s.bad_crc + s.bad_header + s.truncated + s.frames_missing + dropped_;
    if (bad != reported_bad_) {
      reported_bad_ = bad;
      host().warn("scanner " + options_.device.describe() + ": " + std::to_string(s.bad_crc) + " bad CRC, " +
                  std::to_string(s.bad_header) + " bad headers, " + std::to_string(s.truncated) + " truncated, " +
                  std::to_string(s.sequence_gaps) + " sequence gaps (" + std::to_string(s.frames_missing) +
                  " frames missing), " + std::to_string(dropped_) + " dropped behind a full queue");
    }
  }

  sfc::usb::BulkDeviceOptions options_;
  const uint32_t image_profiles_;
  const bool emit_profiles_;
  const size_t queue_limit_;
  const bool device_clock_;
  std::unique_ptr<sfc::usb::FramingParser> parser_;
  std::unique_ptr<sfc::usb::BulkDevice> device_;

  std::mutex m_;
  std::condition_variable cv_;
  std::deque<Profile> queue_;
  uint64_t dropped_ = 0;  // guarded by m_
  // USB event thread.
  uint64_t last_missing_ = 0;
  bool session_start_ = true;
  int64_t clock_offset_ = 0;
  // Module thread.
  uint64_t scan_ = 0, profile_in_scan_ = 0, images_ = 0, reported_bad_ = 0;
  std::vector<uint16_t> image_;
  uint64_t image_rows_ = 0;
  uint32_t image_columns_ = 0;
  uint16_t image_bins_ = 0, image_no_measurement_ = 0;
  int64_t image_time_ = 0;
  std::chrono::steady_clock::time_point next_report_{};
};

constexpr sfc_port outputs[] = {
    {"profiles", SFC_FRAME_RANGE_PROFILE, "one frame per accepted profile; frame id = scan number"},
    {"images", SFC_FRAME_RANGE_IMAGE, "image_profiles profiles stacked (only when image_profiles > 0)"}};

}  // namespace

SFC_PLUGIN(UsbScanner, "usb-scanner", "1.0.0", "USB profile-streaming range scanner (SFCP framing over bulk IN)",
           SFC_KIND_SENSOR, sfc::no_ports, outputs, R"schema({
  "type": "object",
  "additionalProperties": false,
  "required": ["vendor_id", "product_id"],
  "properties": {
    "vendor_id":            {"type": "integer", "minimum": 1, "maximum": 65535, "description": "USB vendor id (decimal; 0x1209 = 4617)"},
    "product_id":           {"type": "integer", "minimum": 0, "maximum": 65535},
    "serial":               {"type": "string", "default": "", "description": "iSerialNumber to select; empty = first matching device"},
    "interface":            {"type": "integer", "minimum": 0, "maximum": 255, "default": 0},
    "in_endpoint":          {"type": "integer", "minimum": 129, "maximum": 143, "default": 129, "description": "bulk IN endpoint address (129 = 0x81)"},
    "transfer_bytes":       {"type": "integer", "minimum": 64, "maximum": 1048576, "default": 16384},
    "transfers_in_flight":  {"type": "integer", "minimum": 1, "maximum": 64, "default": 4},
    "transfer_timeout_ms":  {"type": "integer", "minimum": 1, "maximum": 60000, "default": 1000},
    "reconnect_initial_ms": {"type": "integer", "minimum": 1, "maximum": 60000, "default": 100},
    "reconnect_max_ms":     {"type": "integer", "minimum": 1, "maximum": 600000, "default": 5000},
    "use_hotplug":          {"type": "boolean", "default": true, "description": "false: poll for the device"},
    "image_profiles":       {"type": "integer", "minimum": 0, "maximum": 65536, "default": 0, "description": "stack this many profiles into a range image; 0 = no images"},
    "emit_profiles":        {"type": "boolean", "default": true},
    "queue_profiles":       {"type": "integer", "minimum": 1, "maximum": 1000000, "default": 4096, "description": "profiles buffered between USB and the brick; the oldest are dropped beyond"},
    "timestamps":           {"type": "string", "enum": ["device", "host"], "default": "device", "description": "device: the device clock anchored to host time at connection; host: arrival time"}
  }
})schema");
