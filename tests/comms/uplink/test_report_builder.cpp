// Frames to report samples: quantization within its bound, the points no part explains, health
// states, alarms and geometry blobs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "sfc/compress/draco_codec.hpp"
#include "sfc/compress/parameter_quantization.hpp"
#include "sfc/idl/validation.hpp"
#include "sfc/uplink/report_builder.hpp"

using namespace sfc;

namespace {

sfc_superquadric_part part(int label, double x) {
  sfc_superquadric_part p{};
  p.label = label;
  p.point_count = 1000 + static_cast<uint32_t>(label);
  const double params[15] = {0.3, 0.1, 0.05, 0.4, 1.2, 0.1, 1.5, -0.3, x, 0.2, 0.25, 0.1, -0.05, 0.5, 0.7};
  std::memcpy(p.params, params, sizeof params);
  p.residual_mean = 0.002;
  p.residual_median = 0.0015;
  p.residual_p95 = 0.006;
  p.inlier_fraction = 0.97;
  return p;
}

uplink::FrameOrigin origin() {
  return {"ranger3d-01", 42, 1'700'000'000'000'000'000LL, {{0.1, 0.2, 0.3}, {1.0, 0.0, 0.0, 0.0}}};
}

}  // namespace

TEST(UplinkReportBuilder, QuantizedParametersComeBackWithinTheBoundTheReportCarries) {
  const std::vector<sfc_superquadric_part> parts{part(3, -1.2), part(7, 0.4), part(9, 2.5)};
  const auto r = uplink::build_report(origin(), parts, {"car-1", 0.5F}, {});
  EXPECT_EQ(r.brick_id, "ranger3d-01");
  EXPECT_EQ(r.scan_id, 42U);
  EXPECT_EQ(r.pass.vehicle_id, "car-1");
  EXPECT_FLOAT_EQ(r.pass.speed_m_per_s, 0.5F);
  EXPECT_DOUBLE_EQ(r.sensor_pose.position[2], 0.3);
  ASSERT_EQ(r.parts.size(), 3U);
  compress::QuantizationTable table{r.quantization.origin, r.quantization.step};
  for (std::size_t i = 0; i < parts.size(); ++i) {
    EXPECT_EQ(r.parts[i].label, static_cast<uint32_t>(parts[i].label));
    EXPECT_EQ(r.parts[i].point_count, parts[i].point_count);
    EXPECT_FLOAT_EQ(r.parts[i].residual.p95_m, 0.006F);
    const auto back = compress::dequantize(table, r.parts[i].codes);
    for (std::size_t k = 0; k < 15; ++k)
      EXPECT_LE(std::abs(back[k] - parts[i].params[k]), table.error_bound(k) + 1e-12) << "part " << i << " param " << k;
  }
  // Translation x spans 3.7 m over 65535 steps: the bound is under 30 µm.
  EXPECT_LT(table.error_bound(8), 30e-6);
  EXPECT_EQ(r.unexplained_point_count, 0U);
}

// A vehicle model's set (ABI 1.2): the inspection from the header, the parts' primitive and
// details and the model summary from the trailers.
TEST(UplinkReportBuilder, TheInspectionAndTheModelTrailersTravelInTheReport) {
  std::vector<sfc_superquadric_part> parts{part(3, -1.2), part(7, 0.4)};
  parts[0].primitive = SFC_PRIMITIVE_PLANAR_PATCH;
  const std::vector<sfc_part_detail> details{{0.98, 1.75, 0x781C, 0}, {0.47, 0.0312, 0, 0}};
  sfc_model_summary summary{};
  summary.coverage = 0.91;
  summary.registration_rms = 0.0014;
  summary.seen_area_m2 = 5.5;
  summary.passes = 3;
  summary.unexplained_points = 1234;
  summary.vehicle_frame = {{2.0, -0.25, 0.3}, {0.0, 0.0, 0.0, 1.0}};
  auto o = origin();
  o.inspection_id = 0xFEDC'BA98'7654'3210ULL;
  o.pass_index = 2;
  o.inspection_flags = SFC_ENDS_PASS | SFC_ENDS_INSPECTION;
  const auto r = uplink::build_report(o, parts, {"car-1", 0.5F}, {}, {details, &summary});
  EXPECT_EQ(r.pass.pass_index, 2U);
  EXPECT_EQ(r.inspection.inspection_id, 0xFEDC'BA98'7654'3210ULL);
  EXPECT_TRUE(r.inspection.final_model);
  EXPECT_EQ(r.inspection.pass_count, 3U);
  EXPECT_FLOAT_EQ(r.inspection.coverage, 0.91F);
  EXPECT_FLOAT_EQ(r.inspection.registration_rms_m, 0.0014F);
  EXPECT_FLOAT_EQ(r.inspection.seen_area_m2, 5.5F);
  EXPECT_EQ(r.inspection.vehicle_frame.position, (std::array<double, 3>{2.0, -0.25, 0.3}));
  EXPECT_EQ(r.inspection.vehicle_frame.orientation, (std::array<double, 4>{0.0, 0.0, 0.0, 1.0}));
  ASSERT_EQ(r.parts.size(), 2U);
  EXPECT_EQ(r.parts[0].primitive, idl::PartPrimitive::planar_patch);
  EXPECT_EQ(r.parts[1].primitive, idl::PartPrimitive::superquadric);
  EXPECT_FLOAT_EQ(r.parts[0].seen_fraction, 0.98F);
  EXPECT_FLOAT_EQ(r.parts[1].seen_fraction, 0.47F);
  EXPECT_FLOAT_EQ(r.parts[0].area_m2, 1.75F);
  EXPECT_EQ(r.parts[0].prior_mask, 0x781CU);
  EXPECT_EQ(r.parts[1].prior_mask, 0U);
  EXPECT_NO_THROW(idl::validate(r));

  // The same model after a pass: published alike, marked provisional.
  o.inspection_flags = SFC_PROVISIONAL;
  o.pass_index = 0;
  const auto progress = uplink::build_report(o, parts, {}, {}, {details, &summary});
  EXPECT_FALSE(progress.inspection.final_model);
  EXPECT_EQ(progress.pass.pass_index, 0U);
}

TEST(UplinkReportBuilder, WithoutTrailersTheReportCarriesZerosAsThePerImageChainSendsThem) {
  auto o = origin();
  o.inspection_id = 77;   // copied by the host from the image the parts were fitted to
  o.pass_index = 1;
  o.inspection_flags = SFC_ENDS_PASS;
  const auto r = uplink::build_report(o, std::vector{part(3, 0.0)}, {}, {});
  EXPECT_EQ(r.pass.pass_index, 1U);
  EXPECT_EQ(r.inspection.inspection_id, 77U);
  EXPECT_TRUE(r.inspection.final_model);
  EXPECT_EQ(r.inspection.pass_count, 0U);
  EXPECT_EQ(r.inspection.coverage, 0.0F);
  EXPECT_EQ(r.inspection.vehicle_frame, idl::Pose{});
  EXPECT_EQ(r.parts[0].primitive, idl::PartPrimitive::superquadric);   // what a 1.0/1.1 fitter's zero means
  EXPECT_EQ(r.parts[0].seen_fraction, 0.0F);
  EXPECT_EQ(r.parts[0].prior_mask, 0U);
  EXPECT_NO_THROW(idl::validate(r));
}

TEST(UplinkReportBuilder, RefusesAnUnknownPrimitiveAndDetailsThatAreNotOnePerPart) {
  auto bad = part(4, 0.0);
  bad.primitive = 5;
  try {
    uplink::build_report(origin(), std::vector{part(3, 0.0), bad}, {}, {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "part 1 (label 4) has primitive 5; valid: 0 (SFC_PRIMITIVE_SUPERQUADRIC) or 1 "
                           "(SFC_PRIMITIVE_PLANAR_PATCH)");
  }
  const std::vector<sfc_part_detail> one{{0.5, 1.0, 0, 0}};
  EXPECT_THROW(uplink::build_report(origin(), std::vector{part(3, 0.0), part(4, 1.0)}, {}, {}, {one, nullptr}),
               std::invalid_argument);
  // A detail out of range is built as sent and refused by validation, naming the field.
  const std::vector<sfc_part_detail> wrong{{1.5, 1.0, 0, 0}};
  const auto r = uplink::build_report(origin(), std::vector{part(3, 0.0)}, {}, {}, {wrong, nullptr});
  EXPECT_THROW(idl::validate(r), idl::MalformedSample);
}

TEST(UplinkReportBuilder, RefusesANegativeLabelAndANonFiniteParameter) {
  EXPECT_THROW(uplink::build_report(origin(), std::vector{part(-1, 0.0)}, {}, {}), std::invalid_argument);
  auto bad = part(1, 0.0);
  bad.params[4] = std::nan("");
  EXPECT_THROW(uplink::build_report(origin(), std::vector{bad}, {}, {}), std::invalid_argument);
}

TEST(UplinkReportBuilder, UnexplainedPointsAreTheVerticesNoFittedPartTook) {
  // 10 vertices: labels 1 (fitted), 2 (dropped by the fitter), -1 (noise).
  std::vector<float> xyz;
  std::vector<int32_t> labels{1, 1, 2, -1, 1, 2, -1, 1, 1, -1};
  for (int i = 0; i < 10; ++i) xyz.insert(xyz.end(), {0.1F * i, 0.5F, -0.2F * i});
  const std::vector<sfc_superquadric_part> parts{part(1, 0.0)};
  const auto u = uplink::unexplained_points(xyz, labels, parts, 100, 14);
  ASSERT_EQ(u.count, 5U);
  const auto back = compress::decode_points(u.draco);
  ASSERT_EQ(back.size(), 5U);
  const double bound = std::sqrt(3.0) * compress::position_error_bound(1.8, 14) + 1e-6;
  for (int i : {2, 3, 5, 6, 9}) {
    double best = 1e9;
    for (const auto& p : back)
      best = std::min<double>(best, std::hypot(p[0] - xyz[3 * i], p[1] - xyz[3 * i + 1], p[2] - xyz[3 * i + 2]));
    EXPECT_LE(best, bound) << "vertex " << i;
  }
  EXPECT_EQ(uplink::unexplained_points(xyz, labels, parts, 2, 14).count, 2U);
  EXPECT_EQ(uplink::unexplained_points(xyz, labels, parts, 0, 14).count, 0U);
  EXPECT_TRUE(uplink::unexplained_points(xyz, labels, parts, 0, 14).draco.empty());
}

TEST(UplinkReportBuilder, HealthStatesMapOntoTheIdlEnum) {
  std::vector<sfc_module_health> modules(3);
  std::strcpy(modules[0].module, "scanner");
  std::strcpy(modules[0].state, "running");
  modules[0].frames_out = 512;
  modules[0].latency_mean_us = 2500;
  std::strcpy(modules[1].module, "fitter");
  std::strcpy(modules[1].state, "restarting");
  modules[1].restarts = 2;
  std::strcpy(modules[1].last_error, "watchdog");
  std::strcpy(modules[2].module, "uplink");
  std::strcpy(modules[2].state, "failed");
  const auto h = uplink::build_health(origin(), modules);
  ASSERT_EQ(h.modules.size(), 3U);
  EXPECT_EQ(h.modules[0].name, "scanner");
  EXPECT_EQ(h.modules[0].state, idl::ModuleState::running);
  EXPECT_FLOAT_EQ(h.modules[0].latency_ms, 2.5F);
  EXPECT_EQ(h.modules[0].frames_out, 512U);
  EXPECT_EQ(h.modules[1].state, idl::ModuleState::restarting);
  EXPECT_EQ(h.modules[1].restarts, 2U);
  EXPECT_EQ(h.modules[1].last_error, "watchdog");
  EXPECT_EQ(h.modules[2].state, idl::ModuleState::failed);
}

TEST(UplinkReportBuilder, AlarmsKeepTheirFieldsAndRefuseUnknownLevels) {
  sfc_alarm raw{};
  std::strcpy(raw.kind, "radiation");
  raw.level = SFC_ALARM_ALARM;
  raw.value = 12.5;
  std::strcpy(raw.unit, "uSv/h");
  raw.location = {{1.0, 2.0, 0.0}, {1.0, 0.0, 0.0, 0.0}};
  std::strcpy(raw.message, "dose rate over threshold");
  const auto a = uplink::build_alarm(origin(), raw);
  EXPECT_EQ(a.kind, "radiation");
  EXPECT_EQ(a.level, idl::AlarmLevel::alarm);
  EXPECT_DOUBLE_EQ(a.value, 12.5);
  EXPECT_EQ(a.unit, "uSv/h");
  EXPECT_DOUBLE_EQ(a.location.position[1], 2.0);
  EXPECT_EQ(a.message, "dose rate over threshold");
  raw.level = 9;
  EXPECT_THROW(uplink::build_alarm(origin(), raw), std::invalid_argument);
}

TEST(UplinkReportBuilder, GeometryIsAMeshWithFacesAndACloudWithout) {
  const std::vector<float> xyz{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  const std::vector<uint32_t> faces{0, 1, 2, 1, 3, 2};
  const auto mesh = uplink::build_geometry(origin(), xyz, faces, 14);
  EXPECT_EQ(mesh.kind, idl::GeometryKind::mesh);
  EXPECT_EQ(mesh.vertex_count, 4U);
  EXPECT_EQ(mesh.face_count, 2U);
  EXPECT_EQ(compress::decode_mesh(mesh.draco).faces.size(), 2U);
  const auto cloud = uplink::build_geometry(origin(), xyz, {}, 14);
  EXPECT_EQ(cloud.kind, idl::GeometryKind::point_cloud);
  EXPECT_EQ(compress::decode_points(cloud.draco).size(), 4U);
}
