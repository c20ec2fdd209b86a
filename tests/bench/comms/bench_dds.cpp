// Publish-to-receive latency of a superquadric report and throughput of 100 KB geometry blobs
// between two processes over loopback, through sfc_dds, followed by Cyclone's own ddsperf on the
// same config for comparison.
//   bench_comms_dds [--seconds S] [--samples N] [--blobs M] [--blob-size BYTES] [--parts P]
//                   [--raw | --raw-flat | --modes sfc,raw,flat,listener] [--repeat R] [--cost-rounds N]
//                   [--no-ddsperf]
// The echo peer is this program started again with --echo DOMAIN MODE. Modes of the latency
// exchange (each with its own echo peer, one after the other, then ddsperf; R times over):
// - sfc: through sfc_dds (Writer::write, WaitSet, Reader::take), plus the blob throughput;
// - raw (--raw): the same exchange on the Cyclone C API directly, our report type, loaned samples,
//   no conversion or validation: the difference to sfc is what sfc_dds itself costs;
// - flat (--raw-flat): the same C API exchange with a flat keyed octet-sequence type of the same
//   serialized size (bench_flat.idl, shaped like ddsperf's KeyedSeq): the difference to raw is
//   what our report type costs in Cyclone, the difference to ddsperf is everything else;
// - listener: through sfc_dds with Reader::on_data on both sides, the next ping written from the
//   pong's callback, compared with ddsperf's ping/pong in its listener mode (run only then).
// The bench also prints each type's serialization cost in Cyclone per hop (no networking), timed
// over --cost-rounds conversions (0: skip, e.g. under perf stat), also for the report on sfc_dds's
// own sertype (what the sfc and listener modes use; SFC_DDS_REPORT_SERTYPE=idlc in the environment
// puts both processes of those modes on the idlc type instead).
//
// Both sides measure the same quantities the same way (ddsperf.c: a ping's latency is
// (time the pong was taken - the ping's source timestamp) / 2, each side one thread waiting on a
// waitset, ping/pong reliable KEEP_LAST 1, data reliable KEEP_ALL):
// - latency: round trip / 2 from just before the ping's write to just after the pong's take, with a
//   ping payload of exactly our report's serialized size; ddsperf prints percentiles per second, so
//   both sides report the median over the run's seconds of each second's percentile;
// - throughput: samples received per second while the publisher writes as fast as it can, ddsperf
//   from its subscriber's running total between its first and last report.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "bench_flat.h"
#include "c_api_exchange.hpp"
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

enum class Mode { sfc, raw, flat, listener };
constexpr const char* kFlatTopic = "SfcBenchFlat";
constexpr std::int32_t kFlatQuitKey = -1;

const char* mode_arg(Mode m) {
  return m == Mode::sfc ? "sfc" : m == Mode::raw ? "raw" : m == Mode::flat ? "flat" : "listener";
}
const char* mode_label(Mode m) {
  return m == Mode::sfc        ? "sfc_dds"
         : m == Mode::raw      ? "C API, report type (--raw)"
         : m == Mode::flat     ? "C API, flat type (--raw-flat)"
                               : "sfc_dds, listener (Reader::on_data)";
}

// The sfc peer: echoes every ping as a pong and counts blobs, one thread on one waitset over both
// readers (as ddsperf's pong), so neither topic waits for a timeout on the other; it takes only
// from the readers the waitset names (an empty take costs ~0.1 us).
int echo_sfc(dds_domainid_t domain) {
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
    if (waitset.ready(ping)) ping.take(pings);
    else pings.clear();
    for (auto& s : pings) {
      if (!s.value) continue;
      if (s.value->brick_id == "quit") return 0;
      if (s.value->brick_id == "expect") expected_blobs = s.value->scan_id;
      pong.write(*s.value);
    }
    if (waitset.ready(bulk)) blob_count += bulk.take(received, 256);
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

// The listener peer: Cyclone's receive thread calls the ping reader's on_data, which echoes each
// ping as ddsperf's pong does in its listener mode; this thread only waits for "quit".
int echo_listener(dds_domainid_t domain) {
  dds::Participant participant({.domain_id = domain, .config_file = SFC_DDS_LOOPBACK_CONFIG});
  dds::Topic<idl::SuperquadricReport> reports(participant);
  dds::Reader<idl::SuperquadricReport> ping(participant, reports, {"ping"}, kPingQos);
  dds::Writer<idl::SuperquadricReport> pong(participant, reports, {"pong"}, kPingQos);
  std::mutex mutex;
  std::condition_variable quit_changed;
  bool quit = false;
  std::vector<dds::TakenSample<idl::SuperquadricReport>> pings;
  ping.on_data([&] {
    ping.take(pings);
    for (auto& s : pings) {
      if (!s.value) continue;
      if (s.value->brick_id == "quit") {
        const std::lock_guard lock(mutex);
        quit = true;
        quit_changed.notify_all();
        return;
      }
      pong.write(*s.value);
    }
  });
  std::unique_lock lock(mutex);
  quit_changed.wait(lock, [&] { return quit; });
  return 0;
}

int echo(dds_domainid_t domain, const std::string& mode) {
  if (mode == "sfc") return echo_sfc(domain);
  if (mode == "listener") return echo_listener(domain);
  dds::Participant participant({.domain_id = domain, .config_file = SFC_DDS_LOOPBACK_CONFIG});
  using Traits = idl::TopicTraits<idl::SuperquadricReport>;
  if (mode == "raw") {
    bench::CApiSide side(participant.handle(), Traits::descriptor(), Traits::topic_name, "pong", "ping", kPingQos);
    return bench::echo_c_api<sfc_report_SuperquadricReport>(
        side, [](const sfc_report_SuperquadricReport& w) { return std::strcmp(w.brick_id, "quit") == 0; });
  }
  bench::CApiSide side(participant.handle(), &sfc_bench_FlatPing_desc, kFlatTopic, "pong", "ping", kPingQos);
  return bench::echo_c_api<sfc_bench_FlatPing>(side,
                                               [](const sfc_bench_FlatPing& w) { return w.keyval == kFlatQuitKey; });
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
  // Closes a second of round trips (µs): its percentiles as ddsperf prints them.
  void close(std::vector<double>& second_us) {
    if (second_us.empty()) return;
    p50.push_back(ddsperf_percentile(second_us, 50));
    p90.push_back(ddsperf_percentile(second_us, 90));
    p99.push_back(ddsperf_percentile(second_us, 99));
    second_us.clear();
  }
  void print(const char* who) const {
    std::printf("%s latency (round trip / 2), median over %zu s of the per-second percentiles: 50%% %.1f us, "
                "90%% %.1f us, 99%% %.1f us\n",
                who, p50.size(), percentile(p50, 0.5), percentile(p90, 0.5), percentile(p99, 0.5));
  }
};

struct LatencyRun {
  Seconds seconds;
  std::vector<double> all_us;
  bool lost = false;
  double elapsed_s = 0;
};

// Round trips until `samples` (if > 0) or `seconds` are done; `round_trip(i)` is false when a
// pong did not come back.
template <class RoundTrip>
LatencyRun measure_latency(int samples, int seconds, RoundTrip&& round_trip) {
  LatencyRun run;
  std::vector<double> second_us;
  auto close_second = [&] { run.seconds.close(second_us); };
  const auto start = Clock::now();
  auto next_second = start + 1s;
  for (std::uint64_t i = 1;; ++i) {
    const auto t0 = Clock::now();
    if (samples > 0 ? i > static_cast<std::uint64_t>(samples) : t0 - start >= std::chrono::seconds(seconds)) break;
    if (t0 >= next_second) {
      close_second();
      next_second += 1s;
    }
    if (!round_trip(i)) {
      run.lost = true;
      break;
    }
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / 2.0;
    run.all_us.push_back(us);
    second_us.push_back(us);
  }
  close_second();   // the last, partial second (ddsperf prints one too)
  run.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  return run;
}

void print_latency(Mode mode, const LatencyRun& run) {
  std::printf("%s report latency (round trip / 2, %zu samples in %.1f s)%s: min %.1f us, median %.1f us, "
              "p90 %.1f us, p99 %.1f us\n",
              mode_label(mode), run.all_us.size(), run.elapsed_s, run.lost ? " (A PONG WAS LOST)" : "",
              percentile(run.all_us, 0.0), percentile(run.all_us, 0.5), percentile(run.all_us, 0.9),
              percentile(run.all_us, 0.99));
  run.seconds.print(mode_label(mode));
  std::fflush(stdout);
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
  std::printf("sfc_dds conversion per report on the idlc path (SFC_DDS_REPORT_SERTYPE=idlc; no DDS): write side "
              "%.0f ns, take side %.0f ns\n",
              write_ns, take_ns);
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

struct Options {
  int samples = 0, blobs = 0, seconds = 5;   // 0 samples/blobs: run for `seconds` each
  std::uint32_t parts = 4;
  std::size_t blob_size = 100 * 1024;
};

struct ModeResult {
  double p50_us = -1;          // median of the per-second medians
  double best_us = -1;         // the lowest per-second median
  double blobs_per_s = -1;     // sfc only
};

// The sfc_dds exchange and the blob throughput, against a running sfc echo peer.
ModeResult run_sfc(dds_domainid_t domain, const Options& o) {
  ModeResult result;
  dds::Participant participant({.domain_id = domain, .config_file = SFC_DDS_LOOPBACK_CONFIG});
  dds::Topic<idl::SuperquadricReport> reports(participant);
  dds::Topic<idl::GeometryBlob> blob_topic(participant);
  dds::Writer<idl::SuperquadricReport> ping(participant, reports, {"ping"}, kPingQos);
  dds::Reader<idl::SuperquadricReport> pong(participant, reports, {"pong"}, kPingQos);
  dds::Writer<idl::GeometryBlob> bulk(participant, blob_topic, {"bulk"}, kBulkQos);
  if (!ping.wait_for_readers(1, 10s) || !pong.wait_for_writers(1, 10s) || !bulk.wait_for_readers(1, 10s)) {
    std::fprintf(stderr, "echo peer did not appear\n");
    return result;
  }
  auto report = test::sample_report(0, o.parts);
  std::vector<dds::TakenSample<idl::SuperquadricReport>> got;
  auto round_trip = [&](std::uint64_t i) {
    report.sequence_number = i;
    ping.write(report);
    bool back = false;
    while (!back) {
      if (!pong.wait(1s)) return false;
      pong.take(got);
      for (auto& s : got) back |= s.value && s.value->sequence_number == i;
    }
    return true;
  };
  round_trip(0);   // first sample: not timed (ddsperf pings a second after starting)
  const LatencyRun run = measure_latency(o.samples, o.seconds, round_trip);
  print_latency(Mode::sfc, run);
  result.p50_us = percentile(run.seconds.p50, 0.5);
  result.best_us = percentile(run.seconds.p50, 0.0);

  auto blob = test::sample_blob(0, o.blob_size);
  print_conversion_cost(blob);
  const auto t0 = Clock::now();
  std::uint64_t written = 0;
  while (o.blobs > 0 ? written < static_cast<std::uint64_t>(o.blobs) : Clock::now() - t0 < std::chrono::seconds(o.seconds)) {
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
              static_cast<unsigned long long>(written), o.blob_size, seconds_taken, rate,
              rate * static_cast<double>(o.blob_size) / 1e6, done ? "" : " (INCOMPLETE)");
  result.blobs_per_s = rate;
  auto quit = test::sample_report(2);
  quit.brick_id = "quit";
  ping.write(quit);
  ping.wait_for_acks(2s);
  return result;
}

// The sfc_dds exchange driven by Reader::on_data, as ddsperf's ping in listener mode: the pong's
// callback (Cyclone's receive thread) times the round trip and writes the next ping.
ModeResult run_listener(dds_domainid_t domain, const Options& o) {
  ModeResult result;
  dds::Participant participant({.domain_id = domain, .config_file = SFC_DDS_LOOPBACK_CONFIG});
  dds::Topic<idl::SuperquadricReport> reports(participant);
  dds::Writer<idl::SuperquadricReport> ping(participant, reports, {"ping"}, kPingQos);
  dds::Reader<idl::SuperquadricReport> pong(participant, reports, {"pong"}, kPingQos);
  if (!ping.wait_for_readers(1, 10s) || !pong.wait_for_writers(1, 10s)) {
    std::fprintf(stderr, "echo peer did not appear\n");
    return result;
  }
  auto report = test::sample_report(0, o.parts);
  LatencyRun run;
  std::vector<double> second_us;
  auto close_second = [&] { run.seconds.close(second_us); };
  // Only the callback touches these once the first ping is out; stop_notifications() hands them back.
  Clock::time_point start, next_second, t0;
  std::vector<dds::TakenSample<idl::SuperquadricReport>> got;
  std::atomic<std::uint64_t> sent{0};
  std::atomic<bool> finished{false};
  std::mutex mutex;
  std::condition_variable done;
  auto send_next = [&](Clock::time_point now) {
    if (o.samples > 0 ? sent >= static_cast<std::uint64_t>(o.samples) : now - start >= std::chrono::seconds(o.seconds)) {
      const std::lock_guard lock(mutex);
      finished = true;
      done.notify_all();
      return;
    }
    if (now >= next_second) {
      close_second();
      next_second += 1s;
    }
    report.sequence_number = ++sent;
    t0 = Clock::now();
    ping.write(report);
  };
  pong.on_data([&] {
    if (finished) return;
    pong.take(got);
    bool back = false;
    for (auto& s : got) back |= s.value && s.value->sequence_number == sent;
    if (!back) return;
    const auto now = Clock::now();
    if (sent == 0) {   // the first sample: not timed (ddsperf pings a second after starting)
      start = now;
      next_second = start + 1s;
    } else {
      const double us = std::chrono::duration<double, std::micro>(now - t0).count() / 2.0;
      run.all_us.push_back(us);
      second_us.push_back(us);
    }
    send_next(now);
  });
  t0 = Clock::now();
  ping.write(report);   // sequence 0
  for (std::uint64_t last = 0;;) {   // no progress for a second: a pong was lost
    std::unique_lock lock(mutex);
    if (done.wait_for(lock, 1s, [&] { return finished.load(); })) break;
    if (sent == last) {
      run.lost = true;
      break;
    }
    last = sent;
  }
  finished = true;
  pong.stop_notifications();
  close_second();
  run.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  print_latency(Mode::listener, run);
  result.p50_us = percentile(run.seconds.p50, 0.5);
  result.best_us = percentile(run.seconds.p50, 0.0);
  auto quit = test::sample_report(2);
  quit.brick_id = "quit";
  ping.write(quit);
  ping.wait_for_acks(2s);
  return result;
}

// The C API exchange with our report type (raw) or the flat type (flat), against its echo peer.
ModeResult run_c_api(Mode mode, dds_domainid_t domain, const Options& o, std::uint32_t payload) {
  ModeResult result;
  dds::Participant participant({.domain_id = domain, .config_file = SFC_DDS_LOOPBACK_CONFIG});
  using Traits = idl::TopicTraits<idl::SuperquadricReport>;
  const bool flat = mode == Mode::flat;
  bench::CApiSide side(participant.handle(), flat ? &sfc_bench_FlatPing_desc : Traits::descriptor(),
                       flat ? kFlatTopic : Traits::topic_name, "ping", "pong", kPingQos);
  if (!side.matched(10s)) {
    std::fprintf(stderr, "echo peer did not appear\n");
    return result;
  }
  LatencyRun run;
  if (flat) {
    std::vector<unsigned char> baggage(payload - 12, 0xee);   // ddsperf: 12 B + the sequence
    sfc_bench_FlatPing sample{};
    sample.baggage._buffer = baggage.data();
    sample.baggage._length = sample.baggage._maximum = static_cast<std::uint32_t>(baggage.size());
    auto round_trip = [&](std::uint64_t i) {
      sample.seq = static_cast<std::uint32_t>(i);
      return bench::c_api_round_trip(side, sample, static_cast<std::uint32_t>(i),
                                     [](const sfc_bench_FlatPing& w) { return w.seq; });
    };
    round_trip(0);
    run = measure_latency(o.samples, o.seconds, round_trip);
    sample.keyval = kFlatQuitKey;
    dds_write(side.writer, &sample);
  } else {
    const auto report = test::sample_report(0, o.parts);
    const idl::WireSample<idl::SuperquadricReport> layout(report);
    sfc_report_SuperquadricReport wire = *layout.get();
    auto round_trip = [&](std::uint64_t i) {
      wire.sequence_number = i;
      return bench::c_api_round_trip(side, wire, i,
                                     [](const sfc_report_SuperquadricReport& w) { return w.sequence_number; });
    };
    round_trip(0);
    run = measure_latency(o.samples, o.seconds, round_trip);
    char quit[] = "quit";
    wire.brick_id = quit;
    dds_write(side.writer, &wire);
  }
  dds_wait_for_acks(side.writer, DDS_SECS(2));
  print_latency(mode, run);
  result.p50_us = percentile(run.seconds.p50, 0.5);
  result.best_us = percentile(run.seconds.p50, 0.0);
  return result;
}

ModeResult run_mode(Mode mode, const char* self, dds_domainid_t domain, const Options& o, std::uint32_t payload) {
  const std::string domain_text = std::to_string(domain);
  pid_t child = 0;
  const char* child_argv[] = {self, "--echo", domain_text.c_str(), mode_arg(mode), nullptr};
  if (posix_spawn(&child, "/proc/self/exe", nullptr, nullptr, const_cast<char**>(child_argv), environ) != 0) {
    std::fprintf(stderr, "cannot start the echo peer\n");
    return {};
  }
  const ModeResult result = mode == Mode::sfc        ? run_sfc(domain, o)
                            : mode == Mode::listener ? run_listener(domain, o)
                                                     : run_c_api(mode, domain, o, payload);
  if (result.p50_us < 0) kill(child, SIGTERM);
  int status = 0;
  waitpid(child, &status, 0);
  return result;
}

// Our report's serialized size and what each type costs Cyclone per hop, without networking: the
// report, the same layout keyed on an integer and unkeyed (bench_flat.idl), and the flat type.
static_assert(sizeof(sfc_bench_ReportKeyU64) == sizeof(sfc_report_SuperquadricReport) &&
              sizeof(sfc_bench_ReportNoKey) == sizeof(sfc_report_SuperquadricReport) &&
              offsetof(sfc_bench_ReportNoKey, unexplained_points_draco) ==
                  offsetof(sfc_report_SuperquadricReport, unexplained_points_draco));
// The same three conversions on sfc_dds's own sertype for the report (the C++ value straight to
// and from the bytes; sfc_dds's validation not included).
bench::TypeCost sertype_cost(const ddsi_sertype* type, const idl::SuperquadricReport& report, int rounds) {
  idl::SuperquadricReport back;
  return bench::conversion_cost(type, &report, &back, rounds);
}

std::uint32_t print_type_costs(dds_domainid_t domain, std::uint32_t parts, int rounds) {
  dds::Participant participant({.domain_id = domain, .config_file = SFC_DDS_LOOPBACK_CONFIG});
  const auto report = test::sample_report(0, parts);
  const idl::WireSample<idl::SuperquadricReport> layout(report);
  const dds_entity_t pp = participant.handle();
  const bench::TypeCost ours = bench::type_cost(pp, idl::TopicTraits<idl::SuperquadricReport>::descriptor(),
                                                "SfcBenchCostReport", *layout.get(), rounds);
  if (ours.serialized_bytes <= 12 || rounds == 0) return ours.serialized_bytes;
  const auto& u64_key = *reinterpret_cast<const sfc_bench_ReportKeyU64*>(layout.get());
  const auto& no_key = *reinterpret_cast<const sfc_bench_ReportNoKey*>(layout.get());
  const bench::TypeCost keyed_u64 = bench::type_cost(pp, &sfc_bench_ReportKeyU64_desc, "SfcBenchCostKeyU64", u64_key, rounds);
  const bench::TypeCost unkeyed = bench::type_cost(pp, &sfc_bench_ReportNoKey_desc, "SfcBenchCostNoKey", no_key, rounds);
  std::vector<unsigned char> baggage(ours.serialized_bytes - 12, 0xee);
  sfc_bench_FlatPing flat{};
  flat.baggage._buffer = baggage.data();
  flat.baggage._length = flat.baggage._maximum = static_cast<std::uint32_t>(baggage.size());
  const bench::TypeCost theirs = bench::type_cost(pp, &sfc_bench_FlatPing_desc, "SfcBenchCostFlat", flat, rounds);
  const dds::Topic<idl::SuperquadricReport> sfc_topic(participant);   // sfc_dds's own sertype, unless disabled
  const bench::TypeCost own =
      sfc_topic.own_sertype() != nullptr ? sertype_cost(sfc_topic.own_sertype(), report, rounds) : bench::TypeCost{};
  const std::pair<const char*, bench::TypeCost> rows[] = {{"report type (string key)", ours},
                                                          {"report layout, u64 key  ", keyed_u64},
                                                          {"report layout, no key   ", unkeyed},
                                                          {"flat type (ddsperf-like)", theirs},
                                                          {"report, sfc_dds sertype ", own}};
  for (const auto& [name, c] : rows) {
    if (c.serialized_bytes == 0) continue;
    std::printf("Cyclone per hop, %s (%u B serialized, no I/O): serialize %.0f ns + from bytes %.0f ns + "
                "deserialize %.0f ns = %.2f us\n",
                name, c.serialized_bytes, c.serialize_ns, c.from_bytes_ns, c.to_sample_ns, c.per_hop_ns() / 1e3);
  }
  std::printf("report type minus flat type: %.2f us per hop (the latency figure, a round trip / 2, is one hop)\n",
              (ours.per_hop_ns() - theirs.per_hop_ns()) / 1e3);
  if (own.serialized_bytes != 0)
    std::printf("report on sfc_dds's sertype minus flat type: %.2f us per hop\n",
                (own.per_hop_ns() - theirs.per_hop_ns()) / 1e3);
  return ours.serialized_bytes;
}

struct DdsperfResult {
  double p50_us = -1, best_us = -1, blobs_per_s = -1;
  double listener_p50_us = -1, listener_best_us = -1;   // ddsperf's listener mode, when asked for
};

// ddsperf's ping lines, "[pid] T  peer size N mean ..us min ..us 50% ..us 90% ..us 99% ..us max ..us
// cnt N", as per-second percentiles.
Seconds ddsperf_seconds(const std::string& file, const std::string& size, std::string& last) {
  Seconds seconds;
  std::istringstream ping(read_file(file));
  for (std::string line; std::getline(ping, line);) {
    if (line.find(" size " + size + " mean ") == std::string::npos) continue;
    seconds.p50.push_back(number_after(line, " 50% "));
    seconds.p90.push_back(number_after(line, " 90% "));
    seconds.p99.push_back(number_after(line, " 99% "));
    last = line;
  }
  return seconds;
}

// ddsperf ping/pong in waitset mode (as our sfc, raw and flat modes), in listener mode too when
// `listener` is given (as our listener mode), and pub/sub of 100 KiB blobs.
DdsperfResult run_ddsperf(dds_domainid_t domain, int seconds, std::uint32_t ping_size, bool listener) {
  DdsperfResult result;
  const std::string env = std::string("CYCLONEDDS_URI=file://") + SFC_DDS_LOOPBACK_CONFIG;
  // ddsperf sends its first ping a second after it starts: one second more to get `seconds` of pings.
  const std::string d = std::to_string(domain), s = std::to_string(seconds + 1), size = std::to_string(ping_size);
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("sfc-bench-ddsperf-" + std::to_string(getpid()))).string();
  std::filesystem::create_directories(dir);
  const auto latency = [&](const char* mode) {
    return env + " ddsperf -i " + d + " -D " + s + " pong " + mode + " > " + dir + "/pong 2>&1 & " + env +
           " ddsperf -i " + d + " -D " + s + " ping size " + size + " " + mode + " > " + dir + "/ping-" + mode +
           " 2>&1; wait";
  };
  const std::string throughput = env + " ddsperf -i " + d + " -D " + s + " sub waitset > " + dir + "/sub 2>&1 & " +
                                 env + " ddsperf -i " + d + " -D " + s + " -k all pub size 100k > " + dir +
                                 "/pub 2>&1; wait";
  std::fflush(stdout);
  if (std::system(latency("waitset").c_str()) != 0 || (listener && std::system(latency("listener").c_str()) != 0) ||
      std::system(throughput.c_str()) != 0) {
    std::printf("ddsperf: failed to run (is cyclonedds-tools installed?)\n");
    return result;
  }
  std::string last;
  if (listener) {
    const Seconds in_listener = ddsperf_seconds(dir + "/ping-listener", size, last);
    std::printf("ddsperf ping/pong listener mode, %s B samples, last line: %s\n", size.c_str(), last.c_str());
    in_listener.print("ddsperf (listener mode)");
    if (!in_listener.p50.empty()) {
      result.listener_p50_us = percentile(in_listener.p50, 0.5);
      result.listener_best_us = percentile(in_listener.p50, 0.0);
    }
  }
  const Seconds ddsperf = ddsperf_seconds(dir + "/ping-waitset", size, last);
  std::printf("ddsperf ping/pong, %s B samples, last line: %s\n", size.c_str(), last.c_str());
  ddsperf.print("ddsperf");
  if (!ddsperf.p50.empty()) {
    result.p50_us = percentile(ddsperf.p50, 0.5);
    result.best_us = percentile(ddsperf.p50, 0.0);
  }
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
  result.blobs_per_s = rate;
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  bool ddsperf = true;
  int repeat = 1, cost_rounds = 200000;
  std::vector<Mode> modes{Mode::sfc};
  const auto usage = [&](const std::string& bad) {
    std::fprintf(stderr, "%s; usage: %s [--seconds S] [--samples N] [--blobs M] [--blob-size BYTES] [--parts P] "
                         "[--raw | --raw-flat | --modes sfc,raw,flat,listener] [--repeat R] [--cost-rounds N] [--no-ddsperf]\n",
                 bad.c_str(), argv[0]);
    return 2;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--echo" && i + 2 < argc) return echo(static_cast<dds_domainid_t>(std::stoul(argv[i + 1])), argv[i + 2]);
    if (a == "--samples" && i + 1 < argc) o.samples = std::stoi(argv[++i]);
    else if (a == "--blobs" && i + 1 < argc) o.blobs = std::stoi(argv[++i]);
    else if (a == "--blob-size" && i + 1 < argc) o.blob_size = std::stoul(argv[++i]);
    else if (a == "--seconds" && i + 1 < argc) o.seconds = std::stoi(argv[++i]);
    else if (a == "--parts" && i + 1 < argc) o.parts = static_cast<std::uint32_t>(std::stoul(argv[++i]));
    else if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::stoi(argv[++i]));
    else if (a == "--cost-rounds" && i + 1 < argc) cost_rounds = std::max(0, std::stoi(argv[++i]));
    else if (a == "--raw") modes = {Mode::raw};
    else if (a == "--raw-flat") modes = {Mode::flat};
    else if (a == "--modes" && i + 1 < argc) {
      modes.clear();
      std::stringstream list(argv[++i]);
      for (std::string m; std::getline(list, m, ',');) {
        if (m == "sfc") modes.push_back(Mode::sfc);
        else if (m == "raw") modes.push_back(Mode::raw);
        else if (m == "flat") modes.push_back(Mode::flat);
        else if (m == "listener") modes.push_back(Mode::listener);
        else return usage("--modes: unknown mode '" + m + "' (valid: sfc, raw, flat, listener)");
      }
      if (modes.empty()) return usage("--modes: no mode given (valid: sfc, raw, flat, listener)");
    } else if (a == "--no-ddsperf") ddsperf = false;
    else return usage("unknown argument '" + a + "'");
  }
  // Each mode and ddsperf on its own domain, so a peer of one never meets another's.
  const auto base = static_cast<dds_domainid_t>(getpid() % 200 + 1);
  const std::uint32_t payload = print_type_costs(base, o.parts, cost_rounds);
  if (payload == 0) {
    std::fprintf(stderr, "could not measure the report's serialized size\n");
    return 1;
  }
  {
    const auto report = test::sample_report(0, o.parts);
    std::printf("report sample: %u parts, 7 B of Draco points, %zu B of strings, %u B serialized\n", o.parts,
                report.brick_id.size() + report.pass.vehicle_id.size() + report.pass.pass_id.size(), payload);
    print_conversion_cost(report);
  }
  std::vector<std::vector<ModeResult>> results(static_cast<std::size_t>(repeat));
  std::vector<DdsperfResult> theirs(static_cast<std::size_t>(repeat));
  for (int r = 0; r < repeat; ++r) {
    if (repeat > 1) std::printf("--- run %d of %d\n", r + 1, repeat);
    for (const Mode m : modes)
      results[r].push_back(run_mode(m, argv[0], static_cast<dds_domainid_t>(base + 1 + static_cast<int>(m)), o, payload));
    if (ddsperf)
      theirs[r] = run_ddsperf(base, o.seconds, payload,
                              std::find(modes.begin(), modes.end(), Mode::listener) != modes.end());
  }
  // One line per run: every mode's latency next to ddsperf's, as the median over the seconds of
  // each second's median and as the best second (this shared VM flips between a fast state and
  // one 4-6x slower within seconds, for ddsperf and us alike; the best second is the fast state
  // whenever a run saw it); then over several runs each mode's median and the median of its
  // per-run ratio to ddsperf (a ratio within one run compares like with like).
  // The listener mode is compared with ddsperf's listener mode, the others with its waitset mode.
  const bool with_listener = std::find(modes.begin(), modes.end(), Mode::listener) != modes.end();
  const auto summary = [&](const char* what, bool best) {
    const auto ours = [&](int r, std::size_t k) { return best ? results[r][k].best_us : results[r][k].p50_us; };
    const auto theirs_for = [&](int r, Mode m) {
      const DdsperfResult& t = theirs[r];
      return m == Mode::listener ? (best ? t.listener_best_us : t.listener_p50_us) : (best ? t.best_us : t.p50_us);
    };
    std::printf("summary, latency %s:\n", what);
    for (int r = 0; r < repeat; ++r) {
      std::printf("  run %d:", r + 1);
      for (std::size_t k = 0; k < modes.size(); ++k) {
        std::printf(" %s %.1f us", mode_arg(modes[k]), ours(r, k));
        if (ddsperf && theirs_for(r, modes[k]) > 0)
          std::printf(" [%+.0f %%]", 100.0 * (ours(r, k) / theirs_for(r, modes[k]) - 1.0));
        std::printf(";");
      }
      if (ddsperf) std::printf(" ddsperf %.1f us", theirs_for(r, Mode::sfc));
      if (ddsperf && with_listener) std::printf(", in listener mode %.1f us", theirs_for(r, Mode::listener));
      std::printf("\n");
    }
    if (repeat < 2) return;
    std::printf("  median of %d runs:", repeat);
    for (std::size_t k = 0; k < modes.size(); ++k) {
      std::vector<double> value, ratio;
      for (int r = 0; r < repeat; ++r) {
        value.push_back(ours(r, k));
        if (ddsperf && theirs_for(r, modes[k]) > 0) ratio.push_back(ours(r, k) / theirs_for(r, modes[k]));
      }
      std::printf(" %s %.1f us", mode_arg(modes[k]), percentile(value, 0.5));
      if (!ratio.empty()) std::printf(" [%+.0f %%]", 100.0 * (percentile(ratio, 0.5) - 1.0));
      std::printf(";");
    }
    for (const Mode m : {Mode::sfc, Mode::listener}) {
      if (!ddsperf || (m == Mode::listener && !with_listener)) continue;
      std::vector<double> value;
      for (int r = 0; r < repeat; ++r) value.push_back(theirs_for(r, m));
      std::printf(" ddsperf%s %.1f us", m == Mode::listener ? " (listener mode)" : "", percentile(value, 0.5));
    }
    std::printf("\n");
  };
  summary("50 % (median over the seconds)", false);
  summary("50 % (best second)", true);
  for (std::size_t k = 0; k < modes.size(); ++k) {
    if (modes[k] != Mode::sfc) continue;
    std::printf("summary, blobs/s:");
    std::vector<double> ratio;
    for (int r = 0; r < repeat; ++r) {
      std::printf(" run %d: sfc %.0f", r + 1, results[r][k].blobs_per_s);
      if (ddsperf) std::printf(" ddsperf %.0f;", theirs[r].blobs_per_s);
      if (ddsperf && theirs[r].blobs_per_s > 0) ratio.push_back(results[r][k].blobs_per_s / theirs[r].blobs_per_s);
    }
    if (!ratio.empty()) std::printf(" median ratio %+.0f %%", 100.0 * (percentile(ratio, 0.5) - 1.0));
    std::printf("\n");
  }
  return 0;
}
