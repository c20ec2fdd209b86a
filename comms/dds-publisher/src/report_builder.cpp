#include "sfc/uplink/report_builder.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <unordered_set>

#include "sfc/compress/draco_codec.hpp"
#include "sfc/compress/parameter_quantization.hpp"

namespace sfc::uplink {
namespace {

std::string bounded(const char* text, std::size_t capacity) { return {text, strnlen(text, capacity)}; }

idl::ModuleState module_state(const std::string& state) {
  if (state == "created") return idl::ModuleState::configured;
  if (state == "starting" || state == "restarting") return idl::ModuleState::restarting;
  if (state == "running" || state == "stalled") return idl::ModuleState::running;  // stalled: still in a call
  if (state == "failed") return idl::ModuleState::failed;
  if (state == "stopped") return idl::ModuleState::stopped;
  return idl::ModuleState::loaded;
}

std::span<const compress::Point> as_points(std::span<const float> xyz) {
  return {reinterpret_cast<const compress::Point*>(xyz.data()), xyz.size() / 3};
}

}  // namespace

idl::Pose to_idl(const sfc_pose& pose) {
  idl::Pose p;
  std::copy(std::begin(pose.position), std::end(pose.position), p.position.begin());
  std::copy(std::begin(pose.orientation), std::end(pose.orientation), p.orientation.begin());
  return p;
}

idl::SuperquadricReport build_report(const FrameOrigin& origin, std::span<const sfc_superquadric_part> parts,
                                     const PassMetadata& pass, UnexplainedPoints unexplained,
                                     const ModelTrailers& trailers) {
  idl::SuperquadricReport r;
  r.brick_id = origin.brick_id;
  r.scan_id = origin.scan_id;
  r.time_ns = origin.time_ns;
  r.pass.vehicle_id = pass.vehicle_id;
  r.pass.pass_index = origin.pass_index;
  r.pass.speed_m_per_s = pass.speed_m_per_s;
  r.sensor_pose = to_idl(origin.pose);
  if (!trailers.details.empty() && trailers.details.size() != parts.size())
    throw std::invalid_argument(std::to_string(trailers.details.size()) + " part details for " +
                                std::to_string(parts.size()) + " parts; a set carries one detail per part or none");

  std::vector<compress::ParameterVector> values(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].label < 0)
      throw std::invalid_argument("part " + std::to_string(i) + " has label " + std::to_string(parts[i].label) +
                                  "; a fitted part's label is >= 0");
    std::copy(std::begin(parts[i].params), std::end(parts[i].params), values[i].begin());
  }
  const compress::QuantizedParameters q = compress::quantize(values);
  r.quantization.origin = q.table.origin;
  r.quantization.step = q.table.step;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    idl::SuperquadricPart part;
    part.label = static_cast<std::uint32_t>(parts[i].label);
    part.codes = q.codes[i];
    part.point_count = parts[i].point_count;
    part.residual = {static_cast<float>(parts[i].residual_mean), static_cast<float>(parts[i].residual_median),
                     static_cast<float>(parts[i].residual_p95),
                     static_cast<float>(std::clamp(parts[i].inlier_fraction, 0.0, 1.0))};
    switch (parts[i].primitive) {
      case SFC_PRIMITIVE_SUPERQUADRIC: part.primitive = idl::PartPrimitive::superquadric; break;
      case SFC_PRIMITIVE_PLANAR_PATCH: part.primitive = idl::PartPrimitive::planar_patch; break;
      default:
        throw std::invalid_argument("part " + std::to_string(i) + " (label " + std::to_string(parts[i].label) +
                                    ") has primitive " + std::to_string(parts[i].primitive) +
                                    "; valid: 0 (SFC_PRIMITIVE_SUPERQUADRIC) or 1 (SFC_PRIMITIVE_PLANAR_PATCH)");
    }
    if (!trailers.details.empty()) {
      const sfc_part_detail& d = trailers.details[i];
      // Out of range or not finite: refused by validation, which names the field.
      part.seen_fraction = static_cast<float>(d.seen_fraction);
      part.area_m2 = static_cast<float>(d.area_m2);
      part.prior_mask = d.prior_mask;
    }
    r.parts.push_back(part);
  }
  r.unexplained_point_count = unexplained.count;
  r.unexplained_points_draco = std::move(unexplained.draco);
  r.inspection.inspection_id = origin.inspection_id;
  r.inspection.final_model = (origin.inspection_flags & SFC_PROVISIONAL) == 0;
  if (const sfc_model_summary* s = trailers.summary) {
    r.inspection.pass_count = s->passes;
    r.inspection.coverage = static_cast<float>(s->coverage);
    r.inspection.registration_rms_m = static_cast<float>(s->registration_rms);
    r.inspection.seen_area_m2 = static_cast<float>(s->seen_area_m2);
    r.inspection.vehicle_frame = to_idl(s->vehicle_frame);
  }
  return r;
}

UnexplainedPoints unexplained_points(std::span<const float> xyz, std::span<const std::int32_t> labels,
                                     std::span<const sfc_superquadric_part> parts, std::uint32_t max_points,
                                     int position_bits) {
  std::unordered_set<std::int32_t> explained;
  for (const auto& p : parts) explained.insert(p.label);
  const std::size_t n = std::min(xyz.size() / 3, labels.size());
  std::vector<std::size_t> picked;
  for (std::size_t i = 0; i < n; ++i)
    if (!explained.contains(labels[i])) picked.push_back(i);
  // Evenly spaced over the vertex order, which follows the scan: the subset covers the whole scan.
  const std::size_t keep = std::min<std::size_t>(picked.size(), max_points);
  std::vector<compress::Point> points(keep);
  for (std::size_t k = 0; k < keep; ++k) {
    const std::size_t i = picked[k * picked.size() / keep];
    points[k] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  }
  UnexplainedPoints out;
  if (points.empty()) return out;
  out.count = static_cast<std::uint32_t>(points.size());
  out.draco = compress::encode_points(points, {.position_bits = position_bits});
  return out;
}

idl::Alarm build_alarm(const FrameOrigin& origin, const sfc_alarm& alarm) {
  idl::Alarm a;
  a.brick_id = origin.brick_id;
  a.time_ns = origin.time_ns;
  a.kind = bounded(alarm.kind, sizeof alarm.kind);
  if (alarm.level < SFC_ALARM_INFO || alarm.level > SFC_ALARM_CRITICAL)
    throw std::invalid_argument("alarm level " + std::to_string(alarm.level) + " is not 0 (info) .. 3 (critical)");
  a.level = static_cast<idl::AlarmLevel>(alarm.level);
  a.value = alarm.value;
  a.unit = bounded(alarm.unit, sizeof alarm.unit);
  a.location = to_idl(alarm.location);
  a.message = bounded(alarm.message, sizeof alarm.message);
  return a;
}

idl::BrickHealth build_health(const FrameOrigin& origin, std::span<const sfc_module_health> modules) {
  idl::BrickHealth h;
  h.brick_id = origin.brick_id;
  h.time_ns = origin.time_ns;
  for (const auto& m : modules) {
    idl::ModuleHealth mh;
    mh.name = bounded(m.module, sizeof m.module);
    mh.state = module_state(bounded(m.state, sizeof m.state));
    mh.frames_in = m.frames_in;
    mh.frames_out = m.frames_out;
    mh.drops = m.drops;
    mh.errors = m.errors;
    mh.restarts = static_cast<std::uint32_t>(std::min<std::uint64_t>(m.restarts, UINT32_MAX));
    mh.latency_ms = static_cast<float>(std::max(0.0, m.latency_mean_us) / 1000.0);
    mh.last_error = bounded(m.last_error, sizeof m.last_error);
    h.modules.push_back(std::move(mh));
  }
  return h;
}

idl::GeometryBlob build_geometry(const FrameOrigin& origin, std::span<const float> xyz,
                                 std::span<const std::uint32_t> faces, int position_bits) {
  idl::GeometryBlob b;
  b.brick_id = origin.brick_id;
  b.scan_id = origin.scan_id;
  b.time_ns = origin.time_ns;
  const auto points = as_points(xyz);
  b.vertex_count = static_cast<std::uint32_t>(points.size());
  const compress::DracoOptions options{.position_bits = position_bits};
  if (faces.empty()) {
    b.kind = idl::GeometryKind::point_cloud;
    b.draco = compress::encode_points(points, options);
  } else {
    compress::TriangleMesh mesh;
    mesh.vertices.assign(points.begin(), points.end());
    mesh.faces.resize(faces.size() / 3);
    std::memcpy(mesh.faces.data(), faces.data(), mesh.faces.size() * sizeof(compress::Triangle));
    b.kind = idl::GeometryKind::mesh;
    b.face_count = static_cast<std::uint32_t>(mesh.faces.size());
    b.draco = compress::encode_mesh(mesh, options);
  }
  return b;
}

}  // namespace sfc::uplink
