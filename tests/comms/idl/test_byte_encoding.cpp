#include <gtest/gtest.h>

#include "sample_reports.hpp"
#include "sfc/idl/byte_encoding.hpp"
#include "sfc/idl/validation.hpp"

using namespace sfc;

TEST(IdlByteEncoding, RoundTripsEveryType) {
  const auto report = test::sample_report(5);
  EXPECT_EQ(idl::decode<idl::SuperquadricReport>(idl::encode(report)), report);
  const auto alarm = test::sample_alarm(3);
  EXPECT_EQ(idl::decode<idl::Alarm>(idl::encode(alarm)), alarm);
  const auto health = test::sample_health(2);
  EXPECT_EQ(idl::decode<idl::BrickHealth>(idl::encode(health)), health);
  const auto blob = test::sample_blob(1);
  EXPECT_EQ(idl::decode<idl::GeometryBlob>(idl::encode(blob)), blob);
}

TEST(IdlByteEncoding, ReportSizeIsHeaderPlusThirtyBytesOfCodesPerPart) {
  // 4 parts x 15 codes x 2 bytes: the parameters themselves are 120 bytes, half of 60 floats.
  const auto four = idl::encode(test::sample_report(1, 4));
  const auto five = idl::encode(test::sample_report(1, 5));
  EXPECT_EQ(five.size() - four.size(), 4U + 30U + 16U + 4U);
}

TEST(IdlByteEncoding, EveryTruncationIsDetected) {
  const auto bytes = idl::encode(test::sample_report(9));
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    EXPECT_THROW(idl::decode<idl::SuperquadricReport>(std::span(bytes.data(), n)), idl::MalformedSample) << n;
  }
}

TEST(IdlByteEncoding, TruncationMessageNamesTheField) {
  const auto bytes = idl::encode(test::sample_report(9));
  try {
    idl::decode<idl::SuperquadricReport>(std::span(bytes.data(), bytes.size() - 2));
    FAIL();
  } catch (const idl::MalformedSample& e) {
    EXPECT_NE(std::string(e.what()).find("unexplained_points_draco"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

TEST(IdlByteEncoding, RejectsForeignAndMismatchedBuffers) {
  const std::vector<std::uint8_t> junk = {'P', 'N', 'G', 0, 1, 0, 1, 0};
  EXPECT_THROW(idl::encoded_type(junk), idl::MalformedSample);
  const auto alarm = idl::encode(test::sample_alarm(1));
  EXPECT_EQ(idl::encoded_type(alarm), idl::TypeTag::alarm);
  try {
    idl::decode<idl::SuperquadricReport>(alarm);
    FAIL();
  } catch (const idl::MalformedSample& e) {
    EXPECT_NE(std::string(e.what()).find("type tag = 2"), std::string::npos) << e.what();
  }
  auto extra = idl::encode(test::sample_alarm(1));
  extra.push_back(0);
  EXPECT_THROW(idl::decode<idl::Alarm>(extra), idl::MalformedSample);
}

TEST(IdlByteEncoding, CorruptCountCannotAllocateUnbounded) {
  auto health = test::sample_health(1);
  auto bytes = idl::encode(health);
  // modules count sits after magic(8) + brick id (4 + 11) + sequence (8) + time (8).
  const std::size_t at = 8 + 4 + health.brick_id.size() + 16;
  bytes[at] = bytes[at + 1] = bytes[at + 2] = bytes[at + 3] = 0xff;
  EXPECT_THROW(idl::decode<idl::BrickHealth>(bytes), idl::MalformedSample);
}

TEST(IdlValidation, MessagesNameFieldValueAndConstraint) {
  auto report = test::sample_report(4);
  report.parts[1].residual.mean_m = -1.0F;
  try {
    idl::validate(report);
    FAIL();
  } catch (const idl::MalformedSample& e) {
    EXPECT_STREQ(e.what(),
                 "SuperquadricReport 'ranger3d-01' #4: parts[1].residual.mean_m = -1. Violated constraint: finite and >= 0");
  }
  report = test::sample_report(4);
  report.parts[0].residual.inlier_fraction = 1.5F;
  EXPECT_THROW(idl::validate(report), idl::MalformedSample);
  report = test::sample_report(4);
  report.unexplained_points_draco.clear();
  EXPECT_THROW(idl::validate(report), idl::MalformedSample);
  report = test::sample_report(4);
  report.sensor_pose.orientation = {0.5, 0.0, 0.0, 0.0};
  EXPECT_THROW(idl::validate(report), idl::MalformedSample);
  report = test::sample_report(4);
  report.brick_id.clear();
  EXPECT_THROW(idl::validate(report), idl::MalformedSample);
  EXPECT_NO_THROW(idl::validate(test::sample_report(4)));

  auto blob = test::sample_blob(1);
  blob.kind = idl::GeometryKind::point_cloud;
  EXPECT_THROW(idl::validate(blob), idl::MalformedSample);
  auto alarm = test::sample_alarm(1);
  alarm.kind.clear();
  EXPECT_THROW(idl::validate(alarm), idl::MalformedSample);
}
