// Poses of the sensor along a pass: the planned path plus the bumps and holes the robot hits.
//
// The sensor frame has x to the right of travel, y along travel, z up; for the pose of profile i
// of pass k the sensor has driven s = i * speed_k / profile_rate from the pass's start (speed_k:
// the pass's own speed, or the trajectory's), so a slower pass has more profiles; the
// trajectory start moved left by the pass's lateral offset, heading = trajectory heading + pass
// heading. Bumps add height, then pitch (about x, nose up positive) and roll (about y).
//
//   sfc::sim::TrajectoryPoses poses(scene.trajectory, scene.scanner.profile_rate);
//   Eigen::Isometry3d first = poses.pose(0, 0);          // pass 0, profile 0, with bumps
//   Eigen::Isometry3d planned = poses.nominal_pose(0, 0);
#pragma once

#include "sfc/sim/scene.hpp"

#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

namespace sfc::sim {

class TrajectoryPoses {
 public:
  TrajectoryPoses(const Trajectory& trajectory, double profile_rate);

  std::size_t pass_count() const noexcept { return trajectory_.passes.size(); }
  // Profiles of pass k: floor(length / step_k) + 1, step_k = speed_k / profile_rate.
  std::size_t profiles_in_pass(std::size_t pass) const { return profiles_.at(pass); }
  // The largest profiles_in_pass (every pass's count when no pass sets its own speed).
  std::size_t profiles_per_pass() const noexcept { return max_profiles_; }
  double speed(std::size_t pass) const { return trajectory_.passes.at(pass).speed.value_or(trajectory_.speed); }
  Eigen::Isometry3d pose(std::size_t pass, std::size_t profile) const;
  Eigen::Isometry3d nominal_pose(std::size_t pass, std::size_t profile) const;

 private:
  Eigen::Isometry3d make_pose(std::size_t pass, std::size_t profile, bool with_bumps) const;
  Trajectory trajectory_;
  double profile_rate_;
  std::vector<std::size_t> profiles_;
  std::size_t max_profiles_ = 0;
};

}  // namespace sfc::sim
