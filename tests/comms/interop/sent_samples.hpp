// What the Cyclone side of the interoperability test publishes: every field set to a value that
// would show a mistake (a uint64 beyond double's 53 bits, negative times, UTF-8 text, floats that
// are not short decimals), real Draco blobs of several sizes (a few hundred bytes, and more than a
// UDP datagram so that RTPS fragments them), and an empty blob.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sample_reports.hpp"
#include "sfc/compress/draco_codec.hpp"
#include "sfc/compress/parameter_quantization.hpp"
#include "sfc/idl/types.hpp"

namespace sfc::interop_test {

// Points spread through a 2 x 1.5 x 0.4 m box by a fixed linear congruential generator, so the
// blob is the same on every run.
inline std::vector<compress::Point> box_points(std::size_t n, std::uint32_t seed) {
  std::vector<compress::Point> points;
  points.reserve(n);
  std::uint32_t s = seed;
  auto next = [&s] {
    s = s * 1664525U + 1013904223U;
    return static_cast<float>(s >> 8) / static_cast<float>(1U << 24);
  };
  for (std::size_t i = 0; i < n; ++i) points.push_back({2.0F * next() - 1.0F, 1.5F * next() - 0.75F, 0.4F * next()});
  return points;
}

// A height-field triangle mesh of nx x ny vertices, two triangles per grid cell.
inline compress::TriangleMesh grid_mesh(std::uint32_t nx, std::uint32_t ny) {
  compress::TriangleMesh mesh;
  for (std::uint32_t y = 0; y < ny; ++y)
    for (std::uint32_t x = 0; x < nx; ++x)
      mesh.vertices.push_back({0.02F * static_cast<float>(x), 0.02F * static_cast<float>(y),
                               0.05F * static_cast<float>((x * 7 + y * 3) % 11)});
  for (std::uint32_t y = 0; y + 1 < ny; ++y)
    for (std::uint32_t x = 0; x + 1 < nx; ++x) {
      const std::uint32_t i = y * nx + x;
      mesh.faces.push_back({i, i + 1, i + nx});
      mesh.faces.push_back({i + 1, i + nx + 1, i + nx});
    }
  return mesh;
}

// Replaces a report's parts by `count` real superquadrics (boxes to cylinders along a muffler's
// length, some tapered or bent), quantized as a brick does, so a station can draw them.
inline void set_real_parts(idl::SuperquadricReport& r, std::size_t count) {
  std::vector<compress::ParameterVector> values;
  for (std::size_t p = 0; p < count; ++p) {
    const double k = static_cast<double>(p);
    //                    a1   a2           a3     e1         e2   phi  theta      psi  x            y    z     kx   ky  bend k      alpha
    values.push_back({0.30, 0.10 + 0.02 * k, 0.08, 0.2 + 0.25 * k, 1.0, 0.1, 1.5707963, 0.0, -1.0 + 0.7 * k, 0.2, 0.35,
                      0.1 * k, 0.0, 0.4 * (p % 2), 0.3});
  }
  const compress::QuantizedParameters q = compress::quantize(values);
  r.quantization.origin = q.table.origin;
  r.quantization.step = q.table.step;
  for (std::size_t p = 0; p < r.parts.size() && p < count; ++p) r.parts[p].codes = q.codes[p];
  r.parts.resize(std::min(r.parts.size(), count));
}

// About 2 MB of Draco points (the size a brick's large-samples config is sized for): hundreds of
// RTPS fragments, more than a default socket receive buffer holds.
inline idl::GeometryBlob large_blob() {
  idl::GeometryBlob b = test::sample_blob(3);
  b.kind = idl::GeometryKind::point_cloud;
  b.vertex_count = 700000;
  b.face_count = 0;
  b.draco = compress::encode_points(box_points(b.vertex_count, 4), {.position_bits = 16});
  return b;
}

struct SentSamples {
  // Reports in "operator"; `hidden` goes to "archive", which the Fast DDS reader does not read.
  std::vector<idl::SuperquadricReport> reports;
  idl::SuperquadricReport hidden;
  std::vector<idl::Alarm> alarms;         // "nuclear-experts"
  std::vector<idl::BrickHealth> health;   // "operator"
  std::vector<idl::GeometryBlob> blobs;   // "operator"
  std::size_t count() const { return reports.size() + alarms.size() + health.size() + blobs.size(); }
};

inline SentSamples sent_samples() {
  SentSamples s;

  idl::SuperquadricReport small = test::sample_report(1);
  set_real_parts(small, 4);
  small.time_ns = -1'234'567'890'123LL;   // before the epoch: the sign must survive
  small.pass.speed_m_per_s = 0.1F;          // not exact in binary
  small.sensor_pose.orientation = {0.5, 0.5, -0.5, 0.5};
  small.unexplained_point_count = 300;
  small.unexplained_points_draco = compress::encode_points(box_points(300, 1));
  small.inspection.final_model = true;             // a final model: the flag set...
  small.inspection.coverage = 0.1F;                // ...and floats that are not short decimals
  small.inspection.registration_rms_m = 0.0013F;
  small.parts[1].seen_fraction = 0.3F;
  s.reports.push_back(small);

  idl::SuperquadricReport none = test::sample_report(2, 1);
  set_real_parts(none, 1);
  none.unexplained_point_count = 0;         // no points: an empty sequence<octet>
  none.unexplained_points_draco.clear();
  none.pass = {"", "", 0, 0.0F};
  none.inspection = {};                             // no inspection: the per-image chain's report
  none.parts[0] = {none.parts[0].label, none.parts[0].codes, none.parts[0].residual, none.parts[0].point_count};
  s.reports.push_back(none);

  // Another brick, long running: a sequence number double cannot hold, and 20,000 points (tens of
  // KB, several RTPS fragments).
  idl::SuperquadricReport large = test::sample_report(9'007'199'254'740'993ULL, 7, "ranger3d-02");
  set_real_parts(large, 7);
  large.scan_id = 18'446'744'073'709'551'615ULL;
  large.unexplained_point_count = 20000;
  large.unexplained_points_draco = compress::encode_points(box_points(20000, 2), {.position_bits = 11});
  large.inspection.inspection_id = 18'446'744'073'709'551'557ULL;   // the largest 64-bit prime
  large.inspection.final_model = false;             // a progress report after a pass
  large.inspection.pass_count = 2;
  s.reports.push_back(large);

  s.hidden = test::sample_report(100, 2);

  idl::Alarm alarm = test::sample_alarm(1);
  alarm.message = "dose rate 12.5 µSv/h above threshold 5 µSv/h (Cs-137?)";
  alarm.location.orientation = {0.0, 0.0, 0.0, 1.0};
  s.alarms.push_back(alarm);
  idl::Alarm critical = test::sample_alarm(2);
  critical.level = idl::AlarmLevel::critical;
  critical.value = -0.000123456789012345;
  critical.kind = "chemical";
  critical.unit = "ppm";
  critical.message.clear();
  s.alarms.push_back(critical);

  s.health.push_back(test::sample_health(1));

  const compress::TriangleMesh mesh = grid_mesh(40, 30);
  idl::GeometryBlob mesh_blob = test::sample_blob(1);
  mesh_blob.kind = idl::GeometryKind::mesh;
  mesh_blob.vertex_count = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh_blob.face_count = static_cast<std::uint32_t>(mesh.faces.size());
  mesh_blob.draco = compress::encode_mesh(mesh);
  s.blobs.push_back(mesh_blob);

  // About 150 KB: well past one UDP datagram and Cyclone's default fragment size.
  idl::GeometryBlob cloud_blob = test::sample_blob(2);
  cloud_blob.kind = idl::GeometryKind::point_cloud;
  cloud_blob.vertex_count = 60000;
  cloud_blob.face_count = 0;
  cloud_blob.draco = compress::encode_points(box_points(60000, 3));
  s.blobs.push_back(cloud_blob);
  s.blobs.push_back(large_blob());
  return s;
}

}  // namespace sfc::interop_test
