// sfc-listen: subscribe to a brick's reports, alarms, health and geometry, and show them.
//   sfc listen [--partition P]... [--out DIR] [--json] [--count N] [--timeout S]
// No --partition means every partition ("*"). The Cyclone config comes from CYCLONEDDS_URI, as
// for any Cyclone program, unless --config names a file. --identity-ca, --identity-cert,
// --private-key, --permissions-ca, --governance and --permissions (all six, or none) make the
// listener a DDS Security participant: only then does it hear a brick that uses DDS Security.
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <string_view>

#include <CLI/CLI.hpp>

#include "sfc/dds/endpoint.hpp"
#include "sfc/listen/printing.hpp"
#include "sfc/listen/reconstruction.hpp"
#include "sfc/listen/render.hpp"
#include "sfc/listen/scene_files.hpp"
#include "sfc/listen/sequence_tracker.hpp"

namespace {

volatile std::sig_atomic_t stop_requested = 0;
void request_stop(int) { stop_requested = 1; }

double latency_ms(std::int64_t source_ns, std::int64_t receive_ns) {
  return source_ns > 0 ? static_cast<double>(receive_ns - source_ns) * 1e-6 : 0.0;
}

// Everything `reader` holds, however many takes that needs.
template <class T>
std::vector<sfc::dds::TakenSample<T>> take_everything(sfc::dds::Reader<T>& reader) {
  constexpr std::size_t kBatch = 64;
  std::vector<sfc::dds::TakenSample<T>> all, batch;
  while (reader.take(batch, kBatch) > 0) {
    const bool more = batch.size() == kBatch;
    std::move(batch.begin(), batch.end(), std::back_inserter(all));
    if (!more) break;
  }
  return all;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sfc;
  CLI::App app{"Subscribe to SFC bricks over DDS: print reports, alarms and health as they arrive, flag sequence "
               "gaps and duplicates, and write each report's reconstruction (PLY, glTF, PNG).",
               "sfc listen"};
  app.set_version_flag("--version", "sfc-listen " SFC_VERSION);
  std::vector<std::string> partitions;
  std::string out_dir, config;
  bool json = false;
  std::uint64_t count = 0;
  double timeout_s = 0.0;
  std::uint32_t domain = DDS_DOMAIN_DEFAULT;
  int resolution = 24;
  app.add_option("--partition,-p", partitions, "collection point(s) to listen to; DDS wildcards allowed (default: *)");
  app.add_option("--out,-o", out_dir, "directory for <brick>-<seq>.ply/.gltf/.png of each report");
  app.add_flag("--json", json, "one JSON object per line instead of text");
  app.add_option("--count,-n", count, "exit after this many reports and alarms (0: never)");
  app.add_option("--timeout,-t", timeout_s, "exit after this many seconds (0: never); with --count, fail if short")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--domain", domain, "DDS domain id (default: the config's, else 0)");
  app.add_option("--config", config, "Cyclone XML config file (default: CYCLONEDDS_URI)")->check(CLI::ExistingFile);
  app.add_option("--resolution", resolution, "superquadric mesh resolution for --out")->check(CLI::Range(2, 128));
  dds::SecurityOptions security;
  const std::string sec = "DDS Security";
  app.add_option("--identity-ca", security.identity_ca, "PEM certificate of the CA that issues identities")->group(sec);
  app.add_option("--identity-cert", security.identity_certificate, "this station's PEM identity certificate")->group(sec);
  app.add_option("--private-key", security.private_key, "the PEM private key of --identity-cert")->group(sec);
  app.add_option("--permissions-ca", security.permissions_ca, "PEM certificate of the CA that signed the documents")
      ->group(sec);
  app.add_option("--governance", security.governance, "S/MIME-signed governance document (.p7s)")->group(sec);
  app.add_option("--permissions", security.permissions, "S/MIME-signed permissions document of this station")
      ->group(sec);
  app.add_option("--security-library-dir", security.library_dir,
                 "directory of Cyclone's libdds_security_*.so (default: " +
                     (dds::default_security_library_dir().empty() ? std::string("the loader's path")
                                                                  : dds::default_security_library_dir()) +
                     ")")
      ->group(sec);
  CLI11_PARSE(app, argc, argv);
  if (partitions.empty()) partitions = {"*"};
  if (!config.empty() && domain == DDS_DOMAIN_DEFAULT) domain = 0;

  if (!out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) {
      std::cerr << "sfc listen: cannot create --out directory '" << out_dir << "': " << ec.message() << "\n";
      return 2;
    }
  }
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);

  try {
    dds::Participant participant({.domain_id = domain, .config_file = config, .security = security});
    dds::Topic<idl::SuperquadricReport> report_topic(participant);
    dds::Topic<idl::Alarm> alarm_topic(participant);
    dds::Topic<idl::BrickHealth> health_topic(participant);
    dds::Topic<idl::GeometryBlob> blob_topic(participant);
    const dds::QosOptions qos{.history_depth = 64};
    // Optional so that a stop can delete them before the others (see the end of the loop).
    std::optional<dds::Reader<idl::SuperquadricReport>> reports;
    std::optional<dds::Reader<idl::Alarm>> alarms;
    reports.emplace(participant, report_topic, partitions, qos);
    alarms.emplace(participant, alarm_topic, partitions, qos);
    dds::Reader<idl::BrickHealth> health(participant, health_topic, partitions, {.history_depth = 1});
    dds::Reader<idl::GeometryBlob> blobs(participant, blob_topic, partitions, {.history_depth = 4});

    listen::SequenceTracker tracker;
    std::uint64_t received = 0;
    const auto started = std::chrono::steady_clock::now();
    auto emit = [&](const std::string& text) {
      std::cout << text;
      std::cout.flush();
    };
    auto track = [&](const std::string& stream, std::uint64_t seq) {
      emit(listen::format_sequence_event(stream, seq, tracker.observe(stream, seq), json));
    };

    auto show_reports = [&](std::vector<dds::TakenSample<idl::SuperquadricReport>> taken) {
      for (auto& s : taken) {
        if (!s.value) {
          emit(listen::format_error("malformed report", s.error, json));
          continue;
        }
        const auto& r = *s.value;
        track(r.brick_id + "/report", r.sequence_number);
        emit(listen::format_report(r, listen::part_parameters(r), latency_ms(s.source_time_ns, s.receive_time_ns), json));
        ++received;
        if (!out_dir.empty()) {
          try {
            const auto scene = listen::reconstruct(r, resolution);
            const std::filesystem::path base =
                std::filesystem::path(out_dir) / (r.brick_id + "-" + std::to_string(r.sequence_number));
            listen::write_ply(scene, base.string() + ".ply");
            listen::write_gltf(scene, base.string() + ".gltf");
            listen::write_png(listen::render(scene), base.string() + ".png");
          } catch (const std::exception& e) {
            emit(listen::format_error("reconstruction of " + r.brick_id + " #" + std::to_string(r.sequence_number), e.what(), json));
          }
        }
      }
    };
    auto show_alarms = [&](std::vector<dds::TakenSample<idl::Alarm>> taken) {
      for (auto& s : taken) {
        if (!s.value) {
          emit(listen::format_error("malformed alarm", s.error, json));
          continue;
        }
        track(s.value->brick_id + "/alarm", s.value->sequence_number);
        emit(listen::format_alarm(*s.value, latency_ms(s.source_time_ns, s.receive_time_ns), json));
        ++received;   // an alarm is a brick's report too (the NCB brick sends nothing else)
      }
    };
    // Takes and prints whatever the readers hold.
    auto take_all = [&] {
      show_reports(reports->take());
      show_alarms(alarms->take());
      for (auto& s : health.take()) {
        if (s.value) emit(listen::format_health(*s.value, json));
        else emit(listen::format_error("malformed health", s.error, json));
      }
      for (auto& s : blobs.take()) {
        if (!s.value) {
          emit(listen::format_error("malformed geometry", s.error, json));
          continue;
        }
        emit(listen::format_blob(*s.value, json));
        if (!out_dir.empty()) {
          const auto path = std::filesystem::path(out_dir) /
                            (s.value->brick_id + "-geometry-" + std::to_string(s.value->sequence_number) + ".drc");
          std::ofstream(path, std::ios::binary)
              .write(reinterpret_cast<const char*>(s.value->draco.data()), static_cast<std::streamsize>(s.value->draco.size()));
        }
      }
    };
    while (stop_requested == 0) {
      if (count > 0 && received >= count) break;
      if (timeout_s > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() >= timeout_s) {
        if (count > 0) {
          std::cerr << "sfc listen: timeout after " << timeout_s << " s: received " << received << " of " << count
                    << " reports\n";
          return 1;
        }
        break;
      }
      reports->wait(std::chrono::milliseconds(20));
      take_all();
    }
    if (stop_requested != 0) {
      // Cyclone acknowledges a sample when it arrives, not when it is taken: a report arriving
      // between the last take and the readers' deletion is acknowledged to its brick and never
      // shown. So a stop takes the spooled streams and deletes their readers at once, before the
      // slower work of showing what was taken; the bricks' ack_hold (they keep what a reader that
      // left soon after acknowledged) covers what still slips through.
      auto last_reports = take_everything(*reports);
      reports.reset();
      auto last_alarms = take_everything(*alarms);
      alarms.reset();
      show_reports(std::move(last_reports));
      show_alarms(std::move(last_alarms));
    }
    if (tracker.missing() > 0 || tracker.duplicates() > 0) {
      std::cerr << "sfc listen: " << received << " reports, " << tracker.missing() << " sequence numbers missing, "
                << tracker.duplicates() << " duplicates\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "sfc listen: " << e.what() << "\n";
    if (std::string_view(e.what()).starts_with("SecurityOptions:")) {
      std::cerr << "sfc listen: (SecurityOptions fields are set by --identity-ca identity_ca, --identity-cert "
                   "identity_certificate, --private-key private_key, --permissions-ca permissions_ca, --governance "
                   "governance, --permissions permissions, --security-library-dir library_dir)\n";
    }
    return 2;
  }
  return 0;
}
