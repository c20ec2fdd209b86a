#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <utility>

#include "sample_reports.hpp"
#include "version1_records.hpp"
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
  // label, codes, residual, point count; primitive, seen fraction, area, prior mask
  EXPECT_EQ(five.size() - four.size(), 4U + 30U + 16U + 4U + 16U);
}

TEST(IdlByteEncoding, EveryTruncationIsDetected) {
  const auto bytes = idl::encode(test::sample_report(9));
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    EXPECT_THROW(idl::decode<idl::SuperquadricReport>(std::span(bytes.data(), n)), idl::MalformedSample) << n;
  }
}

TEST(IdlByteEncoding, TruncationMessageNamesTheField) {
  const auto report = test::sample_report(9);
  const auto bytes = idl::encode(report);
  // The inspection's fields follow the Draco bytes: 8 + 4 + 1 + 3 * 4 + 7 * 8 bytes.
  const std::size_t inspection_bytes = 8 + 4 + 1 + 12 + 56;
  for (const auto& [cut, field] : {std::pair<std::size_t, const char*>{2, "inspection.vehicle_frame"},
                                   {inspection_bytes - 8, "inspection.pass_count"},
                                   {inspection_bytes + 2, "unexplained_points_draco"}}) {
    try {
      idl::decode<idl::SuperquadricReport>(std::span(bytes.data(), bytes.size() - cut));
      ADD_FAILURE() << "decoded without " << cut << " bytes";
    } catch (const idl::MalformedSample& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("bytes left for ") + field), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    }
  }
}

TEST(IdlByteEncoding, Version1RecordsDecodeWithTheNewFieldsAtTheirDefaults) {
  const auto old = test::version1_report_record();
  ASSERT_EQ(old.size(), 384U);
  const auto expected = test::version1_report();
  ASSERT_TRUE(expected.inspection.final_model);   // a version-1 report was never provisional
  EXPECT_EQ(idl::decode<idl::SuperquadricReport>(old), expected);
  // Every truncation of an old record is still an error, as for a new one.
  for (std::size_t n = 0; n < old.size(); ++n)
    EXPECT_THROW(idl::decode<idl::SuperquadricReport>(std::span(old.data(), n)), idl::MalformedSample) << n;
  // Re-encoded, it is a version-2 record.
  const auto again = idl::encode(expected);
  EXPECT_EQ(again[4], 2);
  EXPECT_EQ(idl::decode<idl::SuperquadricReport>(again), expected);
}

TEST(IdlByteEncoding, ARecordOfANewerFormatIsRefusedNamingItsVersion) {
  auto bytes = idl::encode(test::sample_report(3));
  bytes[4] = 3;
  try {
    idl::decode<idl::SuperquadricReport>(bytes);
    FAIL();
  } catch (const idl::MalformedSample& e) {
    EXPECT_STREQ(e.what(), "encoded report: format version = 3. Violated constraint: 1 <= version <= 2 (a record of a "
                           "newer brick version?)");
  }
}

TEST(IdlByteEncoding, ABooleanOtherThanZeroOrOneIsRefused) {
  const auto report = test::sample_report(3);
  auto bytes = idl::encode(report);
  const std::size_t final_model_at = bytes.size() - (1 + 12 + 56);
  ASSERT_EQ(bytes[final_model_at], 1);
  bytes[final_model_at] = 2;
  try {
    idl::decode<idl::SuperquadricReport>(bytes);
    FAIL();
  } catch (const idl::MalformedSample& e) {
    EXPECT_STREQ(e.what(), "encoded report: inspection.final_model = 2. Violated constraint: 0 (false) or 1 (true)");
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

  // The parts' details and the inspection (names, values and constraints spelt out).
  auto message = [](const idl::SuperquadricReport& r) {
    try {
      idl::validate(r);
    } catch (const idl::MalformedSample& e) {
      return std::string(e.what());
    }
    return std::string("valid");
  };
  const std::string prefix = "SuperquadricReport 'ranger3d-01' #4: ";
  report = test::sample_report(4);
  report.parts[2].primitive = static_cast<idl::PartPrimitive>(2);
  EXPECT_EQ(message(report), prefix + "parts[2].primitive = 2. Violated constraint: 0 (PRIMITIVE_SUPERQUADRIC) or 1 "
                                      "(PRIMITIVE_PLANAR_PATCH)");
  report = test::sample_report(4);
  report.parts[1].seen_fraction = 1.25F;
  EXPECT_EQ(message(report), prefix + "parts[1].seen_fraction = 1.25. Violated constraint: 0 <= seen_fraction <= 1");
  report = test::sample_report(4);
  report.parts[0].area_m2 = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(message(report), prefix + "parts[0].area_m2 = nan. Violated constraint: finite and >= 0");
  report = test::sample_report(4);
  report.parts[3].prior_mask = 0x8000;
  EXPECT_EQ(message(report), prefix + "parts[3].prior_mask = 0x8000. Violated constraint: prior_mask < 0x8000 (one bit "
                                      "per parameter, 15 parameters)");
  report = test::sample_report(4);
  report.inspection.coverage = -0.5F;
  EXPECT_EQ(message(report), prefix + "inspection.coverage = -0.5. Violated constraint: 0 <= coverage <= 1");
  report = test::sample_report(4);
  report.inspection.registration_rms_m = std::numeric_limits<float>::infinity();
  EXPECT_EQ(message(report), prefix + "inspection.registration_rms_m = inf. Violated constraint: finite and >= 0");
  report = test::sample_report(4);
  report.inspection.seen_area_m2 = -1.0F;
  EXPECT_EQ(message(report), prefix + "inspection.seen_area_m2 = -1. Violated constraint: finite and >= 0");
  report = test::sample_report(4);
  report.inspection.vehicle_frame.orientation = {0.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(message(report), prefix + "|inspection.vehicle_frame.orientation| = 0. Violated constraint: |q| == 1 within 1e-3");
  report = test::sample_report(4);
  report.inspection.vehicle_frame.position[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message(report), prefix + "inspection.vehicle_frame.position[1] = nan. Violated constraint: finite");
  // The edges of the ranges are valid.
  report = test::sample_report(4);
  report.parts[0].seen_fraction = 1.0F;
  report.parts[1].seen_fraction = 0.0F;
  report.parts[0].prior_mask = 0x7FFF;
  report.inspection.coverage = 1.0F;
  EXPECT_EQ(message(report), "valid");

  auto blob = test::sample_blob(1);
  blob.kind = idl::GeometryKind::point_cloud;
  EXPECT_THROW(idl::validate(blob), idl::MalformedSample);
  auto alarm = test::sample_alarm(1);
  alarm.kind.clear();
  EXPECT_THROW(idl::validate(alarm), idl::MalformedSample);
}
