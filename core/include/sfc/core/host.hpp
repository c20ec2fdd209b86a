// The host's main loop: run one brick under POSIX signals until it ends or is told to stop.
//
// SIGINT and SIGTERM stop the sensors and drain every queue, then exit 0; a second one (or a
// drain longer than drain_timeout_s) discards what is left, counted, and exits 1. SIGHUP reloads
// the manifest transactionally: the new one is read, checked and configured while the old brick
// runs; only then is the old one drained and the new one started; if that start fails the old
// manifest is started again. A brick whose sensors all reach end of stream drains and exits 0.
//
//   return sfc::core::run_host({.manifest = "configs/demo.yaml", .for_seconds = 10});
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace sfc::core {

enum ExitCode : int {
  exit_ok = 0,
  exit_runtime_error = 1,  // a forced stop with frames discarded, or an unexpected failure
  exit_usage = 2,          // bad command line
  exit_invalid = 3,        // the manifest or a plugin was refused
  exit_start_failed = 4,   // a module failed to start
};

struct HostOptions {
  std::optional<std::filesystem::path> manifest;  // none: the embedded default brick
  std::optional<double> for_seconds;              // stop (and drain) after this long
  double drain_timeout_s = 30.0;
};

int run_host(const HostOptions& options);

// The default brick compiled into the host (configs/default.yaml at build time).
const char* embedded_manifest_text();

}  // namespace sfc::core
