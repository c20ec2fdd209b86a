// Reports whose parts are real superquadrics (quantized with sfc_compress) and whose unexplained
// points are a real Draco blob, for tests of the subscriber side.
#pragma once

#include <cmath>

#include "sfc/compress/draco_codec.hpp"
#include "sfc/compress/parameter_quantization.hpp"
#include "sfc/idl/types.hpp"

namespace sfc::test {

// Four parts of an exhaust line: muffler, catalytic converter, two pipes (a1 a2 a3 e1 e2 phi theta
// psi tx ty tz kx ky k alpha).
inline std::vector<compress::ParameterVector> exhaust_parts() {
  return {{0.30, 0.15, 0.10, 0.3, 0.8, 0.0, 1.5708, 0.0, 0.0, 0.0, 0.30, 0.0, 0.0, 0.0, 0.0},
          {0.12, 0.08, 0.08, 0.5, 1.0, 0.0, 1.5708, 0.0, -0.6, 0.0, 0.30, 0.1, 0.0, 0.0, 0.0},
          {0.03, 0.03, 0.40, 0.2, 1.0, 0.0, 1.5708, 0.0, -1.1, 0.0, 0.30, 0.0, 0.0, 0.8, 0.0},
          {0.03, 0.03, 0.25, 0.2, 1.0, 0.0, 1.5708, 0.0, 0.6, 0.0, 0.30, 0.0, 0.0, 0.0, 0.0}};
}

inline std::vector<compress::Point> loose_points(std::size_t n) {
  std::vector<compress::Point> points;
  for (std::size_t i = 0; i < n; ++i) {
    const float t = static_cast<float>(i) / static_cast<float>(n);
    points.push_back({-1.0F + 2.0F * t, 0.4F * std::sin(20.0F * t), 0.45F});
  }
  return points;
}

// A report of `parts` (labels 1, 2, ...), quantized as a brick quantizes them.
inline idl::SuperquadricReport report_of_parts(const std::vector<compress::ParameterVector>& parts) {
  idl::SuperquadricReport r;
  r.brick_id = "ranger3d-01";
  const auto q = compress::quantize(parts);
  r.quantization.origin = q.table.origin;
  r.quantization.step = q.table.step;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    idl::SuperquadricPart part;
    part.label = static_cast<std::uint32_t>(p + 1);
    part.codes = q.codes[p];
    part.residual = {0.002F, 0.0015F, 0.006F, 0.95F};
    part.point_count = 1000;
    r.parts.push_back(part);
  }
  return r;
}

inline idl::SuperquadricReport superquadric_report(std::uint64_t sequence, std::size_t points = 200) {
  idl::SuperquadricReport r = report_of_parts(exhaust_parts());
  r.sequence_number = sequence;
  r.scan_id = sequence;
  r.time_ns = 1;
  if (points > 0) {
    r.unexplained_point_count = static_cast<std::uint32_t>(points);
    r.unexplained_points_draco = compress::encode_points(loose_points(points));
  }
  return r;
}

}  // namespace sfc::test
