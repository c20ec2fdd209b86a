// sfc::idl values (the brick's own C++ report types) copied field for field into the classes
// fastddsgen generates from the same IDL, so the Fast DDS publisher can send exactly the samples the
// Cyclone side of the test expects (both build them with sent_samples.hpp).
#pragma once

#include "sfc/idl/types.hpp"
#include "sfc_report.h"

namespace sfc::interop_test {

namespace fr = sfc::report;

inline fr::Pose to_fastdds(const idl::Pose& p) {
  fr::Pose out;
  out.position(p.position);
  out.orientation(p.orientation);
  return out;
}

inline fr::SuperquadricReport to_fastdds(const idl::SuperquadricReport& r) {
  fr::SuperquadricReport out;
  out.brick_id(r.brick_id);
  out.sequence_number(r.sequence_number);
  out.scan_id(r.scan_id);
  out.time_ns(r.time_ns);
  fr::PassInfo pass;
  pass.vehicle_id(r.pass.vehicle_id);
  pass.pass_id(r.pass.pass_id);
  pass.pass_index(r.pass.pass_index);
  pass.speed_m_per_s(r.pass.speed_m_per_s);
  out.pass(pass);
  out.sensor_pose(to_fastdds(r.sensor_pose));
  fr::ParameterQuantization quantization;
  quantization.origin(r.quantization.origin);
  quantization.step(r.quantization.step);
  out.quantization(quantization);
  out.part_count(static_cast<uint32_t>(r.parts.size()));
  for (const idl::SuperquadricPart& p : r.parts) {
    fr::SuperquadricPart part;
    part.label(p.label);
    part.codes(p.codes);
    fr::FitResidual residual;
    residual.mean_m(p.residual.mean_m);
    residual.median_m(p.residual.median_m);
    residual.p95_m(p.residual.p95_m);
    residual.inlier_fraction(p.residual.inlier_fraction);
    part.residual(residual);
    part.point_count(p.point_count);
    part.primitive(static_cast<fr::PartPrimitive>(p.primitive));   // the enumerators are declared in the same order
    part.seen_fraction(p.seen_fraction);
    part.area_m2(p.area_m2);
    part.prior_mask(p.prior_mask);
    out.parts().push_back(part);
  }
  out.unexplained_point_count(r.unexplained_point_count);
  out.unexplained_points_draco(r.unexplained_points_draco);
  fr::InspectionInfo inspection;
  inspection.inspection_id(r.inspection.inspection_id);
  inspection.pass_count(r.inspection.pass_count);
  inspection.final_model(r.inspection.final_model);
  inspection.coverage(r.inspection.coverage);
  inspection.registration_rms_m(r.inspection.registration_rms_m);
  inspection.seen_area_m2(r.inspection.seen_area_m2);
  inspection.vehicle_frame(to_fastdds(r.inspection.vehicle_frame));
  out.inspection(inspection);
  return out;
}

inline fr::Alarm to_fastdds(const idl::Alarm& a) {
  fr::Alarm out;
  out.brick_id(a.brick_id);
  out.sequence_number(a.sequence_number);
  out.time_ns(a.time_ns);
  out.kind(a.kind);
  out.level(static_cast<fr::AlarmLevel>(a.level));   // the enumerators are declared in the same order
  out.value(a.value);
  out.unit(a.unit);
  out.location(to_fastdds(a.location));
  out.message(a.message);
  return out;
}

inline fr::BrickHealth to_fastdds(const idl::BrickHealth& h) {
  fr::BrickHealth out;
  out.brick_id(h.brick_id);
  out.sequence_number(h.sequence_number);
  out.time_ns(h.time_ns);
  for (const idl::ModuleHealth& m : h.modules) {
    fr::ModuleHealth module;
    module.name(m.name);
    module.state(static_cast<fr::ModuleState>(m.state));
    module.frames_in(m.frames_in);
    module.frames_out(m.frames_out);
    module.drops(m.drops);
    module.errors(m.errors);
    module.restarts(m.restarts);
    module.latency_ms(m.latency_ms);
    module.last_error(m.last_error);
    out.modules().push_back(module);
  }
  return out;
}

inline fr::GeometryBlob to_fastdds(const idl::GeometryBlob& b) {
  fr::GeometryBlob out;
  out.brick_id(b.brick_id);
  out.sequence_number(b.sequence_number);
  out.scan_id(b.scan_id);
  out.time_ns(b.time_ns);
  out.kind(static_cast<fr::GeometryKind>(b.kind));
  out.vertex_count(b.vertex_count);
  out.face_count(b.face_count);
  out.draco(b.draco);
  return out;
}

}  // namespace sfc::interop_test
