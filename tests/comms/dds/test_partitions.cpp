#include <gtest/gtest.h>

#include "dds_take.hpp"
#include "dds_test_environment.hpp"
#include "sample_reports.hpp"

using namespace sfc;
using namespace std::chrono_literals;
using Report = idl::SuperquadricReport;

class DdsPartitions : public ::testing::Test {
 protected:
  dds::Participant participant{test::loopback_participant()};
};

TEST_F(DdsPartitions, ReportReachesReadersOfItsPartitionAndNoOther) {
  dds::Topic<Report> topic(participant);
  dds::Writer<Report> writer(participant, topic, {"operator"});
  dds::Reader<Report> operator_reader(participant, topic, {"operator"});
  dds::Reader<Report> archive_reader(participant, topic, {"archive"});
  dds::Reader<Report> everything(participant, topic, {"*"});
  ASSERT_TRUE(writer.wait_for_readers(2, 5s));
  const auto report = test::sample_report(1);
  writer.write(report);

  const auto got = test::take_at_least(operator_reader, 1);
  ASSERT_EQ(got.size(), 1U);
  ASSERT_TRUE(got[0].value) << got[0].error;
  EXPECT_EQ(*got[0].value, report);
  EXPECT_GT(got[0].source_time_ns, 0);
  const auto wild = test::take_at_least(everything, 1);
  ASSERT_EQ(wild.size(), 1U);
  EXPECT_EQ(*wild[0].value, report);

  // The archive reader never matched the writer, so nothing can be in flight to it.
  EXPECT_EQ(writer.matched_readers(), 2U);
  EXPECT_EQ(archive_reader.matched_writers(), 0U);
  EXPECT_FALSE(archive_reader.wait(300ms));
  EXPECT_TRUE(archive_reader.take().empty());
}

TEST_F(DdsPartitions, AlarmGoesStraightToTheExpertsPartition) {
  dds::Topic<idl::Alarm> topic(participant);
  dds::Writer<idl::Alarm> writer(participant, topic, {"nuclear-experts"});
  dds::Reader<idl::Alarm> experts(participant, topic, {"nuclear-experts"});
  dds::Reader<idl::Alarm> operator_reader(participant, topic, {"operator"});
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  writer.write(test::sample_alarm(1));
  const auto got = test::take_at_least(experts, 1);
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].value->kind, "radiation");
  EXPECT_FALSE(operator_reader.wait(300ms));
}

TEST_F(DdsPartitions, WriterInSeveralPartitionsReachesEachOnce) {
  dds::Topic<Report> topic(participant);
  dds::Writer<Report> writer(participant, topic, {"operator", "archive"});
  dds::Reader<Report> operator_reader(participant, topic, {"operator"});
  dds::Reader<Report> archive_reader(participant, topic, {"archive"});
  ASSERT_TRUE(writer.wait_for_readers(2, 5s));
  for (std::uint64_t i = 1; i <= 3; ++i) writer.write(test::sample_report(i));
  for (auto* reader : {&operator_reader, &archive_reader}) {
    const auto got = test::take_at_least(*reader, 3);
    ASSERT_EQ(got.size(), 3U);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(got[i].value->sequence_number, i + 1);
    EXPECT_FALSE(reader->wait(200ms)) << "a sample arrived twice";
  }
}

TEST_F(DdsPartitions, ReliableWriterSeesAcknowledgement) {
  dds::Topic<idl::BrickHealth> topic(participant);
  dds::Writer<idl::BrickHealth> writer(participant, topic, {"operator"});
  dds::Reader<idl::BrickHealth> reader(participant, topic, {"operator"});
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  writer.write(test::sample_health(1));
  EXPECT_TRUE(writer.wait_for_acks(5s));
  const auto got = test::take_at_least(reader, 1);
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(*got[0].value, test::sample_health(1));
}

TEST_F(DdsPartitions, GeometryBlobOfTwoMegabytesArrivesIntact) {
  dds::Topic<idl::GeometryBlob> topic(participant);
  dds::Writer<idl::GeometryBlob> writer(participant, topic, {"archive"}, {.history_depth = 1});
  dds::Reader<idl::GeometryBlob> reader(participant, topic, {"archive"}, {.history_depth = 1});
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  const auto blob = test::sample_blob(1, 2 << 20);
  writer.write(blob);
  const auto got = test::take_at_least(reader, 1);
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(*got[0].value, blob);
}
