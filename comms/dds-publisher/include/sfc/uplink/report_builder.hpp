// Frames in, report samples out: what the brick concluded, in the wire types of sfc_idl.
//
// Each builder takes the plain C payload structs of sfc/frames.h, so the uplink can be tested and
// reused without a host. Sequence numbers are left at 0: the uplink assigns them (from the spool for
// reports and alarms, so they never repeat across restarts).
//
//   sfc::uplink::FrameOrigin origin{.brick_id = "ranger3d-01", .scan_id = 7, .time_ns = t, .pose = pose};
//   sfc::idl::SuperquadricReport r = sfc::uplink::build_report(origin, parts, {}, unexplained,
//                                                              {set.details(), set.summary()});
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sfc/frames.h"
#include "sfc/idl/types.hpp"

namespace sfc::uplink {

// Where and when a frame was made: taken from the frame header.
struct FrameOrigin {
  std::string brick_id;
  std::uint64_t scan_id = 0;   // the frame_id: one acquisition (a range image, a count window), or one model
  std::int64_t time_ns = 0;
  sfc_pose pose{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0, 0.0}};
  std::uint64_t inspection_id = 0;     // ABI 1.2: 0 when the frame belongs to no inspection
  std::uint32_t pass_index = 0;
  std::uint32_t inspection_flags = 0;  // SFC_ENDS_PASS, SFC_ENDS_INSPECTION, SFC_PROVISIONAL
};

// What a superquadric set carries besides its parts (ABI 1.2 trailers): the per-part details
// (empty, or one per part) and the model summary (null when absent).
struct ModelTrailers {
  std::span<const sfc_part_detail> details;
  const sfc_model_summary* summary = nullptr;
};

// What the manifest says about the vehicle under the brick; frames do not carry it.
struct PassMetadata {
  std::string vehicle_id;
  float speed_m_per_s = 0.0F;
};

// Points of the scan that no fitted part accounts for, Draco-encoded.
struct UnexplainedPoints {
  std::uint32_t count = 0;
  std::vector<std::uint8_t> draco;
};

idl::Pose to_idl(const sfc_pose& pose);

// Quantizes the parts' parameters (fusion/compress: every value within step/2, the bound travels
// in the report) and copies their residual statistics and primitive; the inspection comes from
// the origin (a report is final_model unless the frame is SFC_PROVISIONAL), the parts' details
// and the model's coverage, registration and frame from the trailers (zeros where absent, as
// from the per-image chain). Throws std::invalid_argument when a parameter is not finite, a
// label is negative, a primitive unknown, or the details are not one per part.
idl::SuperquadricReport build_report(const FrameOrigin& origin, std::span<const sfc_superquadric_part> parts,
                                     const PassMetadata& pass, UnexplainedPoints unexplained,
                                     const ModelTrailers& trailers = {});

// The vertices of a labeled mesh whose label is not one of `parts` (segmentation noise, label -1, and
// parts too small to fit), at most `max_points` of them spread evenly over the whole set, encoded
// with Draco at `position_bits`. `xyz` holds 3 floats per vertex, `labels` one per vertex.
UnexplainedPoints unexplained_points(std::span<const float> xyz, std::span<const std::int32_t> labels,
                                     std::span<const sfc_superquadric_part> parts, std::uint32_t max_points,
                                     int position_bits);

idl::Alarm build_alarm(const FrameOrigin& origin, const sfc_alarm& alarm);

// Host module states ("created", "running", "restarting", "failed", "stopped") map onto the IDL
// enum; latency is the mean process() time in milliseconds.
idl::BrickHealth build_health(const FrameOrigin& origin, std::span<const sfc_module_health> modules);

// A Draco mesh (faces non-empty) or point cloud (faces empty) of the scan, for a collection point
// that wants the geometry itself. `faces` holds 3 indices per triangle.
idl::GeometryBlob build_geometry(const FrameOrigin& origin, std::span<const float> xyz,
                                 std::span<const std::uint32_t> faces, int position_bits);

}  // namespace sfc::uplink
