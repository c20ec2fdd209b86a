// Rigid registration of two scans by point-to-plane ICP (Chen & Medioni 1991) with outlier
// rejection, from an initial guess (odometry, or the known geometry of two passes).
//
// Each iteration pairs every transformed source point with its nearest target point (nanoflann
// k-d tree), rejects pairs farther than `max_correspondence_distance` and pairs whose normals
// disagree by more than `max_normal_angle_deg` (when both clouds have normals), then solves the
// linearized 6-DoF least-squares step on the residuals (p - q).n. Once that has converged, a
// second phase also rejects pairs beyond `outlier_sigmas` robust standard deviations (1.4826 x
// median absolute residual; never tighter than 1 % of max_correspondence_distance) and iterates to
// convergence again.
//
//   sfc::geometry::IcpOptions options;
//   options.max_correspondence_distance = 0.05;       // 5 cm
//   auto result = sfc::geometry::register_point_to_plane(source, target, initial_guess, options);
//   // result.transform maps source points onto the target; result.rms, result.overlap
#pragma once

#include "sfc/geometry/point_cloud.hpp"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace sfc::geometry {

struct IcpOptions {
  int max_iterations = 60;
  double max_correspondence_distance = 0.05;  // in the clouds' units
  double outlier_sigmas = 3.0;                // 0 disables the robust cut
  double max_normal_angle_deg = 60.0;         // 180 disables the normal test
  int normal_neighbours = 12;                 // for target normals when the target has none
  double min_overlap = 0.05;                  // below this the result is not converged
  // A source point overlaps the target when its inlier pair is closer than this fraction of
  // max_correspondence_distance (point to point).
  double overlap_fraction_of_distance = 0.2;
  // Degeneracy: a motion the pairs constrain less than this share of the best-constrained one
  // (eigenvalues of the normal equations, rotations about the pairs' centroid scaled by their
  // radius) is not solved for but left as the initial guess has it. A plane constrains nothing
  // along itself and a pipe nothing along its axis; solving for those moves anyway, on noise.
  // 0 solves for all six (Zhang, Kaess & Singh 2016 remap the same way).
  double min_constraint_ratio = 0.0;
  double convergence_rotation = 1e-9;         // rad, per iteration
  double convergence_translation = 1e-9;      // units, per iteration

  std::string check() const;
};

struct IcpResult {
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();  // source -> target
  double rms = 0;        // point-to-plane residual of the final inlier pairs
  double overlap = 0;    // overlapping source points / source points
  int iterations = 0;
  bool converged = false;
  std::vector<double> rms_per_iteration;
  std::string message;   // why it stopped
  int constrained_directions = 6;  // of the six motions, those the last step solved for
};

// Throws std::invalid_argument on bad options or empty clouds.
IcpResult register_point_to_plane(const PointCloud& source, const PointCloud& target,
                                  const Eigen::Matrix4d& initial = Eigen::Matrix4d::Identity(),
                                  const IcpOptions& options = {});

// Rotation angle (degrees) and translation length between two rigid transforms.
double rotation_difference_deg(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b);
double translation_difference(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b);

}  // namespace sfc::geometry
