#include "sfc/geometry/watershed_segmentation.hpp"

#include "sfc/geometry/organized_meshing.hpp"
#include "sfc/geometry/segmentation_scores.hpp"
#include "undercarriage_scene.hpp"

#include <gtest/gtest.h>

#include <map>

namespace sfc::geometry {
namespace {

TEST(Watersheds, UndercarriageScenePartsAreCorrectlyDetected) {
  const auto scene = testing::undercarriage_scene(200);
  std::vector<int> vmap;
  const TriangleMesh mesh = mesh_organized_grid(scene.grid, {}, &vmap);
  std::vector<int> truth(mesh.vertex_count(), -1);
  for (std::size_t p = 0; p < vmap.size(); ++p)
    if (vmap[p] >= 0) truth[vmap[p]] = scene.labels[p];
  const Curvature curvature = compute_curvature(mesh);
  const Segmentation seg = segment_watersheds(mesh, curvature);

  const HooverScores s = hoover_measures(truth, seg.vertex_labels, 0.8);
  const double rand = rand_index(truth, seg.vertex_labels);
  std::cout << "undercarriage 200x200: minima " << seg.minima << ", merged " << seg.merged_regions << ", kept "
            << seg.regions.size() << "; Hoover T=0.8: " << s.summary() << "; Rand " << rand << "\n";
  std::map<int, int> part_size;
  for (int t : truth) ++part_size[t];
  for (const auto& [part, size] : part_size) {
    if (size < 0.02 * static_cast<double>(truth.size())) continue;
    EXPECT_TRUE(s.is_correctly_detected(part)) << "part " << part << " (" << size << " vertices)";
  }
  EXPECT_EQ(s.truth_regions, 4);
  EXPECT_GT(rand, 0.95);
  ASSERT_EQ(seg.face_labels.size(), mesh.triangle_count());
  // Stats agree with the labels.
  int labeled = 0;
  for (int l : seg.vertex_labels) labeled += l >= 0;
  int counted = 0;
  for (const auto& r : seg.regions) counted += r.vertex_count;
  EXPECT_EQ(counted, labeled);
  for (std::size_t r = 1; r < seg.regions.size(); ++r)
    EXPECT_GE(seg.regions[r - 1].vertex_count, seg.regions[r].vertex_count);
}

TEST(Watersheds, SmoothConvexSurfaceIsOneRegion) {
  const int n = 60;
  OrganizedGrid g(n, n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const float x = -0.3f + 0.6f * c / (n - 1.f), y = -0.3f + 0.6f * r / (n - 1.f);
      g.set(c, r, {x, y, std::sqrt(1.f - x * x - y * y)});
    }
  g.sensor_origins = {{0, 0, 5}};
  const TriangleMesh mesh = mesh_organized_grid(g);
  const Segmentation seg = segment_watersheds(mesh, compute_curvature(mesh));
  ASSERT_EQ(seg.regions.size(), 1u);
  EXPECT_EQ(seg.regions[0].vertex_count, n * n);
  EXPECT_NEAR(seg.regions[0].mean_k1, 1.f, 0.05f);
}

TEST(Watersheds, OptionsAreValidated) {
  WatershedOptions o;
  o.levels = 1;
  EXPECT_NE(o.check().find("levels = 1. Violated constraint: levels >= 2"), std::string::npos);
  TriangleMesh m;
  m.vertices = {{0, 0, 0}};
  EXPECT_THROW(segment_watersheds(m, Curvature{}, {}), std::invalid_argument);
}

TEST(SegmentationScores, HooverCountsEachCase) {
  // truth: A = 0 (10), B = 1 (10), C = 2 (10), D = 3 (10), E = 4 (2)
  // machine: A exact; B split in two halves; C and D together; E missed (noise there); extra noise.
  std::vector<int> truth, machine;
  for (int i = 0; i < 10; ++i) truth.push_back(0), machine.push_back(10);
  for (int i = 0; i < 10; ++i) truth.push_back(1), machine.push_back(i < 5 ? 11 : 12);
  for (int i = 0; i < 10; ++i) truth.push_back(2), machine.push_back(13);
  for (int i = 0; i < 10; ++i) truth.push_back(3), machine.push_back(13);
  for (int i = 0; i < 2; ++i) truth.push_back(4), machine.push_back(-1);
  for (int i = 0; i < 3; ++i) truth.push_back(-1), machine.push_back(14);
  const HooverScores s = hoover_measures(truth, machine, 0.8);
  EXPECT_EQ(s.correct, 1);
  EXPECT_EQ(s.over, 1);
  EXPECT_EQ(s.under, 1);
  EXPECT_EQ(s.missed, 1);
  EXPECT_EQ(s.noise, 1);
  EXPECT_TRUE(s.is_correctly_detected(0));
  EXPECT_FALSE(s.is_correctly_detected(1));
  EXPECT_EQ(s.summary(), "correct 1, over 1, under 1, missed 1, noise 1 (of 5 true, 5 found)");
}

TEST(SegmentationScores, RandIndexMatchesPairCounting) {
  const std::vector<int> a = {0, 0, 1, 1, 2, -1};
  const std::vector<int> b = {5, 5, 5, 7, 7, 7};
  // Brute force over pairs.
  int agree = 0, total = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j, ++total) agree += (a[i] == a[j]) == (b[i] == b[j]);
  EXPECT_DOUBLE_EQ(rand_index(a, b), static_cast<double>(agree) / total);
  EXPECT_DOUBLE_EQ(rand_index(a, {3, 3, 9, 9, 4, -7}), 1.0);
  EXPECT_THROW(rand_index(a, {1}), std::invalid_argument);
  EXPECT_THROW(hoover_measures(a, b, 0.4), std::invalid_argument);
}

}  // namespace
}  // namespace sfc::geometry
