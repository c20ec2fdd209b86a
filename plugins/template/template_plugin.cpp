// scale: the template plugin. A fusion module that maps every sample of a 1D signal to
// gain * x + offset. Copy this folder to start a plugin of your own: rename the class, the
// plugin name and the ports, declare the config schema, and build it against the installed SDK
// (see CMakeLists.txt beside this file and docs/plugin-guide.md).
#include "sfc/plugin.hpp"

namespace {

class Scale : public sfc::Module {
 public:
  // The config has been validated against the schema below and carries its defaults.
  Scale(sfc::Host& host, const nlohmann::json& config)
      : Module(host), gain_(config.at("gain")), offset_(config.at("offset")) {}

  // Called on the module's own thread for every frame on input 0 ("in"). An exception here is
  // caught by the SDK, counted, and the module restarted by the host.
  void process(uint32_t, const sfc::Frame& in) override {
    auto signal = in.signal_1d();
    auto out = host().make_signal_1d(signal.count(), signal.sample_rate_hz(), signal.unit());
    for (size_t i = 0; i < signal.count(); ++i) out.samples()[i] = gain_ * signal.samples()[i] + offset_;
    host().emit(0, std::move(out), in);
  }

 private:
  double gain_, offset_;
};

constexpr sfc_port inputs[] = {{"in", SFC_FRAME_SIGNAL_1D, "samples to scale"}};
constexpr sfc_port outputs[] = {{"out", SFC_FRAME_SIGNAL_1D, "gain * sample + offset"}};

}  // namespace

SFC_PLUGIN(Scale, "scale", "1.0.0", "scales and offsets 1D signal samples (the template plugin)", SFC_KIND_FUSION,
           inputs, outputs, R"({
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "gain":   {"type": "number", "default": 1, "description": "multiplies every sample"},
    "offset": {"type": "number", "default": 0, "description": "added after the gain"}
  }
})");
