#include "scene_builders.hpp"

#include <sfc/range/organized_points.hpp>
#include <sfc/range/scan_format.hpp>
#include <sfc/sim/simulator.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>

namespace sfc::sim {
namespace {

using range::PixelStatus;

// Half the spacing between the neighbouring bins of a code: the quantization error bound.
double half_bin(const range::Calibration& cal, int column, std::uint16_t code) {
  const int bin = code / cal.codes_per_bin();
  const int other = bin + 1 < cal.bins() ? bin + 1 : bin - 1;
  return 0.5 * (cal.at_bin(column, other) - cal.at_bin(column, bin)).norm() / cal.codes_per_bin();
}

TEST(Simulator, FlatPlateGivesTheAnalyticRangeInEveryColumn) {
  Scene scene = testing::empty_scene(0.004);
  const double height = 0.45;  // above the sensor: the outer columns fall beyond the 0.6 m window
  scene.parts.push_back(testing::plate(1, 0.1 + height, 4, 4));
  const Simulator sim(scene, 1);
  const ScannerModel& m = scene.scanner;
  const double beta_near = std::atan(m.baseline / m.range_near), beta_far = std::atan(m.baseline / m.range_far);
  SimulatedProfile profile;
  sim.simulate_profile(0, 2, profile);
  int measured = 0, beyond = 0;
  for (int u = 0; u < m.columns; ++u) {
    const double phi = m.field_of_view_deg * std::numbers::pi / 180 * ((u + 0.5) / m.columns - 0.5);
    const double range = height / std::cos(phi);
    if (range > m.range_far) {
      EXPECT_EQ(profile.codes[u], Simulator::kNoMeasurement) << "column " << u;
      EXPECT_EQ(profile.status[u], static_cast<std::uint8_t>(PixelStatus::no_surface));
      ++beyond;
      continue;
    }
    const double bin = (beta_near - std::atan(m.baseline / range)) / ((beta_near - beta_far) / (m.bins - 1));
    EXPECT_EQ(profile.codes[u], static_cast<std::uint16_t>(std::lround(bin))) << "column " << u;
    EXPECT_EQ(profile.part_ids[u], 1);
    ++measured;
  }
  EXPECT_GT(measured, 400);
  EXPECT_GT(beyond, 20);
}

TEST(Simulator, SpherePointsLieOnTheSphereWithinTheNoise) {
  Scene scene = testing::empty_scene(0.2);
  scene.noise.range_sigma = 0.0005;
  scene.noise.dropout = 0.01;
  const Eigen::Vector3d centre(0.0, 0.02, 0.35);
  const double radius = 0.08;
  scene.parts.push_back(testing::sphere(1, centre, radius));
  const Simulator sim(scene, 7);
  const range::Scan scan = sim.simulate(1);
  const range::ScanPass& pass = scan.passes[0];
  const auto& cal = scan.calibration.calibration;
  const auto grid = range::to_points(pass.range, cal, range::ProfilePoses::per_profile(pass.poses));
  std::size_t checked = 0, dropouts = 0;
  double sum_squared = 0;
  for (std::size_t p = 0; p < grid.height; ++p)
    for (std::size_t c = 0; c < grid.width; ++c) {
      const auto status = static_cast<PixelStatus>(pass.pixel_status[grid.index(c, p)]);
      if (status == PixelStatus::dropout) ++dropouts;
      EXPECT_EQ(grid.is_valid(c, p), status == PixelStatus::measured);
      if (!grid.is_valid(c, p)) continue;
      const double error = (grid.point(c, p).cast<double>() - centre).norm() - radius;
      const double tolerance = 5 * 0.0005 + half_bin(cal, int(c), pass.range.at(c, p)) + 2e-4;
      EXPECT_LT(std::abs(error), tolerance) << "column " << c << " profile " << p;
      sum_squared += error * error;
      ++checked;
    }
  EXPECT_GT(checked, 10000u);
  // Dropouts happen at the configured rate (1 %) among lit pixels.
  EXPECT_NEAR(double(dropouts) / double(checked + dropouts), 0.01, 0.004);
  // Noise and quantization together, not a systematic offset: RMS ~ sqrt(sigma^2 + bin^2 / 12).
  EXPECT_LT(std::sqrt(sum_squared / checked), 0.0015);
}

TEST(Simulator, OcclusionByANearerPartRemovesExactlyTheShadowedPixels) {
  // A plate 0.4 m above the sensor and a small bracket 0.2 m above it. The laser cannot reach
  // the plate behind the bracket; the camera, 0.2 m behind the laser, cannot see the plate
  // where the segment to it crosses the bracket.
  Scene scene = testing::empty_scene(0.3);
  scene.parts.push_back(testing::plate(1, 0.5, 2, 2));
  scene.parts.push_back(testing::plate(2, 0.3, 0.04, 0.1));
  const Simulator sim(scene, 3);
  const ScannerModel& m = scene.scanner;
  std::size_t laser_shadow = 0, camera_shadow = 0, checked = 0;
  SimulatedProfile profile;
  for (std::size_t i = 0; i < sim.profiles_per_pass(); ++i) {
    sim.simulate_profile(0, i, profile);
    const double x = profile.pose.translation().x();
    for (int u = 0; u < m.columns; ++u) {
      const double phi = m.field_of_view_deg * std::numbers::pi / 180 * ((u + 0.5) / m.columns - 0.5);
      // World y of the ray where it crosses the bracket's and the plate's heights (x is right = -y).
      const double y_bracket = -std::tan(phi) * 0.2, y_plate = -std::tan(phi) * 0.4;
      const double margin = 1e-4;
      const double in_x = 0.02 - std::abs(x), in_y = 0.05 - std::abs(y_bracket);
      if (std::abs(in_x) < margin || std::abs(in_y) < margin) continue;
      // The camera ray from the plate point crosses the bracket's height halfway, at y_plate / 2.
      const double cx = 0.02 - std::abs(x - 0.1), cy = 0.05 - std::abs(y_plate / 2);
      if (std::abs(cx) < margin || std::abs(cy) < margin) continue;
      ++checked;
      const PixelStatus status = static_cast<PixelStatus>(profile.status[u]);
      if (in_x > 0 && in_y > 0) {
        EXPECT_EQ(profile.part_ids[u], 2) << "profile " << i << " column " << u;
        EXPECT_EQ(status, PixelStatus::measured) << "profile " << i << " column " << u;
        ++laser_shadow;
      } else if (cx > 0 && cy > 0) {
        EXPECT_EQ(profile.part_ids[u], 1) << "profile " << i << " column " << u;
        EXPECT_EQ(status, PixelStatus::camera_occluded) << "profile " << i << " column " << u;
        EXPECT_EQ(profile.codes[u], Simulator::kNoMeasurement);
        ++camera_shadow;
      } else {
        EXPECT_EQ(profile.part_ids[u], 1) << "profile " << i << " column " << u;
        EXPECT_EQ(status, PixelStatus::measured) << "profile " << i << " column " << u;
      }
    }
  }
  EXPECT_GT(checked, 150000u);
  EXPECT_GT(laser_shadow, 1000u);
  EXPECT_GT(camera_shadow, 1000u);
}

std::string file_bytes(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

Scene noisy_scene() {
  Scene scene = testing::empty_scene(0.06);
  scene.noise.range_sigma = 0.001;
  scene.noise.dropout = 0.05;
  scene.noise.inter_reflections = true;
  scene.parts.push_back(testing::plate(1, 0.5, 2, 2));
  Part ball = testing::sphere(2, {0, 0.0, 0.33}, 0.07);
  ball.specular = 0.3;
  scene.parts.push_back(ball);
  scene.trajectory.passes = {PassPlan{0, 0}, PassPlan{0.05, 10}};
  scene.trajectory.bumps = {Bump{0.02, 0.02, 0.005, 2, 1}};
  return scene;
}

TEST(Simulator, SameSeedGivesByteIdenticalScans) {
  const auto base = std::filesystem::temp_directory_path() / "sfc-sim-determinism";
  std::filesystem::remove_all(base);
  const Scene scene = noisy_scene();
  for (const char* run : {"a", "b"}) {
    const Simulator sim(scene, 99);
    range::write_scan(base / run, sim.simulate(2), to_yaml(scene));
  }
  range::write_scan(base / "c", Simulator(scene, 100).simulate(2), to_yaml(scene));
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(base / "a")) {
    if (!entry.is_regular_file()) continue;
    const auto relative = std::filesystem::relative(entry.path(), base / "a");
    EXPECT_EQ(file_bytes(entry.path()), file_bytes(base / "b" / relative)) << relative;
    ++files;
  }
  EXPECT_GE(files, 13u);
  EXPECT_NE(file_bytes(base / "a" / "pass-00" / "range.sfcb"), file_bytes(base / "c" / "pass-00" / "range.sfcb"))
      << "another seed gives other noise";
}

TEST(Simulator, ProfileStreamMatchesWholeImagesAndTimestamps) {
  const Simulator sim(noisy_scene(), 5);
  const range::ScanPass second = sim.simulate_pass(1);
  ProfileStream stream(sim);
  SimulatedProfile profile;
  std::size_t count = 0;
  while (stream.next(profile)) {
    if (profile.pass == 1) {
      const auto row = second.range.profile(profile.index);
      EXPECT_TRUE(std::equal(row.begin(), row.end(), profile.codes.begin())) << profile.index;
      EXPECT_TRUE(profile.pose.isApprox(second.poses[profile.index]));
    }
    EXPECT_DOUBLE_EQ(profile.timestamp, double(profile.index) / 500.0);
    ++count;
  }
  EXPECT_EQ(count, 2 * sim.profiles_per_pass());
}

TEST(Simulator, InterReflectionsReturnAWrongRange) {
  Scene scene = noisy_scene();
  scene.noise.range_sigma = 0;
  scene.noise.dropout = 0;
  const Simulator sim(scene, 11);
  const range::Scan scan = sim.simulate(1);
  const auto& pass = scan.passes[0];
  const auto grid = range::to_points(pass.range, scan.calibration.calibration, range::ProfilePoses::per_profile(pass.poses));
  std::size_t reflections = 0, wrong = 0;
  for (std::size_t i = 0; i < pass.pixel_status.size(); ++i) {
    if (static_cast<PixelStatus>(pass.pixel_status[i]) != PixelStatus::inter_reflection) continue;
    ++reflections;
    ASSERT_TRUE(grid.valid[i]) << "an inter-reflection is a measurement, just a wrong one";
    EXPECT_EQ(pass.part_ids[i], 2) << "the ground truth keeps the part the laser really lit";
    const double off_sphere = std::abs((grid.points[i].cast<double>() - Eigen::Vector3d(0, 0, 0.33)).norm() - 0.07);
    if (off_sphere > 0.01) ++wrong;
  }
  EXPECT_GT(reflections, 200u);
  EXPECT_GT(wrong, reflections * 9 / 10);
}

}  // namespace
}  // namespace sfc::sim
