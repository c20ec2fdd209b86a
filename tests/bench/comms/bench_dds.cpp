// Publish-to-receive latency of a superquadric report and throughput of 100 KB geometry blobs
// between two processes over loopback, through sfc_dds, followed by Cyclone's own ddsperf on the
// same config for comparison.
//   bench_comms_dds [--seconds S] [--samples N] [--blobs M] [--blob-size BYTES] [--parts P] [--raw]
//                   [--no-ddsperf]
// The echo peer is this program started again with --echo DOMAIN [raw]. With --raw the latency
// exchange runs on the Cyclone C API directly (the same entities, loaned samples, no conversion or
// validation): the difference to the normal run is what sfc_dds itself costs.
//
// Both sides measure the same quantities the same way (ddsperf.c: a ping's latency is
// (time the pong was taken - the ping's source timestamp) / 2, each side one thread waiting on a
// waitset, ping/pong reliable KEEP_LAST 1, data reliable KEEP_ALL):
// - latency: round trip / 2 from just before the ping's write to just after the pong's take, with a
//   ping payload of exactly our report's serialized size; ddsperf prints percentiles per second, so
//   both sides report the median over the run's seconds of each second's percentile;
// - throughput: samples received per second while the publisher writes as fast as it can, ddsperf
//   from its subscriber's running total between its first and last report.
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
#include <sstream>
#include <string>
#include <vector>

#include <dds/ddsi/ddsi_serdata.h>

#include "sample_reports.hpp"
#include "sfc/dds/endpoint.hpp"
#include "sfc/dds/waitset.hpp"

extern char** environ;

using namespace sfc;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::uint64_t kDoneMarker = 0xD0E;
// ddsperf's choices: ping/pong keep only the latest sample, bulk data keeps everything.
const dds::QosOptions kPingQos{.transient_local = false, .history_depth = 1};
const dds::QosOptions kBulkQos{.transient_local = false, .history_depth = 0};

// The peer: echoes every ping as a pong and counts blobs, one thread on one waitset over both
// readers (as ddsperf's pong), so neither topic waits for a timeout on the other.
// --raw: echo the pings on the C API, loaned samples written back as they are.
bool echo_raw(dds_entity_t ping, dds_entity_t pong, std::uint64_t& expected_blobs) {
  void* buffers[16] = {};
  dds_sample_info_t infos[16];
  const dds_return_t n = dds_take(ping, buffers, infos, 16, 16);
  bool quit = false;
  for (dds_return_t i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;
    const auto* w = static_cast<const sfc_report_SuperquadricReport*>(buffers[i]);
    if (std::strcmp(w->brick_id, "quit") == 0) quit = true;
    if (std::strcmp(w->brick_id, "expect") == 0) expected_blobs = w->scan_id;
    dds_write(pong, w);
  }
  if (n > 0) dds_return_loan(ping, buffers, n);
  return !quit;
}

int echo(dds_domainid_t domain, bool raw) {
  dds::Participant participant({.domain_id = domain, .config_file = SFC_DDS_LOOPBACK_CONFIG});
  dds::Topic<idl::SuperquadricReport> reports(participant);
  dds::Topic<idl::GeometryBlob> blobs(participant);
  dds::Reader<idl::SuperquadricReport> ping(participant, reports, {"ping"}, kPingQos);
  dds::Writer<idl::SuperquadricReport> pong(participant, reports, {"pong"}, kPingQos);
  dds::Reader<idl::GeometryBlob> bulk(participant, blobs, {"bulk"}, kBulkQos);
  dds::WaitSet waitset(participant);
  waitset.attach(ping);
  waitset.attach(bulk);
  std::vector<dds::TakenSample<idl::SuperquadricReport>> pings;
  std::vector<dds::TakenSample<idl::GeometryBlob>> received;
  std::uint64_t blob_count = 0, expected_blobs = 0;
  for (;;) {
    waitset.wait(1s);
    if (raw) {
      if (!echo_raw(ping.handle(), pong.handle(), expected_blobs)) return 0;
      pings.clear();
    } else {
      ping.take(pings);
    }
    for (auto& s : pings) {
      if (!s.value) continue;
      if (s.value->brick_id == "quit") return 0;
      if (s.value->brick_id == "expect") expected_blobs = s.value->scan_id;
      pong.write(*s.value);
    }
    blob_count += bulk.take(received, 256);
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
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

// ddsperf's per-second percentiles: the element it picks from a sorted second (n - ceil(n / k)
// with k = 2, 10, 100 for the 50 %, 90 %, 99 % figures).
double ddsperf_percentile(std::vector<double> v, int p) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size(), k = static_cast<std::size_t>(100 / (100 - p));
  return v[n - (n + k - 1) / k];
}

struct Seconds {   // per-second percentiles over a run, and their medians
  std::vector<double> p50, p90, p99;
  void print(const char* who) const {
    std::printf("%s latency (round trip / 2), median over %zu s of the per-second percentiles: 50%% %.1f us, "
                "90%% %.1f us, 99%% %.1f us\n",
                who, p50.size(), percentile(p50, 0.5), percentile(p90, 0.5), percentile(p99, 0.5));
  }
};

// The payload bytes our report takes on the wire (without the 4-byte encapsulation header), which
// is what ddsperf's "size" counts; from the pong of a first ping, taken raw.
std::uint32_t report_payload_size(dds::Writer<idl::SuperquadricReport>& ping,
                                  dds::Reader<idl::SuperquadricReport>& pong,
                                  const idl::SuperquadricReport& report) {
  ping.write(report);
  for (int tries = 0; tries < 100; ++tries) {
    pong.wait(100ms);
    ddsi_serdata* sd = nullptr;
    dds_sample_info_t info;
    if (dds_takecdr(pong.handle(), &sd, 1, &info, 0) == 1) {
      const std::uint32_t size = info.valid_data ? ddsi_serdata_size(sd) - 4 : 0;
      ddsi_serdata_unref(sd);
      if (size > 0) return size;
    }
  }
  return 0;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double number_after(const std::string& line, const std::string& key) {
  const auto at = line.find(key);
  return at == std::string::npos ? -1.0 : std::atof(line.c_str() + at + key.size());
}

// Our layer's own work per report, without DDS: validation and layout as the C struct (write),
// and the copy into a reused value with validation (take), in a tight loop.
void print_conversion_cost(const idl::SuperquadricReport& report) {
  constexpr int kRounds = 200000;
  idl::WireSample<idl::SuperquadricReport> wire;
  const sfc_report_SuperquadricReport* w = nullptr;
  auto t0 = Clock::now();
  for (int i = 0; i < kRounds; ++i) {
    idl::validate(report);
    w = wire.assign(report);
    asm volatile("" : : "r"(w) : "memory");   // keep the loop
  }
  const double write_ns = std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / kRounds;
  idl::SuperquadricReport back;
  t0 = Clock::now();
  for (int i = 0; i < kRounds; ++i) {
    idl::from_wire(*w, back);
    asm volatile("" : : "r"(&back) : "memory");
  }
  const double take_ns = std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / kRounds;
  std::printf("sfc_dds conversion per report (no DDS): write side %.0f ns, take side %.0f ns\n", write_ns, take_ns);
}

// The same for a blob: writing borrows the bytes, taking copies them once into the reused value.
void print_conversion_cost(const idl::GeometryBlob& blob) {
  constexpr int kRounds = 2000;
  const idl::WireSample<idl::GeometryBlob> wire(blob);
  idl::GeometryBlob back;
  const auto t0 = Clock::now();
  for (int i = 0; i < kRounds; ++i) {
    idl::from_wire(*wire.get(), back);
    asm volatile("" : : "r"(&back) : "memory");
  }
  const double take_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / kRounds;
  std::printf("sfc_dds conversion per %zu B blob (no DDS): take side %.1f us\n", blob.draco.size(), take_us);
}

void run_ddsperf(dds_domainid_t domain, int seconds, std::uint32_t ping_size) {
  const std::string env = std::string("CYCLONEDDS_URI=file://") + SFC_DDS_LOOPBACK_CONFIG;
  // ddsperf sends its first ping a second after it starts: one second more to get `seconds` of pings.
  const std::string d = std::to_string(domain), s = std::to_string(seconds + 1), size = std::to_string(ping_size);
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("sfc-bench-ddsperf-" + std::to_string(getpid()))).string();
  std::filesystem::create_directories(dir);
  const std::string latency = env + " ddsperf -i " + d + " -D " + s + " pong waitset > " + dir + "/pong 2>&1 & " +
                              env + " ddsperf -i " + d + " -D " + s + " ping size " + size + " waitset > " + dir +
                              "/ping 2>&1; wait";
  const std::string throughput = env + " ddsperf -i " + d + " -D " + s + " sub waitset > " + dir + "/sub 2>&1 & " +
                                 env + " ddsperf -i " + d + " -D " + s + " -k all pub size 100k > " + dir +
                                 "/pub 2>&1; wait";
  std::fflush(stdout);
  if (std::system(latency.c_str()) != 0 || std::system(throughput.c_str()) != 0) {
    std::printf("ddsperf: failed to run (is cyclonedds-tools installed?)\n");
    return;
  }
  // Ping lines: "[pid] T  peer size N mean ..us min ..us 50% ..us 90% ..us 99% ..us max ..us cnt N".
  Seconds ddsperf;
  std::string last;
  std::istringstream ping(read_file(dir + "/ping"));
  for (std::string line; std::getline(ping, line);) {
    if (line.find(" size " + size + " mean ") == std::string::npos) continue;
    ddsperf.p50.push_back(number_after(line, " 50% "));
    ddsperf.p90.push_back(number_after(line, " 90% "));
    ddsperf.p99.push_back(number_after(line, " 99% "));
    last = line;
  }
  std::printf("ddsperf ping/pong, %s B samples, last line: %s\n", size.c_str(), last.c_str());
  ddsperf.print("ddsperf");
  // Sub lines: "[pid] T  size 102400 total N lost L delta ...": the rate between the first and last.
  double t_first = -1, n_first = 0, t_last = -1, n_last = 0;
  std::istringstream sub(read_file(dir + "/sub"));
  for (std::string line; std::getline(sub, line);) {
    const double total = number_after(line, "size 102400 total ");
    if (total < 0 || line.find(']') == std::string::npos) continue;
    const double t = std::atof(line.c_str() + line.find(']') + 1);
    if (t_first < 0) t_first = t, n_first = total;
    t_last = t, n_last = total;
    last = line;
  }
  std::printf("ddsperf pub/sub, 100 KiB samples, last line: %s\n", last.c_str());
  const double rate = t_last > t_first ? (n_last - n_first) / (t_last - t_first) : 0.0;
  std::printf("ddsperf blob throughput (%.0f samples over %.1f s): %.0f samples/s, %.1f MB/s\n", n_last - n_first,
              t_last - t_first, rate, rate * 102400.0 / 1e6);
  std::filesystem::remove_all(dir);
}

}  // namespace

int main(int argc, char** argv) {
  int samples = 0, blobs = 0, seconds = 5;   // 0 samples/blobs: run for `seconds` each
  std::uint32_t parts = 4;
  std::size_t blob_size = 100 * 1024;
  bool ddsperf = true, raw = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--echo" && i + 1 < argc)
      return echo(static_cast<dds_domainid_t>(std::stoul(argv[i + 1])), i + 2 < argc && std::strcmp(argv[i + 2], "raw") == 0);
    if (a == "--samples" && i + 1 < argc) samples = std::stoi(argv[++i]);
    else if (a == "--blobs" && i + 1 < argc) blobs = std::stoi(argv[++i]);
    else if (a == "--blob-size" && i + 1 < argc) blob_size = std::stoul(argv[++i]);
    else if (a == "--seconds" && i + 1 < argc) seconds = std::stoi(argv[++i]);
    else if (a == "--parts" && i + 1 < argc) parts = static_cast<std::uint32_t>(std::stoul(argv[++i]));
    else if (a == "--raw") raw = true;
    else if (a == "--no-ddsperf") ddsperf = false;
    else {
      std::fprintf(stderr, "unknown argument '%s'; usage: %s [--seconds S] [--samples N] [--blobs M] "
                           "[--blob-size BYTES] [--parts P] [--raw] [--no-ddsperf]\n", a.c_str(), argv[0]);
      return 2;
    }
  }
  const auto domain = static_cast<dds_domainid_t>(getpid() % 200 + 1);
  const std::string domain_text = std::to_string(domain);
  pid_t child = 0;
  const char* child_argv[] = {argv[0], "--echo", domain_text.c_str(), raw ? "raw" : nullptr, nullptr};
  if (posix_spawn(&child, "/proc/self/exe", nullptr, nullptr, const_cast<char**>(child_argv), environ) != 0) {
    std::fprintf(stderr, "cannot start the echo peer\n");
    return 1;
  }
  std::uint32_t payload = 0;
  {
    dds::Participant participant({.domain_id = domain, .config_file = SFC_DDS_LOOPBACK_CONFIG});
    dds::Topic<idl::SuperquadricReport> reports(participant);
    dds::Topic<idl::GeometryBlob> blob_topic(participant);
    dds::Writer<idl::SuperquadricReport> ping(participant, reports, {"ping"}, kPingQos);
    dds::Reader<idl::SuperquadricReport> pong(participant, reports, {"pong"}, kPingQos);
    dds::Writer<idl::GeometryBlob> bulk(participant, blob_topic, {"bulk"}, kBulkQos);
    if (!ping.wait_for_readers(1, 10s) || !pong.wait_for_writers(1, 10s) || !bulk.wait_for_readers(1, 10s)) {
      std::fprintf(stderr, "echo peer did not appear\n");
      return 1;
    }
    auto report = test::sample_report(0, parts);
    payload = report_payload_size(ping, pong, report);
    std::printf("report sample: %u parts, 7 B of Draco points, %zu B of strings, %u B serialized\n", parts,
                report.brick_id.size() + report.pass.vehicle_id.size() + report.pass.pass_id.size(), payload);
    print_conversion_cost(report);

    std::vector<double> one_way_us, second_us;
    Seconds ours;
    auto close_second = [&] {
      if (second_us.empty()) return;
      ours.p50.push_back(ddsperf_percentile(second_us, 50));
      ours.p90.push_back(ddsperf_percentile(second_us, 90));
      ours.p99.push_back(ddsperf_percentile(second_us, 99));
      second_us.clear();
    };
    std::vector<dds::TakenSample<idl::SuperquadricReport>> got;
    const idl::WireSample<idl::SuperquadricReport> raw_layout(report);
    sfc_report_SuperquadricReport raw_wire = *raw_layout.get();
    const auto start = Clock::now();
    auto next_second = start + 1s;
    bool lost = false;
    for (std::uint64_t i = 1; !lost; ++i) {
      const auto t0 = Clock::now();
      if (samples > 0 ? i > static_cast<std::uint64_t>(samples) : t0 - start >= std::chrono::seconds(seconds)) break;
      if (t0 >= next_second) {
        close_second();
        next_second += 1s;
      }
      report.sequence_number = i;
      bool back = false;
      if (raw) {
        raw_wire.sequence_number = i;
        dds_write(ping.handle(), &raw_wire);
        while (!back && !lost) {
          lost = !pong.wait(1s);
          void* buffers[16] = {};
          dds_sample_info_t infos[16];
          const dds_return_t n = dds_take(pong.handle(), buffers, infos, 16, 16);
          for (dds_return_t k = 0; k < n; ++k)
            back |= infos[k].valid_data &&
                    static_cast<const sfc_report_SuperquadricReport*>(buffers[k])->sequence_number == i;
          if (n > 0) dds_return_loan(pong.handle(), buffers, n);
        }
      } else {
        ping.write(report);
        while (!back && !lost) {
          lost = !pong.wait(1s);
          pong.take(got);
          for (auto& s : got) back |= s.value && s.value->sequence_number == i;
        }
      }
      const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / 2.0;
      one_way_us.push_back(us);
      second_us.push_back(us);
    }
    close_second();   // the last, partial second (ddsperf prints one too)
    std::printf("sfc_dds%s report latency (round trip / 2, %zu samples in %.1f s)%s: min %.1f us, median %.1f us, "
                "p90 %.1f us, p99 %.1f us\n",
                raw ? " (--raw: C API only)" : "", one_way_us.size(), std::chrono::duration<double>(Clock::now() - start).count(),
                lost ? " (A PONG WAS LOST)" : "", percentile(one_way_us, 0.0), percentile(one_way_us, 0.5),
                percentile(one_way_us, 0.9), percentile(one_way_us, 0.99));
    ours.print(raw ? "C API (--raw)" : "sfc_dds");
    std::fflush(stdout);

    auto blob = test::sample_blob(0, blob_size);
    print_conversion_cost(blob);
    const auto t0 = Clock::now();
    std::uint64_t written = 0;
    while (blobs > 0 ? written < static_cast<std::uint64_t>(blobs) : Clock::now() - t0 < std::chrono::seconds(seconds)) {
      blob.sequence_number = written++;
      bulk.write(blob);
    }
    auto expect = test::sample_report(1);
    expect.brick_id = "expect";
    expect.scan_id = written;
    ping.write(expect);
    bool done = false;
    while (!done) {
      if (!pong.wait(30s)) break;
      pong.take(got);
      for (auto& s : got) done |= s.value && s.value->brick_id == "done";
    }
    const double seconds_taken = std::chrono::duration<double>(Clock::now() - t0).count();
    const double rate = static_cast<double>(written) / seconds_taken;
    std::printf("sfc_dds blob throughput (%llu x %zu B in %.1f s): %.0f samples/s, %.1f MB/s%s\n",
                static_cast<unsigned long long>(written), blob_size, seconds_taken, rate,
                rate * static_cast<double>(blob_size) / 1e6, done ? "" : " (INCOMPLETE)");
    auto quit = test::sample_report(2);
    quit.brick_id = "quit";
    ping.write(quit);
    ping.wait_for_acks(2s);
  }
  int status = 0;
  waitpid(child, &status, 0);
  if (ddsperf && payload > 0) run_ddsperf(domain, seconds, payload);
  return 0;
}
