// Residual statistics of a fitted superquadric: how far the points lie from its surface.
//
//   auto stats = sfc::superquadric::residual_statistics(part, points);
//   std::printf("median %g  p95 %g\n", stats.median, stats.p95);
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "sfc/superquadric/model.hpp"

namespace sfc::superquadric {

struct ResidualStatistics {
  std::size_t count = 0;
  double mean = 0, median = 0, p95 = 0, rms = 0, max = 0;  ///< radial distances (eq. 6)
};

ResidualStatistics residual_statistics(const Parameters& params, std::span<const Eigen::Vector3d> points);

/// The same statistics of distances measured some other way (their absolute values are taken).
ResidualStatistics distance_statistics(std::vector<double> distances);

}  // namespace sfc::superquadric
