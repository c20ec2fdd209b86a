#include "sfc/superquadric/fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "sfc/superquadric/canonicalize.hpp"
#include "sfc/superquadric/distance.hpp"
#include "sfc/superquadric/mesh.hpp"
#include "ems_protocol.hpp"

namespace sq = sfc::superquadric;

namespace {

std::vector<Eigen::Vector3d> sample(const sq::Parameters& p, int n, std::uint32_t seed = 3) {
  return sq::sample_surface(sq::surface_mesh(p, 40), n, seed);
}

double chamfer(const sq::Parameters& a, const sq::Parameters& b) {
  return sq::surface_chamfer_distance(sq::surface_mesh(a, 40), sq::surface_mesh(b, 40), 3000);
}

sq::Parameters posed(sq::Parameters p) {
  p.rotation = {0.7, 0.9, -0.4};
  p.translation = {0.5, -1.0, 2.0};
  return p;
}

}  // namespace

TEST(SuperquadricFit, RecoversACubeLikeShape) {
  sq::Parameters truth;
  truth.size = {1.0, 0.8, 0.6};
  truth.epsilon1 = truth.epsilon2 = 0.2;
  truth = posed(truth);
  const auto fit = sq::fit_superquadric(sample(truth, 1500));
  EXPECT_LT(chamfer(truth, fit.parameters), 0.01);
  EXPECT_NEAR(fit.parameters.epsilon1, 0.2, 0.03);
  EXPECT_NEAR(fit.parameters.epsilon2, 0.2, 0.03);
  Eigen::Vector3d sizes = fit.parameters.size;
  std::sort(sizes.data(), sizes.data() + 3);
  EXPECT_NEAR(sizes[0], 0.6, 0.01);
  EXPECT_NEAR(sizes[1], 0.8, 0.01);
  EXPECT_NEAR(sizes[2], 1.0, 0.01);
  EXPECT_NEAR((fit.parameters.translation - truth.translation).norm(), 0, 0.01);
  EXPECT_LT(fit.residual.median, 0.005);
  EXPECT_GT(fit.inlier_fraction, 0.9);
}

TEST(SuperquadricFit, RecoversACylinderLikeShapeWithEitherCost) {
  sq::Parameters truth;
  truth.size = {0.5, 0.5, 2.0};
  truth.epsilon1 = 0.2;
  truth.epsilon2 = 1.0;
  truth = posed(truth);
  const auto pts = sample(truth, 1500);
  for (auto cost : {sq::Cost::kRadial, sq::Cost::kSolina}) {
    sq::FitOptions options;
    options.cost = cost;
    const auto fit = sq::fit_superquadric(pts, options);
    EXPECT_LT(chamfer(truth, fit.parameters), 0.015) << sq::to_string(cost);
    EXPECT_NEAR(fit.parameters.size[2], 2.0, 0.03) << sq::to_string(cost);
    EXPECT_NEAR(fit.parameters.size[0], 0.5, 0.02) << sq::to_string(cost);
    // The cylinder axis is recovered (canonical z axis, up to sign).
    const Eigen::Vector3d axis = fit.parameters.rotation_matrix().col(2);
    EXPECT_GT(std::abs(axis.dot(truth.rotation_matrix().col(2))), 0.999) << sq::to_string(cost);
  }
}

TEST(SuperquadricFit, RecoversATaperedCone) {
  sq::Parameters truth;
  truth.size = {0.6, 0.6, 1.2};
  truth.epsilon1 = 0.3;
  truth.epsilon2 = 1.0;
  truth.taper_x = truth.taper_y = 0.7;
  truth = posed(truth);
  sq::FitOptions options;
  options.deformation = sq::Deformation::kTaper;
  const auto fit = sq::fit_superquadric(sample(truth, 2000), options);
  EXPECT_LT(chamfer(truth, fit.parameters), 0.015);
  // Canonical form may flip z, which flips the sign of both tapers together.
  EXPECT_NEAR(std::abs(fit.parameters.taper_x), 0.7, 0.06);
  EXPECT_NEAR(std::abs(fit.parameters.taper_y), 0.7, 0.06);
  EXPECT_GT(fit.parameters.taper_x * fit.parameters.taper_y, 0);
  EXPECT_NEAR(fit.parameters.size[2], 1.2, 0.03);
}

TEST(SuperquadricFit, RecoversABentPipe) {
  sq::Parameters truth;
  truth.size = {0.25, 0.25, 2.0};
  truth.epsilon1 = 0.3;
  truth.epsilon2 = 1.0;
  truth.bend_curvature = 0.25;  // radius 4 m, the arc turns through 1 rad
  truth.bend_angle = 0.6;
  truth = posed(truth);
  sq::FitOptions options;
  options.deformation = sq::Deformation::kBend;
  const auto fit = sq::fit_superquadric(sample(truth, 2000), options);
  EXPECT_LT(chamfer(truth, fit.parameters), 0.015);
  EXPECT_NEAR(fit.parameters.bend_curvature, 0.25, 0.02);
  EXPECT_NEAR(fit.parameters.size[2], 2.0, 0.05);
  EXPECT_NEAR(fit.parameters.size[0], 0.25, 0.01);
}

TEST(SuperquadricFit, RejectsOutliersThatPullAPlainFitAway) {
  sq::Parameters truth;
  truth.size = {1.0, 0.7, 0.5};
  truth.epsilon1 = 0.5;
  truth.epsilon2 = 0.8;
  truth = posed(truth);
  auto pts = sample(truth, 1000);
  std::mt19937 rng(9);
  std::normal_distribution<double> g(0, 1.4);
  for (int i = 0; i < 300; ++i) pts.push_back(truth.translation + Eigen::Vector3d(g(rng), g(rng), g(rng)));
  sq::FitOptions plain;
  plain.robust = false;
  const auto robust = sq::fit_superquadric(pts);
  const auto naive = sq::fit_superquadric(pts, plain);
  EXPECT_LT(chamfer(truth, robust.parameters), 0.03);
  EXPECT_GT(chamfer(truth, naive.parameters), 2 * chamfer(truth, robust.parameters));
  EXPECT_NEAR(robust.inlier_fraction, 1000.0 / 1300.0, 0.08);
}

TEST(SuperquadricFit, ViewpointKeepsTheLineOfSightFree) {
  // A cylinder seen from below: only its lower half is scanned.
  sq::Parameters truth;
  truth.size = {0.4, 0.4, 1.5};
  truth.epsilon1 = 0.2;
  truth.epsilon2 = 1.0;
  truth.rotation = {0, M_PI / 2, 0};  // axis along world x
  truth.translation = {0, 0, 1};
  sq::FitOptions options;
  options.viewpoint = Eigen::Vector3d(0, 0, -2);
  auto towards_sensor = [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(p + (*options.viewpoint - p).normalized() * 0.05); };
  std::vector<Eigen::Vector3d> seen;  // points the sensor sees: lower half, not hidden behind the part itself
  for (const auto& p : sample(truth, 3000))
    if (p.z() < 1.0 && sq::inside_outside(truth, towards_sensor(p)) > 1) seen.push_back(p);
  const auto fit = sq::fit_superquadric(seen, options);
  EXPECT_LT(chamfer(truth, fit.parameters), 0.05);
  int blocked = 0;
  for (const auto& p : seen) {
    blocked += sq::inside_outside(fit.parameters, towards_sensor(p)) < 1;
  }
  EXPECT_LT(blocked, static_cast<int>(seen.size() / 50));
}

TEST(SuperquadricFit, ReportsEveryIterationAndStopsWhenAsked) {
  sq::Parameters truth;
  truth.size = {1, 0.6, 0.4};
  const auto pts = sample(posed(truth), 800);
  std::vector<double> costs;
  sq::FitOptions options;
  options.on_iteration = [&](const sq::IterationReport& it) {
    EXPECT_EQ(it.iteration, static_cast<int>(costs.size()) + 1);
    EXPECT_NE(it.parameters, nullptr);
    costs.push_back(it.cost);
    return true;
  };
  const auto fit = sq::fit_superquadric(pts, options);
  EXPECT_EQ(fit.iterations, static_cast<int>(costs.size()));
  EXPECT_GT(costs.size(), 3u);
  options.on_iteration = [](const sq::IterationReport& it) { return it.iteration < 2; };
  const auto stopped = sq::fit_superquadric(pts, options);
  EXPECT_EQ(stopped.stop_reason, "stopped by callback");
  EXPECT_EQ(stopped.iterations, 2);
}

TEST(SuperquadricFit, StopsAtTheIterationLimitOrTheErrorThreshold) {
  sq::Parameters truth;
  truth.size = {1, 0.6, 0.4};
  truth.epsilon1 = 0.4;
  const auto pts = sample(posed(truth), 800);
  sq::FitOptions options;
  options.start_iterations = 1;
  options.max_iterations = 1;
  const auto limited = sq::fit_superquadric(pts, options);
  // nine starts, refinement, at most two similarity rounds of three (screen + refinement each)
  EXPECT_LE(limited.iterations, 9 + 1 + 2 * 3 * (1 + 1));
  options = {};
  options.error_threshold = 0.05;
  const auto thresholded = sq::fit_superquadric(pts, options);
  EXPECT_EQ(thresholded.stop_reason, "error threshold");
  EXPECT_LT(thresholded.residual.rms, 0.06);
}

TEST(SuperquadricFit, DegenerateInputGivesAClearError) {
  auto message = [](std::vector<Eigen::Vector3d> pts, sq::FitOptions o = {}) {
    try {
      sq::fit_superquadric(pts, o);
    } catch (const sq::FitError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::vector<Eigen::Vector3d> few(10, Eigen::Vector3d(1, 2, 3));
  EXPECT_NE(message(few).find("got 10 points. Violated constraint: at least 11 points"), std::string::npos) << message(few);
  std::vector<Eigen::Vector3d> same(50, Eigen::Vector3d(1, 2, 3));
  EXPECT_NE(message(same).find("identical"), std::string::npos) << message(same);
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 50; ++i) line.emplace_back(i, 2 * i, -i);
  EXPECT_NE(message(line).find("collinear"), std::string::npos) << message(line);
  auto nan = sample(sq::Parameters{}, 100);
  nan[17].y() = std::nan("");
  EXPECT_NE(message(nan).find("Violated constraint: every coordinate finite"), std::string::npos) << message(nan);
  EXPECT_NE(message(nan).find("point 17"), std::string::npos) << message(nan);
  sq::FitOptions bad;
  bad.deformation = sq::Deformation::kAll;
  std::vector<Eigen::Vector3d> fourteen = sample(sq::Parameters{}, 14);
  EXPECT_NE(message(fourteen, bad).find("at least 15 points"), std::string::npos) << message(fourteen, bad);
  bad = {};
  bad.initial = sq::Parameters{};
  bad.initial->epsilon1 = 3;
  EXPECT_NE(message(sample(sq::Parameters{}, 100), bad).find("FitOptions.initial.epsilon1 = 3. Violated constraint: 0.1 <= epsilon1 <= 1.9"),
            std::string::npos);
  // Planar points are a valid (flat) part, not an error.
  std::vector<Eigen::Vector3d> plane;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) plane.emplace_back(0.05 * i, 0.05 * j, 0);
  const auto flat = sq::fit_superquadric(plane);
  EXPECT_TRUE(flat.parameters.size.allFinite());
  EXPECT_LT(flat.residual.median, 0.02);
}

TEST(SuperquadricCanonicalize, KeepsTheSurfaceAndPicksOneRepresentative) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int t = 0; t < 20; ++t) {
    sq::Parameters p;
    p.size = {1 + 0.5 * u(rng), 1 + 0.5 * u(rng), 1 + 0.5 * u(rng)};
    p.epsilon1 = 1 + 0.8 * u(rng);
    p.epsilon2 = 1 + 0.8 * u(rng);
    p.rotation = {3 * u(rng), 1.5 + 1.5 * u(rng), 3 * u(rng)};
    p.translation = {u(rng), u(rng), u(rng)};
    p.taper_x = 0.5 * u(rng);
    p.taper_y = 0.5 * u(rng);
    p.bend_curvature = 0.2 + 0.1 * u(rng);
    p.bend_angle = 3 * u(rng);
    const auto c = sq::canonicalize(p);
    EXPECT_GE(c.size[0], c.size[1]);
    EXPECT_GE(c.rotation_matrix()(2, 2), -1e-12);
    for (int k = 0; k < 30; ++k) {
      const Eigen::Vector3d x = p.translation + 2 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      EXPECT_NEAR(sq::log_inside_outside(c, x), sq::log_inside_outside(p, x), 1e-6);
    }
    const auto twice = sq::canonicalize(c);
    for (int k = 0; k < 15; ++k) EXPECT_NEAR(twice.to_array()[k], c.to_array()[k], 1e-9);
  }
}

TEST(SuperquadricFit, NloptSolverRecoversTheSameShape) {
  sq::Parameters truth;
  truth.size = {0.9, 0.6, 0.4};
  truth.epsilon1 = 0.4;
  truth.epsilon2 = 0.7;
  truth = posed(truth);
  sq::FitOptions options;
  options.solver = sq::Solver::kNloptLbfgs;
  const auto fit = sq::fit_superquadric(sample(truth, 1000), options);
  EXPECT_LT(chamfer(truth, fit.parameters), 0.02);
  EXPECT_NEAR(fit.parameters.epsilon1, 0.4, 0.05);
}

// The plain radial residual (eq. 9) is biased under noise towards rounder models that fall short
// where the data stop; the normal-scaled one (the default) is not. Noisy 60 % patches of the EMS
// protocol, the benchmark's seed, each fitted from its own (clamped) truth, so that what is
// compared is where each residual's optimum lies, not how the start search fared (that depends
// on the last bits of exp and log, which differ between platforms' maths libraries).
TEST(SuperquadricFit, NormalScaledResidualRecoversNoisyPatchesThatPlainRadialMisses) {
  const sq::bench::Setting noisy_patch{"patch60+noise0.1", sq::bench::View::kPatch, 0.1, 0};
  std::mt19937 rng(2026);
  int scaled_ok = 0, plain_ok = 0;
  const int trials = 50;
  for (int t = 0; t < trials; ++t) {
    const auto shape = sq::bench::make_shape(rng, noisy_patch, false);
    sq::FitOptions options;
    options.initial = shape.truth;
    options.initial->epsilon1 = std::clamp(shape.truth.epsilon1, sq::kMinEpsilon, sq::kMaxEpsilon);
    options.initial->epsilon2 = std::clamp(shape.truth.epsilon2, sq::kMinEpsilon, sq::kMaxEpsilon);
    scaled_ok += sq::bench::surface_chamfer(shape.truth, sq::fit_superquadric(shape.points, options).parameters) < 0.1;
    options.normal_scaled = false;
    plain_ok += sq::bench::surface_chamfer(shape.truth, sq::fit_superquadric(shape.points, options).parameters) < 0.1;
  }
  // 45 and 39 of 50 on x86-64.
  EXPECT_GE(scaled_ok, 43) << "plain radial: " << plain_ok;
  EXPECT_GE(scaled_ok, plain_ok + 4) << "plain radial: " << plain_ok;
}

TEST(SuperquadricFit, StatisticsOnASpreadSubsetAgreeWithAllPoints) {
  sq::Parameters truth;
  truth.size = {0.5, 0.3, 0.2};
  truth.epsilon1 = 0.6;
  truth.epsilon2 = 1.2;
  truth = posed(truth);
  auto points = sample(truth, 40000);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.004);
  for (auto& p : points) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  sq::FitOptions all;
  sq::FitOptions some;
  some.statistics_points = 4000;
  const auto a = sq::fit_superquadric(points, all);
  const auto b = sq::fit_superquadric(points, some);
  ASSERT_LT(chamfer(a.parameters, b.parameters), 1e-9) << "the subset must change only the measurement";
  EXPECT_EQ(a.residual.count, 40000U);
  EXPECT_EQ(b.residual.count, 4000U);
  EXPECT_EQ(b.point_count, 40000U);
  EXPECT_NEAR(b.residual.mean, a.residual.mean, 0.05 * a.residual.mean);
  EXPECT_NEAR(b.residual.median, a.residual.median, 0.05 * a.residual.median);
  EXPECT_NEAR(b.residual.p95, a.residual.p95, 0.05 * a.residual.p95);
  EXPECT_NEAR(b.inlier_fraction, a.inlier_fraction, 0.02);
  some.statistics_points = -1;
  EXPECT_FALSE(some.validate().empty());
}

TEST(SuperquadricFit, AWiderSearchRecoversHalfViewsTheFirstStartsMiss) {
  // Half views of the EMS benchmark (seed 2026) where the nine starts and the second chance all
  // led to a wrong basin that leaves a share of the points unexplained; the wider search (all
  // starts, and the box doubled towards each side of each principal axis) finds the right one.
  const sq::bench::Setting half{"half", sq::bench::View::kHalf, 0, 0};
  const std::vector<int> missed = {25, 70, 74, 156, 187, 218};
  std::mt19937 rng(2026);
  int recovered = 0;
  for (int t = 0; t <= missed.back(); ++t) {
    const auto shape = sq::bench::make_shape(rng, half, false);
    if (std::find(missed.begin(), missed.end(), t) == missed.end()) continue;
    const double cd = sq::bench::surface_chamfer(shape.truth, sq::fit_superquadric(shape.points).parameters);
    recovered += cd < 0.1;
    if (cd >= 0.1) std::printf("half view %d: Chamfer %.3f\n", t, cd);
  }
  // All six on x86-64 (without the wider search: none); the start search depends on the last bits
  // of exp and log, so another platform may lose one.
  EXPECT_GE(recovered, 5);
}
