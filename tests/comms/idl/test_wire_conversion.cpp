#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "sample_reports.hpp"
#include "sfc/idl/c_conversion.hpp"

using namespace sfc;

TEST(IdlWireConversion, ReportRoundTripsThroughTheGeneratedStruct) {
  const auto report = test::sample_report(11, 3);
  const idl::WireSample<idl::SuperquadricReport> wire(report);
  EXPECT_EQ(wire.get()->part_count, 3U);
  EXPECT_EQ(wire.get()->parts._length, 3U);
  EXPECT_EQ(wire.get()->parts._buffer[2].codes[14], report.parts[2].codes[14]);
  EXPECT_STREQ(wire.get()->pass.vehicle_id, "vehicle-XY12");
  EXPECT_EQ(idl::from_wire(*wire.get()), report);
}

TEST(IdlWireConversion, OtherTypesRoundTrip) {
  const auto alarm = test::sample_alarm(2);
  EXPECT_EQ(idl::from_wire(*idl::WireSample<idl::Alarm>(alarm).get()), alarm);
  const auto health = test::sample_health(3);
  EXPECT_EQ(idl::from_wire(*idl::WireSample<idl::BrickHealth>(health).get()), health);
  const auto blob = test::sample_blob(4);
  EXPECT_EQ(idl::from_wire(*idl::WireSample<idl::GeometryBlob>(blob).get()), blob);
}

TEST(IdlWireConversion, PartCountDisagreeingWithPayloadIsRejected) {
  const auto report = test::sample_report(12, 2);
  const idl::WireSample<idl::SuperquadricReport> wire(report);
  sfc_report_SuperquadricReport bad = *wire.get();
  bad.part_count = 3;
  try {
    idl::from_wire(bad);
    FAIL();
  } catch (const idl::MalformedSample& e) {
    EXPECT_STREQ(e.what(),
                 "SuperquadricReport 'ranger3d-01' #12: part_count = 3 but the sample carries 2 parts. "
                 "Violated constraint: part_count == length(parts)");
  }
}

TEST(IdlWireConversion, UnknownEnumValueIsRejected) {
  const auto alarm = test::sample_alarm(2);
  const idl::WireSample<idl::Alarm> wire(alarm);
  sfc_report_Alarm bad = *wire.get();
  bad.level = static_cast<sfc_report_AlarmLevel>(7);
  try {
    idl::from_wire(bad);
    FAIL();
  } catch (const idl::MalformedSample& e) {
    EXPECT_NE(std::string(e.what()).find("level = 7. Violated constraint: 0 <= level <= 3"), std::string::npos)
        << e.what();
  }
}

TEST(IdlWireConversion, UnknownPrimitiveIsRejectedWithItsPart) {
  const auto report = test::sample_report(6, 3);
  const idl::WireSample<idl::SuperquadricReport> wire(report);
  sfc_report_SuperquadricReport bad = *wire.get();
  std::vector<sfc_report_SuperquadricPart> parts(bad.parts._buffer, bad.parts._buffer + bad.parts._length);
  const std::int32_t raw = -1;
  std::memcpy(&parts[2].primitive, &raw, sizeof raw);
  bad.parts._buffer = parts.data();
  try {
    idl::from_wire(bad);
    FAIL();
  } catch (const idl::MalformedSample& e) {
    EXPECT_STREQ(e.what(), "SuperquadricReport 'ranger3d-01' #6: parts[2].primitive = -1. Violated constraint: "
                           "0 (PRIMITIVE_SUPERQUADRIC) or 1 (PRIMITIVE_PLANAR_PATCH)");
  }
}

TEST(IdlWireConversion, TheInspectionTravelsInTheGeneratedStruct) {
  const auto report = test::sample_report(8, 2);
  const idl::WireSample<idl::SuperquadricReport> wire(report);
  EXPECT_EQ(wire.get()->inspection.inspection_id, report.inspection.inspection_id);
  EXPECT_EQ(wire.get()->inspection.pass_count, 3U);
  EXPECT_FALSE(wire.get()->inspection.final_model);   // sample_report: even sequence numbers are provisional
  EXPECT_EQ(wire.get()->inspection.vehicle_frame.position[0], 1.25);
  EXPECT_EQ(wire.get()->parts._buffer[0].primitive, sfc_report_PRIMITIVE_PLANAR_PATCH);
  EXPECT_EQ(wire.get()->parts._buffer[0].prior_mask, 0x781CU);
  EXPECT_EQ(wire.get()->parts._buffer[1].seen_fraction, report.parts[1].seen_fraction);
  EXPECT_EQ(idl::from_wire(*wire.get()), report);
}

TEST(IdlWireConversion, TopicNamesAreDistinctAndTypeNamesComeFromTheIdl) {
  EXPECT_STREQ(idl::TopicTraits<idl::SuperquadricReport>::descriptor()->m_typename, "sfc::report::SuperquadricReport");
  EXPECT_STREQ(idl::TopicTraits<idl::Alarm>::descriptor()->m_typename, "sfc::report::Alarm");
  EXPECT_STRNE(idl::TopicTraits<idl::Alarm>::topic_name, idl::TopicTraits<idl::BrickHealth>::topic_name);
}

TEST(IdlWireConversion, ReusedWireSampleAndValueCarryOnlyTheLatestSample) {
  idl::WireSample<idl::SuperquadricReport> wire;
  idl::SuperquadricReport back;
  const auto big = test::sample_report(1, 5);
  idl::from_wire(*wire.assign(big), back);
  EXPECT_EQ(back, big);
  auto small = test::sample_report(2, 1, "b");
  small.unexplained_point_count = 0;
  small.unexplained_points_draco.clear();
  const auto* w = wire.assign(small);
  EXPECT_EQ(w->parts._length, 1U);
  EXPECT_EQ(w->part_count, 1U);
  idl::from_wire(*w, back);
  EXPECT_EQ(back, small);

  idl::BrickHealth health_back;
  idl::WireSample<idl::BrickHealth> health_wire;
  idl::from_wire(*health_wire.assign(test::sample_health(3)), health_back);
  idl::BrickHealth one = test::sample_health(4);
  one.modules.resize(1);
  idl::from_wire(*health_wire.assign(one), health_back);
  EXPECT_EQ(health_back, one);
}

TEST(IdlWireConversion, UnknownModuleStateIsRejectedWithItsIndex) {
  const auto health = test::sample_health(5);   // the wire struct borrows its strings
  const idl::WireSample<idl::BrickHealth> wire(health);
  sfc_report_BrickHealth bad = *wire.get();
  std::vector<sfc_report_ModuleHealth> modules(bad.modules._buffer, bad.modules._buffer + bad.modules._length);
  const std::int32_t raw = -2;   // any 32-bit value may arrive; it is read as such, not as the enum
  std::memcpy(&modules[1].state, &raw, sizeof raw);
  bad.modules._buffer = modules.data();
  try {
    idl::from_wire(bad);
    FAIL();
  } catch (const idl::MalformedSample& e) {
    EXPECT_STREQ(e.what(), "BrickHealth 'ranger3d-01' #5: modules[1].state = -2. Violated constraint: "
                           "0 <= modules[1].state <= 5");
  }
}
