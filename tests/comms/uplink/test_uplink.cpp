// The uplink against real Cyclone readers: routes reach their partitions only, reports wait in the
// spool for a subscriber and are replayed when one appears, sequence numbers carry on across a
// restart, and an unreachable DDS leaves the brick spooling.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <thread>

#include "dds_take.hpp"
#include "dds_test_environment.hpp"
#include "sample_reports.hpp"
#include "sfc/idl/byte_encoding.hpp"
#include "sfc/idl/validation.hpp"
#include "sfc/spool/spool.hpp"
#include "sfc/uplink/uplink.hpp"
#include "temp_directory.hpp"
#include "version1_records.hpp"

using namespace sfc;
using namespace std::chrono_literals;
using Report = idl::SuperquadricReport;

namespace {

struct Logged {
  std::vector<std::string> lines;
  uplink::LogSink sink() {
    return [this](uplink::LogLevel, const std::string& m) { lines.push_back(m); };
  }
  bool contains(const std::string& text) const {
    for (const auto& l : lines)
      if (l.find(text) != std::string::npos) return true;
    return false;
  }
};

class UplinkTest : public ::testing::Test {
 protected:
  uplink::UplinkOptions options(const std::string& spool = "spool") {
    uplink::UplinkOptions o;
    o.participant = test::loopback_participant();
    o.spool_directory = dir.path() / spool;
    o.spool_durable = false;
    o.reports.partitions = {"operator", "archive"};
    o.alarms.partitions = {"nuclear-experts"};
    o.ack_timeout = 2s;
    o.ack_hold = 0ms;   // the tests of the hold set their own
    return o;
  }
  std::vector<std::uint64_t> sequences(std::vector<dds::TakenSample<Report>> got) {
    std::vector<std::uint64_t> s;
    for (const auto& g : got) s.push_back(g.value->sequence_number);
    return s;
  }
  test::TempDirectory dir{"sfc-uplink-test"};
  dds::Participant participant{test::loopback_participant()};
  Logged log;
};

}  // namespace

TEST_F(UplinkTest, ReportsReachTheirPartitionsAndNoOther) {
  uplink::Uplink up(options(), log.sink());
  dds::Topic<Report> topic(participant);
  dds::Reader<Report> operator_reader(participant, topic, {"operator"});
  dds::Reader<Report> archive_reader(participant, topic, {"archive"});
  dds::Reader<Report> experts_reader(participant, topic, {"nuclear-experts"});
  ASSERT_TRUE(operator_reader.wait_for_writers(1, 5s));
  ASSERT_TRUE(archive_reader.wait_for_writers(1, 5s));
  up.service();
  EXPECT_EQ(up.publish(test::sample_report(0)), 1U);
  EXPECT_EQ(up.publish(test::sample_report(0)), 2U);
  EXPECT_EQ(sequences(test::take_at_least(operator_reader, 2)), (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(sequences(test::take_at_least(archive_reader, 2)), (std::vector<std::uint64_t>{1, 2}));
  EXPECT_FALSE(experts_reader.wait(300ms));
  EXPECT_EQ(experts_reader.matched_writers(), 0U);
  // Both subscribers acknowledged: nothing is left in the spool.
  EXPECT_EQ(up.status().pending_reports, 0U);
  EXPECT_EQ(up.status().acknowledged, 2U);
}

TEST_F(UplinkTest, AlarmsGoToTheExpertsOnly) {
  uplink::Uplink up(options(), log.sink());
  dds::Topic<idl::Alarm> topic(participant);
  dds::Reader<idl::Alarm> experts(participant, topic, {"nuclear-experts"});
  dds::Reader<idl::Alarm> operator_reader(participant, topic, {"operator"});
  ASSERT_TRUE(experts.wait_for_writers(1, 5s));
  up.service();
  up.publish(test::sample_alarm(0));
  const auto got = test::take_at_least(experts, 1);
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].value->kind, "radiation");
  EXPECT_EQ(got[0].value->sequence_number, 1U);
  EXPECT_FALSE(operator_reader.wait(300ms));
}

TEST_F(UplinkTest, WithoutASubscriberReportsWaitInTheSpoolAndAreReplayedWhenOneAppears) {
  uplink::Uplink up(options(), log.sink());
  for (int i = 0; i < 3; ++i) up.publish(test::sample_report(0));
  EXPECT_EQ(up.status().pending_reports, 3U);
  dds::Topic<Report> topic(participant);
  dds::Reader<Report> late(participant, topic, {"operator"});
  ASSERT_TRUE(late.wait_for_writers(1, 5s));
  up.service();
  EXPECT_EQ(sequences(test::take_at_least(late, 3)), (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_TRUE(log.contains("3 stored record(s) written again")) << testing::PrintToString(log.lines);
  up.flush(2s);
  EXPECT_EQ(up.status().pending_reports, 0U);
}

TEST_F(UplinkTest, ARestartedUplinkReplaysWhatWasNotAcknowledgedAndCarriesOnItsSequence) {
  {
    uplink::Uplink first(options(), log.sink());
    for (int i = 0; i < 4; ++i) first.publish(test::sample_report(0));
  }
  uplink::Uplink second(options(), log.sink());
  EXPECT_EQ(second.status().pending_reports, 4U);
  EXPECT_TRUE(log.contains("4 unacknowledged record(s)")) << testing::PrintToString(log.lines);
  dds::Topic<Report> topic(participant);
  dds::Reader<Report> reader(participant, topic, {"archive"});
  ASSERT_TRUE(reader.wait_for_writers(1, 5s));
  second.service();
  EXPECT_EQ(second.publish(test::sample_report(0)), 5U);
  EXPECT_EQ(sequences(test::take_at_least(reader, 5)), (std::vector<std::uint64_t>{1, 2, 3, 4, 5}));
}

TEST_F(UplinkTest, AMissingCycloneConfigIsReportedAndTheReportsAreStillSpooled) {
  auto o = options();
  o.participant.config_file = (dir.path() / "no-such.xml").string();
  o.retry_period = 100ms;
  uplink::Uplink up(o, log.sink());
  EXPECT_FALSE(up.status().connected);
  EXPECT_TRUE(log.contains("no-such.xml")) << testing::PrintToString(log.lines);
  EXPECT_TRUE(log.contains("kept in the spool")) << testing::PrintToString(log.lines);
  EXPECT_EQ(up.publish(test::sample_report(0)), 1U);
  EXPECT_EQ(up.publish(test::sample_report(0)), 2U);
  std::this_thread::sleep_for(150ms);
  up.service();   // retried, failed again: not logged a second time
  std::size_t mentions = 0;
  for (const auto& l : log.lines) mentions += l.find("no-such.xml") != std::string::npos;
  EXPECT_EQ(mentions, 1U);
  EXPECT_EQ(up.status().pending_reports, 2U);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "spool" / "reports" / "00000000000000000002.rec"));
  for (int i = 0; i < 8; ++i) up.publish(test::sample_report(0));
  EXPECT_TRUE(log.contains("10 reports wait in")) << testing::PrintToString(log.lines);
}

TEST_F(UplinkTest, AnInvalidReportIsRefusedAndNothingIsStored) {
  uplink::Uplink up(options(), log.sink());
  auto bad = test::sample_report(0);
  bad.parts[0].residual.inlier_fraction = 1.5F;
  EXPECT_THROW(up.publish(bad), idl::MalformedSample);
  EXPECT_EQ(up.status().pending_reports, 0U);
  EXPECT_EQ(up.publish(test::sample_report(0)), 1U);
}

TEST_F(UplinkTest, WildcardAndEmptyRoutesAreConfigurationErrors) {
  auto o = options();
  o.reports.partitions = {"oper*"};
  try {
    uplink::Uplink up(o, log.sink());
    FAIL() << "a wildcard writer partition was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'oper*'"), std::string::npos) << e.what();
  }
  o.reports.partitions = {};
  EXPECT_THROW(uplink::Uplink(o, log.sink()), std::invalid_argument);
}

TEST_F(UplinkTest, HealthIsNotSpooledAndALateSubscriberGetsTheLatest) {
  uplink::Uplink up(options(), log.sink());
  for (int i = 0; i < 3; ++i) up.publish(test::sample_health(0));
  dds::Topic<idl::BrickHealth> topic(participant);
  dds::Reader<idl::BrickHealth> late(participant, topic, {"operator"});
  const auto got = test::take_at_least(late, 1);
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].value->sequence_number, 3U);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "spool" / "health"));
}

TEST_F(UplinkTest, AReportPublishedAsASubscriberAppearsNeverAcknowledgesStoredOnesUnwritten) {
  uplink::Uplink up(options(), log.sink());
  for (int i = 0; i < 3; ++i) up.publish(test::sample_report(0));   // stored: nobody listens
  dds::Topic<Report> topic(participant);
  dds::Reader<Report> reader(participant, topic, {"operator"});
  ASSERT_TRUE(reader.wait_for_writers(1, 5s));
  // No service() between the subscriber's arrival and the next report: the stored three must
  // still be written before the new one is acknowledged.
  EXPECT_EQ(up.publish(test::sample_report(0)), 4U);
  EXPECT_EQ(sequences(test::take_at_least(reader, 4)), (std::vector<std::uint64_t>{1, 2, 3, 4}));
  up.flush(2s);
  EXPECT_EQ(up.status().pending_reports, 0U);
}

TEST_F(UplinkTest, AcknowledgedRecordsLeaveTheSpoolOnlyOnceTheirSubscriberStayedForTheHold) {
  auto o = options();
  o.ack_hold = 400ms;
  uplink::Uplink up(o, log.sink());
  dds::Topic<Report> topic(participant);
  dds::Reader<Report> reader(participant, topic, {"operator"});
  ASSERT_TRUE(reader.wait_for_writers(1, 5s));
  up.service();
  up.publish(test::sample_report(0));
  up.publish(test::sample_report(0));
  EXPECT_EQ(sequences(test::take_at_least(reader, 2)), (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(up.status().pending_reports, 2U);   // acknowledged, but held
  // A station joining during the hold gets them from the writer's history, not from a replay that
  // would send them to the first station again.
  dds::Reader<Report> joining(participant, topic, {"archive"});
  ASSERT_TRUE(joining.wait_for_writers(1, 5s));
  up.service();
  EXPECT_EQ(sequences(test::take_at_least(joining, 2)), (std::vector<std::uint64_t>{1, 2}));
  EXPECT_FALSE(reader.wait(200ms)) << "the first station got a replay of what it had acknowledged";
  std::this_thread::sleep_for(500ms);
  up.service();
  EXPECT_EQ(up.status().pending_reports, 0U);
  EXPECT_EQ(up.status().acknowledged, 2U);
}

TEST_F(UplinkTest, ASubscriberThatLeavesWithinTheHoldLeavesItsRecordsToTheNextOne) {
  auto o = options();
  o.ack_hold = 400ms;
  uplink::Uplink up(o, log.sink());
  dds::Topic<Report> topic(participant);
  {
    // A station that acknowledges and goes: DDS acknowledged on arrival, whether it showed them or not.
    dds::Reader<Report> leaving(participant, topic, {"operator"});
    ASSERT_TRUE(leaving.wait_for_writers(1, 5s));
    up.service();
    up.publish(test::sample_report(0));
    up.publish(test::sample_report(0));
    up.flush(0ms);   // waits out the hold with the station still there: nothing may go yet
    ASSERT_EQ(up.status().pending_reports, 0U) << "a subscriber that stayed for the hold released nothing";
    up.publish(test::sample_report(0));
    up.publish(test::sample_report(0));
  }
  std::this_thread::sleep_for(500ms);
  up.service();
  EXPECT_EQ(up.status().pending_reports, 2U);
  EXPECT_TRUE(log.contains("#3 stay in the spool")) << testing::PrintToString(log.lines);
  EXPECT_TRUE(log.contains("#4 stay in the spool")) << testing::PrintToString(log.lines);
  EXPECT_FALSE(log.contains("#2 stay in the spool")) << testing::PrintToString(log.lines);
  dds::Reader<Report> next(participant, topic, {"operator"});
  ASSERT_TRUE(next.wait_for_writers(1, 5s));
  up.service();
  // History brings 1-4 (transient-local), the replay 3-4 again: each arrives, the replayed twice.
  auto got = sequences(test::take_at_least(next, 6));
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, (std::vector<std::uint64_t>{1, 2, 3, 3, 4, 4}));
  up.flush(2s);
  EXPECT_EQ(up.status().pending_reports, 0U);
}

// An upgrade: the spool holds what the previous version stored (format 1), what a newer version
// stored (a downgrade), and a payload that is no report at all. The old record is replayed with
// the new fields at their defaults; the others are each skipped with an error naming the record
// and why, and leave the spool; the uplink keeps going.
TEST_F(UplinkTest, RecordsOfThePreviousVersionAreReplayedAndUnreadableOnesSkippedWithAClearError) {
  const auto o = options();
  {
    spool::Spool stored({.directory = o.spool_directory / "reports", .durable = false});
    stored.append(7, test::version1_report_record());   // sample_report(7, 2), as version 1 stored it
    auto newer = idl::encode(test::sample_report(8));
    newer[4] = 3;                                          // format version 3
    stored.append(8, newer);
    const std::vector<std::uint8_t> junk = {'n', 'o', 't', ' ', 'a', ' ', 'r', 'e', 'p', 'o', 'r', 't'};
    stored.append(9, junk);
    stored.append(10, idl::encode(test::sample_report(10)));
  }
  uplink::Uplink up(o, log.sink());
  EXPECT_EQ(up.status().pending_reports, 4U);
  dds::Topic<Report> topic(participant);
  dds::Reader<Report> reader(participant, topic, {"operator"});
  ASSERT_TRUE(reader.wait_for_writers(1, 5s));
  up.service();
  const auto got = test::take_at_least(reader, 2);
  ASSERT_EQ(got.size(), 2U);
  ASSERT_TRUE(got[0].value && got[1].value) << got[0].error << got[1].error;
  EXPECT_EQ(*got[0].value, test::version1_report());
  EXPECT_EQ(*got[1].value, test::sample_report(10));
  const std::string where = (o.spool_directory / "reports").string();
  EXPECT_TRUE(log.contains("reports record 8 in " + where + " is unreadable and is dropped: encoded report: format "
                           "version = 3. Violated constraint: 1 <= version <= 2 (a record of a newer brick version?)"))
      << testing::PrintToString(log.lines);
  EXPECT_TRUE(log.contains("reports record 9 in " + where + " is unreadable and is dropped: encoded report: header of 12 "
                           "bytes does not start with \"SFCR\""))
      << testing::PrintToString(log.lines);
  EXPECT_TRUE(log.contains("2 stored record(s) written again")) << testing::PrintToString(log.lines);
  up.flush(2s);
  EXPECT_EQ(up.status().pending_reports, 0U);   // 7 and 10 acknowledged, 8 and 9 dropped
  // Later reports carry on after the highest stored number.
  EXPECT_EQ(up.publish(test::sample_report(0)), 11U);
}
