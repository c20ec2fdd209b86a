// Host figures: start-up to first frame, idle RSS, the cost of one hop between modules, and
// frames/s through a 3-stage pipeline on one core. Prints figures; never fails on time.
//   bench_host [frames]        (default 2,000,000)
#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "sfc/core/brick.hpp"
#include "sfc/core/log.hpp"
#include "sfc/manifest/manifest.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

fs::path scratch() {
  std::string tmpl = (fs::temp_directory_path() / "sfc-bench-XXXXXX").string();
  return ::mkdtemp(tmpl.data());
}

// Seconds to push `frames` through source -> (relays...) -> sink, in this process.
double pipeline_seconds(const fs::path& dir, uint64_t frames, int relays) {
  std::string body = "brick: bench\nplugin_paths: [" SFC_TEST_PLUGIN_DIR "]\nhealth_period: 0\nmodules:\n"
                     "  - name: src\n    kind: sensor\n    plugin: test-source\n    config: {count: " +
                     std::to_string(frames) + "}\n";
  std::string prev = "src.out";
  for (int i = 0; i < relays; ++i) {
    std::string name = "relay" + std::to_string(i);
    body += "  - name: " + name + "\n    kind: fusion\n    plugin: test-relay\n    inputs: {in: {from: " + prev +
            ", capacity: 1024}}\n";
    prev = name + ".out";
  }
  body += "  - name: sink\n    kind: comms\n    plugin: test-sink\n    inputs: {in: {from: " + prev +
          ", capacity: 1024}}\n    config: {report: " + (dir / "sink.json").string() + "}\n";
  auto brick = sfc::core::Brick::build(sfc::manifest::parse_manifest_text(body, "bench.yaml", dir));
  auto t0 = Clock::now();
  if (auto why = brick->start()) {
    std::fprintf(stderr, "start failed: %s\n", why->c_str());
    std::exit(1);
  }
  brick->wait(std::chrono::hours(1));
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double best_of(int runs, auto f) {
  double best = 1e300;
  for (int i = 0; i < runs; ++i) best = std::min(best, f());
  return best;
}

// Runs sfc-brick on a manifest and returns the child's pid, its stdout read end.
pid_t spawn_host(const fs::path& manifest, int& out_fd) {
  int fds[2];
  if (pipe(fds) != 0) std::exit(1);
  pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    close(fds[0]);
    int null = open("/dev/null", O_WRONLY);
    dup2(null, STDERR_FILENO);
    execl(SFC_BRICK_EXE, SFC_BRICK_EXE, "--log-level", "warn", "run", manifest.c_str(), nullptr);
    _exit(127);
  }
  close(fds[1]);
  out_fd = fds[0];
  return pid;
}

long rss_kb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  long value = 0;
  while (in >> key) {
    if (key == "VmRSS:") {
      in >> value;
      return value;
    }
    in.ignore(1 << 20, '\n');
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  const uint64_t frames = argc > 1 ? std::stoull(argv[1]) : 2000000;
  const int runs = frames >= 100000 ? 3 : 1;
  sfc::core::log::configure(sfc::core::log::Level::warn, sfc::core::log::Format::text);
  fs::path dir = scratch();

  // Start-up: exec to the first frame the console plugin prints (dlopen, YAML, wiring, start).
  std::ofstream(dir / "startup.yaml") << "brick: startup\nmodules:\n"
                                         "  - name: ticker\n    kind: sensor\n    plugin: ticker\n"
                                         "    config: {rate_hz: 1000, samples: 1}\n"
                                         "  - name: console\n    kind: comms\n    plugin: console\n"
                                         "    inputs: {frames: ticker.samples}\n";
  double startup_ms = 1e300;
  for (int i = 0; i < 5; ++i) {
    int fd;
    auto t0 = Clock::now();
    pid_t pid = spawn_host(dir / "startup.yaml", fd);
    char c;
    if (read(fd, &c, 1) != 1) return 1;
    startup_ms = std::min(startup_ms, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    kill(pid, SIGTERM);
    waitpid(pid, nullptr, 0);
    close(fd);
  }

  // Idle RSS: the demo brick (three modules, one frame every 250 ms) after it settles.
  std::ofstream(dir / "idle.yaml") << "brick: idle\nmodules:\n"
                                      "  - name: ticker\n    kind: sensor\n    plugin: ticker\n    config: {rate_hz: 4}\n"
                                      "  - name: scale\n    kind: fusion\n    plugin: scale\n    inputs: {in: ticker.samples}\n"
                                      "  - name: console\n    kind: comms\n    plugin: console\n"
                                      "    inputs: {frames: scale.out, health: brick.health}\n";
  int fd;
  pid_t pid = spawn_host(dir / "idle.yaml", fd);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  long idle_rss = rss_kb(pid);
  kill(pid, SIGTERM);
  waitpid(pid, nullptr, 0);
  close(fd);

  // Pipelines on one core: every module thread shares CPU 0, so the figures are per core.
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(0, &one);
  sched_setaffinity(0, sizeof one, &one);
  // The hop cost is the slope over a chain of relays: one hop alone drowns in scheduling noise.
  constexpr int kChain = 4;
  double two_stage = best_of(runs, [&] { return pipeline_seconds(dir, frames, 0); });
  double three_stage = best_of(runs, [&] { return pipeline_seconds(dir, frames, 1); });
  double chain = best_of(runs, [&] { return pipeline_seconds(dir, frames, kChain); });
  double hop_ns = (chain - two_stage) / kChain / frames * 1e9;

  std::printf("host benchmark (%llu frames per pipeline run, best of %d)\n", static_cast<unsigned long long>(frames), runs);
  std::printf("  start-up to first frame     %8.1f ms   (target < 50 ms)\n", startup_ms);
  std::printf("  idle RSS, demo brick        %8.1f MB   (target < 10 MB)\n", idle_rss / 1024.0);
  std::printf("  source -> sink              %8.0f frames/s on one core\n", frames / two_stage);
  std::printf("  source -> relay -> sink     %8.0f frames/s on one core\n", frames / three_stage);
  std::printf("  source -> %d relays -> sink  %8.0f frames/s on one core\n", kChain, frames / chain);
  std::printf("  one more hop costs          %8.0f ns per frame   (target < 2000 ns)\n", hop_ns);
  fs::remove_all(dir);
  return 0;
}
