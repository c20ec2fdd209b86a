// The JSON lines of sfc_interop_fastdds_subscriber read back into sfc::idl values, so the test can
// compare what Fast DDS decoded with what Cyclone sent using the values' own operator==.
//
// Every field is looked up with at(): a field the subscriber left out throws
// nlohmann::json::out_of_range naming it, rather than reading as a default that might match.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sfc/idl/types.hpp"

namespace sfc::interop_test {

using nlohmann::json;

inline std::vector<std::uint8_t> bytes_from_json(const json& j) {
  const std::string hex = j.at("hex").get<std::string>();
  if (hex.size() != 2 * j.at("bytes").get<std::size_t>())
    throw std::runtime_error("hex has " + std::to_string(hex.size()) + " digits for " + j.at("bytes").dump() +
                             " bytes");
  std::vector<std::uint8_t> bytes(hex.size() / 2);
  for (std::size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = static_cast<std::uint8_t>(std::stoul(hex.substr(2 * i, 2), nullptr, 16));
  return bytes;
}

// The index of `name` in `names`; throws naming the field for a value the IDL does not define.
template <std::size_t N>
std::int32_t enum_from_json(const json& j, const char* field, const char* const (&names)[N]) {
  for (std::size_t i = 0; i < N; ++i)
    if (j == names[i]) return static_cast<std::int32_t>(i);
  throw std::runtime_error(std::string(field) + " = " + j.dump() + " is no enumerator of the IDL");
}

inline idl::Pose pose_from_json(const json& j) {
  idl::Pose p;
  p.position = j.at("position").get<std::array<double, 3>>();
  p.orientation = j.at("orientation").get<std::array<double, 4>>();
  return p;
}

// Floats travel as the double of the same value; converting back is exact.
inline float float_from_json(const json& j) { return static_cast<float>(j.get<double>()); }

inline idl::SuperquadricReport report_from_json(const json& j) {
  idl::SuperquadricReport r;
  r.brick_id = j.at("brick_id").get<std::string>();
  r.sequence_number = j.at("sequence_number").get<std::uint64_t>();
  r.scan_id = j.at("scan_id").get<std::uint64_t>();
  r.time_ns = j.at("time_ns").get<std::int64_t>();
  const json& pass = j.at("pass");
  r.pass = {pass.at("vehicle_id").get<std::string>(), pass.at("pass_id").get<std::string>(),
            pass.at("pass_index").get<std::uint32_t>(), float_from_json(pass.at("speed_m_per_s"))};
  r.sensor_pose = pose_from_json(j.at("sensor_pose"));
  for (std::size_t i = 0; i < idl::kParameterCount; ++i) {
    r.quantization.origin[i] = float_from_json(j.at("quantization").at("origin").at(i));
    r.quantization.step[i] = float_from_json(j.at("quantization").at("step").at(i));
  }
  for (const json& p : j.at("parts")) {
    idl::SuperquadricPart part;
    part.label = p.at("label").get<std::uint32_t>();
    part.codes = p.at("codes").get<std::array<std::uint16_t, idl::kParameterCount>>();
    const json& res = p.at("residual");
    part.residual = {float_from_json(res.at("mean_m")), float_from_json(res.at("median_m")),
                     float_from_json(res.at("p95_m")), float_from_json(res.at("inlier_fraction"))};
    part.point_count = p.at("point_count").get<std::uint32_t>();
    static const char* const primitives[] = {"PRIMITIVE_SUPERQUADRIC", "PRIMITIVE_PLANAR_PATCH"};
    part.primitive = static_cast<idl::PartPrimitive>(enum_from_json(p.at("primitive"), "primitive", primitives));
    part.seen_fraction = float_from_json(p.at("seen_fraction"));
    part.area_m2 = float_from_json(p.at("area_m2"));
    part.prior_mask = p.at("prior_mask").get<std::uint32_t>();
    r.parts.push_back(part);
  }
  // The value type has no part_count of its own (it is parts.size() on the wire): check it here.
  if (j.at("part_count").get<std::size_t>() != r.parts.size())
    throw std::runtime_error("part_count = " + j.at("part_count").dump() + " but " + std::to_string(r.parts.size()) +
                             " parts arrived");
  r.unexplained_point_count = j.at("unexplained_point_count").get<std::uint32_t>();
  r.unexplained_points_draco = bytes_from_json(j.at("unexplained_points_draco"));
  const json& inspection = j.at("inspection");
  r.inspection.inspection_id = inspection.at("inspection_id").get<std::uint64_t>();
  r.inspection.pass_count = inspection.at("pass_count").get<std::uint32_t>();
  r.inspection.final_model = inspection.at("final_model").get<bool>();
  r.inspection.coverage = float_from_json(inspection.at("coverage"));
  r.inspection.registration_rms_m = float_from_json(inspection.at("registration_rms_m"));
  r.inspection.seen_area_m2 = float_from_json(inspection.at("seen_area_m2"));
  r.inspection.vehicle_frame = pose_from_json(inspection.at("vehicle_frame"));
  return r;
}

inline idl::Alarm alarm_from_json(const json& j) {
  static const char* const levels[] = {"ALARM_INFO", "ALARM_WARNING", "ALARM_ALARM", "ALARM_CRITICAL"};
  idl::Alarm a;
  a.brick_id = j.at("brick_id").get<std::string>();
  a.sequence_number = j.at("sequence_number").get<std::uint64_t>();
  a.time_ns = j.at("time_ns").get<std::int64_t>();
  a.kind = j.at("kind").get<std::string>();
  a.level = static_cast<idl::AlarmLevel>(enum_from_json(j.at("level"), "level", levels));
  a.value = j.at("value").get<double>();
  a.unit = j.at("unit").get<std::string>();
  a.location = pose_from_json(j.at("location"));
  a.message = j.at("message").get<std::string>();
  return a;
}

inline idl::BrickHealth health_from_json(const json& j) {
  static const char* const states[] = {"MODULE_LOADED",  "MODULE_CONFIGURED", "MODULE_RUNNING",
                                       "MODULE_STOPPED", "MODULE_FAILED",     "MODULE_RESTARTING"};
  idl::BrickHealth h;
  h.brick_id = j.at("brick_id").get<std::string>();
  h.sequence_number = j.at("sequence_number").get<std::uint64_t>();
  h.time_ns = j.at("time_ns").get<std::int64_t>();
  for (const json& m : j.at("modules")) {
    idl::ModuleHealth module;
    module.name = m.at("name").get<std::string>();
    module.state = static_cast<idl::ModuleState>(enum_from_json(m.at("state"), "state", states));
    module.frames_in = m.at("frames_in").get<std::uint64_t>();
    module.frames_out = m.at("frames_out").get<std::uint64_t>();
    module.drops = m.at("drops").get<std::uint64_t>();
    module.errors = m.at("errors").get<std::uint64_t>();
    module.restarts = m.at("restarts").get<std::uint32_t>();
    module.latency_ms = float_from_json(m.at("latency_ms"));
    module.last_error = m.at("last_error").get<std::string>();
    h.modules.push_back(module);
  }
  return h;
}

inline idl::GeometryBlob blob_from_json(const json& j) {
  static const char* const kinds[] = {"GEOMETRY_POINT_CLOUD", "GEOMETRY_MESH"};
  idl::GeometryBlob b;
  b.brick_id = j.at("brick_id").get<std::string>();
  b.sequence_number = j.at("sequence_number").get<std::uint64_t>();
  b.scan_id = j.at("scan_id").get<std::uint64_t>();
  b.time_ns = j.at("time_ns").get<std::int64_t>();
  b.kind = static_cast<idl::GeometryKind>(enum_from_json(j.at("kind"), "kind", kinds));
  b.vertex_count = j.at("vertex_count").get<std::uint32_t>();
  b.face_count = j.at("face_count").get<std::uint32_t>();
  b.draco = bytes_from_json(j.at("draco"));
  return b;
}

}  // namespace sfc::interop_test
