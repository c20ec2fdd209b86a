#include <sfc/range/profile_poses.hpp>
#include <sfc/range/range_image.hpp>

#include <gtest/gtest.h>

#include <numbers>

namespace sfc::range {
namespace {

TEST(RangeImage, AppendsProfilesAndCountsMeasuredPixels) {
  RangeImage image(4, 0);
  EXPECT_EQ(image.profiles(), 0u);
  const std::vector<std::uint16_t> a{1, 0xFFFF, 3, 4}, b{0xFFFF, 0xFFFF, 7, 8};
  image.append_profile(a);
  image.append_profile(b);
  EXPECT_EQ(image.profiles(), 2u);
  EXPECT_EQ(image.at(2, 1), 7);
  EXPECT_FALSE(image.is_measured(1, 0));
  EXPECT_TRUE(image.is_measured(0, 0));
  EXPECT_EQ(image.measured_count(), 5u);
}

TEST(RangeImage, NoMeasurementCodeIsConfigurable) {
  RangeImage image(3, 2, 0);
  EXPECT_EQ(image.measured_count(), 0u);
  image.at(1, 1) = 5;
  EXPECT_EQ(image.measured_count(), 1u);
}

TEST(ProfilePoses, ConstantSpeedMovesAlongTheSensorsY) {
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  start.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // y -> -x
  start.translation() = Eigen::Vector3d(1, 2, 0.1);
  const auto poses = ProfilePoses::constant_speed(start, 0.5, 500);
  EXPECT_FALSE(poses.is_per_profile());
  const Eigen::Vector3d p = poses.pose(1000).translation();
  EXPECT_NEAR((p - Eigen::Vector3d(0, 2, 0.1)).norm(), 0.0, 1e-12);
}

TEST(ProfilePoses, PerProfileReturnsTheRecordedPoses) {
  std::vector<Eigen::Isometry3d> list(3, Eigen::Isometry3d::Identity());
  list[2].translation() = Eigen::Vector3d(4, 5, 6);
  const auto poses = ProfilePoses::per_profile(list);
  EXPECT_EQ(poses.size(), 3u);
  EXPECT_EQ(poses.pose(2).translation(), Eigen::Vector3d(4, 5, 6));
}

}  // namespace
}  // namespace sfc::range
