#include "sfc/core/host.hpp"

#include <pthread.h>
#include <signal.h>

#include <chrono>
#include <memory>

#include "sfc/core/brick.hpp"
#include "sfc/core/frame_pool.hpp"
#include "sfc/core/log.hpp"
#include "sfc/core/plugin_library.hpp"
#include "sfc/core/plugin_swap.hpp"
#include "sfc/manifest/manifest.hpp"

namespace sfc::core {
namespace {

using Clock = std::chrono::steady_clock;

manifest::Manifest read_manifest(const HostOptions& o) {
  if (o.manifest) return manifest::parse_manifest_file(*o.manifest);
  return manifest::parse_manifest_text(embedded_manifest_text(), "<embedded default brick>",
                                       default_config_dir());
}

void log_problems(const char* what, const manifest::ManifestError& e) {
  for (const auto& d : e.diagnostics()) log::error(what, {{"error", d.to_string()}});
}

void log_summary(Brick& brick) {
  for (const auto& h : brick.health()) log_health(log::Level::info, "module summary", h);
}

// Waits up to `timeout` for one of the blocked signals; 0 when none came.
int next_signal(const sigset_t& set, std::chrono::milliseconds timeout) {
  timespec ts{0, static_cast<long>(timeout.count()) * 1000000L};
  int sig = sigtimedwait(&set, nullptr, &ts);
  return sig > 0 ? sig : 0;
}

// Drains the brick; a second stop signal or the timeout discards what is left.
bool drain(Brick& brick, const sigset_t& signals, double timeout_s) {
  brick.request_stop();
  auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  while (!brick.wait(std::chrono::milliseconds(0))) {
    int sig = next_signal(signals, std::chrono::milliseconds(20));
    if (sig == SIGINT || sig == SIGTERM || Clock::now() > deadline) {
      log::warn(sig ? "second stop signal: discarding queued frames" : "drain timed out: discarding queued frames");
      brick.abort();
      brick.wait(std::chrono::hours(1));
      return false;
    }
    brick.supervise();
  }
  return true;
}

}  // namespace

int run_host(const HostOptions& options) {
  // Signals are taken synchronously by this thread only: block them before any module thread exists.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  std::unique_ptr<Brick> brick;
  try {
    brick = Brick::build(read_manifest(options));
  } catch (const manifest::ManifestError& e) {
    log_problems("invalid brick", e);
    return exit_invalid;
  } catch (const std::exception& e) {
    log::error("invalid brick", {{"error", e.what()}});
    return exit_invalid;
  }
  if (auto why = brick->start()) {
    log::error("brick failed to start", {{"error", *why}});
    return exit_start_failed;
  }
  log::info("brick running", {{"brick", brick->manifest().brick_id},
                              {"modules", std::to_string(brick->modules().size())},
                              {"manifest", options.manifest ? options.manifest->string() : "<embedded>"}});

  const auto until = options.for_seconds
                         ? std::optional(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                            std::chrono::duration<double>(*options.for_seconds)))
                         : std::nullopt;
  for (;;) {
    int sig = next_signal(signals, std::chrono::milliseconds(50));
    brick->supervise();
    if (sig == SIGINT || sig == SIGTERM || (until && Clock::now() >= until)) {
      log::info(sig ? "stop signal: draining" : "run time reached: draining", {{"signal", sig ? strsignal(sig) : "none"}});
      bool clean = drain(*brick, signals, options.drain_timeout_s);
      log_summary(*brick);
      return clean ? exit_ok : exit_runtime_error;
    }
    if (sig == SIGHUP) {
      log::info("reload requested");
      // The running brick's libraries stay loaded until the new brick has started, so a rollback
      // runs them again even when a plugin file was replaced on disk (the field update).
      auto previous_libraries = live_plugin_libraries();
      std::unique_ptr<Brick> next;
      try {
        next = Brick::build(read_manifest(options));
      } catch (const manifest::ManifestError& e) {
        log_problems("reload refused, the running brick continues", e);
        continue;
      } catch (const std::exception& e) {
        // Whatever else building the new brick throws is a refused reload too: the promise is that
        // the running brick continues.
        log::error("reload refused, the running brick continues", {{"error", e.what()}});
        continue;
      }
      manifest::Manifest previous = brick->manifest();
      drain(*brick, signals, options.drain_timeout_s);
      log_summary(*brick);
      brick.reset();
      if (auto why = next->start()) {
        log::error("reloaded brick failed to start; rolling back", {{"error", *why}});
        next.reset();
        try {
          PreferredLibraries rollback(previous_libraries);
          brick = Brick::build(previous);
        } catch (const manifest::ManifestError& e) {
          log_problems("rollback failed", e);
          return exit_start_failed;
        }
        if (auto again = brick->start()) {
          log::error("rollback failed to start", {{"error", *again}});
          return exit_start_failed;
        }
        log::info("rolled back to the previous manifest");
      } else {
        brick = std::move(next);
        log::info("reload complete", {{"brick", brick->manifest().brick_id},
                                      {"modules", std::to_string(brick->modules().size())}});
      }
      continue;
    }
    if (brick->finished()) {
      brick->wait(std::chrono::milliseconds(0));
      log::info("every sensor reached end of stream; brick drained");
      log_summary(*brick);
      return exit_ok;
    }
  }
}

}  // namespace sfc::core
