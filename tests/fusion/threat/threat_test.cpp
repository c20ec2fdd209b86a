// The threat check on synthetic undersides whose truth is known by construction: a floor, a pipe
// along the vehicle and a cross member across it, sampled as a scanner below sees them, parked
// somewhere else and given noise; then a package added, a part taken away.
#include <sfc/threat/check.hpp>
#include <sfc/threat/reference_store.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

namespace {

using sfc::geometry::PointCloud;
using sfc::threat::Finding;
using sfc::threat::Level;

struct Box {
  Eigen::Vector3d lo, hi;  // axis-aligned, vehicle frame
};

// What a scanner below sees of a floor at z = 0 over [-1, 1] x [-0.5, 0.5] and boxes under it:
// in each 5 mm column the lowest surface, facing down, plus the boxes' sides facing out.
PointCloud underside(const std::vector<Box>& boxes, const Eigen::Isometry3d& park, double noise, std::uint32_t seed,
                     double x_max = 1.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, noise);
  PointCloud c;
  auto add = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& normal) {
    c.positions.push_back((park * (p + Eigen::Vector3d(0, 0, n(rng)))).cast<float>());
    c.normals.push_back((park.linear() * normal).cast<float>());
  };
  const double step = 0.005;
  for (double x = -1.0; x <= x_max; x += step)
    for (double y = -0.5; y <= 0.5; y += step) {
      double z = 0;
      for (const auto& b : boxes)
        if (x >= b.lo.x() && x <= b.hi.x() && y >= b.lo.y() && y <= b.hi.y()) z = std::min(z, b.lo.z());
      add({x, y, z}, {0, 0, -1});
    }
  for (const auto& b : boxes)
    for (double z = b.lo.z(); z < 0; z += step) {
      for (double x = b.lo.x(); x <= b.hi.x(); x += step) add({x, b.lo.y(), z}, {0, -1, 0}), add({x, b.hi.y(), z}, {0, 1, 0});
      for (double y = b.lo.y(); y <= b.hi.y(); y += step) add({b.lo.x(), y, z}, {-1, 0, 0}), add({b.hi.x(), y, z}, {1, 0, 0});
    }
  return c;
}

const std::vector<Box> kVehicle = {
    {{-0.9, 0.2, -0.05}, {0.9, 0.25, 0}},    // a pipe-like rail along x
    {{0.3, -0.45, -0.06}, {0.36, 0.45, 0}},  // a cross member along y
    {{-0.5, -0.3, -0.12}, {-0.2, -0.1, 0}},  // a tank
};

Eigen::Isometry3d parked(double dx, double dy, double yaw_deg) {
  return Eigen::Translation3d(dx, dy, 0) * Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitZ());
}

TEST(ThreatCheck, ACleanInspectionParkedElsewhereIsCleanAndItsParkingIsRecovered) {
  const auto reference = underside(kVehicle, Eigen::Isometry3d::Identity(), 0.0007, 1);
  const Eigen::Isometry3d park = parked(0.02, -0.015, 1.5);
  const auto inspection = underside(kVehicle, park, 0.0007, 2);
  const auto r = sfc::threat::check_underside(reference, inspection);
  EXPECT_EQ(r.level, Level::kInfo) << r.summary();
  EXPECT_TRUE(r.registered) << r.summary();
  EXPECT_TRUE(r.findings.empty()) << r.summary();
  // The registration undoes the parking.
  const Eigen::Matrix4d residual = r.registration * park.matrix();
  const Eigen::Vector3d shift = residual.topRightCorner<3, 1>();
  EXPECT_LT(shift.norm(), 0.003);
  const Eigen::Matrix3d turn = residual.topLeftCorner<3, 3>();
  EXPECT_LT(Eigen::AngleAxisd(turn).angle(), 0.002);
  EXPECT_NEAR(r.threshold, 0.008, 1e-9) << "noise this low leaves the floor of the threshold";
}

TEST(ThreatCheck, APackageUnderTheFloorIsAnAlarmAtItsPlaceWithItsSize) {
  const auto reference = underside(kVehicle, Eigen::Isometry3d::Identity(), 0.0007, 1);
  auto tampered = kVehicle;
  tampered.push_back({{0.55, -0.35, -0.05}, {0.65, -0.30, 0}});  // 10 x 5 x 5 cm: 0.25 L
  const auto r = sfc::threat::check_underside(reference, underside(tampered, parked(-0.01, 0.02, -1.0), 0.0007, 3));
  ASSERT_EQ(r.level, Level::kAlarm) << r.summary();
  ASSERT_EQ(r.findings.size(), 1u) << r.summary();
  const Finding& f = r.findings.front();
  EXPECT_EQ(f.kind, Finding::Kind::kAdded);
  EXPECT_LT((f.centre.head<2>() - Eigen::Vector2d(0.60, -0.325)).norm(), 0.01) << f.describe();
  EXPECT_NEAR(f.size.z(), 0.05, 0.005) << f.describe();
  EXPECT_NEAR(f.volume_m3, 0.25e-3, 0.1e-3) << f.describe();
}

TEST(ThreatCheck, APartTakenAwayIsMissingAndAWarning) {
  const auto reference = underside(kVehicle, Eigen::Isometry3d::Identity(), 0.0007, 1);
  const std::vector<Box> without_tank(kVehicle.begin(), kVehicle.begin() + 2);
  const auto r = sfc::threat::check_underside(reference, underside(without_tank, Eigen::Isometry3d::Identity(), 0.0007, 4));
  ASSERT_EQ(r.level, Level::kWarning) << r.summary();
  ASSERT_FALSE(r.findings.empty());
  EXPECT_EQ(r.findings.front().kind, Finding::Kind::kMissing);
  EXPECT_LT((r.findings.front().centre.head<2>() - Eigen::Vector2d(-0.35, -0.2)).norm(), 0.02) << r.summary();
}

TEST(ThreatCheck, SurfaceOnlyOneScanSawIsCoverageNotAFinding) {
  const auto reference = underside(kVehicle, Eigen::Isometry3d::Identity(), 0.0007, 1, 0.6);  // saw less
  const auto r = sfc::threat::check_underside(reference, underside(kVehicle, Eigen::Isometry3d::Identity(), 0.0007, 5));
  EXPECT_EQ(r.level, Level::kInfo) << r.summary();
  EXPECT_GT(r.inspection_only_cells, 1000u);
}

TEST(ThreatCheck, NoiseRaisesTheThreshold) {
  const auto reference = underside(kVehicle, Eigen::Isometry3d::Identity(), 0.003, 1);
  const auto r = sfc::threat::check_underside(reference, underside(kVehicle, Eigen::Isometry3d::Identity(), 0.003, 6));
  EXPECT_GT(r.threshold, 0.015) << "6 sigma of the differences of two 3 mm-noise scans";
  EXPECT_EQ(r.level, Level::kInfo) << r.summary();
}

TEST(ReferenceStore, SavesAndLoadsAVehiclesReference) {
  const auto dir = std::filesystem::temp_directory_path() / ("sfc-threat-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  sfc::threat::ReferenceStore store(dir);
  EXPECT_FALSE(store.load("AB-123").has_value());
  sfc::threat::Reference ref{"AB-123", 42, 1000, 3, 0.9, underside(kVehicle, Eigen::Isometry3d::Identity(), 0, 1)};
  store.save(ref);
  const auto back = store.load("AB-123");
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->inspection_id, 42u);
  EXPECT_EQ(back->surface.size(), ref.surface.size());
  EXPECT_TRUE(back->surface.has_normals());
  EXPECT_EQ(store.vehicles(), std::vector<std::string>{"AB-123"});
  // A broken metadata file is an error naming it, not a missing reference.
  std::ofstream(dir / "AB-123" / "reference.json") << "{\"vehicle_id\": 7";
  try {
    store.load("AB-123");
    FAIL() << "a broken reference.json loaded";
  } catch (const sfc::threat::ReferenceError& e) {
    EXPECT_NE(std::string(e.what()).find("reference.json"), std::string::npos) << e.what();
  }
  EXPECT_THROW(store.load("../etc"), sfc::threat::ReferenceError);
  std::filesystem::remove_all(dir);
}

}  // namespace
