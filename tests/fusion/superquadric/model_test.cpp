#include "sfc/superquadric/model.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace sq = sfc::superquadric;

namespace {

sq::Parameters deformed_part() {
  sq::Parameters p;
  p.size = {0.4, 0.6, 1.5};
  p.epsilon1 = 0.3;
  p.epsilon2 = 1.4;
  p.rotation = {0.3, 1.1, -0.7};
  p.translation = {1, -2, 0.5};
  p.taper_x = 0.4;
  p.taper_y = -0.3;
  p.bend_curvature = 0.3;
  p.bend_angle = 0.8;
  return p;
}

}  // namespace

TEST(SuperquadricModel, ArrayRoundTripKeepsTheSeedOrder) {
  const auto p = deformed_part();
  const auto a = p.to_array();
  EXPECT_DOUBLE_EQ(a[0], 0.4);
  EXPECT_DOUBLE_EQ(a[3], 0.3);
  EXPECT_DOUBLE_EQ(a[6], 1.1);
  EXPECT_DOUBLE_EQ(a[10], 0.5);
  EXPECT_DOUBLE_EQ(a[14], 0.8);
  EXPECT_EQ(sq::Parameters::from_array(a).to_array(), a);
}

TEST(SuperquadricModel, RotationMatrixIsZyzAndInvertible) {
  sq::Parameters p;
  p.rotation = {0.5, 0, 0};
  EXPECT_NEAR((p.rotation_matrix() * Eigen::Vector3d::UnitX() - Eigen::Vector3d(std::cos(0.5), std::sin(0.5), 0)).norm(), 0, 1e-12);
  p.rotation = {0, 0.5, 0};
  EXPECT_NEAR((p.rotation_matrix() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(std::sin(0.5), 0, std::cos(0.5))).norm(), 0, 1e-12);
  for (const Eigen::Vector3d& angles : {Eigen::Vector3d(0.3, 1.1, -0.7), Eigen::Vector3d(2.5, 0, 0.4), Eigen::Vector3d(-1, M_PI, 0.2)}) {
    p.rotation = angles;
    const Eigen::Matrix3d r = p.rotation_matrix();
    sq::Parameters q;
    q.set_rotation_matrix(r);
    EXPECT_NEAR((q.rotation_matrix() - r).norm(), 0, 1e-9) << angles.transpose();
  }
}

TEST(SuperquadricModel, CanonicalFrameRoundTripsThroughAllDeformations) {
  const auto p = deformed_part();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d c(0.4 * u(rng), 0.6 * u(rng), 1.5 * u(rng));
    const Eigen::Vector3d w = sq::from_canonical(p, c);
    EXPECT_NEAR((sq::to_canonical(p, w) - c).norm(), 0, 1e-9);
  }
}

TEST(SuperquadricModel, BendingKeepsTheAxisLengthAndHasTheRightRadius) {
  sq::Parameters p;
  p.size = {0.1, 0.1, 1};
  p.bend_curvature = 0.5;  // radius 2
  p.bend_angle = 0;
  // The canonical z axis maps onto a circle of radius 1/k centred at (1/k, 0, 0).
  for (double z : {-1.0, -0.3, 0.0, 0.5, 1.0}) {
    const Eigen::Vector3d w = sq::from_canonical(p, {0, 0, z});
    EXPECT_NEAR((w - Eigen::Vector3d(2, 0, 0)).norm(), 2, 1e-12);
    EXPECT_NEAR(std::atan2(w.z(), 2 - w.x()), 0.5 * z, 1e-12);  // arc length = z
  }
}

TEST(SuperquadricModel, TinyCurvatureIsContinuousWithNoBending) {
  sq::Parameters straight = deformed_part(), nearly = deformed_part();
  straight.bend_curvature = 0;
  nearly.bend_curvature = 1e-9;
  const Eigen::Vector3d w(1.2, -1.7, 1.1);
  EXPECT_NEAR((sq::to_canonical(straight, w) - sq::to_canonical(nearly, w)).norm(), 0, 1e-8);
}

TEST(SuperquadricModel, InsideOutsideIsOneOnTheSurfaceForEveryShape) {
  for (double e1 : {0.1, 0.5, 1.0, 1.9}) {
    for (double e2 : {0.1, 0.7, 1.0, 1.9}) {
      auto p = deformed_part();
      p.epsilon1 = e1;
      p.epsilon2 = e2;
      for (double eta = -1.5; eta <= 1.5; eta += 0.37) {
        for (double omega = -3.1; omega <= 3.1; omega += 0.41) {
          const Eigen::Vector3d s = sq::surface_point(p, eta, omega);
          ASSERT_NEAR(sq::inside_outside(p, s), 1, 1e-6) << e1 << " " << e2 << " " << eta << " " << omega;
          EXPECT_NEAR(sq::radial_distance(p, s), 0, 1e-8);
        }
      }
    }
  }
}

TEST(SuperquadricModel, InsideOutsideOrdersPointsAndIsFiniteOnAxesAndCentre) {
  sq::Parameters p;
  p.size = {1, 2, 3};
  p.epsilon1 = 0.1;
  p.epsilon2 = 0.1;
  EXPECT_LT(sq::inside_outside(p, {0, 0, 0}), 1e-100);
  EXPECT_TRUE(std::isfinite(sq::log_inside_outside(p, {0, 0, 0})));
  EXPECT_LT(sq::inside_outside(p, {0.9, 0, 0}), 1);
  EXPECT_GT(sq::inside_outside(p, {1.1, 0, 0}), 1);
  EXPECT_NEAR(sq::inside_outside(p, {0, 0, 3}), 1, 1e-12);
  EXPECT_TRUE(std::isfinite(sq::log_inside_outside(p, {1e6, 0, 0})));
  EXPECT_NEAR(sq::radial_distance(p, {0, 0, 0}), 0, 1e-12);
}

TEST(SuperquadricModel, RadialDistanceIsTheDistanceAlongTheRay) {
  sq::Parameters p;
  p.size = {1, 2, 0.5};
  p.epsilon1 = 0.6;
  p.epsilon2 = 1.3;
  p.rotation = {0.2, 0.4, 0.6};
  p.translation = {3, 2, 1};
  for (double scale : {0.25, 0.8, 1.0, 1.5, 3.0}) {
    const Eigen::Vector3d c = sq::radial_surface_point(p, {0.3, -0.8, 0.2});
    const Eigen::Vector3d w = sq::from_canonical(p, scale * c);
    EXPECT_NEAR(sq::radial_distance(p, w), std::abs(scale - 1) * c.norm(), 1e-10) << scale;
  }
}

TEST(SuperquadricModel, SignedPowerCoversAllOctants) {
  EXPECT_DOUBLE_EQ(sq::signed_power(-8, 1.0 / 3), -2);
  EXPECT_DOUBLE_EQ(sq::signed_power(0, 0.1), 0);
  sq::Parameters p;
  p.size = {1, 2, 3};
  const Eigen::Vector3d s = sq::surface_point(p, -M_PI / 4, -3 * M_PI / 4);
  EXPECT_LT(s.x(), 0);
  EXPECT_LT(s.y(), 0);
  EXPECT_LT(s.z(), 0);
}
