#include "sfc/superquadric/multi_part.hpp"

#include <gtest/gtest.h>

#include "sfc/superquadric/distance.hpp"
#include "sfc/superquadric/mesh.hpp"

namespace sq = sfc::superquadric;

TEST(SuperquadricMultiPart, FitsEachLabelAndDropsSmallOnes) {
  // An exhaust-like set: a muffler box, a pipe, and a 20-point speck.
  sq::Parameters muffler, pipe;
  muffler.size = {0.5, 0.25, 0.15};
  muffler.epsilon1 = muffler.epsilon2 = 0.3;
  muffler.translation = {0, 0, 0.4};
  pipe.size = {0.04, 0.04, 0.6};
  pipe.epsilon1 = 0.2;
  pipe.rotation = {0, M_PI / 2, 0};
  pipe.translation = {1.2, 0, 0.4};
  std::vector<Eigen::Vector3d> pts;
  std::vector<int> labels;
  for (const auto& p : sq::sample_surface(sq::surface_mesh(muffler, 30), 1200, 1)) { pts.push_back(p); labels.push_back(7); }
  for (const auto& p : sq::sample_surface(sq::surface_mesh(pipe, 30), 800, 2)) { pts.push_back(p); labels.push_back(3); }
  for (int i = 0; i < 20; ++i) { pts.emplace_back(3 + 0.01 * i, 0, 0); labels.push_back(9); }
  sq::MultiPartOptions options;
  options.min_points = 100;
  const auto result = sq::fit_parts(pts, labels, options);
  ASSERT_EQ(result.fitted.size(), 2u);
  EXPECT_EQ(result.fitted[0].label, 3);
  EXPECT_EQ(result.fitted[1].label, 7);
  ASSERT_EQ(result.dropped.size(), 1u);
  EXPECT_EQ(result.dropped[0].label, 9);
  EXPECT_EQ(result.dropped[0].point_count, 20u);
  EXPECT_EQ(result.fitted[0].fit.point_count, 800u);
  auto cd = [](const sq::Parameters& a, const sq::Parameters& b) {
    return sq::surface_chamfer_distance(sq::surface_mesh(a, 30), sq::surface_mesh(b, 30), 2000);
  };
  EXPECT_LT(cd(pipe, result.fitted[0].fit.parameters), 0.01);
  EXPECT_LT(cd(muffler, result.fitted[1].fit.parameters), 0.01);
  for (const auto& part : result.fitted) {
    EXPECT_LT(part.fit.residual.median, 0.005);
    EXPECT_LE(part.fit.residual.median, part.fit.residual.p95);
  }
  // Same answers whatever the thread count.
  options.threads = 1;
  const auto serial = sq::fit_parts(pts, labels, options);
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_EQ(serial.fitted[i].fit.parameters.to_array(), result.fitted[i].fit.parameters.to_array());
}

TEST(SuperquadricMultiPart, MismatchedLabelsAreAnError) {
  std::vector<Eigen::Vector3d> pts(20, Eigen::Vector3d::Zero());
  std::vector<int> labels(19, 0);
  EXPECT_THROW(sq::fit_parts(pts, labels), sq::FitError);
}

TEST(SuperquadricMultiPart, ADegenerateLabelIsDroppedWithItsReason) {
  std::vector<Eigen::Vector3d> pts;
  std::vector<int> labels;
  for (int i = 0; i < 60; ++i) { pts.emplace_back(0.1 * i, 0, 0); labels.push_back(1); }
  const auto result = sq::fit_parts(pts, labels);
  ASSERT_EQ(result.dropped.size(), 1u);
  EXPECT_NE(result.dropped[0].reason.find("collinear"), std::string::npos);
}
