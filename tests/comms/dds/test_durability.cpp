#include <gtest/gtest.h>

#include "dds_take.hpp"
#include "dds_test_environment.hpp"
#include "sample_reports.hpp"

using namespace sfc;
using namespace std::chrono_literals;
using Report = idl::SuperquadricReport;

class DdsDurability : public ::testing::Test {
 protected:
  dds::Participant participant{test::loopback_participant()};
};

TEST_F(DdsDurability, LateReaderGetsTheLatestHistoryDepthReports) {
  dds::Topic<Report> topic(participant);
  dds::Writer<Report> writer(participant, topic, {"operator"}, {.history_depth = 4});
  for (std::uint64_t i = 1; i <= 10; ++i) writer.write(test::sample_report(i));
  dds::Reader<Report> late(participant, topic, {"operator"}, {.history_depth = 16});
  const auto got = test::take_at_least(late, 4);
  ASSERT_EQ(got.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(got[i].value->sequence_number, 7 + i);
  EXPECT_FALSE(late.wait(200ms));
}

TEST_F(DdsDurability, HistoryIsKeptPerBrick) {
  dds::Topic<Report> topic(participant);
  dds::Writer<Report> writer(participant, topic, {"operator"}, {.history_depth = 3});
  for (std::uint64_t i = 1; i <= 10; ++i) writer.write(test::sample_report(i, 2, "brick-a"));
  for (std::uint64_t i = 1; i <= 2; ++i) writer.write(test::sample_report(i, 2, "brick-b"));
  dds::Reader<Report> late(participant, topic, {"*"}, {.history_depth = 16});
  auto got = test::take_at_least(late, 5);
  ASSERT_EQ(got.size(), 5U);
  std::size_t a = 0, b = 0;
  for (const auto& s : got) {
    if (s.value->brick_id == "brick-a") {
      EXPECT_GE(s.value->sequence_number, 8U);
      ++a;
    } else {
      ++b;
    }
  }
  EXPECT_EQ(a, 3U);
  EXPECT_EQ(b, 2U);
}

TEST_F(DdsDurability, VolatileReaderGetsNoHistory) {
  dds::Topic<Report> topic(participant);
  dds::Writer<Report> writer(participant, topic, {"operator"}, {.history_depth = 4});
  for (std::uint64_t i = 1; i <= 3; ++i) writer.write(test::sample_report(i));
  dds::Reader<Report> late(participant, topic, {"operator"}, {.transient_local = false});
  ASSERT_TRUE(late.wait_for_writers(1, 5s));
  EXPECT_FALSE(late.wait(300ms));
  writer.write(test::sample_report(4));
  const auto got = test::take_at_least(late, 1);
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].value->sequence_number, 4U);
}
