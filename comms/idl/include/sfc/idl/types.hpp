// The report types a brick publishes, as plain C++ values.
//
// These mirror the @final IDL types in comms/idl/sfc_report.idl one to one (same fields, same
// order, same units; see docs/report-format.md) but own their memory with std::string and
// std::vector, so code that builds or reads reports never touches the generated C structs.
// Conversion to and from the wire types lives in c_conversion.hpp, the spool's byte encoding in
// byte_encoding.hpp.
//
//   sfc::idl::SuperquadricReport report;
//   report.brick_id = "ranger3d-01";
//   report.sequence_number = 42;
//   report.parts.push_back(part);          // part_count on the wire is parts.size()
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sfc::idl {

inline constexpr std::size_t kParameterCount = 15;

struct Pose {
  std::array<double, 3> position{0.0, 0.0, 0.0};           // metres
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};   // unit quaternion w, x, y, z
  bool operator==(const Pose&) const = default;
};

struct PassInfo {
  std::string vehicle_id;
  std::string pass_id;
  std::uint32_t pass_index = 0;
  float speed_m_per_s = 0.0F;
  bool operator==(const PassInfo&) const = default;
};

// value_i = origin[i] + code_i * step[i]; the true value is within step[i] / 2 of it.
struct ParameterQuantization {
  std::array<float, kParameterCount> origin{};
  std::array<float, kParameterCount> step{};
  bool operator==(const ParameterQuantization&) const = default;
};

// Radial distances of the part's points to its surface (metres) and the inlier share in [0, 1].
struct FitResidual {
  float mean_m = 0.0F;
  float median_m = 0.0F;
  float p95_m = 0.0F;
  float inlier_fraction = 0.0F;
  bool operator==(const FitResidual&) const = default;
};

// What a part's parameters describe (a planar patch is a box superquadric spanning a seen sheet).
// The underlying type is fixed, so a received out-of-range value is representable and
// validate() names it.
enum class PartPrimitive : std::int32_t { superquadric = 0, planar_patch = 1 };

struct SuperquadricPart {
  std::uint32_t label = 0;
  std::array<std::uint16_t, kParameterCount> codes{};
  FitResidual residual;
  std::uint32_t point_count = 0;
  PartPrimitive primitive = PartPrimitive::superquadric;
  float seen_fraction = 0.0F;   // share of the model surface with data near it, 0..1; 0: not measured
  float area_m2 = 0.0F;         // area of the measured surface
  std::uint32_t prior_mask = 0; // bit i: parameter i (Parameters::to_array order) came from a prior
  bool operator==(const SuperquadricPart&) const = default;
};

// The inspection a report belongs to and the quality of its model (all zero but the flags when
// the brick sends no model summary, as the per-image chain does).
struct InspectionInfo {
  std::uint64_t inspection_id = 0;   // 0: not part of an inspection
  std::uint32_t pass_count = 0;      // passes integrated into the model
  bool final_model = true;           // false: a progress report that a later one supersedes
  float coverage = 0.0F;             // seen share of the undercarriage's footprint, 0..1
  float registration_rms_m = 0.0F;   // point-to-plane RMS of the registration; 0 with one pass
  float seen_area_m2 = 0.0F;         // area of the integrated surface
  Pose vehicle_frame;                // the parts' frame in the brick's frame
  bool operator==(const InspectionInfo&) const = default;
};

struct SuperquadricReport {
  std::string brick_id;
  std::uint64_t sequence_number = 0;
  std::uint64_t scan_id = 0;
  std::int64_t time_ns = 0;   // nanoseconds since the Unix epoch
  PassInfo pass;
  Pose sensor_pose;
  ParameterQuantization quantization;
  std::vector<SuperquadricPart> parts;
  std::uint32_t unexplained_point_count = 0;
  std::vector<std::uint8_t> unexplained_points_draco;   // empty when no points are sent
  InspectionInfo inspection;
  bool operator==(const SuperquadricReport&) const = default;
};

enum class AlarmLevel : std::int32_t { info = 0, warning = 1, alarm = 2, critical = 3 };

struct Alarm {
  std::string brick_id;
  std::uint64_t sequence_number = 0;
  std::int64_t time_ns = 0;
  std::string kind;     // e.g. "radiation", "chemical", "anomaly"
  AlarmLevel level = AlarmLevel::info;
  double value = 0.0;
  std::string unit;     // e.g. "uSv/h"
  Pose location;
  std::string message;
  bool operator==(const Alarm&) const = default;
};

enum class ModuleState : std::int32_t {
  loaded = 0, configured = 1, running = 2, stopped = 3, failed = 4, restarting = 5
};

struct ModuleHealth {
  std::string name;
  ModuleState state = ModuleState::loaded;
  std::uint64_t frames_in = 0;
  std::uint64_t frames_out = 0;
  std::uint64_t drops = 0;
  std::uint64_t errors = 0;
  std::uint32_t restarts = 0;
  float latency_ms = 0.0F;
  std::string last_error;
  bool operator==(const ModuleHealth&) const = default;
};

struct BrickHealth {
  std::string brick_id;
  std::uint64_t sequence_number = 0;
  std::int64_t time_ns = 0;
  std::vector<ModuleHealth> modules;
  bool operator==(const BrickHealth&) const = default;
};

enum class GeometryKind : std::int32_t { point_cloud = 0, mesh = 1 };

struct GeometryBlob {
  std::string brick_id;
  std::uint64_t sequence_number = 0;
  std::uint64_t scan_id = 0;
  std::int64_t time_ns = 0;
  GeometryKind kind = GeometryKind::point_cloud;
  std::uint32_t vertex_count = 0;
  std::uint32_t face_count = 0;
  std::vector<std::uint8_t> draco;
  bool operator==(const GeometryBlob&) const = default;
};

const char* to_string(PartPrimitive primitive);   // "superquadric", "planar_patch"
const char* to_string(AlarmLevel level);
const char* to_string(ModuleState state);
const char* to_string(GeometryKind kind);

}  // namespace sfc::idl
