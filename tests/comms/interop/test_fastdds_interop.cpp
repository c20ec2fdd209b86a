// Cyclone DDS writes, Fast DDS reads: the brick's sfc::dds writers publish known reports, alarms,
// health and geometry blobs on loopback; sfc_interop_fastdds_subscriber (Fast DDS, types from
// fastddsgen on the same IDL) prints what it decoded as JSON; every field must come back exactly,
// nothing from a partition it does not read may arrive, and Debian's draco_decoder must decode
// every Draco blob Fast DDS received to the point, vertex and face counts the samples state.
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>
#include <tuple>

#include "child_process.hpp"
#include "dds_test_environment.hpp"
#include "draco_decoder.hpp"
#include "received_json.hpp"
#include "sent_samples.hpp"
#include "sfc/dds/endpoint.hpp"
#include "temp_directory.hpp"

using namespace sfc;
using namespace std::chrono_literals;
using interop_test::json;

namespace {

using interop_test::Child;
using interop_test::read_file;
using interop_test::wait_exit;

// Starts the Fast DDS subscriber with `args`, its stdout and stderr in files under `dir`.
Child start_subscriber(const std::vector<std::string>& args, const std::filesystem::path& dir) {
  return interop_test::spawn(SFC_INTEROP_SUBSCRIBER, args, dir, "subscriber");
}

std::vector<std::string> args_for(dds_domainid_t domain) {
  return {"--domain", std::to_string(domain), "--profile", SFC_INTEROP_FASTDDS_PROFILE};
}

// A received line shortened for failure messages (blobs are long hex strings).
std::string excerpt(const std::string& line) { return line.size() > 600 ? line.substr(0, 600) + "..." : line; }

using SampleKey = std::tuple<std::string, std::string, std::uint64_t>;   // topic, brick, sequence

template <class T>
SampleKey key_of(const char* topic, const T& v) {
  return {topic, v.brick_id, v.sequence_number};
}

void expect_same(const idl::SuperquadricReport& got, const idl::SuperquadricReport& sent) {
  EXPECT_EQ(got.scan_id, sent.scan_id);
  EXPECT_EQ(got.time_ns, sent.time_ns);
  EXPECT_EQ(got.pass.vehicle_id, sent.pass.vehicle_id);
  EXPECT_EQ(got.pass.pass_id, sent.pass.pass_id);
  EXPECT_EQ(got.pass.pass_index, sent.pass.pass_index);
  EXPECT_EQ(got.pass.speed_m_per_s, sent.pass.speed_m_per_s);
  EXPECT_EQ(got.sensor_pose.position, sent.sensor_pose.position);
  EXPECT_EQ(got.sensor_pose.orientation, sent.sensor_pose.orientation);
  EXPECT_EQ(got.quantization.origin, sent.quantization.origin);
  EXPECT_EQ(got.quantization.step, sent.quantization.step);
  ASSERT_EQ(got.parts.size(), sent.parts.size());
  for (std::size_t p = 0; p < sent.parts.size(); ++p) {
    SCOPED_TRACE("part " + std::to_string(p));
    EXPECT_EQ(got.parts[p].label, sent.parts[p].label);
    EXPECT_EQ(got.parts[p].codes, sent.parts[p].codes);
    EXPECT_EQ(got.parts[p].residual.mean_m, sent.parts[p].residual.mean_m);
    EXPECT_EQ(got.parts[p].residual.median_m, sent.parts[p].residual.median_m);
    EXPECT_EQ(got.parts[p].residual.p95_m, sent.parts[p].residual.p95_m);
    EXPECT_EQ(got.parts[p].residual.inlier_fraction, sent.parts[p].residual.inlier_fraction);
    EXPECT_EQ(got.parts[p].point_count, sent.parts[p].point_count);
    EXPECT_EQ(got.parts[p].primitive, sent.parts[p].primitive);
    EXPECT_EQ(got.parts[p].seen_fraction, sent.parts[p].seen_fraction);
    EXPECT_EQ(got.parts[p].area_m2, sent.parts[p].area_m2);
    EXPECT_EQ(got.parts[p].prior_mask, sent.parts[p].prior_mask);
  }
  EXPECT_EQ(got.unexplained_point_count, sent.unexplained_point_count);
  EXPECT_TRUE(got.unexplained_points_draco == sent.unexplained_points_draco)
      << got.unexplained_points_draco.size() << " bytes received, " << sent.unexplained_points_draco.size() << " sent";
  EXPECT_EQ(got.inspection.inspection_id, sent.inspection.inspection_id);
  EXPECT_EQ(got.inspection.pass_count, sent.inspection.pass_count);
  EXPECT_EQ(got.inspection.final_model, sent.inspection.final_model);
  EXPECT_EQ(got.inspection.coverage, sent.inspection.coverage);
  EXPECT_EQ(got.inspection.registration_rms_m, sent.inspection.registration_rms_m);
  EXPECT_EQ(got.inspection.seen_area_m2, sent.inspection.seen_area_m2);
  EXPECT_EQ(got.inspection.vehicle_frame, sent.inspection.vehicle_frame);
  EXPECT_TRUE(got == sent);   // and nothing the field list above forgot
}

void expect_same(const idl::Alarm& got, const idl::Alarm& sent) {
  EXPECT_EQ(got.time_ns, sent.time_ns);
  EXPECT_EQ(got.kind, sent.kind);
  EXPECT_EQ(got.level, sent.level);
  EXPECT_EQ(got.value, sent.value);
  EXPECT_EQ(got.unit, sent.unit);
  EXPECT_EQ(got.location.position, sent.location.position);
  EXPECT_EQ(got.location.orientation, sent.location.orientation);
  EXPECT_EQ(got.message, sent.message);
  EXPECT_TRUE(got == sent);
}

void expect_same(const idl::BrickHealth& got, const idl::BrickHealth& sent) {
  EXPECT_EQ(got.time_ns, sent.time_ns);
  ASSERT_EQ(got.modules.size(), sent.modules.size());
  for (std::size_t m = 0; m < sent.modules.size(); ++m) {
    SCOPED_TRACE("module " + sent.modules[m].name);
    const auto& g = got.modules[m];
    const auto& s = sent.modules[m];
    EXPECT_EQ(g.name, s.name);
    EXPECT_EQ(g.state, s.state);
    EXPECT_EQ(g.frames_in, s.frames_in);
    EXPECT_EQ(g.frames_out, s.frames_out);
    EXPECT_EQ(g.drops, s.drops);
    EXPECT_EQ(g.errors, s.errors);
    EXPECT_EQ(g.restarts, s.restarts);
    EXPECT_EQ(g.latency_ms, s.latency_ms);
    EXPECT_EQ(g.last_error, s.last_error);
  }
  EXPECT_TRUE(got == sent);
}

void expect_same(const idl::GeometryBlob& got, const idl::GeometryBlob& sent) {
  EXPECT_EQ(got.scan_id, sent.scan_id);
  EXPECT_EQ(got.time_ns, sent.time_ns);
  EXPECT_EQ(got.kind, sent.kind);
  EXPECT_EQ(got.vertex_count, sent.vertex_count);
  EXPECT_EQ(got.face_count, sent.face_count);
  EXPECT_TRUE(got.draco == sent.draco) << got.draco.size() << " bytes received, " << sent.draco.size() << " sent";
  EXPECT_TRUE(got == sent);
}

// The blob file the subscriber wrote for a sample (its JSON's "file") must hold the bytes sent and
// decode with draco_decoder to the stated counts.
void expect_decodable(const json& bytes_json, const std::vector<std::uint8_t>& sent, std::size_t vertices,
                      std::size_t faces) {
  ASSERT_TRUE(bytes_json.contains("file")) << "the subscriber saved no file for this blob: "
                                           << excerpt(bytes_json.dump());
  const std::filesystem::path file = bytes_json.at("file").get<std::string>();
  const std::string bytes = read_file(file);
  EXPECT_TRUE(std::equal(bytes.begin(), bytes.end(), sent.begin(), sent.end(),
                         [](char a, std::uint8_t b) { return static_cast<std::uint8_t>(a) == b; }))
      << file << ": " << bytes.size() << " bytes, " << sent.size() << " sent";
  std::string error;
  const auto counts = interop_test::draco_decode(SFC_DRACO_DECODER, file, error);
  ASSERT_TRUE(counts) << error;
  EXPECT_EQ(counts->vertices, vertices) << file;
  EXPECT_EQ(counts->faces, faces) << file;
}

}  // namespace

TEST(InteropFastDds, FastDdsSubscriberDecodesEveryFieldCycloneWrites) {
  const std::string decoder = SFC_DRACO_DECODER;
  ASSERT_TRUE(!decoder.empty() && decoder.find("NOTFOUND") == std::string::npos && std::filesystem::exists(decoder))
      << "draco_decoder (Debian package draco) was not found when CMake configured this build";
  const interop_test::SentSamples sent = interop_test::sent_samples();
  std::cout << "Draco blobs sent: report points " << sent.reports[0].unexplained_points_draco.size() << " and "
            << sent.reports[2].unexplained_points_draco.size() << " bytes, mesh " << sent.blobs[0].draco.size()
            << " bytes, clouds " << sent.blobs[1].draco.size() << " and " << sent.blobs[2].draco.size() << " bytes\n";
  test::TempDirectory dir("sfc-interop-fastdds");

  dds::Participant participant(test::loopback_participant());
  dds::Topic<idl::SuperquadricReport> report_topic(participant);
  dds::Topic<idl::Alarm> alarm_topic(participant);
  dds::Topic<idl::BrickHealth> health_topic(participant);
  dds::Topic<idl::GeometryBlob> blob_topic(participant);
  dds::Writer<idl::SuperquadricReport> reports(participant, report_topic, {"operator"});
  dds::Writer<idl::SuperquadricReport> archive(participant, report_topic, {"archive"});
  dds::Writer<idl::Alarm> alarms(participant, alarm_topic, {"nuclear-experts"});
  dds::Writer<idl::BrickHealth> health(participant, health_topic, {"operator"});
  dds::Writer<idl::GeometryBlob> blobs(participant, blob_topic, {"operator"});

  // Written before the Fast DDS reader exists: it must get them from the transient-local history.
  archive.write(sent.hidden);
  reports.write(sent.reports[0]);
  alarms.write(sent.alarms[0]);

  auto args = args_for(participant.domain_id());
  for (const char* a : {"--partition", "operator", "--partition", "nuclear-experts", "--count"}) args.emplace_back(a);
  args.push_back(std::to_string(sent.count()));
  for (const char* a : {"--timeout", "60", "--out"}) args.emplace_back(a);
  args.push_back((dir.path() / "blobs").string());
  const Child sub = start_subscriber(args, dir.path());

  const bool matched = reports.wait_for_readers(1, 30s) && alarms.wait_for_readers(1, 30s) &&
                       health.wait_for_readers(1, 30s) && blobs.wait_for_readers(1, 30s);
  if (!matched) kill(sub.pid, SIGTERM);
  ASSERT_TRUE(matched) << "the Fast DDS reader was not discovered within 30 s; its stderr:\n" << read_file(sub.err);
  EXPECT_EQ(archive.matched_readers(), 0U) << "a reader of operator + nuclear-experts matched the archive writer";

  for (std::size_t i = 1; i < sent.reports.size(); ++i) reports.write(sent.reports[i]);
  for (std::size_t i = 1; i < sent.alarms.size(); ++i) alarms.write(sent.alarms[i]);
  for (const auto& h : sent.health) health.write(h);
  for (const auto& b : sent.blobs) blobs.write(b);
  EXPECT_TRUE(reports.wait_for_acks(30s) && alarms.wait_for_acks(30s) && health.wait_for_acks(30s) &&
              blobs.wait_for_acks(30s))
      << "the Fast DDS reader did not acknowledge every sample";

  const int exit_status = wait_exit(sub);
  ASSERT_EQ(exit_status, 0) << read_file(sub.err);

  // Index what was sent, then take each received line off the index.
  std::map<SampleKey, const idl::SuperquadricReport*> want_reports;
  std::map<SampleKey, const idl::Alarm*> want_alarms;
  std::map<SampleKey, const idl::BrickHealth*> want_health;
  std::map<SampleKey, const idl::GeometryBlob*> want_blobs;
  for (const auto& r : sent.reports) want_reports[key_of("SfcSuperquadricReport", r)] = &r;
  for (const auto& a : sent.alarms) want_alarms[key_of("SfcAlarm", a)] = &a;
  for (const auto& h : sent.health) want_health[key_of("SfcBrickHealth", h)] = &h;
  for (const auto& b : sent.blobs) want_blobs[key_of("SfcGeometryBlob", b)] = &b;

  std::size_t lines = 0, blob_files = 0;
  std::ifstream out(sub.out);
  for (std::string line; std::getline(out, line);) {
    ++lines;
    SCOPED_TRACE(excerpt(line));
    const json j = json::parse(line);
    const std::string topic = j.at("topic").get<std::string>();
    const SampleKey key{topic, j.at("brick_id").get<std::string>(), j.at("sequence_number").get<std::uint64_t>()};
    if (topic == "SfcSuperquadricReport") {
      const auto it = want_reports.find(key);
      ASSERT_NE(it, want_reports.end()) << "a report that was not sent to these partitions, or arrived twice";
      const idl::SuperquadricReport got = interop_test::report_from_json(j);
      expect_same(got, *it->second);
      if (!it->second->unexplained_points_draco.empty()) {
        expect_decodable(j.at("unexplained_points_draco"), it->second->unexplained_points_draco,
                         it->second->unexplained_point_count, 0);
        ++blob_files;
      }
      want_reports.erase(it);
    } else if (topic == "SfcAlarm") {
      const auto it = want_alarms.find(key);
      ASSERT_NE(it, want_alarms.end()) << "an alarm that was not sent, or arrived twice";
      expect_same(interop_test::alarm_from_json(j), *it->second);
      want_alarms.erase(it);
    } else if (topic == "SfcBrickHealth") {
      const auto it = want_health.find(key);
      ASSERT_NE(it, want_health.end()) << "a health sample that was not sent, or arrived twice";
      expect_same(interop_test::health_from_json(j), *it->second);
      want_health.erase(it);
    } else if (topic == "SfcGeometryBlob") {
      const auto it = want_blobs.find(key);
      ASSERT_NE(it, want_blobs.end()) << "a geometry blob that was not sent, or arrived twice";
      expect_same(interop_test::blob_from_json(j), *it->second);
      expect_decodable(j.at("draco"), it->second->draco, it->second->vertex_count, it->second->face_count);
      ++blob_files;
      want_blobs.erase(it);
    } else {
      ADD_FAILURE() << "unknown topic " << topic;
    }
  }
  EXPECT_EQ(lines, sent.count());
  EXPECT_TRUE(want_reports.empty() && want_alarms.empty() && want_health.empty() && want_blobs.empty())
      << "missing: " << want_reports.size() << " reports, " << want_alarms.size() << " alarms, " << want_health.size()
      << " health samples, " << want_blobs.size() << " blobs";
  EXPECT_EQ(blob_files, 5U);   // two reports with points, a mesh and two clouds
}

// The other order: Fast DDS joins first (it takes the lowest free participant index, Cyclone the
// next), and each side still reaches the other through its unicast peer list.
TEST(InteropFastDds, DiscoveryWorksWhenFastDdsStartsFirst) {
  test::TempDirectory dir("sfc-interop-order");
  auto args = args_for(test::unique_domain_id());
  for (const char* a : {"--partition", "nuclear-experts", "--count", "1", "--timeout", "60"}) args.emplace_back(a);
  const Child sub = start_subscriber(args, dir.path());
  std::this_thread::sleep_for(500ms);   // let it bind its ports first

  dds::Participant participant(test::loopback_participant());
  dds::Topic<idl::Alarm> topic(participant);
  dds::Writer<idl::Alarm> writer(participant, topic, {"nuclear-experts"});
  const bool matched = writer.wait_for_readers(1, 30s);
  if (!matched) kill(sub.pid, SIGTERM);
  ASSERT_TRUE(matched) << read_file(sub.err);
  const idl::Alarm alarm = interop_test::sent_samples().alarms.at(0);
  writer.write(alarm);
  ASSERT_EQ(wait_exit(sub), 0) << read_file(sub.err);
  std::istringstream lines(read_file(sub.out));
  std::string line;
  ASSERT_TRUE(std::getline(lines, line));
  expect_same(interop_test::alarm_from_json(json::parse(line)), alarm);
  EXPECT_FALSE(std::getline(lines, line)) << "more than one sample: " << excerpt(line);
}

TEST(InteropFastDds, SubscriberTimesOutNamingTheCount) {
  test::TempDirectory dir("sfc-interop-timeout");
  // A partition nobody writes to, so a test of another process on the same domain cannot feed it.
  auto args = args_for(test::unique_domain_id());
  for (const char* a : {"--partition", "sfc-interop-nobody", "--count", "2", "--timeout", "1"}) args.emplace_back(a);
  const Child sub = start_subscriber(args, dir.path());
  EXPECT_EQ(wait_exit(sub), 1);
  EXPECT_NE(read_file(sub.err).find("timeout after 1 s: received 0 of 2 samples"), std::string::npos)
      << read_file(sub.err);
  EXPECT_EQ(read_file(sub.out), "");
}

TEST(InteropFastDds, SubscriberRefusesAMissingProfile) {
  test::TempDirectory dir("sfc-interop-profile");
  const Child sub =
      start_subscriber({"--domain", "1", "--profile", (dir.path() / "absent.xml").string()}, dir.path());
  EXPECT_EQ(wait_exit(sub), 2);
  EXPECT_NE(read_file(sub.err).find("absent.xml: no such file"), std::string::npos) << read_file(sub.err);
}
