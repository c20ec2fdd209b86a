#include <gtest/gtest.h>

#include <cstdio>

#include "dds_take.hpp"
#include "dds_test_environment.hpp"
#include "peer_publisher_process.hpp"
#include "sample_reports.hpp"

using namespace sfc;
using namespace std::chrono_literals;
using Report = idl::SuperquadricReport;

TEST(DdsCrossProcess, LateReaderInAnotherProcessGetsLatestReportsInItsPartitionOnly) {
  test::PeerPublisher peer({.partition = "operator", .count = 10, .history_depth = 4});
  ASSERT_EQ(peer.read_line(), "published 10");

  dds::Participant participant(test::loopback_participant());
  dds::Topic<Report> topic(participant);
  dds::Reader<Report> archive(participant, topic, {"archive"});
  dds::Reader<Report> operator_reader(participant, topic, {"operator"});
  const auto got = test::take_at_least(operator_reader, 4);
  ASSERT_EQ(got.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) {
    ASSERT_TRUE(got[i].value) << got[i].error;
    EXPECT_EQ(*got[i].value, test::sample_report(7 + i));
  }
  EXPECT_EQ(operator_reader.matched_writers(), 1U);
  EXPECT_EQ(archive.matched_writers(), 0U);
  EXPECT_FALSE(archive.wait(200ms));
}
