#include <sfc/sim/trajectory_poses.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sfc::sim {
namespace {

Trajectory two_passes() {
  Trajectory t;
  t.speed = 0.5;
  t.sensor_height = 0.1;
  t.start = {1.0, 2.0};
  t.length = 1.0;
  t.passes = {PassPlan{0.0, 0.0}, PassPlan{0.3, 90.0}};
  t.bumps = {Bump{0.4, 0.2, 0.02, 3.0, 2.0}};
  return t;
}

TEST(TrajectoryPoses, NominalPathFollowsSpeedOffsetAndHeading) {
  const TrajectoryPoses poses(two_passes(), 500);
  EXPECT_EQ(poses.profiles_per_pass(), 1001u);  // 1 m at 1 mm per profile, both ends
  const Eigen::Isometry3d p = poses.nominal_pose(0, 200);
  EXPECT_NEAR((p.translation() - Eigen::Vector3d(1.2, 2.0, 0.1)).norm(), 0, 1e-12);
  EXPECT_NEAR((p.linear().col(1) - Eigen::Vector3d::UnitX()).norm(), 0, 1e-12);  // travel along +y of the sensor
  EXPECT_NEAR((p.linear().col(0) - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-12);  // x to the right
  const Eigen::Isometry3d q = poses.nominal_pose(1, 200);  // offset 0.3 to the left, heading +90
  EXPECT_NEAR((q.translation() - Eigen::Vector3d(1.0, 2.5, 0.1)).norm(), 0, 1e-12);
  EXPECT_NEAR((q.linear().col(1) - Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
}

TEST(TrajectoryPoses, BumpsAddHeightPitchAndRollOnlyOverTheirLength) {
  const TrajectoryPoses poses(two_passes(), 500);
  // Middle of the bump (s = 0.5): full height and roll, pitch crosses zero.
  const Eigen::Isometry3d mid = poses.pose(0, 500);
  EXPECT_NEAR(mid.translation().z(), 0.12, 1e-12);
  const Eigen::Matrix3d relative = poses.nominal_pose(0, 500).linear().transpose() * mid.linear();
  EXPECT_NEAR(Eigen::AngleAxisd(relative).angle(), 2.0 * std::numbers::pi / 180, 1e-9);
  // A quarter in (s = 0.45): half height, full nose-up pitch, half roll.
  const Eigen::Isometry3d quarter = poses.pose(0, 450);
  EXPECT_NEAR(quarter.translation().z(), 0.11, 1e-12);
  const Eigen::Vector3d forward = quarter.linear().col(1);
  EXPECT_NEAR(std::asin(forward.z()), 3.0 * std::numbers::pi / 180, 1e-9);
  // Outside the bump the true pose is the nominal one.
  EXPECT_TRUE(poses.pose(0, 100).isApprox(poses.nominal_pose(0, 100), 1e-15));
  EXPECT_TRUE(poses.pose(0, 700).isApprox(poses.nominal_pose(0, 700), 1e-15));
}

TEST(TrajectoryPoses, APassWithItsOwnSpeedDrivesTheSameLengthInMoreOrFewerProfiles) {
  Trajectory t;
  t.speed = 0.5;
  t.length = 1.0;
  t.passes = {PassPlan{0, 0}, PassPlan{0, 0, 0.25}, PassPlan{0, 0, 0.7}};
  const TrajectoryPoses poses(t, 500);
  EXPECT_EQ(poses.profiles_in_pass(0), 1001u);
  EXPECT_EQ(poses.profiles_in_pass(1), 2001u);  // half the speed: 0.5 mm per profile
  EXPECT_EQ(poses.profiles_in_pass(2), 715u);   // floor(1 / 0.0014) + 1
  EXPECT_EQ(poses.profiles_per_pass(), 2001u);
  EXPECT_DOUBLE_EQ(poses.speed(1), 0.25);
  EXPECT_DOUBLE_EQ(poses.speed(0), 0.5);
  // Profile i of a pass is at i * speed / rate along it.
  EXPECT_NEAR(poses.nominal_pose(1, 1000).translation().x(), 0.5, 1e-12);
  EXPECT_NEAR(poses.nominal_pose(2, 500).translation().x(), 0.7, 1e-12);
  EXPECT_NEAR(poses.nominal_pose(2, 714).translation().x(), 0.9996, 1e-12);
}

}  // namespace
}  // namespace sfc::sim
