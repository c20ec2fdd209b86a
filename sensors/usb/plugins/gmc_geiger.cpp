// gmc-geiger: a GQ GMC-300/320 Geiger counter on a CH340 USB-serial bridge, emitting its
// counts per second as 1D signal frames (unit "cps", 1 Hz). The radiation sensor of the NCB brick.
#include <chrono>

#include "sfc/plugin.hpp"
#include "sfc/usb/gmc_counter.hpp"

namespace {

using namespace std::chrono_literals;

class GmcGeiger : public sfc::Module {
 public:
  GmcGeiger(sfc::Host& host, const nlohmann::json& c) : Module(host), samples_per_frame_(c.at("samples_per_frame")) {
    auto& u = options_.usb;
    u.device = {c.at("vendor_id").get<uint16_t>(), c.at("product_id").get<uint16_t>(), c.at("serial").get<std::string>()};
    u.transfer_timeout = std::chrono::milliseconds(c.at("transfer_timeout_ms").get<int64_t>());
    u.reconnect_initial = std::chrono::milliseconds(c.at("reconnect_initial_ms").get<int64_t>());
    u.reconnect_max = std::chrono::milliseconds(c.at("reconnect_max_ms").get<int64_t>());
    u.use_hotplug = c.at("use_hotplug");
    options_.baud = c.at("baud");
    options_.reply_timeout = std::chrono::milliseconds(c.at("reply_timeout_ms").get<int64_t>());
    options_.heartbeat_timeout = std::chrono::milliseconds(c.at("heartbeat_timeout_ms").get<int64_t>());
    options_.settle = std::chrono::milliseconds(c.at("settle_ms").get<int64_t>());
    if (auto err = sfc::usb::validate(u)) throw sfc::FatalError(*err);
  }

  void start() override {
    try {
      counter_ = std::make_unique<sfc::usb::GmcCounter>(options_);
    } catch (const std::invalid_argument& e) {
      throw sfc::FatalError(e.what());
    }
  }

  bool tick() override {
    auto s = counter_->next_sample(100ms);
    if (!s) {
      report();
      return true;
    }
    if (!pending_.empty() && s->session != session_) flush();  // a reconnect breaks the even spacing
    if (pending_.empty()) first_time_ = s->time_ns;
    session_ = s->session;
    pending_.push_back(s->cps);
    if (pending_.size() >= samples_per_frame_) flush();
    return true;
  }

  void stop() override {
    if (!pending_.empty()) flush();
    if (counter_) {
      auto st = counter_->stats();
      host().info("GMC counter " + options_.usb.device.describe() + " (" + st.version + "): " +
                  std::to_string(st.samples) + " samples, " + std::to_string(st.usb.connects) + " connections");
      counter_->stop();
    }
    counter_.reset();
  }

 private:
  void flush() {
    auto out = host().make_signal_1d(pending_.size(), 1.0, "cps");
    std::copy(pending_.begin(), pending_.end(), out.samples().begin());
    out.set_timestamp_ns(first_time_);
    out.set_frame_id(session_);
    host().emit(0, std::move(out));
    pending_.clear();
  }

  void report() {
    auto st = counter_->stats();
    std::string problem = st.last_error.empty() ? st.usb.last_error : st.last_error;
    if (!problem.empty() && problem != reported_) {
      reported_ = problem;
      host().warn(problem);
    }
  }

  sfc::usb::GmcOptions options_;
  const size_t samples_per_frame_;
  std::unique_ptr<sfc::usb::GmcCounter> counter_;
  std::vector<double> pending_;
  int64_t first_time_ = 0;
  uint64_t session_ = 0;
  std::string reported_;
};

constexpr sfc_port outputs[] = {{"cps", SFC_FRAME_SIGNAL_1D, "counts per second, 1 Hz, unit cps"}};

}  // namespace

SFC_PLUGIN(GmcGeiger, "gmc-geiger", "1.0.0", "GQ GMC-300/320 Geiger counter over a CH340 USB-serial bridge",
           SFC_KIND_SENSOR, sfc::no_ports, outputs, R"schema({
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "vendor_id":            {"type": "integer", "minimum": 1, "maximum": 65535, "default": 6790, "description": "6790 = 0x1a86 (WCH)"},
    "product_id":           {"type": "integer", "minimum": 0, "maximum": 65535, "default": 29987, "description": "29987 = 0x7523 (CH340)"},
    "serial":               {"type": "string", "default": "", "description": "iSerialNumber to select (a CH340 usually has none)"},
    "baud":                 {"type": "integer", "minimum": 1200, "maximum": 2000000, "default": 57600, "description": "GMC-300/320: 57600; newer GMC-320 firmware: 115200"},
    "samples_per_frame":    {"type": "integer", "minimum": 1, "maximum": 3600, "default": 1},
    "reply_timeout_ms":     {"type": "integer", "minimum": 10, "maximum": 60000, "default": 2000},
    "heartbeat_timeout_ms": {"type": "integer", "minimum": 1100, "maximum": 600000, "default": 5000},
    "settle_ms":            {"type": "integer", "minimum": 0, "maximum": 5000, "default": 100},
    "transfer_timeout_ms":  {"type": "integer", "minimum": 1, "maximum": 60000, "default": 1000},
    "reconnect_initial_ms": {"type": "integer", "minimum": 1, "maximum": 60000, "default": 100},
    "reconnect_max_ms":     {"type": "integer", "minimum": 1, "maximum": 600000, "default": 5000},
    "use_hotplug":          {"type": "boolean", "default": true}
  }
})schema");
