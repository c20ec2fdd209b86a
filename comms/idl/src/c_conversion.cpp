#include "sfc/idl/c_conversion.hpp"

#include <algorithm>
#include <cstring>
#include <sstream>

#include "sfc/idl/validation.hpp"

namespace sfc::idl {
namespace {

// The C API takes char* / uint8_t* but only reads a sample on write, so borrowing is safe.
char* borrow(const std::string& s) { return const_cast<char*>(s.c_str()); }

dds_sequence_octet borrow(const std::vector<std::uint8_t>& bytes) {
  dds_sequence_octet seq{};
  seq._length = seq._maximum = static_cast<std::uint32_t>(bytes.size());
  seq._buffer = const_cast<std::uint8_t*>(bytes.data());
  seq._release = false;
  return seq;
}

std::string copy(const char* s) { return s != nullptr ? std::string(s) : std::string(); }

// Copies into existing storage: assign() keeps the capacity a reused value already has.
void copy_into(const char* s, std::string& into) {
  if (s != nullptr) into.assign(s);
  else into.clear();
}

void copy_into(const dds_sequence_octet& seq, std::vector<std::uint8_t>& into) {
  if (seq._length == 0 || seq._buffer == nullptr) into.clear();
  else into.assign(seq._buffer, seq._buffer + seq._length);
}

sfc_report_Pose to_wire(const Pose& p) {
  sfc_report_Pose w{};
  std::copy(p.position.begin(), p.position.end(), w.position);
  std::copy(p.orientation.begin(), p.orientation.end(), w.orientation);
  return w;
}

Pose from_wire_pose(const sfc_report_Pose& w) {
  Pose p;
  std::copy(w.position, w.position + 3, p.position.begin());
  std::copy(w.orientation, w.orientation + 4, p.orientation.begin());
  return p;
}

// The value a received C enum field holds. A foreign publisher may send any 32-bit value, and
// loading an out-of-range value through the enum type is undefined: read its bytes instead.
template <class CEnum>
std::int64_t raw_enum(const CEnum& field) {
  std::int32_t raw;
  static_assert(sizeof raw == sizeof field, "the IDL enums are 32 bits on the wire and in C");
  std::memcpy(&raw, &field, sizeof raw);
  return raw;
}

std::string describe(const char* brick_id, std::uint64_t seq);

// The sample is named (brick_id, sequence number) only when the value is out of range: this runs
// on every received sample.
template <class Enum>
Enum checked_enum(std::int64_t raw, std::int64_t max, const char* type_name, const char* field,
                  const char* brick_id, std::uint64_t seq) {
  if (raw < 0 || raw > max) {
    std::ostringstream msg;
    msg << type_name << " " << describe(brick_id, seq) << ": " << field << " = " << raw
        << ". Violated constraint: 0 <= " << field << " <= " << max;
    throw MalformedSample(msg.str());
  }
  return static_cast<Enum>(raw);
}

std::string describe(const char* brick_id, std::uint64_t seq) {
  return "'" + copy(brick_id) + "' #" + std::to_string(seq);
}

}  // namespace

const sfc_report_SuperquadricReport* WireSample<SuperquadricReport>::assign(const SuperquadricReport& v) {
  parts_.resize(v.parts.size());   // keeps its capacity from earlier samples
  for (std::size_t i = 0; i < v.parts.size(); ++i) {
    const auto& p = v.parts[i];
    auto& w = parts_[i];
    w.label = p.label;
    std::copy(p.codes.begin(), p.codes.end(), w.codes);
    w.residual = {p.residual.mean_m, p.residual.median_m, p.residual.p95_m, p.residual.inlier_fraction};
    w.point_count = p.point_count;
    w.primitive = static_cast<sfc_report_PartPrimitive>(p.primitive);
    w.seen_fraction = p.seen_fraction;
    w.area_m2 = p.area_m2;
    w.prior_mask = p.prior_mask;
  }
  wire_.brick_id = borrow(v.brick_id);
  wire_.sequence_number = v.sequence_number;
  wire_.scan_id = v.scan_id;
  wire_.time_ns = v.time_ns;
  wire_.pass.vehicle_id = borrow(v.pass.vehicle_id);
  wire_.pass.pass_id = borrow(v.pass.pass_id);
  wire_.pass.pass_index = v.pass.pass_index;
  wire_.pass.speed_m_per_s = v.pass.speed_m_per_s;
  wire_.sensor_pose = to_wire(v.sensor_pose);
  std::copy(v.quantization.origin.begin(), v.quantization.origin.end(), wire_.quantization.origin);
  std::copy(v.quantization.step.begin(), v.quantization.step.end(), wire_.quantization.step);
  wire_.part_count = static_cast<std::uint32_t>(parts_.size());
  wire_.parts._length = wire_.parts._maximum = static_cast<std::uint32_t>(parts_.size());
  wire_.parts._buffer = parts_.data();
  wire_.parts._release = false;
  wire_.unexplained_point_count = v.unexplained_point_count;
  wire_.unexplained_points_draco = borrow(v.unexplained_points_draco);
  wire_.inspection.inspection_id = v.inspection.inspection_id;
  wire_.inspection.pass_count = v.inspection.pass_count;
  wire_.inspection.final_model = v.inspection.final_model;
  wire_.inspection.coverage = v.inspection.coverage;
  wire_.inspection.registration_rms_m = v.inspection.registration_rms_m;
  wire_.inspection.seen_area_m2 = v.inspection.seen_area_m2;
  wire_.inspection.vehicle_frame = to_wire(v.inspection.vehicle_frame);
  return &wire_;
}

const sfc_report_Alarm* WireSample<Alarm>::assign(const Alarm& v) {
  wire_.brick_id = borrow(v.brick_id);
  wire_.sequence_number = v.sequence_number;
  wire_.time_ns = v.time_ns;
  wire_.kind = borrow(v.kind);
  wire_.level = static_cast<sfc_report_AlarmLevel>(v.level);
  wire_.value = v.value;
  wire_.unit = borrow(v.unit);
  wire_.location = to_wire(v.location);
  wire_.message = borrow(v.message);
  return &wire_;
}

const sfc_report_BrickHealth* WireSample<BrickHealth>::assign(const BrickHealth& v) {
  modules_.resize(v.modules.size());
  for (std::size_t i = 0; i < v.modules.size(); ++i) {
    const auto& m = v.modules[i];
    auto& w = modules_[i];
    w.name = borrow(m.name);
    w.state = static_cast<sfc_report_ModuleState>(m.state);
    w.frames_in = m.frames_in;
    w.frames_out = m.frames_out;
    w.drops = m.drops;
    w.errors = m.errors;
    w.restarts = m.restarts;
    w.latency_ms = m.latency_ms;
    w.last_error = borrow(m.last_error);
  }
  wire_.brick_id = borrow(v.brick_id);
  wire_.sequence_number = v.sequence_number;
  wire_.time_ns = v.time_ns;
  wire_.modules._length = wire_.modules._maximum = static_cast<std::uint32_t>(modules_.size());
  wire_.modules._buffer = modules_.data();
  wire_.modules._release = false;
  return &wire_;
}

const sfc_report_GeometryBlob* WireSample<GeometryBlob>::assign(const GeometryBlob& v) {
  wire_.brick_id = borrow(v.brick_id);
  wire_.sequence_number = v.sequence_number;
  wire_.scan_id = v.scan_id;
  wire_.time_ns = v.time_ns;
  wire_.kind = static_cast<sfc_report_GeometryKind>(v.kind);
  wire_.vertex_count = v.vertex_count;
  wire_.face_count = v.face_count;
  wire_.draco = borrow(v.draco);
  return &wire_;
}

void copy_from_wire(const sfc_report_SuperquadricReport& w, SuperquadricReport& v) {
  copy_into(w.brick_id, v.brick_id);
  v.sequence_number = w.sequence_number;
  v.scan_id = w.scan_id;
  v.time_ns = w.time_ns;
  copy_into(w.pass.vehicle_id, v.pass.vehicle_id);
  copy_into(w.pass.pass_id, v.pass.pass_id);
  v.pass.pass_index = w.pass.pass_index;
  v.pass.speed_m_per_s = w.pass.speed_m_per_s;
  v.sensor_pose = from_wire_pose(w.sensor_pose);
  std::copy(w.quantization.origin, w.quantization.origin + kParameterCount, v.quantization.origin.begin());
  std::copy(w.quantization.step, w.quantization.step + kParameterCount, v.quantization.step.begin());
  v.parts.resize(w.parts._buffer != nullptr ? w.parts._length : 0);
  for (std::size_t i = 0; i < v.parts.size(); ++i) {
    const auto& wp = w.parts._buffer[i];
    auto& p = v.parts[i];
    p.label = wp.label;
    std::copy(wp.codes, wp.codes + kParameterCount, p.codes.begin());
    p.residual = {wp.residual.mean_m, wp.residual.median_m, wp.residual.p95_m, wp.residual.inlier_fraction};
    p.point_count = wp.point_count;
    // Any 32-bit value may arrive; the enum's fixed underlying type holds it and validate() names it.
    p.primitive = static_cast<PartPrimitive>(raw_enum(wp.primitive));
    p.seen_fraction = wp.seen_fraction;
    p.area_m2 = wp.area_m2;
    p.prior_mask = wp.prior_mask;
  }
  v.unexplained_point_count = w.unexplained_point_count;
  copy_into(w.unexplained_points_draco, v.unexplained_points_draco);
  const auto& wi = w.inspection;
  v.inspection.inspection_id = wi.inspection_id;
  v.inspection.pass_count = wi.pass_count;
  // Read as a byte: a C writer may have stored any value in the bool.
  std::uint8_t final_model;
  static_assert(sizeof final_model == sizeof wi.final_model, "IDL boolean is one byte");
  std::memcpy(&final_model, &wi.final_model, 1);
  v.inspection.final_model = final_model != 0;
  v.inspection.coverage = wi.coverage;
  v.inspection.registration_rms_m = wi.registration_rms_m;
  v.inspection.seen_area_m2 = wi.seen_area_m2;
  v.inspection.vehicle_frame = from_wire_pose(wi.vehicle_frame);
}

void from_wire(const sfc_report_SuperquadricReport& w, SuperquadricReport& v) {
  if (w.part_count != w.parts._length) {
    std::ostringstream msg;
    msg << "SuperquadricReport " << describe(w.brick_id, w.sequence_number) << ": part_count = "
        << w.part_count << " but the sample carries " << w.parts._length
        << " parts. Violated constraint: part_count == length(parts)";
    throw MalformedSample(msg.str());
  }
  copy_from_wire(w, v);
  validate(v);
}

void from_wire(const sfc_report_Alarm& w, Alarm& v) {
  copy_into(w.brick_id, v.brick_id);
  v.sequence_number = w.sequence_number;
  v.time_ns = w.time_ns;
  copy_into(w.kind, v.kind);
  v.level = checked_enum<AlarmLevel>(raw_enum(w.level), 3, "Alarm", "level", w.brick_id, w.sequence_number);
  v.value = w.value;
  copy_into(w.unit, v.unit);
  v.location = from_wire_pose(w.location);
  copy_into(w.message, v.message);
  validate(v);
}

void from_wire(const sfc_report_BrickHealth& w, BrickHealth& v) {
  copy_into(w.brick_id, v.brick_id);
  v.sequence_number = w.sequence_number;
  v.time_ns = w.time_ns;
  v.modules.resize(w.modules._length);
  for (std::uint32_t i = 0; i < w.modules._length; ++i) {
    const auto& wm = w.modules._buffer[i];
    auto& m = v.modules[i];
    copy_into(wm.name, m.name);
    const std::int64_t state = raw_enum(wm.state);
    if (state < 0 || state > 5) {   // the indexed field name is spelt out only for the error
      const std::string field = "modules[" + std::to_string(i) + "].state";
      checked_enum<ModuleState>(state, 5, "BrickHealth", field.c_str(), w.brick_id, w.sequence_number);
    }
    m.state = static_cast<ModuleState>(state);
    m.frames_in = wm.frames_in;
    m.frames_out = wm.frames_out;
    m.drops = wm.drops;
    m.errors = wm.errors;
    m.restarts = wm.restarts;
    m.latency_ms = wm.latency_ms;
    copy_into(wm.last_error, m.last_error);
  }
  validate(v);
}

void from_wire(const sfc_report_GeometryBlob& w, GeometryBlob& v) {
  copy_into(w.brick_id, v.brick_id);
  v.sequence_number = w.sequence_number;
  v.scan_id = w.scan_id;
  v.time_ns = w.time_ns;
  v.kind = checked_enum<GeometryKind>(raw_enum(w.kind), 1, "GeometryBlob", "kind", w.brick_id,
                                      w.sequence_number);
  v.vertex_count = w.vertex_count;
  v.face_count = w.face_count;
  copy_into(w.draco, v.draco);
  validate(v);
}

SuperquadricReport from_wire(const sfc_report_SuperquadricReport& w) {
  SuperquadricReport v;
  from_wire(w, v);
  return v;
}

Alarm from_wire(const sfc_report_Alarm& w) {
  Alarm v;
  from_wire(w, v);
  return v;
}

BrickHealth from_wire(const sfc_report_BrickHealth& w) {
  BrickHealth v;
  from_wire(w, v);
  return v;
}

GeometryBlob from_wire(const sfc_report_GeometryBlob& w) {
  GeometryBlob v;
  from_wire(w, v);
  return v;
}

const char* to_string(PartPrimitive primitive) {
  switch (primitive) {
    case PartPrimitive::superquadric: return "superquadric";
    case PartPrimitive::planar_patch: return "planar_patch";
  }
  return "unknown";
}

const char* to_string(AlarmLevel level) {
  switch (level) {
    case AlarmLevel::info: return "info";
    case AlarmLevel::warning: return "warning";
    case AlarmLevel::alarm: return "alarm";
    case AlarmLevel::critical: return "critical";
  }
  return "unknown";
}

const char* to_string(ModuleState state) {
  switch (state) {
    case ModuleState::loaded: return "loaded";
    case ModuleState::configured: return "configured";
    case ModuleState::running: return "running";
    case ModuleState::stopped: return "stopped";
    case ModuleState::failed: return "failed";
    case ModuleState::restarting: return "restarting";
  }
  return "unknown";
}

const char* to_string(GeometryKind kind) {
  switch (kind) {
    case GeometryKind::point_cloud: return "point_cloud";
    case GeometryKind::mesh: return "mesh";
  }
  return "unknown";
}

}  // namespace sfc::idl
