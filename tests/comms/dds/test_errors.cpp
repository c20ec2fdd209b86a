#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dds_take.hpp"
#include "dds_test_environment.hpp"
#include "sample_reports.hpp"

using namespace sfc;
using namespace std::chrono_literals;
using Report = idl::SuperquadricReport;

namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace

TEST(DdsErrors, MissingConfigFileIsNamed) {
  const std::string msg = message_of([] {
    dds::Participant p({.domain_id = test::unique_domain_id(), .config_file = "/nonexistent/cyclone.xml"});
  });
  EXPECT_NE(msg.find("'/nonexistent/cyclone.xml' does not exist"), std::string::npos) << msg;
}

TEST(DdsErrors, InvalidConfigFailsInDdsCreateDomain) {
  const auto path = std::filesystem::temp_directory_path() / ("sfc-bad-cyclone-" + std::to_string(getpid()) + ".xml");
  std::ofstream(path) << "<CycloneDDS><Domain><General><NoSuchSetting>1</NoSuchSetting></General></Domain></CycloneDDS>";
  const std::string msg = message_of([&] {
    dds::Participant p({.domain_id = test::unique_domain_id(), .config_file = path.string()});
  });
  std::filesystem::remove(path);
  EXPECT_EQ(msg.rfind("dds_create_domain(", 0), 0U) << msg;
  EXPECT_NE(msg.find(path.string()), std::string::npos) << msg;
}

TEST(DdsErrors, OneConfigPerDomainPerProcess) {
  dds::Participant first(test::loopback_participant());
  dds::Participant same(test::loopback_participant());   // same file: shares the domain
  const std::string msg = message_of([] {
    dds::Participant other({.domain_id = test::unique_domain_id(), .config_file = SFC_DDS_LARGE_SAMPLES_CONFIG});
  });
  EXPECT_NE(msg.find("Violated constraint: one Cyclone config per domain per process"), std::string::npos) << msg;
}

TEST(DdsErrors, ShippedLargeSamplesConfigIsAccepted) {
  // Its own domain: this config uses the default interface, not loopback, and carries no data here.
  const auto domain = static_cast<dds_domainid_t>(test::unique_domain_id() + 25);
  EXPECT_NO_THROW(dds::Participant({.domain_id = domain, .config_file = SFC_DDS_LARGE_SAMPLES_CONFIG}));
}

TEST(DdsErrors, DomainIdIsCheckedWithAConfigFile) {
  const std::string msg = message_of([] {
    dds::Participant p({.domain_id = 231, .config_file = test::loopback_config()});
  });
  EXPECT_NE(msg.find("domain_id = 231"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0 <= domain_id <= 230"), std::string::npos) << msg;
}

TEST(DdsErrors, QosOptionsAreValidated) {
  EXPECT_EQ(message_of([] { dds::QosOptions{.history_depth = -2}.validate(); }),
            "QosOptions: history_depth = -2. Violated constraint: history_depth >= 0 (0 = keep all)");
  EXPECT_THROW((dds::QosOptions{.history_depth = 8, .max_samples = 4}.validate()), std::invalid_argument);
  EXPECT_NO_THROW((dds::QosOptions{.history_depth = 0, .max_samples = 100}.validate()));
}

TEST(DdsErrors, WriterPartitionsMustBePlainNames) {
  dds::Participant participant(test::loopback_participant());
  dds::Topic<Report> topic(participant);
  EXPECT_NE(message_of([&] { dds::Writer<Report> w(participant, topic, {"*"}); }).find("has a wildcard"),
            std::string::npos);
  EXPECT_NE(message_of([&] { dds::Writer<Report> w(participant, topic, {}); }).find("no partition given"),
            std::string::npos);
  EXPECT_NE(message_of([&] { dds::Reader<Report> r(participant, topic, {""}); }).find("empty partition name"),
            std::string::npos);
}

TEST(DdsErrors, DdsCallFailureCarriesCallSubjectAndReturnCode) {
  const std::string msg = message_of([] { dds::check(DDS_RETCODE_BAD_PARAMETER, "dds_write", "topic 'X'"); });
  EXPECT_EQ(msg, "dds_write(topic 'X') failed: " + std::string(dds_strretcode(DDS_RETCODE_BAD_PARAMETER)) + " (-3)");
  try {
    dds::check(DDS_RETCODE_TIMEOUT, "dds_write", "x");
  } catch (const dds::DdsError& e) {
    EXPECT_EQ(e.code(), DDS_RETCODE_TIMEOUT);
  }
}

TEST(DdsErrors, MalformedSampleArrivesAsAnErrorNotAValue) {
  dds::Participant participant(test::loopback_participant());
  dds::Topic<Report> topic(participant);
  dds::Writer<Report> writer(participant, topic, {"operator"});
  dds::Reader<Report> reader(participant, topic, {"operator"});
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  const auto report = test::sample_report(21, 2);
  const idl::WireSample<Report> wire(report);
  sfc_report_SuperquadricReport bad = *wire.get();
  bad.part_count = 5;   // what a buggy foreign publisher might send
  writer.write_wire(bad);
  writer.write(test::sample_report(22, 2));
  const auto got = test::take_at_least(reader, 2);
  ASSERT_EQ(got.size(), 2U);
  EXPECT_FALSE(got[0].value);
  EXPECT_NE(got[0].error.find("part_count = 5 but the sample carries 2 parts"), std::string::npos) << got[0].error;
  ASSERT_TRUE(got[1].value);
  EXPECT_EQ(got[1].value->sequence_number, 22U);
}

TEST(DdsErrors, InvalidValueIsRefusedBeforeItIsWritten) {
  dds::Participant participant(test::loopback_participant());
  dds::Topic<Report> topic(participant);
  dds::Writer<Report> writer(participant, topic, {"operator"});
  auto report = test::sample_report(1);
  report.quantization.step[3] = -1.0F;
  EXPECT_THROW(writer.write(report), idl::MalformedSample);
}
