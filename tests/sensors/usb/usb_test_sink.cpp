// usb-test-sink: records what the USB sensor plugins emitted (range profiles, range images,
// 1D signals) and writes it as JSON on stop, for test_usb_plugins to check.
#include <fstream>

#include "sfc/plugin.hpp"

namespace {

class UsbTestSink : public sfc::Module {
 public:
  UsbTestSink(sfc::Host& host, const nlohmann::json& c) : Module(host), report_(c.at("report").get<std::string>()) {}
  void process(uint32_t, const sfc::Frame& f) override {
    if (f.type() == SFC_FRAME_RANGE_PROFILE) {
      auto p = f.range_profile();
      bool values_ok = true;  // the tests' devices send value (index + column) % 256
      for (uint32_t c = 0; c < p.columns(); ++c)
        if (p.range()[c] != (p.profile_index() + c) % 256) values_ok = false;
      profiles_.push_back({{"index", p.profile_index()}, {"scan", f.frame_id()}, {"columns", p.columns()},
                           {"bins", p.bins()}, {"values_ok", values_ok}, {"time", f.timestamp_ns()}});
    } else if (f.type() == SFC_FRAME_RANGE_IMAGE) {
      auto img = f.range_image();
      nlohmann::json rows = nlohmann::json::array();
      for (uint32_t r = 0; r < img.height(); ++r) rows.push_back(img.at(0, r));
      images_.push_back({{"width", img.width()}, {"height", img.height()}, {"first_column", rows}});
    } else {
      auto s = f.signal_1d();
      for (double v : s.samples()) samples_.push_back(v);
      unit_ = std::string(s.unit());
      rate_ = s.sample_rate_hz();
    }
  }
  void stop() override {
    std::ofstream(report_ + ".tmp") << nlohmann::json{{"profiles", profiles_}, {"images", images_},
                                                      {"samples", samples_}, {"unit", unit_}, {"rate", rate_}}
                                           .dump();
    std::rename((report_ + ".tmp").c_str(), report_.c_str());
  }

 private:
  std::string report_;
  nlohmann::json profiles_ = nlohmann::json::array(), images_ = nlohmann::json::array(),
                 samples_ = nlohmann::json::array();
  std::string unit_;
  double rate_ = 0;
};

constexpr sfc_port inputs[] = {{"profiles", SFC_FRAME_RANGE_PROFILE, "range profiles"},
                               {"images", SFC_FRAME_RANGE_IMAGE, "range images"},
                               {"signal", SFC_FRAME_SIGNAL_1D, "1D samples"}};

}  // namespace

SFC_PLUGIN(UsbTestSink, "usb-test-sink", "1.0.0", "records USB sensor output for tests", SFC_KIND_COMMS, inputs,
           sfc::no_ports, R"({"type":"object","additionalProperties":false,"required":["report"],
             "properties":{"report":{"type":"string","minLength":1}}})");
