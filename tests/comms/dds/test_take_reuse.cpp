// take(out) reusing the caller's values, bounded takes, and one WaitSet over several readers.
#include <gtest/gtest.h>

#include "dds_test_environment.hpp"
#include "sample_reports.hpp"
#include "sfc/dds/waitset.hpp"

using namespace sfc;
using namespace std::chrono_literals;
using Report = idl::SuperquadricReport;

namespace {

const dds::QosOptions kKeepAll{.transient_local = false, .history_depth = 0};

// Waits on `reader` and takes into `out` until it holds something or 5 s passed.
template <class T>
std::size_t take_some(dds::Reader<T>& reader, std::vector<dds::TakenSample<T>>& out) {
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (std::chrono::steady_clock::now() < deadline) {
    if (reader.wait(50ms) && reader.take(out) > 0) return out.size();
  }
  out.clear();
  return 0;
}

}  // namespace

TEST(DdsTakeReuse, ReusedValuesTakeEveryFieldOfTheNextSample) {
  dds::Participant participant(test::loopback_participant());
  dds::Topic<Report> topic(participant);
  dds::Writer<Report> writer(participant, topic, {"operator"}, kKeepAll);
  dds::Reader<Report> reader(participant, topic, {"operator"}, kKeepAll);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  std::vector<dds::TakenSample<Report>> out;

  const auto big = test::sample_report(1, 6);
  writer.write(big);
  ASSERT_EQ(take_some(reader, out), 1U);
  ASSERT_TRUE(out[0].value) << out[0].error;
  EXPECT_EQ(*out[0].value, big);

  // Fewer parts, no points, shorter strings: nothing of the previous sample may survive.
  auto small = test::sample_report(2, 1, "b");
  small.unexplained_point_count = 0;
  small.unexplained_points_draco.clear();
  small.pass = {"", "p", 1, 0.0F};
  writer.write(small);
  ASSERT_EQ(take_some(reader, out), 1U);
  ASSERT_TRUE(out[0].value) << out[0].error;
  EXPECT_EQ(*out[0].value, small);

  // A malformed sample empties the value and says why; the next good one fills it again.
  const auto two_parts = test::sample_report(3, 2);   // the wire struct borrows its strings
  const idl::WireSample<Report> wire(two_parts);
  sfc_report_SuperquadricReport bad = *wire.get();
  bad.part_count = 7;
  writer.write_wire(bad);
  ASSERT_EQ(take_some(reader, out), 1U);
  EXPECT_FALSE(out[0].value);
  EXPECT_NE(out[0].error.find("part_count = 7 but the sample carries 2 parts"), std::string::npos) << out[0].error;
  writer.write(big);
  ASSERT_EQ(take_some(reader, out), 1U);
  ASSERT_TRUE(out[0].value) << out[0].error;
  EXPECT_TRUE(out[0].error.empty());
  EXPECT_EQ(*out[0].value, big);
}

TEST(DdsTakeReuse, BoundedTakeLeavesTheRestForTheNextOne) {
  dds::Participant participant(test::loopback_participant());
  dds::Topic<idl::Alarm> topic(participant);
  dds::Writer<idl::Alarm> writer(participant, topic, {"experts"}, kKeepAll);
  dds::Reader<idl::Alarm> reader(participant, topic, {"experts"}, kKeepAll);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  for (std::uint64_t i = 1; i <= 5; ++i) writer.write(test::sample_alarm(i));
  ASSERT_TRUE(writer.wait_for_acks(5s));
  std::vector<dds::TakenSample<idl::Alarm>> out;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  std::vector<std::uint64_t> seen;
  while (seen.size() < 5 && std::chrono::steady_clock::now() < deadline) {
    if (!reader.wait(50ms)) continue;
    EXPECT_LE(reader.take(out, 2), 2U);
    for (const auto& s : out) seen.push_back(s.value->sequence_number);
  }
  EXPECT_EQ(seen, (std::vector<std::uint64_t>{1, 2, 3, 4, 5}));
  EXPECT_FALSE(reader.wait(100ms));
  EXPECT_EQ(reader.take(out), 0U);
  EXPECT_TRUE(out.empty());
}

TEST(DdsWaitSet, WakesForWhicheverAttachedReaderHasData) {
  dds::Participant participant(test::loopback_participant());
  dds::Topic<Report> reports(participant);
  dds::Topic<idl::GeometryBlob> blobs(participant);
  dds::Writer<Report> report_writer(participant, reports, {"operator"}, kKeepAll);
  dds::Writer<idl::GeometryBlob> blob_writer(participant, blobs, {"operator"}, kKeepAll);
  dds::Reader<Report> report_reader(participant, reports, {"operator"}, kKeepAll);
  dds::Reader<idl::GeometryBlob> blob_reader(participant, blobs, {"operator"}, kKeepAll);
  ASSERT_TRUE(report_writer.wait_for_readers(1, 5s));
  ASSERT_TRUE(blob_writer.wait_for_readers(1, 5s));
  dds::WaitSet waitset(participant);
  waitset.attach(report_reader);
  waitset.attach(blob_reader);
  EXPECT_FALSE(waitset.ready(report_reader));   // no wait yet
  EXPECT_FALSE(waitset.wait(100ms));
  EXPECT_FALSE(waitset.ready(report_reader));
  EXPECT_FALSE(waitset.ready(blob_reader));

  blob_writer.write(test::sample_blob(1, 50'000));
  ASSERT_TRUE(waitset.wait(5s));
  EXPECT_TRUE(waitset.ready(blob_reader));
  EXPECT_FALSE(waitset.ready(report_reader));
  std::vector<dds::TakenSample<idl::GeometryBlob>> got_blobs;
  std::vector<dds::TakenSample<Report>> got_reports;
  EXPECT_EQ(report_reader.take(got_reports), 0U);
  ASSERT_EQ(blob_reader.take(got_blobs), 1U);
  EXPECT_EQ(got_blobs[0].value->draco.size(), 50'000U);
  EXPECT_FALSE(waitset.wait(100ms));   // everything taken: nothing to wake for

  report_writer.write(test::sample_report(9));
  ASSERT_TRUE(waitset.wait(5s));
  EXPECT_TRUE(waitset.ready(report_reader));
  EXPECT_FALSE(waitset.ready(blob_reader));
  ASSERT_EQ(report_reader.take(got_reports), 1U);
  EXPECT_EQ(got_reports[0].value->sequence_number, 9U);
  EXPECT_FALSE(waitset.wait(100ms));
  EXPECT_FALSE(waitset.ready(report_reader));   // a wait that timed out clears the answer
}

TEST(DdsWaitSet, ReadyNamesEveryReaderWithDataAndOnlyThose) {
  dds::Participant participant(test::loopback_participant());
  dds::Topic<Report> reports(participant);
  dds::Topic<idl::GeometryBlob> blobs(participant);
  dds::Writer<Report> report_writer(participant, reports, {"operator"}, kKeepAll);
  dds::Writer<idl::GeometryBlob> blob_writer(participant, blobs, {"operator"}, kKeepAll);
  dds::Reader<Report> report_reader(participant, reports, {"operator"}, kKeepAll);
  dds::Reader<Report> archive_reader(participant, reports, {"archive"}, kKeepAll);   // never gets data
  dds::Reader<idl::GeometryBlob> blob_reader(participant, blobs, {"operator"}, kKeepAll);
  ASSERT_TRUE(report_writer.wait_for_readers(1, 5s));
  ASSERT_TRUE(blob_writer.wait_for_readers(1, 5s));
  dds::WaitSet waitset(participant);
  waitset.attach(report_reader);
  waitset.attach(archive_reader);
  waitset.attach(blob_reader);

  report_writer.write(test::sample_report(1));
  blob_writer.write(test::sample_blob(1, 1'000));
  // Both may arrive a little apart: wait until both readers are named, at most 5 s.
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (std::chrono::steady_clock::now() < deadline &&
         !(waitset.wait(1s) && waitset.ready(report_reader) && waitset.ready(blob_reader))) {
  }
  EXPECT_TRUE(waitset.ready(report_reader));
  EXPECT_TRUE(waitset.ready(blob_reader));
  EXPECT_FALSE(waitset.ready(archive_reader));

  // Taking one reader's samples drops it from the next answer; the other stays until taken.
  std::vector<dds::TakenSample<Report>> got_reports;
  ASSERT_EQ(report_reader.take(got_reports), 1U);
  ASSERT_TRUE(waitset.wait(1s));
  EXPECT_FALSE(waitset.ready(report_reader));
  EXPECT_TRUE(waitset.ready(blob_reader));
}
