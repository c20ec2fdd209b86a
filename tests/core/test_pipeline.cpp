// Frames through running bricks: no loss under back-pressure, counted drops under drop-oldest,
// restarts of a failing module while its neighbours run on, the watchdog, and fatal failures.
#include <gtest/gtest.h>

#include <chrono>

#include "brick_fixture.hpp"
#include "sfc/core/brick.hpp"
#include "sfc/core/frame_pool.hpp"

namespace {

using namespace std::chrono_literals;
using sfc::core::Brick;
using sfc::core::ModuleHealth;

struct Run {
  nlohmann::json sink;
  std::map<std::string, ModuleHealth> health;
};

// Runs a manifest until every sensor reached end of stream and the queues drained.
Run run_to_end(const sfc::test::ScratchDir& dir, const std::string& body, std::chrono::seconds limit = 60s) {
  auto brick = Brick::build(sfc::manifest::parse_manifest_file(dir.manifest("brick.yaml", body)));
  auto started = brick->start();
  EXPECT_FALSE(started) << *started;
  EXPECT_TRUE(brick->wait(limit)) << "brick did not drain in time";
  Run r;
  for (auto& h : brick->health()) r.health[h.module] = h;
  brick.reset();
  r.sink = sfc::test::read_report(dir / "sink.json");
  return r;
}

std::string sink_module(const sfc::test::ScratchDir& dir, const std::string& input, const std::string& extra = "") {
  return "  - name: sink\n    kind: comms\n    plugin: test-sink\n    inputs:\n      in: " + input +
         "\n    config: {report: " + (dir / "sink.json").string() + extra + "}\n";
}

TEST(RuntimePipeline, MovesAMillionFramesWithNoLossUnderBlock) {
  sfc::test::ScratchDir dir;
#if defined(__SANITIZE_THREAD__)
  const uint64_t n = 20000;  // ThreadSanitizer makes every lock far slower
#else
  const uint64_t n = 1000000;
#endif
  auto r = run_to_end(dir, "modules:\n  - name: src\n    kind: sensor\n    plugin: test-source\n    config: {count: " +
                               std::to_string(n) +
                               "}\n  - name: relay\n    kind: fusion\n    plugin: test-relay\n    inputs:\n      in: "
                               "{from: src.out, policy: block, capacity: 256}\n" +
                               sink_module(dir, "{from: relay.out, policy: block, capacity: 256}"));
  ASSERT_TRUE(r.sink.is_object());
  EXPECT_EQ(r.sink["frames"], n);
  EXPECT_EQ(r.sink["sum"], n * (n + 1) / 2);
  EXPECT_EQ(r.sink["out_of_order"], 0);
  EXPECT_EQ(r.health["src"].frames_out, n);
  EXPECT_EQ(r.health["relay"].frames_in, n);
  EXPECT_EQ(r.health["relay"].drops, 0u);
  EXPECT_EQ(r.health["sink"].drops, 0u);
  EXPECT_EQ(sfc::core::frames::live_count(), 0);
}

TEST(RuntimePipeline, DropOldestCountsEveryDroppedFrame) {
  sfc::test::ScratchDir dir;
  const uint64_t n = 20000;
  auto r = run_to_end(dir, "modules:\n  - name: src\n    kind: sensor\n    plugin: test-source\n    config: {count: " +
                               std::to_string(n) + "}\n" +
                               sink_module(dir, "{from: src.out, policy: drop-oldest, capacity: 8}", ", delay_us: 20"));
  uint64_t received = r.sink["frames"];
  EXPECT_GT(r.health["sink"].drops, 0u) << "a slow sink behind a drop-oldest queue should drop";
  EXPECT_EQ(received + r.health["sink"].drops, n) << "every frame is either received or counted as dropped";
  EXPECT_EQ(r.sink["out_of_order"], 0);
  EXPECT_EQ(r.sink["last"], n) << "drop-oldest keeps the newest frame";
}

TEST(RuntimePipeline, AThrowingModuleIsRestartedWhileItsNeighboursRunOn) {
  sfc::test::ScratchDir dir;
  const uint64_t n = 2000, every = 100;
  auto r = run_to_end(dir, "supervision: {restart_initial: 0.001, restart_max: 0.004}\nmodules:\n"
                           "  - name: src\n    kind: sensor\n    plugin: test-source\n    config: {count: " +
                               std::to_string(n) +
                               "}\n  - name: relay\n    kind: fusion\n    plugin: test-relay\n    inputs: {in: src.out}\n"
                               "    config: {throw_every: " + std::to_string(every) + "}\n" +
                               sink_module(dir, "relay.out"));
  const uint64_t failures = n / every;
  EXPECT_EQ(r.health["relay"].errors, failures);
  EXPECT_EQ(r.health["relay"].restarts, failures);
  EXPECT_NE(r.health["relay"].last_error.find("relay throws on frame 2000"), std::string::npos)
      << r.health["relay"].last_error;
  EXPECT_EQ(r.health["src"].frames_out, n) << "the source ran on";
  EXPECT_EQ(r.health["src"].errors, 0u);
  EXPECT_EQ(r.sink["frames"], n - failures) << "every frame but the failing ones reached the sink";
  EXPECT_EQ(r.health["sink"].restarts, 0u);
}

TEST(RuntimePipeline, AFatalModuleStopsForGoodAndCountsWhatReachesIt) {
  sfc::test::ScratchDir dir;
  auto r = run_to_end(dir, "modules:\n  - name: src\n    kind: sensor\n    plugin: test-source\n    config: {count: 500}\n"
                           "  - name: relay\n    kind: fusion\n    plugin: test-relay\n    inputs: {in: src.out}\n"
                           "    config: {fatal_after: 100}\n" + sink_module(dir, "relay.out"));
  EXPECT_EQ(sfc::core::state_name(r.health["relay"].state), std::string("failed"));
  EXPECT_EQ(r.health["relay"].restarts, 0u);
  EXPECT_EQ(r.health["relay"].frames_in, 500u);
  EXPECT_EQ(r.health["relay"].drops, 399u) << "frames after the fatal one are discarded and counted";
  EXPECT_EQ(r.sink["frames"], 100);
}

TEST(RuntimePipeline, TheWatchdogFlagsAStalledCallAndTheModuleRestarts) {
  sfc::test::ScratchDir dir;
  auto brick = Brick::build(sfc::manifest::parse_manifest_file(dir.manifest(
      "brick.yaml", "supervision: {watchdog: 0.2, restart_initial: 0.001}\nmodules:\n"
                    "  - name: src\n    kind: sensor\n    plugin: test-source\n    config: {count: 50}\n"
                    "  - name: relay\n    kind: fusion\n    plugin: test-relay\n    inputs: {in: src.out}\n"
                    "    config: {stall_ms: 800}\n" + sink_module(dir, "relay.out"))));
  ASSERT_FALSE(brick->start());
  bool saw_stalled = false;
  auto deadline = std::chrono::steady_clock::now() + 20s;
  while (!brick->finished() && std::chrono::steady_clock::now() < deadline) {
    brick->supervise();
    for (auto& h : brick->health())
      if (h.module == "relay" && h.state == sfc::core::ModuleState::stalled) saw_stalled = true;
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_TRUE(brick->wait(5s));
  std::map<std::string, ModuleHealth> h;
  for (auto& m : brick->health()) h[m.module] = m;
  EXPECT_TRUE(saw_stalled);
  EXPECT_EQ(h["relay"].errors, 1u);
  EXPECT_EQ(h["relay"].restarts, 1u);
  EXPECT_NE(h["relay"].last_error.find("watchdog: process() has been running for"), std::string::npos)
      << h["relay"].last_error;
  brick.reset();
  EXPECT_EQ(sfc::test::read_report(dir / "sink.json")["frames"], 50) << "a stalled call that returns keeps its result";
}

TEST(RuntimePipeline, HealthFramesReachAModuleThatAsksForThem) {
  sfc::test::ScratchDir dir;
  auto brick = Brick::build(sfc::manifest::parse_manifest_file(dir.manifest(
      "brick.yaml", "health_period: 0.05\nmodules:\n"
                    "  - name: src\n    kind: sensor\n    plugin: test-source\n    config: {interval_us: 1000}\n"
                    "  - name: sink\n    kind: comms\n    plugin: test-sink\n    inputs:\n      in: src.out\n"
                    "      health: {from: brick.health, policy: drop-oldest, capacity: 4}\n"
                    "    config: {report: " + (dir / "sink.json").string() + "}\n")));
  ASSERT_FALSE(brick->start());
  auto until = std::chrono::steady_clock::now() + 400ms;
  while (std::chrono::steady_clock::now() < until) {
    brick->supervise();
    std::this_thread::sleep_for(5ms);
  }
  brick->request_stop();
  ASSERT_TRUE(brick->wait(10s));
  brick.reset();
  auto report = sfc::test::read_report(dir / "sink.json");
  EXPECT_GE(report["health_frames"], 4);
  ASSERT_EQ(report["health"].size(), 2u);
  EXPECT_EQ(report["health"][0]["module"], "src");
  EXPECT_EQ(report["health"][0]["state"], "running");
  EXPECT_EQ(report["health"][1]["module"], "sink");
  EXPECT_GT(report["health"][1]["in"], 0) << "the sink's row counts the frames it had taken";
}

TEST(RuntimePipeline, InputsReachTheirPortWhateverTheManifestOrder) {
  sfc::test::ScratchDir dir;
  // health is the sink's port 1 but the manifest's first input: frames must still arrive by port.
  auto brick = Brick::build(sfc::manifest::parse_manifest_file(dir.manifest(
      "brick.yaml", "health_period: 0.02\nmodules:\n"
                    "  - name: src\n    kind: sensor\n    plugin: test-source\n    config: {count: 200, interval_us: 1000}\n"
                    "  - name: sink\n    kind: comms\n    plugin: test-sink\n    inputs:\n"
                    "      health: {from: brick.health, policy: drop-oldest, capacity: 4}\n      in: src.out\n"
                    "    config: {report: " + (dir / "sink.json").string() + "}\n")));
  ASSERT_FALSE(brick->start());
  ASSERT_TRUE(brick->wait(20s)) << "the brick ends by itself once its only sensor ends";
  brick.reset();
  auto report = sfc::test::read_report(dir / "sink.json");
  EXPECT_EQ(report["frames"], 200);
  EXPECT_GE(report["health_frames"], 1);
}

TEST(RuntimePipeline, AStartFailureStopsWhatStartedAndNamesTheModule) {
  sfc::test::ScratchDir dir;
  auto brick = Brick::build(sfc::manifest::parse_manifest_file(dir.manifest(
      "brick.yaml", "modules:\n  - name: src\n    kind: sensor\n    plugin: test-source\n    config: {fail_start: true}\n" +
                        sink_module(dir, "src.out"))));
  auto why = brick->start();
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("module 'src' failed to start: source configured to fail on start"), std::string::npos) << *why;
  EXPECT_TRUE(brick->finished());
  brick.reset();
  EXPECT_EQ(sfc::test::read_report(dir / "sink.json")["frames"], 0) << "the started sink was stopped cleanly";
}

}  // namespace
