#include "sfc/geometry/curvature.hpp"

#include "sfc/geometry/organized_meshing.hpp"
#include "synthetic_surfaces.hpp"

#include <gtest/gtest.h>

namespace sfc::geometry {
namespace {

// Vertices at least `margin` grid steps from the border of an n x n grid without holes.
template <class F>
void for_interior(int n, int margin, F&& f) {
  for (int r = margin; r < n - margin; ++r)
    for (int c = margin; c < n - margin; ++c) f(r * n + c);
}

TEST(Curvature, SphereWithOutwardNormalsIsConvexOneOverR) {
  const float R = 0.5f;
  const int n = 61;
  const auto g = testing::sample_grid(n, n, -0.3f, 0.3f, -0.3f, 0.3f, [&](float x, float y) {
    return std::optional<Eigen::Vector3f>({x, y, std::sqrt(R * R - x * x - y * y)});
  }, {0.f, 0.f, 5.f});
  const TriangleMesh m = mesh_organized_grid(g);
  ASSERT_EQ(m.vertex_count(), static_cast<std::size_t>(n * n));
  const Curvature k = compute_curvature(m);
  double max_err = 0;
  for_interior(n, 3, [&](int v) {
    ASSERT_TRUE(k.estimated[v]);
    max_err = std::max({max_err, double(std::abs(k.k1[v] - 1 / R)), double(std::abs(k.k2[v] - 1 / R))});
  });
  EXPECT_LT(max_err, 0.02 / R);  // 2 %
}

TEST(Curvature, SphereSeenFromInsideIsConcave) {
  const float R = 0.5f;
  const int n = 41;
  const auto g = testing::sample_grid(n, n, -0.2f, 0.2f, -0.2f, 0.2f, [&](float x, float y) {
    return std::optional<Eigen::Vector3f>({x, y, std::sqrt(R * R - x * x - y * y)});
  }, {0.f, 0.f, 0.f});
  const Curvature k = compute_curvature(mesh_organized_grid(g));
  for_interior(n, 3, [&](int v) {
    EXPECT_NEAR(k.k1[v], -1 / R, 0.02 / R);
    EXPECT_NEAR(k.k2[v], -1 / R, 0.02 / R);
  });
}

TEST(Curvature, CylinderHasOneOverRAroundAndZeroAlongTheAxis) {
  const float R = 0.2f;
  const int n = 61;
  // Axis along y; the visible upper half z = sqrt(R^2 - x^2).
  const auto g = testing::sample_grid(n, n, -0.15f, 0.15f, -0.3f, 0.3f, [&](float x, float y) {
    return std::optional<Eigen::Vector3f>({x, y, std::sqrt(R * R - x * x)});
  }, {0.f, 0.f, 5.f});
  const Curvature k = compute_curvature(mesh_organized_grid(g));
  for_interior(n, 3, [&](int v) {
    EXPECT_NEAR(k.k1[v], 1 / R, 0.03 / R) << v;
    EXPECT_NEAR(k.k2[v], 0.f, 0.03 / R) << v;
    EXPECT_GT(std::abs(k.d2[v].y()), 0.99f) << "min direction along the axis";
    EXPECT_LT(std::abs(k.d1[v].y()), 0.1f) << "max direction around the axis";
  });
}

TEST(Curvature, SaddleHasOppositeCurvaturesAtTheCentre) {
  const float a = 0.5f;  // z = a (x^2 - y^2): concave along x, convex along y for normal +z
  const int n = 81;
  const auto g = testing::height_field(n, 0.2f, [&](float x, float y) { return a * (x * x - y * y); });
  const TriangleMesh m = mesh_organized_grid(g);
  const Curvature k = compute_curvature(m);
  const int centre = (n / 2) * n + n / 2;
  EXPECT_NEAR(k.k1[centre], 2 * a, 0.01);
  EXPECT_NEAR(k.k2[centre], -2 * a, 0.01);
  EXPECT_GT(std::abs(k.d1[centre].y()), 0.999f);
  EXPECT_GT(std::abs(k.d2[centre].x()), 0.999f);
  EXPECT_NEAR(k.normal_curvature(centre, Eigen::Vector3f(1, 1, 0).normalized()), 0.f, 0.01);
}

TEST(Curvature, PlaneIsFlatAndRingsAreValidated) {
  const auto g = testing::height_field(20, 1.f, [](float x, float y) { return 0.3f * x - 0.1f * y; });
  const Curvature k = compute_curvature(mesh_organized_grid(g));
  for (std::size_t v = 0; v < k.k1.size(); ++v) {
    EXPECT_NEAR(k.k1[v], 0.f, 1e-3f);
    EXPECT_NEAR(k.k2[v], 0.f, 1e-3f);
  }
  CurvatureOptions o;
  o.rings = 0;
  EXPECT_THROW(compute_curvature(mesh_organized_grid(g), o), std::invalid_argument);
}

}  // namespace
}  // namespace sfc::geometry
