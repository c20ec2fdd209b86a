// ticker: a sensor that needs no hardware. Emits a sampled sine wave with Gaussian noise as
// 1D-signal frames at a steady rate: the demo brick's source and a stand-in for any sampled
// sensor while a brick is being wired up.
#include <chrono>
#include <cmath>
#include <random>
#include <thread>

#include "sfc/plugin.hpp"

namespace {

class Ticker : public sfc::Module {
 public:
  Ticker(sfc::Host& host, const nlohmann::json& c)
      : Module(host),
        rate_hz_(c.at("rate_hz")),
        samples_(c.at("samples")),
        frequency_hz_(c.at("frequency_hz")),
        amplitude_(c.at("amplitude")),
        noise_(c.at("noise")),
        count_(c.at("count")),
        rng_(c.at("seed").get<uint64_t>()) {}

  void start() override { next_ = std::chrono::steady_clock::now(); }

  bool tick() override {
    if (count_ > 0 && emitted_ >= count_) return false;
    // Sleep in short steps so a stop request is seen promptly even at low rates.
    while (std::chrono::steady_clock::now() < next_) {
      if (host().stop_requested()) return true;
      std::this_thread::sleep_until(std::min(next_, std::chrono::steady_clock::now() + std::chrono::milliseconds(50)));
    }
    next_ += std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(1.0 / rate_hz_));
    const double sample_rate = rate_hz_ * samples_;
    auto out = host().make_signal_1d(samples_, sample_rate, "V");
    std::normal_distribution<double> noise(0.0, noise_);
    for (uint64_t i = 0; i < samples_; ++i) {
      double t = static_cast<double>(sample_index_++) / sample_rate;
      out.samples()[i] = amplitude_ * std::sin(2 * M_PI * frequency_hz_ * t) + (noise_ > 0 ? noise(rng_) : 0.0);
    }
    out.set_frame_id(++emitted_);
    host().emit(0, std::move(out));
    return true;
  }

 private:
  double rate_hz_;
  uint64_t samples_;
  double frequency_hz_, amplitude_, noise_;
  uint64_t count_, emitted_ = 0, sample_index_ = 0;
  std::mt19937_64 rng_;
  std::chrono::steady_clock::time_point next_;
};

constexpr sfc_port outputs[] = {{"samples", SFC_FRAME_SIGNAL_1D, "noisy sine samples, one frame per tick"}};

}  // namespace

SFC_PLUGIN(Ticker, "ticker", "1.0.0", "synthetic sine-wave signal source (no hardware)", SFC_KIND_SENSOR,
           sfc::no_ports, outputs, R"({
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "rate_hz":      {"type": "number", "exclusiveMinimum": 0, "maximum": 100000, "default": 10, "description": "frames per second"},
    "samples":      {"type": "integer", "minimum": 1, "maximum": 1000000, "default": 100, "description": "samples per frame"},
    "frequency_hz": {"type": "number", "minimum": 0, "default": 1, "description": "sine frequency"},
    "amplitude":    {"type": "number", "default": 1},
    "noise":        {"type": "number", "minimum": 0, "default": 0.05, "description": "Gaussian noise sigma"},
    "count":        {"type": "integer", "minimum": 0, "default": 0, "description": "frames before end of stream; 0 = endless"},
    "seed":         {"type": "integer", "minimum": 0, "default": 1}
  }
})");
