#include "sfc/geometry/icp.hpp"

#include "sfc/geometry/organized_meshing.hpp"
#include "undercarriage_scene.hpp"

#include <gtest/gtest.h>

#include <random>

namespace sfc::geometry {
namespace {

Eigen::Matrix4d rigid(double angle_deg, const Eigen::Vector3d& axis, const Eigen::Vector3d& t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle_deg * M_PI / 180.0, axis.normalized()).toRotationMatrix();
  m.topRightCorner<3, 1>() = t;
  return m;
}

PointCloud transformed(const PointCloud& c, const Eigen::Matrix4d& m) {
  PointCloud out = c;
  const Eigen::Matrix3f R = m.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Vector3f t = m.topRightCorner<3, 1>().cast<float>();
  for (auto& p : out.positions) p = R * p + t;
  for (auto& n : out.normals) n = R * n;
  return out;
}

PointCloud scene_cloud(int n) {
  return mesh_organized_grid(testing::undercarriage_scene(n).grid).to_point_cloud();
}

TEST(Icp, RecoversKnownTransformFromTenDegreesAndTwoCentimetres) {
  const PointCloud target = scene_cloud(120);
  const Eigen::Matrix4d truth = rigid(4.0, {0.2, -1, 0.5}, {0.10, -0.05, 0.02});
  const PointCloud source = transformed(target, truth.inverse());
  const Eigen::Matrix4d perturbation = rigid(10.0, {1, 2, 3}, Eigen::Vector3d(1, -1, 1).normalized() * 0.02);
  const Eigen::Matrix4d initial = perturbation * truth;
  ASSERT_NEAR(rotation_difference_deg(initial, truth), 10.0, 1e-6);

  IcpOptions o;
  o.max_correspondence_distance = 0.1;
  const IcpResult r = register_point_to_plane(source, target, initial, o);
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_LT(rotation_difference_deg(r.transform, truth), 0.1);
  EXPECT_LT(translation_difference(r.transform, truth), 1e-4);
  EXPECT_LT(r.rms, 1e-5);
  EXPECT_GT(r.overlap, 0.99);
  std::cout << "icp: " << r.iterations << " iterations, rotation error " << rotation_difference_deg(r.transform, truth)
            << " deg, translation error " << translation_difference(r.transform, truth) * 1e3 << " mm\n";
}

TEST(Icp, PartialOverlapAndOutliersAreRejected) {
  const PointCloud full = scene_cloud(120);
  PointCloud target, part;
  // Target: x < 0.25; source: x > -0.25 plus 5 % far outliers. Overlap about 50 / 75 of the source.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> uni(-0.5f, 0.5f);
  for (std::size_t i = 0; i < full.size(); ++i) {
    if (full.positions[i].x() < 0.25f) target.positions.push_back(full.positions[i]), target.normals.push_back(full.normals[i]);
    if (full.positions[i].x() > -0.25f) part.positions.push_back(full.positions[i]), part.normals.push_back(full.normals[i]);
  }
  const std::size_t inliers = part.size();
  for (std::size_t i = 0; i < inliers / 20; ++i) {
    part.positions.push_back({uni(rng), uni(rng), 0.2f + 0.3f * uni(rng)});
    part.normals.push_back(Eigen::Vector3f::UnitZ());
  }
  const Eigen::Matrix4d truth = rigid(3.0, {0, 0, 1}, {0.0, 0.03, -0.01});
  const PointCloud source = transformed(part, truth.inverse());
  const Eigen::Matrix4d initial = rigid(10.0, {0, 1, 1}, {0.02, 0, 0}) * truth;
  IcpOptions o;
  o.max_correspondence_distance = 0.08;
  const IcpResult r = register_point_to_plane(source, target, initial, o);
  EXPECT_LT(rotation_difference_deg(r.transform, truth), 0.1) << r.message;
  EXPECT_LT(translation_difference(r.transform, truth), 1e-4);
  const double expected_overlap = 0.5 / 0.75 / 1.05;
  EXPECT_NEAR(r.overlap, expected_overlap, 0.05);
}

TEST(Icp, NoCorrespondencesIsReportedNotConverged) {
  const PointCloud target = scene_cloud(40);
  const PointCloud source = transformed(target, rigid(0, {0, 0, 1}, {5, 0, 0}));
  const IcpResult r = register_point_to_plane(source, target);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("correspondences within max_correspondence_distance"), std::string::npos) << r.message;
  IcpOptions bad;
  bad.max_correspondence_distance = -1;
  EXPECT_THROW(register_point_to_plane(source, target, Eigen::Matrix4d::Identity(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace sfc::geometry
