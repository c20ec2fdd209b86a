#include "sfc/sim/trajectory_poses.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sfc::sim {

TrajectoryPoses::TrajectoryPoses(const Trajectory& trajectory, double profile_rate)
    : trajectory_(trajectory), profile_rate_(profile_rate) {
  for (std::size_t k = 0; k < trajectory_.passes.size(); ++k) {
    profiles_.push_back(static_cast<std::size_t>(std::floor(trajectory_.length / (speed(k) / profile_rate_))) + 1);
    max_profiles_ = std::max(max_profiles_, profiles_.back());
  }
}

Eigen::Isometry3d TrajectoryPoses::pose(std::size_t pass, std::size_t profile) const {
  return make_pose(pass, profile, true);
}

Eigen::Isometry3d TrajectoryPoses::nominal_pose(std::size_t pass, std::size_t profile) const {
  return make_pose(pass, profile, false);
}

Eigen::Isometry3d TrajectoryPoses::make_pose(std::size_t pass, std::size_t profile, bool with_bumps) const {
  constexpr double kDeg = std::numbers::pi / 180.0;
  const PassPlan& plan = trajectory_.passes[pass];
  const double heading = (trajectory_.heading_deg + plan.heading_deg) * kDeg;
  const double base_heading = trajectory_.heading_deg * kDeg;
  const Eigen::Vector3d forward(std::cos(heading), std::sin(heading), 0);
  const Eigen::Vector3d left_of_base(-std::sin(base_heading), std::cos(base_heading), 0);
  const double s = speed(pass) / profile_rate_ * static_cast<double>(profile);
  double height = trajectory_.sensor_height, pitch = 0, roll = 0;
  if (with_bumps) {
    for (const Bump& b : trajectory_.bumps) {
      const double u = (s - b.at) / b.length;
      if (u < 0 || u > 1) continue;
      const double w = 0.5 * (1 - std::cos(2 * std::numbers::pi * u));
      height += b.height * w;
      pitch += b.pitch_deg * kDeg * std::sin(2 * std::numbers::pi * u);
      roll += b.roll_deg * kDeg * w;
    }
  }
  Eigen::Matrix3d nominal;
  nominal.col(0) = forward.cross(Eigen::Vector3d::UnitZ());  // right of travel
  nominal.col(1) = forward;
  nominal.col(2) = Eigen::Vector3d::UnitZ();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = nominal * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                  Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d start(trajectory_.start.x(), trajectory_.start.y(), 0);
  pose.translation() = start + plan.lateral_offset * left_of_base + s * forward + Eigen::Vector3d(0, 0, height);
  return pose;
}

}  // namespace sfc::sim
