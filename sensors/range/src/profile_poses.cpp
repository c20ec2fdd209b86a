#include "sfc/range/profile_poses.hpp"

#include <cassert>

namespace sfc::range {

ProfilePoses ProfilePoses::constant_speed(const Eigen::Isometry3d& start, double speed, double profile_rate) {
  assert(profile_rate > 0);
  ProfilePoses p;
  p.start_ = start;
  p.step_ = speed / profile_rate;
  return p;
}

ProfilePoses ProfilePoses::per_profile(std::vector<Eigen::Isometry3d> poses) {
  ProfilePoses p;
  p.per_profile_ = true;
  p.poses_ = std::move(poses);
  return p;
}

Eigen::Isometry3d ProfilePoses::pose(std::size_t profile) const {
  if (per_profile_) {
    assert(profile < poses_.size());
    return poses_[profile];
  }
  Eigen::Isometry3d pose = start_;
  pose.translation() += start_.linear().col(1) * (step_ * static_cast<double>(profile));
  return pose;
}

}  // namespace sfc::range
