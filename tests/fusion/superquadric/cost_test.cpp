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
