// A brick: the modules of one manifest, loaded, wired and run together.
//
// build() does everything that can fail before anything runs: finds and opens each plugin,
// checks its kind against the manifest, resolves every input to an existing output of a
// compatible frame type, validates each config block against the plugin's schema, and creates
// every instance. All problems come back at once as a ManifestError with file:line:column, so a
// bad manifest never disturbs a running brick (the basis of the transactional reload).
//
// start() starts consumers before producers, so no frame is emitted into a module that is not
// running; request_stop() stops the sensors and lets the stop ripple downstream as each inbox
// drains. The host's own output `brick.health` carries a health frame every health_period.
//
//   auto brick = Brick::build(manifest::parse_manifest_file("brick.yaml"));
//   if (auto err = brick->start()) fail(*err);
//   while (!brick->finished()) { brick->supervise(); sleep(100ms); }
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sfc/core/module.hpp"
#include "sfc/manifest/manifest.hpp"

namespace sfc::core {

class Brick {
 public:
  // With create_instances false it only loads and checks (`sfc-brick validate`): no plugin code runs.
  static std::unique_ptr<Brick> build(const manifest::Manifest& manifest, bool create_instances = true);
  ~Brick();
  Brick(const Brick&) = delete;
  Brick& operator=(const Brick&) = delete;

  // Starts every module; on the first failure stops the started ones and returns its message.
  std::optional<std::string> start();
  void request_stop();
  // Hard stop: discards queued frames (counted), for a second signal or a drain timeout.
  void abort();
  // Blocks until every module finished or the timeout passed; true when finished.
  bool wait(std::chrono::milliseconds timeout);
  bool finished() const;

  // Watchdog checks and, when due, the health frame. Call a few times per second.
  void supervise();
  std::vector<ModuleHealth> health();
  const manifest::Manifest& manifest() const { return manifest_; }
  const std::vector<std::unique_ptr<ModuleRunner>>& modules() const { return modules_; }

 private:
  explicit Brick(manifest::Manifest m);
  void emit_health();
  void close_health();

  manifest::Manifest manifest_;
  BrickContext context_;
  std::vector<std::unique_ptr<ModuleRunner>> modules_;  // topological order: producers first
  struct HealthConsumer {
    Inbox* inbox;
    size_t input;
  };
  std::vector<HealthConsumer> health_consumers_;
  bool health_open_ = false;
  uint64_t health_sequence_ = 0;
  std::chrono::steady_clock::time_point started_at_, next_health_;
  bool started_ = false;
};

}  // namespace sfc::core
