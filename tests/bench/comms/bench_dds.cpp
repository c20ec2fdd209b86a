// Publish-to-receive latency of a superquadric report and throughput of 100 KB geometry blobs
// between two processes over loopback, through sfc_dds, followed by Cyclone's own ddsperf on the
// same config for comparison (ddsperf in waitset mode, as sfc_dds readers wait on a waitset).
//   bench_comms_dds [--samples N] [--blobs M] [--blob-size BYTES] [--seconds S] [--no-ddsperf]
// The echo peer is this program started again with --echo DOMAIN.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sample_reports.hpp"
#include "sfc/dds/endpoint.hpp"

extern char** environ;

using namespace sfc;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::uint64_t kDoneMarker = 0xD0E;

int echo(dds_domainid_t domain) {
  dds::Participant participant({.domain_id = domain, .config_file = SFC_DDS_LOOPBACK_CONFIG});
  dds::Topic<idl::SuperquadricReport> reports(participant);
  dds::Topic<idl::GeometryBlob> blobs(participant);
  dds::Reader<idl::SuperquadricReport> ping(participant, reports, {"ping"}, {.transient_local = false, .history_depth = 0});
  dds::Writer<idl::SuperquadricReport> pong(participant, reports, {"pong"}, {.transient_local = false, .history_depth = 0});
  dds::Reader<idl::GeometryBlob> bulk(participant, blobs, {"bulk"}, {.transient_local = false, .history_depth = 0});
  std::uint64_t blob_count = 0, expected_blobs = 0;
  for (;;) {
    ping.wait(1ms);
    for (auto& s : ping.take()) {
      if (s.value->brick_id == "quit") return 0;
      if (s.value->brick_id == "expect") expected_blobs = s.value->scan_id;
      pong.write(*s.value);
    }
    blob_count += bulk.take(256).size();
    if (expected_blobs > 0 && blob_count >= expected_blobs) {
      auto done = test::sample_report(kDoneMarker, 0);
      done.unexplained_point_count = 0;
      done.unexplained_points_draco.clear();
      done.brick_id = "done";
      pong.write(done);
      expected_blobs = 0;
      blob_count = 0;
    }
  }
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

void run_ddsperf(dds_domainid_t domain, int seconds) {
  const std::string env = std::string("CYCLONEDDS_URI=file://") + SFC_DDS_LOOPBACK_CONFIG;
  const std::string d = std::to_string(domain), s = std::to_string(seconds);
  const std::string dir = "/tmp/sfc-bench-ddsperf-" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  const std::string latency = env + " ddsperf -i " + d + " -D " + s + " pong waitset > " + dir +
                              "/pong 2>&1 & " + env + " ddsperf -i " + d + " -D " + s + " ping size 600 waitset > " + dir +
                              "/ping 2>&1; wait";
  const std::string throughput = env + " ddsperf -i " + d + " -D " + s + " sub waitset > " + dir + "/sub 2>&1 & " + env +
                                 " ddsperf -i " + d + " -D " + s + " -k all pub size 100k > " + dir + "/pub 2>&1; wait";
  std::fflush(stdout);
  if (std::system(latency.c_str()) != 0 || std::system(throughput.c_str()) != 0) {
    std::printf("ddsperf: failed to run (is cyclonedds-tools installed?)\n");
    return;
  }
  std::printf("ddsperf ping/pong, 600 B samples (last summary line):\n");
  std::fflush(stdout);
  std::system(("grep -h 'size 600 mean' " + dir + "/ping | tail -n 1").c_str());
  std::printf("ddsperf pub/sub, 100 KiB samples (last summary line):\n");
  std::fflush(stdout);
  std::system(("grep -h 'size 102400' " + dir + "/sub | tail -n 1").c_str());
  // The per-second lines fluctuate; the cumulative count over the run is the comparable figure.
  std::ifstream sub(dir + "/sub");
  std::uint64_t total = 0;
  for (std::string line; std::getline(sub, line);) {
    const auto at = line.find("size 102400 total ");
    if (at != std::string::npos) total = std::max<std::uint64_t>(total, std::stoull(line.substr(at + 18)));
  }
  std::printf("ddsperf blob throughput over %d s: %.0f samples/s, %.1f MB/s\n", seconds,
              static_cast<double>(total) / seconds, static_cast<double>(total) * 102400.0 / seconds / 1e6);
  std::system(("rm -rf " + dir).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  int samples = 2000, blobs = 2000, seconds = 5;
  std::size_t blob_size = 100 * 1024;
  bool ddsperf = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--echo" && i + 1 < argc) return echo(static_cast<dds_domainid_t>(std::stoul(argv[i + 1])));
    if (a == "--samples" && i + 1 < argc) samples = std::stoi(argv[++i]);
    else if (a == "--blobs" && i + 1 < argc) blobs = std::stoi(argv[++i]);
    else if (a == "--blob-size" && i + 1 < argc) blob_size = std::stoul(argv[++i]);
    else if (a == "--seconds" && i + 1 < argc) seconds = std::stoi(argv[++i]);
    else if (a == "--no-ddsperf") ddsperf = false;
  }
  const auto domain = static_cast<dds_domainid_t>(getpid() % 200 + 1);
  const std::string domain_text = std::to_string(domain);
  pid_t child = 0;
  const char* child_argv[] = {argv[0], "--echo", domain_text.c_str(), nullptr};
  if (posix_spawn(&child, "/proc/self/exe", nullptr, nullptr, const_cast<char**>(child_argv), environ) != 0) {
    std::fprintf(stderr, "cannot start the echo peer\n");
    return 1;
  }
  {
    dds::Participant participant({.domain_id = domain, .config_file = SFC_DDS_LOOPBACK_CONFIG});
    dds::Topic<idl::SuperquadricReport> reports(participant);
    dds::Topic<idl::GeometryBlob> blob_topic(participant);
    const dds::QosOptions qos{.transient_local = false, .history_depth = 0};
    dds::Writer<idl::SuperquadricReport> ping(participant, reports, {"ping"}, qos);
    dds::Reader<idl::SuperquadricReport> pong(participant, reports, {"pong"}, qos);
    dds::Writer<idl::GeometryBlob> bulk(participant, blob_topic, {"bulk"}, qos);
    if (!ping.wait_for_readers(1, 10s) || !pong.wait_for_writers(1, 10s) || !bulk.wait_for_readers(1, 10s)) {
      std::fprintf(stderr, "echo peer did not appear\n");
      return 1;
    }
    auto report = test::sample_report(0);
    std::printf("report sample: 4 parts, 7 B of Draco points, %zu B of strings\n",
                report.brick_id.size() + report.pass.vehicle_id.size() + report.pass.pass_id.size());
    std::vector<double> one_way_us;
    for (int i = 0; i < samples; ++i) {
      report.sequence_number = static_cast<std::uint64_t>(i);
      const auto t0 = Clock::now();
      ping.write(report);
      bool back = false;
      while (!back) {
        pong.wait(1s);
        for (auto& s : pong.take()) back |= s.value && s.value->sequence_number == report.sequence_number;
      }
      one_way_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / 2.0);
    }
    std::printf("sfc_dds report latency (round trip / 2, %d samples): min %.1f us, median %.1f us, p90 %.1f us, "
                "p99 %.1f us\n",
                samples, percentile(one_way_us, 0.0), percentile(one_way_us, 0.5), percentile(one_way_us, 0.9),
                percentile(one_way_us, 0.99));
    std::fflush(stdout);

    auto expect = test::sample_report(1);
    expect.brick_id = "expect";
    expect.scan_id = static_cast<std::uint64_t>(blobs);
    ping.write(expect);
    auto blob = test::sample_blob(0, blob_size);
    const auto t0 = Clock::now();
    for (int i = 0; i < blobs; ++i) {
      blob.sequence_number = static_cast<std::uint64_t>(i);
      bulk.write(blob);
    }
    bool done = false;
    while (!done) {
      if (!pong.wait(30s)) break;
      for (auto& s : pong.take()) done |= s.value && s.value->brick_id == "done";
    }
    const double seconds_taken = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf("sfc_dds blob throughput (%d x %zu B): %.0f samples/s, %.1f MB/s, %.0f Mb/s%s\n", blobs, blob_size,
                blobs / seconds_taken, blobs * static_cast<double>(blob_size) / seconds_taken / 1e6,
                blobs * static_cast<double>(blob_size) * 8 / seconds_taken / 1e6, done ? "" : " (INCOMPLETE)");
    auto quit = test::sample_report(2);
    quit.brick_id = "quit";
    ping.write(quit);
    ping.wait_for_acks(2s);
  }
  int status = 0;
  waitpid(child, &status, 0);
  if (ddsperf) run_ddsperf(domain, seconds);
  return 0;
}
