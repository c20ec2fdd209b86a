#include "sfc/core/module.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "sfc/core/frame_pool.hpp"
#include "sfc/core/log.hpp"
#include "sfc/frame_layout.hpp"

namespace sfc::core {
namespace {

using Clock = std::chrono::steady_clock;

int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

void copy_text(char* dst, size_t capacity, const std::string& s) {
  size_t n = std::min(s.size(), capacity - 1);
  std::memcpy(dst, s.data(), n);
  dst[n] = '\0';
}

}  // namespace

const char* state_name(ModuleState s) {
  switch (s) {
    case ModuleState::created: return "created";
    case ModuleState::starting: return "starting";
    case ModuleState::running: return "running";
    case ModuleState::restarting: return "restarting";
    case ModuleState::stalled: return "stalled";
    case ModuleState::failed: return "failed";
    case ModuleState::stopped: return "stopped";
  }
  return "?";
}

void log_health(log::Level level, std::string_view message, const ModuleHealth& h) {
  log::write(level, message,
             {{"module", h.module},
              {"state", state_name(h.state)},
              {"in", std::to_string(h.frames_in)},
              {"out", std::to_string(h.frames_out)},
              {"drops", std::to_string(h.drops)},
              {"errors", std::to_string(h.errors)},
              {"restarts", std::to_string(h.restarts)}});
}

ModuleRunner::ModuleRunner(const manifest::ModuleSpec& spec, std::shared_ptr<PluginLibrary> library,
                           std::string config_json, const BrickContext& context)
    : name_(spec.name), library_(std::move(library)), config_json_(std::move(config_json)), context_(context) {
  const auto& d = library_->descriptor();
  ticks_ = d.input_count == 0;
  for (uint32_t i = 0; i < d.output_count; ++i) outputs_.push_back(std::make_unique<Output>());
  host_.struct_size = sizeof(sfc_host);
  host_.abi_major = SFC_ABI_MAJOR;
  host_.abi_minor = SFC_ABI_MINOR;
  host_.context = this;
  host_.brick_id = context_.brick_id.c_str();
  host_.module_name = name_.c_str();
  host_.frame_create = &host_frame_create;
  host_.frame_retain = &frames::retain;
  host_.frame_release = &frames::release;
  host_.emit = &host_emit;
  host_.log = &host_log;
  host_.set_error = &host_set_error;
  host_.stop_requested = &host_stop_requested;
  host_.now_ns = &host_now_ns;
}

ModuleRunner::~ModuleRunner() {
  abort();
  join();
}

size_t ModuleRunner::add_input(uint32_t port, manifest::QueuePolicy policy, size_t capacity) {
  port_of_queue_.push_back(port);
  return inbox_.add_input(policy, capacity);
}

void ModuleRunner::connect(uint32_t output, Inbox& consumer, size_t input, uint32_t accepted_type) {
  outputs_.at(output)->consumers.push_back({&consumer, input, accepted_type});
  consumer.add_producer();
}

std::string ModuleRunner::take_pending_error() {
  std::lock_guard lock(stats_mutex_);
  return std::exchange(pending_error_, std::string());
}

std::string ModuleRunner::last_error() {
  std::lock_guard lock(stats_mutex_);
  return last_error_;
}

std::optional<std::string> ModuleRunner::create() {
  take_pending_error();
  sfc_status s = descriptor().create(&host_, config_json_.c_str(), &instance_);
  if (s == SFC_OK && instance_) return std::nullopt;
  instance_ = nullptr;
  std::string why = take_pending_error();
  if (why.empty()) why = "create() returned status " + std::to_string(s);
  set_error(why);
  return why;
}

void ModuleRunner::launch() { thread_ = std::thread([this] { run(); }); }

void ModuleRunner::retire() {
  set_state(ModuleState::stopped);
  inbox_.shut();
  close_outputs();
  finished_ = true;
}

std::optional<std::string> ModuleRunner::wait_started() {
  std::unique_lock lock(start_mutex_);
  start_cv_.wait(lock, [&] { return start_done_; });
  return start_error_;
}

void ModuleRunner::request_stop() {
  stop_requested_ = true;
  sleep_cv_.notify_all();
}

void ModuleRunner::abort() {
  aborted_ = true;
  request_stop();
  inbox_.shut();
}

void ModuleRunner::join() {
  if (thread_.joinable()) thread_.join();
  if (instance_) {
    descriptor().destroy(instance_);
    instance_ = nullptr;
  }
}

void ModuleRunner::set_state(ModuleState s) { state_ = s; }

void ModuleRunner::set_error(std::string message) {
  std::lock_guard lock(stats_mutex_);
  last_error_ = std::move(message);
}

bool ModuleRunner::start_instance(std::string& error) {
  if (!instance_) {
    if (auto why = create()) {
      error = *why;
      return false;
    }
  }
  take_pending_error();
  sfc_status s = descriptor().start(instance_);
  if (s == SFC_OK) return true;
  error = take_pending_error();
  if (error.empty()) error = "start() returned status " + std::to_string(s);
  set_error(error);
  descriptor().destroy(instance_);
  instance_ = nullptr;
  return false;
}

void ModuleRunner::stop_instance() {
  if (!instance_) return;
  take_pending_error();
  if (descriptor().stop(instance_) != SFC_OK)
    log::warn("stop() failed", {{"module", name_}, {"error", take_pending_error()}});
  descriptor().destroy(instance_);
  instance_ = nullptr;
}

void ModuleRunner::fail(const std::string& message, bool fatal) {
  set_error(message);
  set_state(ModuleState::failed);
  log::error(fatal ? "module failed fatally; it will not be restarted" : "module failed; giving up",
             {{"module", name_}, {"error", message}});
  stop_instance();
}

// Restarts the instance after a failed call. False when the module is now failed for good.
bool ModuleRunner::restart_after_failure() {
  const auto& sup = context_.supervision;
  for (;;) {
    if (sup.max_restarts > 0 && restarts_.load() >= static_cast<uint64_t>(sup.max_restarts)) {
      fail("gave up after " + std::to_string(restarts_.load()) + " restarts (supervision.max_restarts = " +
               std::to_string(sup.max_restarts) + "); last error: " + last_error(),
           false);
      return false;
    }
    set_state(ModuleState::restarting);
    stop_instance();
    double delay = std::min(sup.restart_max_s, sup.restart_initial_s * std::pow(2.0, consecutive_failures_));
    ++consecutive_failures_;
    log::warn("restarting module", {{"module", name_},
                                    {"restarts", std::to_string(restarts_.load() + 1)},
                                    {"backoff_s", std::to_string(delay)},
                                    {"error", last_error()}});
    {
      std::unique_lock lock(sleep_mutex_);
      sleep_cv_.wait_for(lock, std::chrono::duration<double>(delay), [&] { return aborted_.load(); });
    }
    if (aborted_) return false;
    ++restarts_;
    std::string error;
    if (start_instance(error)) {
      set_state(ModuleState::running);
      return true;
    }
    errors_++;
  }
}

void ModuleRunner::discard_inputs() {
  size_t input;
  const sfc_frame* f;
  while (inbox_.pop(input, f) == Inbox::Pop::frame) {
    ++frames_in_;
    ++discarded_;
    frames::release(f);
  }
}

void ModuleRunner::close_outputs() {
  for (auto& o : outputs_)
    for (auto& c : o->consumers) c.inbox->producer_done();
}

void ModuleRunner::run() {
  set_state(ModuleState::starting);
  std::string error;
  bool started = start_instance(error);
  {
    std::lock_guard lock(start_mutex_);
    start_done_ = true;
    if (!started) start_error_ = error;
  }
  start_cv_.notify_all();
  if (!started) {
    set_state(ModuleState::failed);
    if (!ticks_) discard_inputs();
    close_outputs();
    finished_ = true;
    return;
  }
  set_state(ModuleState::running);
  auto healthy_since = Clock::now();

  // One call into the plugin, timed, with the watchdog armed; true when the module may go on.
  auto call = [&](uint32_t input, const sfc_frame* frame) {
    take_pending_error();
    auto t0 = Clock::now();
    call_started_ns_ = steady_ns();
    current_input_ = frame;
    sfc_status s = descriptor().process(instance_, input, frame);
    current_input_ = nullptr;
    call_started_ns_ = 0;
    double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    {
      std::lock_guard lock(stats_mutex_);
      latency_sum_us_ += us;
      latency_max_us_ = std::max(latency_max_us_, us);
      ++latency_count_;
    }
    if (watchdog_fired_.exchange(false) && s == SFC_OK) s = SFC_ERROR;  // already counted and explained
    else if (s == SFC_ERROR || s == SFC_FATAL) {
      ++errors_;
      std::string why = take_pending_error();
      set_error(why.empty() ? "process() returned status " + std::to_string(s) : why);
    }
    if (s == SFC_OK || s == SFC_END_OF_STREAM) {
      if (consecutive_failures_ > 0 &&
          Clock::now() - healthy_since > std::chrono::duration<double>(context_.supervision.restart_max_s))
        consecutive_failures_ = 0;
      return s;
    }
    if (s == SFC_FATAL) {
      fail(last_error(), true);
      return s;
    }
    if (!restart_after_failure()) return SFC_FATAL;
    healthy_since = Clock::now();
    return SFC_OK;
  };

  if (ticks_) {
    while (!stop_requested_) {
      sfc_status s = call(SFC_TICK, nullptr);
      if (s == SFC_END_OF_STREAM) {
        log::info("end of stream", {{"module", name_}});
        break;
      }
      if (s == SFC_FATAL) break;
    }
  } else {
    size_t input;
    const sfc_frame* f;
    while (inbox_.pop(input, f) == Inbox::Pop::frame) {
      ++frames_in_;
      if (state_ == ModuleState::failed) {
        ++discarded_;
      } else {
        call(port_of_queue_[input], f);
      }
      frames::release(f);
    }
  }
  if (state_ != ModuleState::failed) {
    stop_instance();
    set_state(ModuleState::stopped);
  }
  close_outputs();
  finished_ = true;
}

void ModuleRunner::check_watchdog(Clock::time_point now) {
  int64_t started = call_started_ns_.load();
  if (started == 0 || watchdog_fired_) return;
  double running_s = (std::chrono::duration_cast<std::chrono::nanoseconds>(now.time_since_epoch()).count() - started) / 1e9;
  if (running_s <= context_.supervision.watchdog_s) return;
  watchdog_fired_ = true;
  ++errors_;
  std::string why = "watchdog: process() has been running for " + std::to_string(running_s) +
                    " s (supervision.watchdog = " + std::to_string(context_.supervision.watchdog_s) +
                    " s); the module restarts when the call returns";
  set_error(why);
  set_state(ModuleState::stalled);
  log::error("module stalled", {{"module", name_}, {"error", why}});
}

ModuleHealth ModuleRunner::health(bool reset_latency) {
  ModuleHealth h;
  h.module = name_;
  h.plugin = descriptor().name;
  h.state = state_;
  h.frames_in = frames_in_;
  h.frames_out = frames_out_;
  h.drops = inbox_.drops() + discarded_;
  h.errors = errors_;
  h.restarts = restarts_;
  h.queue_depth = inbox_.depth();
  h.queue_capacity = inbox_.capacity();
  std::lock_guard lock(stats_mutex_);
  h.latency_mean_us = latency_count_ ? latency_sum_us_ / latency_count_ : 0;
  h.latency_max_us = latency_max_us_;
  h.last_error = last_error_;
  if (reset_latency) {
    latency_sum_us_ = latency_max_us_ = 0;
    latency_count_ = 0;
  }
  return h;
}

sfc_status ModuleRunner::emit(uint32_t output, sfc_frame* frame) {
  auto refuse = [&](const std::string& why) {
    frames::release(frame);
    std::string message = "emit refused: " + why;
    host_set_error(this, message.c_str());
    return SFC_ERROR;
  };
  const auto& d = descriptor();
  if (!frame) return SFC_ERROR;
  if (output >= outputs_.size())
    return refuse("output index " + std::to_string(output) + ", but plugin '" + d.name + "' declares " +
                  std::to_string(outputs_.size()) + " outputs");
  const sfc_port& port = d.outputs[output];
  if (port.frame_type != SFC_FRAME_ANY && frame->type != port.frame_type)
    return refuse(std::string("a ") + layout::type_name(frame->type) + " frame on output '" + port.name +
                  "', which carries " + layout::type_name(port.frame_type) + " frames");
  std::string why;
  auto needed = layout::required_size(frame->type, frame->payload, frame->payload_size, &why);
  if (!needed) return refuse(std::string("malformed ") + layout::type_name(frame->type) + " payload on '" + port.name + "': " + why);
  if (*needed > frame->payload_size)
    return refuse(std::string(layout::type_name(frame->type)) + " payload on '" + port.name + "' is " +
                  std::to_string(frame->payload_size) + " bytes but its header needs " + std::to_string(*needed));
  Output& out = *outputs_[output];
  for (const auto& c : out.consumers)
    if (c.type != SFC_FRAME_ANY && c.type != frame->type)
      return refuse(std::string("a ") + layout::type_name(frame->type) + " frame on '" + port.name +
                    "' reaches an input that accepts only " + layout::type_name(c.type) + " frames");

  copy_text(frame->brick_id, sizeof frame->brick_id, context_.brick_id);
  copy_text(frame->source, sizeof frame->source, name_ + "." + port.name);
  if (frame->sequence == 0) frame->sequence = ++out.sequence;
  if (frame->timestamp_ns == 0) frame->timestamp_ns = host_now_ns(this);
  // A frame made from an input belongs to the input's inspection unless the plugin said otherwise
  // (plugins older than ABI 1.2 cannot say).
  if (const sfc_frame* input = current_input_.load(); frame->inspection_id == 0 && input && input != frame) {
    frame->inspection_id = input->inspection_id;
    frame->pass_index = input->pass_index;
    frame->inspection_flags = input->inspection_flags;
  }
  ++frames_out_;
  if (out.consumers.empty()) {
    frames::release(frame);
    return SFC_OK;
  }
  for (size_t i = 1; i < out.consumers.size(); ++i) frames::retain(frame);
  for (const auto& c : out.consumers)
    if (!c.inbox->push(c.input, frame)) frames::release(frame);
  return SFC_OK;
}

sfc_frame* ModuleRunner::host_frame_create(void*, uint32_t type, uint64_t size) { return frames::create(type, size); }

sfc_status ModuleRunner::host_emit(void* ctx, uint32_t output, sfc_frame* frame) {
  return static_cast<ModuleRunner*>(ctx)->emit(output, frame);
}

void ModuleRunner::host_log(void* ctx, sfc_log_level level, const char* message) {
  auto* self = static_cast<ModuleRunner*>(ctx);
  log::Level l = level <= SFC_LOG_DEBUG ? log::Level::debug
                 : level == SFC_LOG_INFO ? log::Level::info
                 : level == SFC_LOG_WARN ? log::Level::warn
                                         : log::Level::error;
  log::write(l, message ? message : "", {{"module", self->name_}});
}

void ModuleRunner::host_set_error(void* ctx, const char* message) {
  auto* self = static_cast<ModuleRunner*>(ctx);
  std::lock_guard lock(self->stats_mutex_);
  self->pending_error_ = message ? message : "";
}

int ModuleRunner::host_stop_requested(void* ctx) { return static_cast<ModuleRunner*>(ctx)->stop_requested_.load(); }

int64_t ModuleRunner::host_now_ns(void*) {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return int64_t{ts.tv_sec} * 1000000000 + ts.tv_nsec;
}

}  // namespace sfc::core
