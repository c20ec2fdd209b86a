#include "scene_builders.hpp"

#include <sfc/sim/ray_caster.hpp>
#include <sfc/superquadric/model.hpp>

#include <gtest/gtest.h>

namespace sfc::sim {
namespace {

TEST(RayCaster, HitsOnADeformedSuperquadricLieOnItsSurface) {
  Part part;
  part.id = 4;
  part.superquadric.size = {0.05, 0.08, 0.3};
  part.superquadric.epsilon1 = 0.3;
  part.superquadric.epsilon2 = 0.7;
  part.superquadric.rotation = {0.3, 1.4, -0.2};
  part.superquadric.translation = {0.1, -0.05, 0.4};
  part.superquadric.taper_x = 0.3;
  part.superquadric.bend_curvature = 1.0;
  part.superquadric.bend_angle = 0.5;
  const RayCaster caster({part});
  int hits = 0;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) {
      const Eigen::Vector3d origin(0.1 + 0.01 * i, -0.05 + 0.01 * j, 0.0);
      const auto hit = caster.first_hit(origin, Eigen::Vector3d::UnitZ(), 0, 1);
      if (!hit) continue;
      ++hits;
      EXPECT_EQ(hit->part_id, 4);
      const Eigen::Vector3d p = origin + hit->t * Eigen::Vector3d::UnitZ();
      EXPECT_LT(std::abs(superquadric::radial_distance(part.superquadric, p)), 3e-4) << i << " " << j;
      EXPECT_LT(hit->normal.z(), 0) << "the normal faces the ray's origin";
    }
  EXPECT_GT(hits, 100);
}

TEST(RayCaster, FirstHitIsTheNearestAndAnyHitRespectsTheInterval) {
  const RayCaster caster({testing::plate(1, 0.5, 1, 1), testing::plate(2, 0.3, 1, 1), testing::sphere(3, {0, 0, 1.0}, 0.1)});
  const auto hit = caster.first_hit({0, 0, 0}, Eigen::Vector3d::UnitZ(), 0, 10);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->part_id, 2);
  EXPECT_NEAR(hit->t, 0.3, 1e-6);
  const auto beyond = caster.first_hit({0, 0, 0}, Eigen::Vector3d::UnitZ(), 0.6, 10);
  ASSERT_TRUE(beyond);
  EXPECT_EQ(beyond->part_id, 3);
  EXPECT_NEAR(beyond->t, 0.9, 1e-4);
  EXPECT_TRUE(caster.any_hit({0, 0, 0}, Eigen::Vector3d::UnitZ(), 0, 0.35));
  EXPECT_FALSE(caster.any_hit({0, 0, 0}, Eigen::Vector3d::UnitZ(), 0, 0.25));
  EXPECT_FALSE(caster.any_hit({0, 0, 0}, Eigen::Vector3d::UnitZ(), 0.31, 0.49));
  EXPECT_FALSE(caster.first_hit({2, 0, 0}, Eigen::Vector3d::UnitZ(), 0, 10));
}

}  // namespace
}  // namespace sfc::sim
