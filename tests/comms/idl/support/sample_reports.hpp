// Report values with every field set, shared by the comms tests.
#pragma once

#include "sfc/idl/types.hpp"

namespace sfc::test {

inline idl::SuperquadricReport sample_report(std::uint64_t sequence, std::uint32_t parts = 4,
                                             const std::string& brick = "ranger3d-01") {
  idl::SuperquadricReport r;
  r.brick_id = brick;
  r.sequence_number = sequence;
  r.scan_id = 1000 + sequence;
  r.time_ns = 1'700'000'000'000'000'000LL + static_cast<std::int64_t>(sequence);
  r.pass = {"vehicle-XY12", "pass-7", 7, 0.5F};
  r.sensor_pose.position = {0.1, -0.2, 0.3};
  r.sensor_pose.orientation = {0.0, 1.0, 0.0, 0.0};
  for (std::size_t i = 0; i < idl::kParameterCount; ++i) {
    r.quantization.origin[i] = -1.0F + 0.1F * static_cast<float>(i);
    r.quantization.step[i] = 1e-4F * static_cast<float>(i + 1);
  }
  for (std::uint32_t p = 0; p < parts; ++p) {
    idl::SuperquadricPart part;
    part.label = p + 1;
    for (std::size_t i = 0; i < idl::kParameterCount; ++i) part.codes[i] = static_cast<std::uint16_t>(1000 * p + 17 * i);
    part.residual = {0.002F * static_cast<float>(p + 1), 0.0015F, 0.006F, 0.97F};
    part.point_count = 5000 + p;
    part.primitive = p % 2 == 0 ? idl::PartPrimitive::planar_patch : idl::PartPrimitive::superquadric;
    part.seen_fraction = 0.25F + 0.125F * static_cast<float>(p % 6);
    part.area_m2 = 0.013F * static_cast<float>(p + 1);
    part.prior_mask = p % 2 == 0 ? 0x781CU : 0U;   // a patch: a3, e1, e2 and the deformations from the prior
    r.parts.push_back(part);
  }
  r.unexplained_point_count = 3;
  r.unexplained_points_draco = {0x44, 0x52, 0x41, 0x43, 0x4f, 0x02, 0x02};
  r.inspection.inspection_id = 0x0123'4567'89AB'CDEFULL + sequence;   // beyond double's 53 bits
  r.inspection.pass_count = 3;
  r.inspection.final_model = sequence % 2 == 1;
  r.inspection.coverage = 0.87F;
  r.inspection.registration_rms_m = 0.0012F;
  r.inspection.seen_area_m2 = 4.75F;
  r.inspection.vehicle_frame.position = {1.25, -0.5, 0.02};
  r.inspection.vehicle_frame.orientation = {0.9998, 0.0, 0.0, 0.019998};
  return r;
}

inline idl::Alarm sample_alarm(std::uint64_t sequence) {
  idl::Alarm a;
  a.brick_id = "ncb-01";
  a.sequence_number = sequence;
  a.time_ns = 42;
  a.kind = "radiation";
  a.level = idl::AlarmLevel::alarm;
  a.value = 12.5;
  a.unit = "uSv/h";
  a.location.position = {1.0, 2.0, 0.0};
  a.message = "dose rate 12.5 uSv/h above threshold 5 uSv/h";
  return a;
}

inline idl::BrickHealth sample_health(std::uint64_t sequence) {
  idl::BrickHealth h;
  h.brick_id = "ranger3d-01";
  h.sequence_number = sequence;
  h.time_ns = 7;
  h.modules.push_back({"scanner", idl::ModuleState::running, 512, 1, 0, 0, 0, 3.5F, ""});
  h.modules.push_back({"fit", idl::ModuleState::restarting, 1, 0, 2, 1, 3, 120.0F, "watchdog timeout"});
  return h;
}

inline idl::GeometryBlob sample_blob(std::uint64_t sequence, std::size_t bytes = 1000) {
  idl::GeometryBlob b;
  b.brick_id = "ranger3d-01";
  b.sequence_number = sequence;
  b.scan_id = 99;
  b.time_ns = 8;
  b.kind = idl::GeometryKind::mesh;
  b.vertex_count = 100;
  b.face_count = 180;
  b.draco.resize(bytes);
  for (std::size_t i = 0; i < bytes; ++i) b.draco[i] = static_cast<std::uint8_t>(i * 31 + 7);
  return b;
}

}  // namespace sfc::test
