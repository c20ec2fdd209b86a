// One module of a running brick: a plugin instance, its thread, its inbox and its supervision.
//
// The thread runs start(), then feeds the instance (ticks for a module without inputs, frames
// from the inbox otherwise) until the sensors stop and its inbox drains, then stop(). An error
// return or a caught exception restarts the instance (stop, destroy, create, start) after an
// exponential backoff; the frame that failed is counted, the queued ones wait. A fatal return,
// or more restarts than the manifest allows, parks the module as failed: it then discards and
// counts what reaches it so its producers never block on it.
//
//   ModuleRunner m(spec, library, config_json, context);
//   m.create();                       // on the caller's thread: errors come back as text
//   m.launch(); m.wait_started();     // start() on the module's thread
//   m.request_stop(); m.join();
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "sfc/core/inbox.hpp"
#include "sfc/core/log.hpp"
#include "sfc/core/plugin_library.hpp"
#include "sfc/manifest/manifest.hpp"
#include "sfc/plugin.h"

namespace sfc::core {

enum class ModuleState { created, starting, running, restarting, stalled, failed, stopped };
const char* state_name(ModuleState);

// What a module shares with the rest of its brick.
struct BrickContext {
  std::string brick_id;
  manifest::Supervision supervision;
};

struct ModuleHealth {
  std::string module, plugin;
  ModuleState state;
  uint64_t frames_in, frames_out, drops, errors, restarts;
  size_t queue_depth, queue_capacity;
  double latency_mean_us, latency_max_us;
  std::string last_error;
};

// One log line with a module's counters: the health log and the exit summary read the same.
void log_health(log::Level level, std::string_view message, const ModuleHealth& h);

class ModuleRunner {
 public:
  ModuleRunner(const manifest::ModuleSpec& spec, std::shared_ptr<PluginLibrary> library, std::string config_json,
               const BrickContext& context);
  ~ModuleRunner();
  ModuleRunner(const ModuleRunner&) = delete;
  ModuleRunner& operator=(const ModuleRunner&) = delete;

  const std::string& name() const { return name_; }
  const sfc_plugin_descriptor& descriptor() const { return library_->descriptor(); }
  Inbox& inbox() { return inbox_; }

  // Wiring, before launch: a queue for input port `port`; returns the queue's index in the inbox.
  size_t add_input(uint32_t port, manifest::QueuePolicy policy, size_t capacity);
  // Frames emitted on `output` go to `consumer`'s inbox queue `input`.
  void connect(uint32_t output, Inbox& consumer, size_t input, uint32_t accepted_type);

  // Creates the plugin instance; on failure returns the plugin's message.
  std::optional<std::string> create();
  void launch();
  // Ends a module that was never launched: its consumers stop waiting for it.
  void retire();
  // Blocks until start() returned on the module's thread; its error message on failure.
  std::optional<std::string> wait_started();
  // Sensors stop ticking; others stop once their inbox drains.
  void request_stop();
  // Hard stop: queued frames are discarded (counted as drops), blocked producers released.
  void abort();
  void join();
  bool finished() const { return finished_.load(); }
  bool is_source() const { return ticks_; }

  ModuleHealth health(bool reset_latency);
  // Called by the brick's supervisor: flags a process() call running longer than the watchdog.
  void check_watchdog(std::chrono::steady_clock::time_point now);

 private:
  struct Output {
    struct Consumer {
      Inbox* inbox;
      size_t input;
      uint32_t type;
    };
    std::vector<Consumer> consumers;
    std::atomic<uint64_t> sequence{0};
  };

  void run();
  bool start_instance(std::string& error);
  void stop_instance();
  bool restart_after_failure();
  void fail(const std::string& message, bool fatal);
  void set_state(ModuleState s);
  void discard_inputs();
  void close_outputs();
  sfc_status emit(uint32_t output, sfc_frame* frame);
  void set_error(std::string message);
  std::string take_pending_error();
  std::string last_error();

  static sfc_frame* host_frame_create(void* ctx, uint32_t type, uint64_t size);
  static sfc_status host_emit(void* ctx, uint32_t output, sfc_frame* frame);
  static void host_log(void* ctx, sfc_log_level level, const char* message);
  static void host_set_error(void* ctx, const char* message);
  static int host_stop_requested(void* ctx);
  static int64_t host_now_ns(void* ctx);

  std::string name_;
  std::shared_ptr<PluginLibrary> library_;
  std::string config_json_;
  const BrickContext& context_;
  sfc_host host_{};
  void* instance_ = nullptr;
  Inbox inbox_;
  std::vector<std::unique_ptr<Output>> outputs_;
  bool ticks_;  // no inputs: driven by SFC_TICK
  std::vector<uint32_t> port_of_queue_;  // inbox queue index -> the plugin's input port index

  std::thread thread_;
  std::atomic<bool> stop_requested_{false}, aborted_{false}, finished_{false};
  std::atomic<ModuleState> state_{ModuleState::created};
  std::atomic<int64_t> call_started_ns_{0};  // steady clock; 0 = not inside process()
  std::atomic<bool> watchdog_fired_{false};

  std::mutex start_mutex_;
  std::condition_variable start_cv_;
  bool start_done_ = false;
  std::optional<std::string> start_error_;

  std::atomic<uint64_t> frames_in_{0}, frames_out_{0}, errors_{0}, restarts_{0}, discarded_{0};
  std::mutex stats_mutex_;  // latency and last error
  double latency_sum_us_ = 0, latency_max_us_ = 0;
  uint64_t latency_count_ = 0;
  std::string last_error_;
  std::string pending_error_;  // set_error() text for the current call
  std::atomic<const sfc_frame*> current_input_{nullptr};  // the frame process() is handling
  int consecutive_failures_ = 0;
  std::mutex sleep_mutex_;
  std::condition_variable sleep_cv_;
};

}  // namespace sfc::core
