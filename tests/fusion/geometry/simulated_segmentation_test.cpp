// Segmentation of the simulator's scenes against their per-pixel ground truth, the way the 3D range
// brick runs it: each pass cut into 512-profile range images, meshed with the range-mesh plugin's
// options, segmented with segment_parts' defaults (the segment plugin's), scored with the Hoover et
// al. measures at T = 0.8 and the Rand index.
#include "sfc/geometry/normals.hpp"
#include "sfc/geometry/part_segmentation.hpp"
#include "sfc/geometry/segmentation_scores.hpp"
#include "simulated_scan.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>

namespace sfc::geometry {
namespace {

class SimulatedScene : public ::testing::TestWithParam<const char*> {};

TEST_P(SimulatedScene, EveryPartOverTwoPercentIsCorrectlyDetected) {
  const std::string scene = GetParam();
  const auto images = testing::simulated_images(std::string(SFC_SCENES_DIR) + "/" + scene + ".yaml", 512);
  ASSERT_GE(images.size(), 3u);
  HooverScores total;
  double rand_sum = 0;
  for (const auto& im : images) {
    std::vector<int> vmap;
    TriangleMesh mesh = mesh_organized_grid(im.grid, testing::brick_mesh_options(), &vmap);
    compute_vertex_normals(mesh);
    std::vector<int> truth(mesh.vertex_count(), -1);
    for (std::size_t p = 0; p < vmap.size(); ++p)
      if (vmap[p] >= 0) truth[vmap[p]] = im.truth[p];
    const PartSegmentation seg = segment_parts(mesh);
    const HooverScores s = hoover_measures(truth, seg.vertex_labels, 0.8);
    const double rand = rand_index(truth, seg.vertex_labels);
    std::printf("%s profiles %zu-%zu: %zu vertices, %d cells, %zu regions; Hoover T=0.8: %s; Rand %.3f\n",
                scene.c_str(), im.first_profile, im.first_profile + static_cast<std::size_t>(im.grid.height) - 1,
                mesh.vertex_count(), seg.coarse_vertices, seg.regions.size(), s.summary().c_str(), rand);
    std::map<int, int> part_size;
    for (int t : truth)
      if (t >= 0) ++part_size[t];
    for (const auto& [part, size] : part_size) {
      if (size < 0.02 * static_cast<double>(truth.size())) continue;
      EXPECT_TRUE(s.is_correctly_detected(part))
          << scene << " profiles from " << im.first_profile << ": part " << part << " (" << size << " of "
          << truth.size() << " vertices) is not correctly detected; " << s.summary();
    }
    EXPECT_GT(rand, 0.9) << scene << " profiles from " << im.first_profile;
    total.correct += s.correct, total.over += s.over, total.under += s.under, total.missed += s.missed,
        total.noise += s.noise, total.truth_regions += s.truth_regions, total.machine_regions += s.machine_regions;
    rand_sum += rand;
  }
  std::printf("%s, %zu images: %s; mean Rand %.3f\n", scene.c_str(), images.size(), total.summary().c_str(),
              rand_sum / static_cast<double>(images.size()));
}

INSTANTIATE_TEST_SUITE_P(Scenes, SimulatedScene, ::testing::Values("sedan_exhaust", "axle_fuel_tank", "foreign_object"));


// The range-mesh plugin computes its points into reused buffers with one laser origin per profile;
// the points must be the calibration's (Calibration::to_plane, then the profile's pose) and the mesh
// the one the per-pixel origins of to_points give.
TEST(SimulatedScan, PerProfileOriginsGiveTheSamePointsAndMesh) {
  const sim::Simulator simulator(sim::load_scene(std::string(SFC_SCENES_DIR) + "/sedan_exhaust.yaml"), 1);
  const range::Calibration calibration = simulator.geometry().calibration();
  const range::ScanPass scan = simulator.simulate_pass(0);
  const std::size_t width = scan.range.width(), count = 512;
  range::RangeImage image(width, count, scan.range.no_measurement());
  std::copy_n(scan.range.codes().begin(), width * count, image.codes().begin());
  const auto poses = range::ProfilePoses::per_profile({scan.poses.begin(), scan.poses.begin() + count});

  const range::OrganizedPoints per_pixel = range::to_points(image, calibration, poses);
  OrganizedGrid rows(static_cast<int>(width), static_cast<int>(count));
  range::to_points(image, calibration, poses, rows.points, rows.valid, rows.sensor_origins);
  ASSERT_EQ(rows.sensor_origins.size(), count);
  std::size_t measured = 0;
  for (std::size_t p = 0; p < count; ++p)
    for (std::size_t c = 0; c < width; ++c) {
      const std::size_t i = p * width + c;
      ASSERT_EQ(rows.valid[i], per_pixel.valid[i]);
      ASSERT_EQ(rows.sensor_origins[p], per_pixel.origins[i]);
      const auto xz = image.is_measured(c, p) ? calibration.to_plane(static_cast<int>(c), image.at(c, p)) : std::nullopt;
      ASSERT_EQ(rows.valid[i] != 0, xz.has_value()) << c << ", " << p;
      if (!xz) continue;
      ++measured;
      const Eigen::Vector3f expected = (scan.poses[p] * Eigen::Vector3d(xz->x(), 0.0, xz->y())).cast<float>();
      ASSERT_EQ(rows.points[i], expected) << c << ", " << p;
    }
  EXPECT_GT(measured, 200000u);

  OrganizedGrid pixels(static_cast<int>(width), static_cast<int>(count));
  pixels.points = per_pixel.points, pixels.valid = per_pixel.valid, pixels.sensor_origins = per_pixel.origins;
  const TriangleMesh a = mesh_organized_grid(pixels, testing::brick_mesh_options());
  const TriangleMesh b = mesh_organized_grid(rows, testing::brick_mesh_options());
  EXPECT_GT(a.triangle_count(), 400000u);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.triangles, b.triangles);
}

}  // namespace
}  // namespace sfc::geometry
