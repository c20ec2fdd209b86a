// Poses of the sensor along a pass: the planned path plus the bumps and holes the robot hits.
//
// The sensor frame has x to the right of travel, y along travel, z up; for the pose of profile i
// of pass k the sensor has driven s = i * speed / profile_rate from the pass's start, the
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

namespace sfc::sim {

class TrajectoryPoses {
 public:
  TrajectoryPoses(const Trajectory& trajectory, double profile_rate);

  std::size_t pass_count() const noexcept { return trajectory_.passes.size(); }
  std::size_t profiles_per_pass() const noexcept { return profiles_; }
  Eigen::Isometry3d pose(std::size_t pass, std::size_t profile) const;
  Eigen::Isometry3d nominal_pose(std::size_t pass, std::size_t profile) const;

 private:
  Eigen::Isometry3d make_pose(std::size_t pass, std::size_t profile, bool with_bumps) const;
  Trajectory trajectory_;
  double step_;
  std::size_t profiles_;
};

}  // namespace sfc::sim
