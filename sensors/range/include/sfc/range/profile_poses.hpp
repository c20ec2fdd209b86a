// ProfilePoses: where the sensor was for each profile of a pass (sensor frame -> world).
//
// Either a constant motion along the sensor's +y axis from a start pose (what a replayed PGM with
// a calibration file knows), or one pose per profile (what the simulator's ground truth or a
// robot's odometry records).
//
//   auto poses = sfc::range::ProfilePoses::constant_speed(Eigen::Isometry3d::Identity(), 0.5, 500);
//   Eigen::Vector3d p = poses.pose(500).translation();   // (0, 0.5, 0): one second later
#pragma once

#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

namespace sfc::range {

class ProfilePoses {
 public:
  ProfilePoses() = default;
  static ProfilePoses constant_speed(const Eigen::Isometry3d& start, double speed, double profile_rate);
  static ProfilePoses per_profile(std::vector<Eigen::Isometry3d> poses);

  bool is_per_profile() const noexcept { return per_profile_; }
  // Number of recorded poses; a constant-speed motion covers any profile index and returns 0.
  std::size_t size() const noexcept { return poses_.size(); }
  // Sensor-to-world transform of `profile`; for per-profile poses, profile < size().
  Eigen::Isometry3d pose(std::size_t profile) const;

 private:
  bool per_profile_ = false;
  Eigen::Isometry3d start_ = Eigen::Isometry3d::Identity();
  double step_ = 0;  // metres per profile along the start pose's +y
  std::vector<Eigen::Isometry3d> poses_;
};

}  // namespace sfc::range
