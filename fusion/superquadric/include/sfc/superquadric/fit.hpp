// Recovering one superquadric from the points of one segmented part (seed paper §2.2.3).
//
// The fitter initialises from the part's principal axes (PCA / oriented box), trying each axis as
// the superquadric's z axis, runs a few Levenberg-Marquardt iterations from each start on a small
// subsample, keeps the best, and refines it on the (subsampled) cloud. An EM outlier model
// (Gaussian residuals on the surface plus a uniform background over the part's box) reweights the
// points at every iteration, so glints and inter-reflections lose their pull; with a viewpoint the
// line of sight to each point must stay outside the model (free space), which fixes the far side of
// one-sided scans. Bounds: 0.1 <= e1, e2 <= 1.9, -1 <= kx, ky <= 1, sizes and bending kept within
// the part's scale.
//
//   sfc::superquadric::FitOptions options;
//   options.deformation = sfc::superquadric::Deformation::kAll;
//   options.on_iteration = [](const sfc::superquadric::IterationReport& it) {
//     std::printf("%d %g\n", it.iteration, it.cost);   // the seed's Figure 8 sequence
//     return true;                                       // false stops the fit
//   };
//   auto fit = sfc::superquadric::fit_superquadric(points, options);  // throws FitError on bad input
//   use(fit.parameters, fit.residual.median);
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sfc/superquadric/cost.hpp"
#include "sfc/superquadric/model.hpp"
#include "sfc/superquadric/statistics.hpp"

namespace sfc::superquadric {

/// Input or options a caller can get wrong; the message says what, where and what is valid.
class FitError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

enum class Solver {
  kLevenbergMarquardt,  ///< default: projected LM on the residuals, exact Jacobians
  kNloptLbfgs,          ///< NLopt's bounded L-BFGS on the same cost (comparison / fallback)
};

struct IterationReport {
  int iteration = 0;           ///< counts across the whole fit (starts, then refinement)
  int start = -1;              ///< which initial guess is being refined; -1 during final refinement
  double cost = 0;             ///< weighted sum of squared residuals on the points in use
  const Parameters* parameters = nullptr;
};

struct FitOptions {
  Cost cost = Cost::kRadial;
  Deformation deformation = Deformation::kNone;
  Solver solver = Solver::kLevenbergMarquardt;
  bool robust = true;                         ///< EM outlier model
  /// Radial cost, undeformed fits only: scale each radial residual by the cosine between its ray
  /// and the surface normal (normal_scaled_residual, ~ the Euclidean distance). Plain eq. 9
  /// (false) is biased under noise towards rounder models that fall short where the data stop.
  /// Not applied with tapering or bending free (the canonical frame's angles are not the world's).
  bool normal_scaled = true;
  std::optional<Eigen::Vector3d> viewpoint;   ///< sensor position: use free space along its rays
  /// Where each point was measured from (empty, or one per point; with fit_parts one per point of
  /// the whole set): for a sheet-of-light scanner, the laser's position for the profile that saw
  /// the point. The line of sight from there to the point is free space, which the model must not
  /// claim: it fixes the side a one-sided view faces, and rules out models that reach towards
  /// the sensor around the seen surface. Set it for parts scanned from one side (a vehicle's
  /// underside); it overrides `viewpoint`. Not owned: it must outlive the call.
  std::span<const Eigen::Vector3d> sensor_origins;
  int max_iterations = 60;                    ///< refinement iterations after the starts
  int start_iterations = 8;                   ///< iterations per initial guess
  double error_threshold = 0;                 ///< stop once the RMS radial residual is below this
  int max_points = 400;                       ///< points used while solving
  /// Points the final residual statistics and inlier fraction are measured on, evenly spaced
  /// over the part; 0 = all. A floor pan of 250,000 points needs no more than ~20,000 for its
  /// mean, median and p95 to within about 1 %, and takes half a second on all of them.
  int statistics_points = 0;
  int start_points = 128;                     ///< points used while comparing initial guesses
  std::optional<Parameters> initial;          ///< skip PCA initialisation and start here
  bool canonicalize = true;                   ///< return the canonical parameter set
  std::uint32_t seed = 1;                     ///< subsampling
  std::function<bool(const IterationReport&)> on_iteration;

  /// Empty if valid, else the first violated constraint in Ceres style.
  std::string validate() const;
};

struct FitResult {
  Parameters parameters;
  ResidualStatistics residual;   ///< radial distances of all points (inliers and outliers)
  double inlier_fraction = 1;    ///< points the outlier model keeps (weight > 0.5)
  double cost = 0;               ///< final weighted cost on the points in use
  int iterations = 0;
  double milliseconds = 0;
  std::size_t point_count = 0;
  std::string stop_reason;       ///< "converged", "iteration limit", "error threshold", "stopped by callback"
};

/// Fits one superquadric. Throws FitError for fewer than 11 points, non-finite coordinates, points
/// that span less than a plane (all duplicates or collinear), or invalid options.
FitResult fit_superquadric(std::span<const Eigen::Vector3d> points, const FitOptions& options = {});

}  // namespace sfc::superquadric
