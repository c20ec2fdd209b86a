// Fitting every part of a labeled point set: one superquadric per label, labels fitted in
// parallel on std::threads, labels with too few points dropped (and reported as dropped).
//
//   sfc::superquadric::MultiPartOptions options;
//   options.min_points = 200;
//   auto parts = sfc::superquadric::fit_parts(points, labels, options);
//   for (const auto& part : parts.fitted) report(part.label, part.fit.parameters, part.fit.residual);
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "sfc/superquadric/fit.hpp"

namespace sfc::superquadric {

struct MultiPartOptions {
  FitOptions fit;
  std::size_t min_points = 50;  ///< labels with fewer points are dropped (at least 11 are needed anyway)
  int threads = 0;              ///< 0: std::thread::hardware_concurrency()
};

struct PartFit {
  int label = 0;
  FitResult fit;
};

struct DroppedPart {
  int label = 0;
  std::size_t point_count = 0;
  std::string reason;  ///< "fewer than min_points" or the FitError message
};

struct MultiPartResult {
  std::vector<PartFit> fitted;        ///< ascending label
  std::vector<DroppedPart> dropped;   ///< ascending label
  double milliseconds = 0;            ///< wall time of the whole set
};

/// Throws FitError when points and labels differ in length or the options are invalid.
MultiPartResult fit_parts(std::span<const Eigen::Vector3d> points, std::span<const int> labels,
                          const MultiPartOptions& options = {});

}  // namespace sfc::superquadric
