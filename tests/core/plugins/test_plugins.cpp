// Plugins the runtime tests drive: a counting source, a relay that can fail in chosen ways, and a
// sink that checks order and writes what it saw to a file for the test to read. One source file,
// several plugins: each is compiled with one SFC_TEST_PLUGIN_* definition.
#include <atomic>
#include <chrono>
#include <fstream>
#include <thread>

#include "sfc/plugin.hpp"

namespace {

#if defined(SFC_TEST_PLUGIN_SOURCE)
// Emits `count` signal frames as fast as the queues take them, then ends the stream.
class Source : public sfc::Module {
 public:
  Source(sfc::Host& host, const nlohmann::json& c)
      : Module(host), count_(c.at("count")), interval_us_(c.at("interval_us")), fail_start_(c.at("fail_start")) {}
  void start() override {
    if (fail_start_) throw std::runtime_error("source configured to fail on start");
  }
  bool tick() override {
    if (count_ > 0 && emitted_ >= count_) return false;
    auto out = host().make_signal_1d(1, 1000.0, "n");
    out.samples()[0] = static_cast<double>(++emitted_);
    out.set_frame_id(emitted_);
    host().emit(0, std::move(out));
    if (interval_us_ > 0) std::this_thread::sleep_for(std::chrono::microseconds(interval_us_));
    return true;
  }

 private:
  uint64_t count_, interval_us_;
  bool fail_start_;
  uint64_t emitted_ = 0;
};
constexpr sfc_port outputs[] = {{"out", SFC_FRAME_SIGNAL_1D, "frame n carries the value n"}};
SFC_PLUGIN(Source, "test-source", "1.0.0", "counting source for runtime tests", SFC_KIND_SENSOR, sfc::no_ports,
           outputs, R"({"type":"object","additionalProperties":false,"properties":{
             "count":{"type":"integer","minimum":0,"default":0},
             "interval_us":{"type":"integer","minimum":0,"default":0},
             "fail_start":{"type":"boolean","default":false}}})");

#elif defined(SFC_TEST_PLUGIN_RELAY)
// Forwards frames unchanged; can throw on every Nth frame, sleep per frame, or stall once.
class Relay : public sfc::Module {
 public:
  Relay(sfc::Host& host, const nlohmann::json& c)
      : Module(host),
        throw_every_(c.at("throw_every")),
        delay_us_(c.at("delay_us")),
        stall_ms_(c.at("stall_ms")),
        fatal_after_(c.at("fatal_after")) {}
  void process(uint32_t, const sfc::Frame& f) override {
    uint64_t n = ++seen_total;
    if (fatal_after_ > 0 && n > fatal_after_) throw sfc::FatalError("relay configured to fail for good");
    if (throw_every_ > 0 && n % throw_every_ == 0) throw std::runtime_error("relay throws on frame " + std::to_string(n));
    if (stall_ms_ > 0 && n == 1) std::this_thread::sleep_for(std::chrono::milliseconds(stall_ms_));
    if (delay_us_ > 0) std::this_thread::sleep_for(std::chrono::microseconds(delay_us_));
    host().forward(0, f);
  }
  // Survives restarts, so the Nth frame is counted across instances.
  static inline std::atomic<uint64_t> seen_total{0};

 private:
  uint64_t throw_every_, delay_us_, stall_ms_, fatal_after_;
};
constexpr sfc_port inputs[] = {{"in", SFC_FRAME_ANY, "any frame"}};
constexpr sfc_port outputs[] = {{"out", SFC_FRAME_ANY, "the same frame"}};
SFC_PLUGIN(Relay, "test-relay", "1.0.0", "forwarding relay with injectable failures", SFC_KIND_FUSION, inputs,
           outputs, R"({"type":"object","additionalProperties":false,"properties":{
             "throw_every":{"type":"integer","minimum":0,"default":0},
             "delay_us":{"type":"integer","minimum":0,"default":0},
             "stall_ms":{"type":"integer","minimum":0,"default":0},
             "fatal_after":{"type":"integer","minimum":0,"default":0}}})");

#elif defined(SFC_TEST_PLUGIN_SINK)
// Counts frames, the values they carry and any reordering; writes a JSON report on stop.
class Sink : public sfc::Module {
 public:
  Sink(sfc::Host& host, const nlohmann::json& c)
      : Module(host), report_(c.at("report").get<std::string>()), delay_us_(c.at("delay_us")) {}
  void process(uint32_t input, const sfc::Frame& f) override {
    if (input == 1) {
      ++health_frames_;
      last_health_ = nlohmann::json::array();
      for (const auto& m : f.health().modules())
        last_health_.push_back({{"module", m.module}, {"state", m.state}, {"in", m.frames_in}, {"errors", m.errors},
                                {"restarts", m.restarts}, {"drops", m.drops}});
      return;
    }
    ++frames_;
    auto v = static_cast<uint64_t>(f.signal_1d().samples()[0]);
    if (v <= last_value_) ++out_of_order_;
    last_value_ = v;
    sum_ += v;
    if (delay_us_ > 0) std::this_thread::sleep_for(std::chrono::microseconds(delay_us_));
  }
  void stop() override {
    std::ofstream(report_ + ".tmp") << nlohmann::json{{"frames", frames_}, {"sum", sum_}, {"last", last_value_},
                                                      {"out_of_order", out_of_order_},
                                                      {"health_frames", health_frames_}, {"health", last_health_}}
                                           .dump();
    std::rename((report_ + ".tmp").c_str(), report_.c_str());
  }

 private:
  std::string report_;
  uint64_t delay_us_;
  uint64_t frames_ = 0, sum_ = 0, last_value_ = 0, out_of_order_ = 0, health_frames_ = 0;
  nlohmann::json last_health_ = nlohmann::json::array();
};
constexpr sfc_port inputs[] = {{"in", SFC_FRAME_SIGNAL_1D, "counted frames"}, {"health", SFC_FRAME_HEALTH, "health"}};
SFC_PLUGIN(Sink, "test-sink", "1.0.0", "counting sink for runtime tests", SFC_KIND_COMMS, inputs, sfc::no_ports,
           R"({"type":"object","additionalProperties":false,"required":["report"],"properties":{
             "report":{"type":"string","minLength":1},
             "delay_us":{"type":"integer","minimum":0,"default":0}}})");

#elif defined(SFC_TEST_PLUGIN_MESH_SINK)
// Accepts only meshes: for the port type mismatch test.
class MeshSink : public sfc::Module {
 public:
  MeshSink(sfc::Host& host, const nlohmann::json&) : Module(host) {}
};
constexpr sfc_port inputs[] = {{"mesh", SFC_FRAME_MESH, "meshes"}};
SFC_PLUGIN(MeshSink, "test-mesh-sink", "1.0.0", "accepts meshes only", SFC_KIND_COMMS, inputs, sfc::no_ports, "{}");

#elif defined(SFC_TEST_PLUGIN_BAD_ABI_MAJOR) || defined(SFC_TEST_PLUGIN_BAD_ABI_MINOR)
// A descriptor from an ABI this host does not speak; its entry points must never be called.
sfc_status create(const sfc_host*, const char*, void**) { std::abort(); }
sfc_status start(void*) { std::abort(); }
sfc_status process(void*, uint32_t, const sfc_frame*) { std::abort(); }
void destroy(void*) { std::abort(); }
}  // namespace
extern "C" SFC_PLUGIN_EXPORT const sfc_plugin_descriptor sfc_plugin = {
    sizeof(sfc_plugin_descriptor),
#if defined(SFC_TEST_PLUGIN_BAD_ABI_MAJOR)
    SFC_ABI_MAJOR + 1, 0, "test-future-major",
#else
    SFC_ABI_MAJOR, SFC_ABI_MINOR + 1, "test-future-minor",
#endif
    "1.0.0", "from the future", SFC_KIND_FUSION, 0, nullptr, 0, nullptr, "{}", create, start, process, start, destroy};
namespace {

#elif defined(SFC_TEST_PLUGIN_NO_DESCRIPTOR)
// A shared library that is no plugin at all.
}  // namespace
extern "C" SFC_PLUGIN_EXPORT int sfc_plugin_descriptor_misnamed = 1;
namespace {

#elif defined(SFC_TEST_PLUGIN_UNRESOLVED)
// Needs a function nothing provides: loading must fail and name it.
}  // namespace
extern "C" int sfc_test_symbol_nobody_defines(int);
extern "C" SFC_PLUGIN_EXPORT int sfc_test_use_it(int x) { return sfc_test_symbol_nobody_defines(x); }
namespace {
#endif

}  // namespace
