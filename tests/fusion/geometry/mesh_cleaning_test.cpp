#include "sfc/geometry/mesh_cleaning.hpp"

#include "sfc/geometry/curvature.hpp"
#include "sfc/geometry/normals.hpp"
#include "sfc/geometry/organized_meshing.hpp"
#include "synthetic_surfaces.hpp"

#include <gtest/gtest.h>

#include <random>

namespace sfc::geometry {
namespace {

TriangleMesh sphere_cap(int n, float R, float noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> gauss(0.f, noise);
  const auto g = testing::sample_grid(n, n, -0.4f * R, 0.4f * R, -0.4f * R, 0.4f * R, [&](float x, float y) {
    const Eigen::Vector3f p(x, y, std::sqrt(R * R - x * x - y * y));
    return std::optional<Eigen::Vector3f>(p * (1.f + (noise > 0 ? gauss(rng) / R : 0.f)));
  }, {0, 0, 10 * R});
  return mesh_organized_grid(g);
}

double rms_radius_error(const TriangleMesh& m, float R) {
  double s = 0;
  for (const auto& v : m.vertices) s += (v.norm() - R) * (v.norm() - R);
  return std::sqrt(s / static_cast<double>(m.vertices.size()));
}

TEST(MeshCleaning, SmallComponentsAndOutliersGo) {
  TriangleMesh m = sphere_cap(30, 1.f, 0.f, 0);
  const std::size_t main_vertices = m.vertex_count();
  // A floating triangle far away and a lone vertex.
  const int b = static_cast<int>(m.vertex_count());
  m.vertices.push_back({5, 5, 5}), m.vertices.push_back({5.1f, 5, 5}), m.vertices.push_back({5, 5.1f, 5});
  m.triangles.push_back({b, b + 1, b + 2});
  m.vertices.push_back({-3, 0, 0});
  m.normals.resize(m.vertices.size(), Eigen::Vector3f::UnitZ());
  int count = 0;
  connected_components(m, &count);
  EXPECT_EQ(count, 3);
  TriangleMesh a = m;
  EXPECT_EQ(remove_small_components(a, 10), 4u);
  EXPECT_EQ(a.vertex_count(), main_vertices);
  EXPECT_TRUE(a.is_consistent());
  TriangleMesh o = m;
  EXPECT_EQ(remove_outlier_vertices(o, 4, 3.0), 4u);
  EXPECT_EQ(o.triangle_count(), m.triangle_count() - 1);
}

TEST(MeshCleaning, TaubinRemovesNoiseWithoutShrinking) {
  const float R = 1.f;
  TriangleMesh noisy = sphere_cap(60, R, 0.004f, 5);
  const double before = rms_radius_error(noisy, R);
  TriangleMesh taubin = noisy;
  taubin_smooth(taubin, {});
  const double after = rms_radius_error(taubin, R);
  EXPECT_LT(after, 0.5 * before);
  // Mean radius (shrinkage) of interior vertices stays within 0.1 % of R.
  double mean = 0;
  for (const auto& v : taubin.vertices) mean += v.norm();
  mean /= static_cast<double>(taubin.vertex_count());
  EXPECT_NEAR(mean, R, 1e-3);
  std::cout << "taubin: rms radius error " << before * 1e3 << " -> " << after * 1e3 << " (x1e-3 R)\n";
  TaubinOptions bad;
  bad.mu = -0.2f;
  EXPECT_NE(bad.check().find("Violated constraint: mu < -lambda"), std::string::npos);
}

TEST(MeshCleaning, SmallHolesAreFilledAndTheBorderIsNot) {
  auto g = testing::height_field(30, 1.f, [](float, float) { return 0.f; });
  // A 2x2-pixel hole in the middle: the corner cells keep their three valid pixels, so the
  // boundary loop is an octagon of 8 edges.
  for (int r = 14; r < 16; ++r)
    for (int c = 14; c < 16; ++c) g.valid[g.index(c, r)] = 0;
  TriangleMesh m = mesh_organized_grid(g);
  const std::size_t triangles = m.triangle_count();
  EXPECT_EQ(fill_small_holes(m, 7), 0u);
  EXPECT_EQ(fill_small_holes(m, 20), 1u);
  EXPECT_EQ(m.triangle_count(), triangles + 8);
  EXPECT_EQ(m.vertex_count(), 30u * 30u - 4u + 1u);
  EXPECT_NEAR(m.vertices.back().z(), 0.f, 1e-6f);
  for (const auto& t : m.triangles) {
    const Eigen::Vector3f n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    EXPECT_GT(n.z(), 0.f) << "hole triangles keep the mesh orientation";
  }
  EXPECT_EQ(fill_small_holes(m, 1000), 0u);  // only the outer border is left
}

}  // namespace
}  // namespace sfc::geometry
