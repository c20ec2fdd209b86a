#include "test_support.hpp"

#include <sfc/range/organized_points.hpp>

#include <gtest/gtest.h>

namespace sfc::range {
namespace {

TEST(OrganizedPoints, PixelsBecomeWorldPointsWithTheirLaserOrigin) {
  const Calibration cal = testing::fan_calibration(8, 11);
  RangeImage image(8, 2);
  image.at(3, 0) = 10;  // 0.6 m along column 3's ray
  image.at(5, 1) = 0;   // 0.1 m along column 5's ray
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  start.translation() = Eigen::Vector3d(0, 0, 0.2);
  const auto poses = ProfilePoses::constant_speed(start, 0.5, 500);
  const OrganizedPoints grid = to_points(image, cal, poses);
  ASSERT_EQ(grid.width, 8u);
  ASSERT_EQ(grid.height, 2u);
  EXPECT_EQ(grid.valid_count(), 2u);
  EXPECT_TRUE(grid.is_valid(3, 0));
  EXPECT_FALSE(grid.is_valid(4, 0));
  EXPECT_TRUE(std::isnan(grid.point(4, 0).x()));
  const Eigen::Vector2d xz = cal.at_bin(3, 10);
  EXPECT_NEAR((grid.point(3, 0) - Eigen::Vector3f(float(xz.x()), 0.f, float(0.2 + xz.y()))).norm(), 0.f, 1e-6f);
  EXPECT_NEAR((grid.origin(3, 0) - Eigen::Vector3f(0, 0, 0.2f)).norm(), 0.f, 1e-7f);
  EXPECT_NEAR((grid.origin(5, 1) - Eigen::Vector3f(0, 0.001f, 0.2f)).norm(), 0.f, 1e-7f);  // 0.5 m/s / 500 Hz
  EXPECT_NEAR((grid.point(5, 1) - grid.origin(5, 1)).norm(), 0.1f, 1e-6f);
}

TEST(OrganizedPoints, MismatchedInputsAreReported) {
  const Calibration cal = testing::fan_calibration(8, 11);
  EXPECT_THROW(to_points(RangeImage(9, 1), cal, ProfilePoses::constant_speed(Eigen::Isometry3d::Identity(), 1, 1)),
               std::invalid_argument);
  EXPECT_THROW(to_points(RangeImage(8, 3), cal, ProfilePoses::per_profile({Eigen::Isometry3d::Identity()})),
               std::invalid_argument);
}

}  // namespace
}  // namespace sfc::range
