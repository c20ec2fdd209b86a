// Start-up of the NCB brick to its first published report, as a subscriber sees it: the real
// `sfc-brick run ncb.yaml` and `sfc-listen` processes, the GQ GMC-320 emulated behind its CH340
// (the umockdev testbed of the USB tests, served from this process: umockdev forwards the brick's
// usbdevfs ioctls here over its socket). The counter reads `--cps` counts a second from the moment
// gmc-geiger switches its heartbeat on, as with a source already in front of it.
//
// Printed per run, in ms from the fork of sfc-brick: "brick running" in its log, the heartbeat
// switched on (the counter opened and configured), the first health sample and the first alarm
// at the subscriber. A benchmark: it prints figures and fails only when a run gets no alarm.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "emulated_usb_device.hpp"
#include "gmc_firmware.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

struct Child {
  pid_t pid = -1;
  int out = -1;  // its stdout and stderr, read end
};

// argv[0] is the program; env entries NAME=VALUE are added to this process's environment.
Child spawn(const std::vector<std::string>& argv, const std::vector<std::string>& env) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    dup2(fds[1], 1);
    dup2(fds[1], 2);
    for (const auto& e : env) putenv(const_cast<char*>(e.c_str()));
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    std::perror(args[0]);
    _exit(127);
  }
  close(fds[1]);
  return {pid, fds[0]};
}

// Reads a child's output line by line, stamping the first line that contains all of a mark's words.
struct Watch {
  std::vector<std::pair<std::vector<std::string>, std::optional<Clock::time_point>>> marks;
  std::string text;
  std::thread reader;
  mutable std::mutex m;  // marks: written by the reader, read by the run
  bool seen(size_t i) const {
    std::lock_guard lock(m);
    return marks[i].second.has_value();
  }

  Watch(int fd, std::vector<std::vector<std::string>> needles) {
    for (auto& n : needles) marks.emplace_back(std::move(n), std::nullopt);
    reader = std::thread([this, fd] {
      char buf[4096];
      std::string line;
      for (ssize_t n; (n = read(fd, buf, sizeof buf)) > 0;) {
        const auto now = Clock::now();
        std::lock_guard lock(m);
        for (ssize_t i = 0; i < n; ++i) {
          if (buf[i] != '\n') { line += buf[i]; continue; }
          for (auto& [words, at] : marks)
            if (!at && std::all_of(words.begin(), words.end(),
                                   [&](const std::string& w) { return line.find(w) != std::string::npos; }))
              at = now;
          text += line + "\n";
          line.clear();
        }
      }
      close(fd);
    });
  }
  void join() { if (reader.joinable()) reader.join(); }
  ~Watch() { join(); }
  std::optional<Clock::time_point> at(size_t i) const {
    std::lock_guard lock(m);
    return marks[i].second;
  }
};

std::string arg(int argc, char** argv, const std::string& name, const std::string& fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (argv[i] == name) return argv[i + 1];
  return fallback;
}

double ms(Clock::time_point from, std::optional<Clock::time_point> to) {
  return to ? std::chrono::duration<double, std::milli>(*to - from).count() : -1.0;
}

struct Run {
  double running, heartbeat, health, alarm;
};

Run run_once(const std::string& brick, const std::string& listen, const std::string& manifest,
             const std::string& dds_config, const std::string& devices, int cps) {
  const auto state = std::filesystem::temp_directory_path() / ("sfc-bench-ncb-" + std::to_string(getpid()));
  std::filesystem::remove_all(state);
  std::filesystem::create_directories(state);
  // The shipped manifest under a brick id of this run: other bricks on DDS domain 0 (the tests
  // beside it) must not count as this one's reports.
  const std::string id = "ncb-bench-" + std::to_string(getpid());
  std::ifstream in(manifest);
  if (!in) throw std::runtime_error("cannot read the manifest " + manifest);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const auto at = yaml.find("\nbrick: ");
  if (at == std::string::npos) throw std::runtime_error(manifest + ": no top-level 'brick:' line to rename");
  yaml.replace(at + 1, yaml.find('\n', at + 1) - at - 1, "brick: " + id);
  const auto copy = state / "ncb.yaml";
  std::ofstream(copy) << yaml;

  sfc::test::UsbTestbed bed;
  sfc::test::EmulatedUsbDevice dev(bed, devices + "/gmc320-ch340.umockdev");
  sfc::test::GmcFirmware firmware(dev);
  dev.plug();

  // The subscriber first, on every partition: health goes to `operator`, alarms to `nuclear-experts`.
  Child listener = spawn({listen, "--config", dds_config}, {});
  Watch heard(listener.out, {{"health " + id + " #"}, {"ALARM ", " " + id + " #"}});
  std::this_thread::sleep_for(1500ms);  // its participant and readers up before the brick starts

  const std::string uri = "CYCLONEDDS_URI=file://" + dds_config;
  const std::string state_env = "STATE_DIRECTORY=" + state.string();
  const auto t0 = Clock::now();
  Child b = spawn({brick, "run", copy.string()}, {uri, state_env});
  Watch log(b.out, {{"brick running"}});

  std::optional<Clock::time_point> heartbeat;
  const auto deadline = t0 + 30s;
  auto next_beat = Clock::now();
  while (Clock::now() < deadline && !heard.seen(1)) {
    if (!heartbeat && firmware.heartbeat_on()) {
      heartbeat = Clock::now();
      next_beat = *heartbeat;
    }
    if (heartbeat && Clock::now() >= next_beat) {
      firmware.beat(static_cast<std::uint16_t>(cps));
      next_beat += 1s;
    }
    std::this_thread::sleep_for(1ms);
  }
  kill(b.pid, SIGTERM);
  int status = 0;
  waitpid(b.pid, &status, 0);
  kill(listener.pid, SIGINT);
  waitpid(listener.pid, &status, 0);
  log.join();
  heard.join();
  Run r{ms(t0, log.at(0)), ms(t0, heartbeat), ms(t0, heard.at(0)), ms(t0, heard.at(1))};
  std::filesystem::remove_all(state);
  if (r.alarm < 0) {
    std::cerr << "no alarm of " << id << " reached the subscriber within 30 s\n--- sfc-listen:\n" << heard.text
              << "--- sfc-brick:\n" << log.text;
    throw std::runtime_error("no alarm");
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  // The testbed needs umockdev's preload library in this process, and the brick inherits it.
  const char* preload = std::getenv("LD_PRELOAD");
  if (!preload || !std::strstr(preload, "libumockdev-preload")) {
    std::string value = "libumockdev-preload.so.0";
    if (preload && *preload) value += std::string(":") + preload;
    setenv("LD_PRELOAD", value.c_str(), 1);
    execv("/proc/self/exe", argv);
    std::perror("re-executing with libumockdev-preload.so.0");
    return 1;
  }
  const std::string brick = arg(argc, argv, "--brick", SFC_BRICK_BINARY);
  const std::string listen = arg(argc, argv, "--listen", SFC_LISTEN_BINARY);
  const std::string manifest = arg(argc, argv, "--manifest", SFC_NCB_MANIFEST);
  const std::string dds_config = arg(argc, argv, "--dds-config", SFC_DDS_LOOPBACK_CONFIG);
  const std::string devices = arg(argc, argv, "--devices", SFC_USB_DEVICES_DIR);
  const int runs = std::stoi(arg(argc, argv, "--runs", "5"));
  const int cps = std::stoi(arg(argc, argv, "--cps", "50"));

  std::printf("NCB brick start-up (%s), GMC-320 emulated at %d cps, ms from the fork of sfc-brick:\n",
              manifest.c_str(), cps);
  std::printf("%4s %14s %14s %14s %14s\n", "run", "brick running", "heartbeat on", "first health", "first alarm");
  std::vector<Run> all;
  try {
    for (int i = 0; i < runs; ++i) {
      all.push_back(run_once(brick, listen, manifest, dds_config, devices, cps));
      const Run& r = all.back();
      std::printf("%4d %14.0f %14.0f %14.0f %14.0f\n", i + 1, r.running, r.heartbeat, r.health, r.alarm);
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_ncb_first_report: %s\n", e.what());
    return 1;
  }
  auto median = [&](double Run::*f) {
    std::vector<double> v;
    for (const auto& r : all) v.push_back(r.*f);
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::printf("%4s %14.0f %14.0f %14.0f %14.0f\n", "med", median(&Run::running), median(&Run::heartbeat),
              median(&Run::health), median(&Run::alarm));
  return 0;
}
