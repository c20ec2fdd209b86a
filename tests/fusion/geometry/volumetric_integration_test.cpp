#include "sfc/geometry/volumetric_integration.hpp"

#include "sfc/geometry/mesh_cleaning.hpp"
#include "undercarriage_scene.hpp"

#include <gtest/gtest.h>

#include <random>

namespace sfc::geometry {
namespace {

// The scene's true height under (x, y): the floor at 0.5 except where a part hangs below.
float true_height(const testing::LabeledGrid& world, float x, float y) {
  const int n = world.grid.width;
  const int c = std::clamp(static_cast<int>(std::lround((x + 0.5f) * (n - 1))), 0, n - 1);
  const int r = std::clamp(static_cast<int>(std::lround((y + 0.5f) * (n - 1))), 0, n - 1);
  return world.grid.at(c, r).z();
}

// Eleven overlapping passes of the floor pan: each pass sees a 0.5 m wide band, shifted by 4 cm
// along y and given in its own sensor frame (the inverse of its pose), with 1 mm range noise.
TEST(VolumetricIntegration, ElevenPassesFuseIntoOneLayer) {
  const int n = 160;
  const float noise = 0.001f;
  std::mt19937 rng(11);
  std::normal_distribution<float> gauss(0.f, noise);
  const auto world = testing::undercarriage_scene(n);
  std::vector<OrganizedGrid> passes;
  std::vector<Eigen::Matrix4d> poses;
  for (int p = 0; p < 11; ++p) {
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    pose.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.01 * p, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose(1, 3) = -0.2 + 0.04 * p;
    const Eigen::Matrix4d inv = pose.inverse();
    const Eigen::Matrix3f R = inv.topLeftCorner<3, 3>().cast<float>();
    const Eigen::Vector3f t = inv.topRightCorner<3, 1>().cast<float>();
    OrganizedGrid g(n, n / 2);
    g.sensor_origins.resize(g.size());
    const int row0 = static_cast<int>(std::lround((pose(1, 3) + 0.5 - 0.25) * (n - 1)));
    for (int r = 0; r < g.height; ++r)
      for (int c = 0; c < n; ++c) {
        const int wr = row0 + r;
        if (wr < 0 || wr >= n) continue;
        const Eigen::Vector3f o = world.grid.origin(c, wr);
        Eigen::Vector3f q = world.grid.at(c, wr);
        q += (q - o).normalized() * gauss(rng);
        g.set(c, r, R * q + t);
        g.sensor_origins[g.index(c, r)] = R * o + t;
      }
    passes.push_back(std::move(g));
    poses.push_back(pose);
  }
  IntegrationOptions o;
  o.voxel_size = 0.008f;
  std::size_t progress_calls = 0;
  TriangleMesh mesh = integrate_passes(passes, poses, o, [&](std::size_t done, std::size_t total) {
    ++progress_calls;
    EXPECT_EQ(total, 11u);
    EXPECT_EQ(done, progress_calls);
  });
  ASSERT_GT(mesh.vertex_count(), 1000u);

  // One layer: on open floor (well away from parts), vertices per unit area match one sheet of
  // cells, and every vertex lies on the floor within a fraction of a voxel.
  std::size_t floor_vertices = 0;
  double sum_sq = 0;
  for (const auto& v : mesh.vertices) {
    if (v.x() < 0.35f || v.x() > 0.45f || v.y() < -0.2f || v.y() > 0.1f) continue;  // open floor patch
    ++floor_vertices;
    sum_sq += (v.z() - 0.5) * (v.z() - 0.5);
    EXPECT_NEAR(v.z(), 0.5f, 0.25f * o.voxel_size);
  }
  const double cells = (0.10 / o.voxel_size) * (0.30 / o.voxel_size);
  EXPECT_GT(floor_vertices, 0.8 * cells);
  EXPECT_LT(floor_vertices, 1.25 * cells) << "a second layer would double this";
  const double rms = std::sqrt(sum_sq / static_cast<double>(floor_vertices));
  EXPECT_LT(rms, noise) << "fusion averages the range noise down";
  // Everywhere: near the true surface, and facing the sensor below.
  std::size_t far = 0;
  for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
    const auto& v = mesh.vertices[i];
    if (std::abs(v.z() - true_height(world, v.x(), v.y())) > 2 * o.voxel_size) ++far;
  }
  EXPECT_LT(far, mesh.vertex_count() / 50) << "vertices off the true surface (steep walls count here)";
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f c = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.f;
    if (c.x() < 0.35f || c.y() < -0.2f || c.y() > 0.1f) continue;
    const Eigen::Vector3f nrm = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    EXPECT_LT(nrm.z(), 0.f) << "floor triangles face down, towards the scanner";
  }
  int components = 0;
  const std::vector<int> component = connected_components(mesh, &components);
  std::vector<int> component_size(components, 0);
  for (int c : component) ++component_size[c];
  EXPECT_GT(component_size[0], static_cast<int>(mesh.vertex_count() * 0.9)) << "the scene is one piece";
  if (std::getenv("DUMP")) {
    for (int c = 0; c < std::min(components, 8); ++c) {
      Eigen::Vector3f lo = Eigen::Vector3f::Constant(9), hi = -lo;
      for (std::size_t v = 0; v < component.size(); ++v)
        if (component[v] == c) lo = lo.cwiseMin(mesh.vertices[v]), hi = hi.cwiseMax(mesh.vertices[v]);
      std::cout << c << ": " << component_size[c] << " " << lo.transpose() << " | " << hi.transpose() << "\n";
    }
  }
  std::cout << "integration: " << mesh.vertex_count() << " vertices, " << mesh.triangle_count() << " triangles, "
            << components << " components, floor rms " << rms * 1e3 << " mm (noise " << noise * 1e3 << " mm)\n";
}

TEST(VolumetricIntegration, OptionsAndPoseCountAreChecked) {
  IntegrationOptions o;
  o.voxel_size = 0.f;
  EXPECT_THROW(TsdfVolume{o}, std::invalid_argument);
  o.voxel_size = 0.01f;
  o.truncation = 0.001f;
  EXPECT_NE(o.check().find("Violated constraint: truncation >= voxel_size"), std::string::npos);
  EXPECT_THROW(integrate_passes({OrganizedGrid(2, 2)}, {Eigen::Matrix4d::Identity(), Eigen::Matrix4d::Identity()}, {}),
               std::invalid_argument);
}

}  // namespace
}  // namespace sfc::geometry
