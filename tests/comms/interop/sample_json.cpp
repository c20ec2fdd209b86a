#include "sample_json.hpp"

#include <string>

namespace sfc::interop {
namespace {

using json = nlohmann::ordered_json;  // fields in IDL order
namespace r = sfc::report;

// An enumerator name, or the number itself when a sample carries a value the IDL does not define
// (the comparison in the test then fails naming it).
template <std::size_t N>
json enum_name(std::uint32_t value, const char* const (&names)[N]) {
  if (value < N) return names[value];
  return value;
}

const char* const kAlarmLevels[] = {"ALARM_INFO", "ALARM_WARNING", "ALARM_ALARM", "ALARM_CRITICAL"};
const char* const kModuleStates[] = {"MODULE_LOADED",  "MODULE_CONFIGURED", "MODULE_RUNNING",
                                     "MODULE_STOPPED", "MODULE_FAILED",     "MODULE_RESTARTING"};
const char* const kGeometryKinds[] = {"GEOMETRY_POINT_CLOUD", "GEOMETRY_MESH"};
const char* const kPartPrimitives[] = {"PRIMITIVE_SUPERQUADRIC", "PRIMITIVE_PLANAR_PATCH"};

json pose(const r::Pose& p) { return {{"position", p.position()}, {"orientation", p.orientation()}}; }

json part(const r::SuperquadricPart& p) {
  const r::FitResidual& res = p.residual();
  return {{"label", p.label()},
          {"codes", p.codes()},
          {"residual",
           {{"mean_m", res.mean_m()},
            {"median_m", res.median_m()},
            {"p95_m", res.p95_m()},
            {"inlier_fraction", res.inlier_fraction()}}},
          {"point_count", p.point_count()},
          {"primitive", enum_name(static_cast<std::uint32_t>(p.primitive()), kPartPrimitives)},
          {"seen_fraction", p.seen_fraction()},
          {"area_m2", p.area_m2()},
          {"prior_mask", p.prior_mask()}};
}

json inspection(const r::InspectionInfo& i) {
  return {{"inspection_id", i.inspection_id()},
          {"pass_count", i.pass_count()},
          {"final_model", i.final_model()},
          {"coverage", i.coverage()},
          {"registration_rms_m", i.registration_rms_m()},
          {"seen_area_m2", i.seen_area_m2()},
          {"vehicle_frame", pose(i.vehicle_frame())}};
}

json module(const r::ModuleHealth& m) {
  return {{"name", m.name()},
          {"state", enum_name(static_cast<std::uint32_t>(m.state()), kModuleStates)},
          {"frames_in", m.frames_in()},
          {"frames_out", m.frames_out()},
          {"drops", m.drops()},
          {"errors", m.errors()},
          {"restarts", m.restarts()},
          {"latency_ms", m.latency_ms()},
          {"last_error", m.last_error()}};
}

}  // namespace

json bytes_to_json(const std::vector<uint8_t>& bytes) {
  static const char digits[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(2 * bytes.size());
  for (const uint8_t b : bytes) {
    hex.push_back(digits[b >> 4]);
    hex.push_back(digits[b & 0xF]);
  }
  return {{"bytes", bytes.size()}, {"hex", std::move(hex)}};
}

json to_json(const r::SuperquadricReport& report) {
  json parts = json::array();
  for (const auto& p : report.parts()) parts.push_back(part(p));
  const r::PassInfo& pass = report.pass();
  return {{"topic", "SfcSuperquadricReport"},
          {"brick_id", report.brick_id()},
          {"sequence_number", report.sequence_number()},
          {"scan_id", report.scan_id()},
          {"time_ns", report.time_ns()},
          {"pass",
           {{"vehicle_id", pass.vehicle_id()},
            {"pass_id", pass.pass_id()},
            {"pass_index", pass.pass_index()},
            {"speed_m_per_s", pass.speed_m_per_s()}}},
          {"sensor_pose", pose(report.sensor_pose())},
          {"quantization", {{"origin", report.quantization().origin()}, {"step", report.quantization().step()}}},
          {"part_count", report.part_count()},
          {"parts", std::move(parts)},
          {"unexplained_point_count", report.unexplained_point_count()},
          {"unexplained_points_draco", bytes_to_json(report.unexplained_points_draco())},
          {"inspection", inspection(report.inspection())}};
}

json to_json(const r::Alarm& alarm) {
  return {{"topic", "SfcAlarm"},
          {"brick_id", alarm.brick_id()},
          {"sequence_number", alarm.sequence_number()},
          {"time_ns", alarm.time_ns()},
          {"kind", alarm.kind()},
          {"level", enum_name(static_cast<std::uint32_t>(alarm.level()), kAlarmLevels)},
          {"value", alarm.value()},
          {"unit", alarm.unit()},
          {"location", pose(alarm.location())},
          {"message", alarm.message()}};
}

json to_json(const r::BrickHealth& health) {
  json modules = json::array();
  for (const auto& m : health.modules()) modules.push_back(module(m));
  return {{"topic", "SfcBrickHealth"},
          {"brick_id", health.brick_id()},
          {"sequence_number", health.sequence_number()},
          {"time_ns", health.time_ns()},
          {"modules", std::move(modules)}};
}

json to_json(const r::GeometryBlob& blob) {
  return {{"topic", "SfcGeometryBlob"},
          {"brick_id", blob.brick_id()},
          {"sequence_number", blob.sequence_number()},
          {"scan_id", blob.scan_id()},
          {"time_ns", blob.time_ns()},
          {"kind", enum_name(static_cast<std::uint32_t>(blob.kind()), kGeometryKinds)},
          {"vertex_count", blob.vertex_count()},
          {"face_count", blob.face_count()},
          {"draco", bytes_to_json(blob.draco())}};
}

}  // namespace sfc::interop
