// Fast DDS writes, Cyclone reads: sfc_interop_fastdds_publisher (a brick written with Fast DDS,
// types from fastddsgen) publishes the samples of sent_samples.hpp, a ~2 MB geometry blob among them; an
// sfc::dds reader in this process must decode every field exactly and see nothing of the partition
// it does not read, and `sfc listen` (the station tool) must print every report and alarm and write
// their reconstructions.
#include <gtest/gtest.h>

#include <csignal>
#include <map>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "dds_test_environment.hpp"
#include "sent_samples.hpp"
#include "sfc/dds/endpoint.hpp"
#include "temp_directory.hpp"

using namespace sfc;
using namespace std::chrono_literals;

namespace {

using interop_test::Child;
using interop_test::read_file;
using interop_test::spawn;
using interop_test::wait_exit;

// Takes from `reader` into `got` (keyed by sequence number) until `want` samples arrived or the
// deadline passed; a sample Cyclone could not convert is a failure naming why.
template <class T>
void collect(dds::Reader<T>& reader, std::map<std::uint64_t, T>& got, std::size_t want,
             std::chrono::steady_clock::time_point deadline) {
  while (got.size() < want && std::chrono::steady_clock::now() < deadline) {
    reader.wait(100ms);
    for (auto& s : reader.take()) {
      ASSERT_TRUE(s.value) << "a sample Cyclone could not decode: " << s.error;
      EXPECT_TRUE(got.emplace(s.value->sequence_number, *s.value).second)
          << "sequence " << s.value->sequence_number << " arrived twice";
    }
  }
}

// Every sent value arrived unchanged (operator== of the value types covers every field).
template <class T>
void expect_all(const std::map<std::uint64_t, T>& got, const std::vector<T>& sent, const char* what) {
  EXPECT_EQ(got.size(), sent.size()) << what;
  for (const T& s : sent) {
    SCOPED_TRACE(std::string(what) + " sequence " + std::to_string(s.sequence_number));
    const auto it = got.find(s.sequence_number);
    ASSERT_NE(it, got.end()) << "never arrived";
    EXPECT_TRUE(it->second == s) << "arrived changed";
  }
}

}  // namespace

TEST(InteropFastDds, CycloneReadersDecodeEveryFieldFastDdsWrites) {
  test::TempDirectory dir("sfc-interop-fastdds-pub");
  const interop_test::SentSamples sent = interop_test::sent_samples();

  dds::Participant participant(test::loopback_participant());
  const std::string domain = std::to_string(participant.domain_id());
  dds::Topic<idl::SuperquadricReport> report_topic(participant);
  dds::Topic<idl::Alarm> alarm_topic(participant);
  dds::Topic<idl::BrickHealth> health_topic(participant);
  dds::Topic<idl::GeometryBlob> blob_topic(participant);
  const std::vector<std::string> partitions{"operator", "nuclear-experts"};
  dds::Reader<idl::SuperquadricReport> reports(participant, report_topic, partitions);
  dds::Reader<idl::Alarm> alarms(participant, alarm_topic, partitions);
  dds::Reader<idl::BrickHealth> health(participant, health_topic, partitions);
  dds::Reader<idl::GeometryBlob> blobs(participant, blob_topic, partitions);

  // The station tool beside it: it counts reports and alarms, and draws each report.
  const Child listen =
      spawn(SFC_LISTEN_PROGRAM,
            {"--config", SFC_DDS_LOOPBACK_CONFIG, "--domain", domain, "--partition", "operator", "--partition",
             "nuclear-experts", "--json", "--count", std::to_string(sent.reports.size() + sent.alarms.size()),
             "--timeout", "90", "--out", (dir.path() / "scenes").string()},
            dir.path(), "listen");
  const Child publisher = spawn(SFC_INTEROP_PUBLISHER,
                                {"--domain", domain, "--profile", SFC_INTEROP_FASTDDS_PROFILE, "--readers", "2",
                                 "--timeout", "90"},
                                dir.path(), "publisher");

  const auto deadline = std::chrono::steady_clock::now() + 90s;
  std::map<std::uint64_t, idl::SuperquadricReport> got_reports;
  std::map<std::uint64_t, idl::Alarm> got_alarms;
  std::map<std::uint64_t, idl::BrickHealth> got_health;
  std::map<std::uint64_t, idl::GeometryBlob> got_blobs;
  collect(reports, got_reports, sent.reports.size(), deadline);
  collect(alarms, got_alarms, sent.alarms.size(), deadline);
  collect(health, got_health, sent.health.size(), deadline);
  collect(blobs, got_blobs, sent.blobs.size(), deadline);
  const int publisher_status = wait_exit(publisher);
  const int listen_status = wait_exit(listen);

  EXPECT_EQ(publisher_status, 0) << read_file(publisher.err);
  expect_all(got_reports, sent.reports, "report");
  EXPECT_EQ(got_reports.count(sent.hidden.sequence_number), 0U) << "the archive's report reached the operator";
  expect_all(got_alarms, sent.alarms, "alarm");
  expect_all(got_health, sent.health, "health");
  expect_all(got_blobs, sent.blobs, "geometry blob");
  for (auto& s : reports.take()) ADD_FAILURE() << "one report more than was sent: " << s.error;

  // sfc listen: every report and alarm once, in order per brick, no decode error, and a picture
  // and meshes for each report.
  ASSERT_EQ(listen_status, 0) << read_file(listen.err);
  std::map<std::string, int> lines_of_type;
  std::istringstream lines(read_file(listen.out));
  for (std::string line; std::getline(lines, line);) {
    SCOPED_TRACE(line.substr(0, 300));
    const auto j = nlohmann::json::parse(line);
    const std::string type = j.at("type").get<std::string>();
    EXPECT_NE(type, "error");
    EXPECT_NE(type, "gap");
    EXPECT_NE(type, "duplicate");
    ++lines_of_type[type];
  }
  EXPECT_EQ(lines_of_type["report"], static_cast<int>(sent.reports.size()));
  EXPECT_EQ(lines_of_type["alarm"], static_cast<int>(sent.alarms.size()));
  for (const auto& r : sent.reports) {
    const auto stem = dir.path() / "scenes" / (r.brick_id + "-" + std::to_string(r.sequence_number));
    for (const char* ext : {".ply", ".gltf", ".png"})
      EXPECT_TRUE(std::filesystem::exists(stem.string() + ext)) << stem.string() + ext << "\n" << read_file(listen.err);
  }
}
