#include "sfc/superquadric/cost.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace sq = sfc::superquadric;

namespace {

sq::Parameters base(bool deformed) {
  sq::Parameters p;
  p.size = {0.7, 1.1, 1.6};
  p.epsilon1 = 0.6;
  p.epsilon2 = 1.3;
  p.rotation = {0.4, 0.9, -1.2};
  p.translation = {0.3, -0.2, 0.5};
  if (deformed) {
    p.taper_x = 0.3;
    p.taper_y = -0.4;
    p.bend_curvature = 0.25;
    p.bend_angle = 0.7;
  }
  return p;
}

// Central differences through the same retraction the solver uses.
sq::LocalVector numeric_gradient(const sq::Parameters& p, const Eigen::Vector3d& x, sq::Cost cost) {
  sq::LocalVector g;
  const double h = 1e-6;
  for (int k = 0; k < sq::kLocalCount; ++k) {
    sq::LocalVector d = sq::LocalVector::Zero();
    d[k] = h;
    const double plus = sq::residual(sq::retract(p, d), x, cost);
    const double minus = sq::residual(sq::retract(p, -d), x, cost);
    g[k] = (plus - minus) / (2 * h);
  }
  return g;
}

std::vector<Eigen::Vector3d> probe_points(const sq::Parameters& p) {
  std::vector<Eigen::Vector3d> pts;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector3d c = sq::radial_surface_point(p, {u(rng), u(rng), u(rng)}) * (1 + 0.4 * u(rng));
    pts.push_back(sq::from_canonical(p, c));
  }
  return pts;
}

}  // namespace

class SuperquadricCostGradient : public testing::TestWithParam<std::tuple<sq::Cost, bool>> {};

TEST_P(SuperquadricCostGradient, AutomaticDerivativesMatchCentralDifferences) {
  const auto [cost, deformed] = GetParam();
  const auto p = base(deformed);
  for (const auto& x : probe_points(p)) {
    sq::LocalVector g;
    const double r = sq::residual(p, x, cost, &g);
    EXPECT_NEAR(r, sq::residual(p, x, cost), 1e-12);
    const sq::LocalVector n = numeric_gradient(p, x, cost);
    for (int k = 0; k < sq::kLocalCount; ++k)
      EXPECT_NEAR(g[k], n[k], 1e-5 * (1 + std::abs(n[k]))) << "local coordinate " << k << " at " << x.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(Costs, SuperquadricCostGradient,
                         testing::Combine(testing::Values(sq::Cost::kSolina, sq::Cost::kRadial), testing::Bool()),
                         [](const auto& info) {
                           return std::string(sq::to_string(std::get<0>(info.param))) +
                                  (std::get<1>(info.param) ? "Deformed" : "Undeformed");
                         });

TEST(SuperquadricCost, HandDerivedUndeformedJacobianMatchesAutomatic) {
  const auto p = base(false);
  for (auto cost : {sq::Cost::kSolina, sq::Cost::kRadial}) {
    for (const auto& x : probe_points(p)) {
      sq::LocalVector automatic, hand;
      const double r = sq::residual(p, x, cost, &automatic);
      EXPECT_NEAR(sq::detail::undeformed_residual(p, x, cost, hand), r, 1e-12);
      for (int k = 0; k < 11; ++k) EXPECT_NEAR(hand[k], automatic[k], 1e-9 * (1 + std::abs(automatic[k]))) << k;
    }
  }
}

TEST(SuperquadricCost, HandChainedDeformedJacobianMatchesAutomaticAndCentralDifferences) {
  // Tapered and bent, mildly bent, and straight (the first-order unbending branch at k = 0).
  for (double k : {0.25, 1e-9, 0.0}) {
    auto p = base(true);
    p.bend_curvature = k;
    for (auto cost : {sq::Cost::kSolina, sq::Cost::kRadial}) {
      for (const auto& x : probe_points(p)) {
        sq::LocalVector automatic, hand;
        const double r = sq::residual(p, x, cost, &automatic);
        EXPECT_NEAR(sq::detail::deformed_residual(p, x, cost, hand), r, 1e-12);
        for (int i = 0; i < sq::kLocalCount; ++i)
          EXPECT_NEAR(hand[i], automatic[i], 1e-9 * (1 + std::abs(automatic[i]))) << "coordinate " << i << " k " << k;
        if (k == 0.25) {
          const sq::LocalVector n = numeric_gradient(p, x, cost);
          for (int i = 0; i < sq::kLocalCount; ++i) EXPECT_NEAR(hand[i], n[i], 1e-5 * (1 + std::abs(n[i]))) << i;
        }
      }
    }
  }
}

TEST(SuperquadricCost, BendingGradientIsSmoothThroughZeroCurvature) {
  auto p = base(false);
  p.bend_curvature = 0;
  const Eigen::Vector3d x = sq::from_canonical(p, {0.3, 0.2, 1.4});
  sq::LocalVector g;
  sq::residual(p, x, sq::Cost::kRadial, &g);
  const sq::LocalVector n = numeric_gradient(p, x, sq::Cost::kRadial);
  EXPECT_GT(std::abs(n[sq::kLocalBendX]), 1e-3);  // a bend moves this far-up point
  EXPECT_NEAR(g[sq::kLocalBendX], n[sq::kLocalBendX], 1e-5);
  EXPECT_NEAR(g[sq::kLocalBendY], n[sq::kLocalBendY], 1e-5);
}

TEST(SuperquadricCost, ResidualsVanishOnTheSurfaceAndHaveTheSeedSigns) {
  const auto p = base(true);
  const Eigen::Vector3d c = sq::radial_surface_point(p, {0.2, 0.5, -0.3});
  for (auto cost : {sq::Cost::kSolina, sq::Cost::kRadial}) {
    EXPECT_NEAR(sq::residual(p, sq::from_canonical(p, c), cost), 0, 1e-9);
    EXPECT_GT(sq::residual(p, sq::from_canonical(p, 1.2 * c), cost), 0);
    EXPECT_LT(sq::residual(p, sq::from_canonical(p, 0.8 * c), cost), 0);
  }
  // Radial residual is the distance along the ray (eq. 6); Solina's is F^e1 - 1 scaled by sqrt(a1 a2 a3).
  EXPECT_NEAR(sq::residual(p, sq::from_canonical(p, 1.2 * c), sq::Cost::kRadial), 0.2 * c.norm(), 1e-9);
  const double f = std::pow(1.2, 2 / p.epsilon1);
  EXPECT_NEAR(sq::residual(p, sq::from_canonical(p, 1.2 * c), sq::Cost::kSolina),
              std::sqrt(p.size.prod()) * (std::pow(f, p.epsilon1) - 1), 1e-9);
}

// Central differences of the normal-scaled residual through the solver's retraction.
static sq::LocalVector numeric_normal_gradient(const sq::Parameters& p, const Eigen::Vector3d& x) {
  sq::LocalVector g;
  const double h = 1e-6;
  for (int k = 0; k < sq::kLocalCount; ++k) {
    sq::LocalVector d = sq::LocalVector::Zero();
    d[k] = h;
    g[k] = (sq::normal_scaled_residual(sq::retract(p, d), x) - sq::normal_scaled_residual(sq::retract(p, -d), x)) / (2 * h);
  }
  return g;
}

TEST(SuperquadricCost, NormalScaledDerivativesMatchCentralDifferencesAndTheHandDerivedRow) {
  for (bool deformed : {false, true}) {
    const auto p = base(deformed);
    for (const auto& x : probe_points(p)) {
      sq::LocalVector g;
      const double r = sq::normal_scaled_residual(p, x, &g);
      EXPECT_NEAR(r, sq::normal_scaled_residual(p, x), 1e-12);
      const sq::LocalVector n = numeric_normal_gradient(p, x);
      for (int k = 0; k < sq::kLocalCount; ++k)
        EXPECT_NEAR(g[k], n[k], 1e-5 * (1 + std::abs(n[k]))) << "local coordinate " << k << " deformed " << deformed;
      if (deformed) continue;
      sq::LocalVector hand;
      EXPECT_NEAR(sq::detail::undeformed_normal_scaled_residual(p, x, hand), r, 1e-12);
      for (int k = 0; k < 11; ++k) EXPECT_NEAR(hand[k], g[k], 1e-9 * (1 + std::abs(g[k]))) << k;
    }
  }
}

TEST(SuperquadricCost, NormalScaledResidualIsTheTangentPlaneDistance) {
  // Sphere: the ray is the normal, so it equals the radial distance |c| - 1.
  sq::Parameters sphere;
  EXPECT_NEAR(sq::normal_scaled_residual(sphere, {0.3, -1.1, 0.7}), Eigen::Vector3d(0.3, -1.1, 0.7).norm() - 1, 1e-12);
  // Elongated ellipsoid: near the flank the ray meets the surface obliquely; the residual is the
  // distance to the tangent plane at the radial surface point, below the radial distance.
  sq::Parameters cigar;
  cigar.size = {0.5, 0.5, 2.0};
  const Eigen::Vector3d s = sq::radial_surface_point(cigar, {1, 0, 1});  // on the surface
  const Eigen::Vector3d normal = Eigen::Vector3d(s.x() / 0.25, 0, s.z() / 4).normalized();
  const Eigen::Vector3d x = 1.1 * s;
  EXPECT_NEAR(sq::normal_scaled_residual(cigar, x), (x - s).dot(normal), 1e-12);
  EXPECT_LT(sq::normal_scaled_residual(cigar, x), 0.8 * sq::residual(cigar, x, sq::Cost::kRadial));
  // Signs as the radial residual; zero on the surface; finite on the axes and at the centre.
  EXPECT_NEAR(sq::normal_scaled_residual(cigar, s), 0, 1e-12);
  EXPECT_LT(sq::normal_scaled_residual(cigar, 0.9 * s), 0);
  EXPECT_NEAR(sq::normal_scaled_residual(cigar, {0, 0, 3}), 1.0, 1e-12);
  EXPECT_TRUE(std::isfinite(sq::normal_scaled_residual(cigar, {0, 0, 0})));
}
