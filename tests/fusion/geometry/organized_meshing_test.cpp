#include "sfc/geometry/organized_meshing.hpp"

#include "sfc/geometry/normals.hpp"

#include "synthetic_surfaces.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>

namespace sfc::geometry {
namespace {

// A sheet-of-light pass: one profile per row, the scanner 1 m below a ceiling at z = 1 that steps
// down to z = 0.7 for x >= 0 (a 30 cm depth jump, like a muffler hanging under the floor pan).
OrganizedGrid stepped_ceiling(int w, int h, float hole_fraction, unsigned seed) {
  OrganizedGrid g(w, h);
  g.sensor_origins.resize(h);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uni(0.f, 1.f);
  for (int r = 0; r < h; ++r) {
    const float y = 0.004f * static_cast<float>(r);
    g.sensor_origins[r] = {0.f, y, 0.f};
    for (int c = 0; c < w; ++c) {
      if (uni(rng) < hole_fraction) continue;
      const float angle = -0.6f + 1.2f * static_cast<float>(c) / static_cast<float>(w - 1);  // fan of rays
      const float z = angle < 0.f ? 1.f : 0.7f;
      g.set(c, r, {z * std::tan(angle), y, z});
    }
  }
  return g;
}

TEST(OrganizedMeshing, FlatPlaneKeepsEveryPixelAndMakesTwoTrianglesPerCell) {
  const auto g = testing::height_field(40, 1.f, [](float, float) { return 0.f; });
  std::vector<int> vmap;
  const TriangleMesh m = mesh_organized_grid(g, {}, &vmap);
  EXPECT_EQ(m.vertex_count(), 40u * 40u);
  EXPECT_EQ(m.triangle_count(), 2u * 39u * 39u);
  for (std::size_t i = 0; i < vmap.size(); ++i) EXPECT_EQ(vmap[i], static_cast<int>(i));
  for (const auto& n : m.normals) EXPECT_NEAR(n.z(), 1.f, 1e-6f);  // towards the sensor above
  for (const auto& t : m.triangles) {
    const Eigen::Vector3f n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    EXPECT_GT(n.z(), 0.f);
  }
}

TEST(OrganizedMeshing, NoTriangleSpansADepthJumpAndEveryValidPixelIsAVertex) {
  const OrganizedGrid g = stepped_ceiling(101, 60, 0.05f, 7);
  std::vector<int> vmap;
  const TriangleMesh m = mesh_organized_grid(g, {}, &vmap);
  EXPECT_EQ(m.vertex_count(), g.valid_count());
  for (std::size_t i = 0; i < g.size(); ++i) EXPECT_EQ(vmap[i] >= 0, g.valid[i] != 0) << i;
  std::size_t near = 0, far = 0;
  for (const auto& t : m.triangles) {
    const float z0 = m.vertices[t[0]].z();
    for (int k = 1; k < 3; ++k) ASSERT_FLOAT_EQ(m.vertices[t[k]].z(), z0) << "triangle across the jump";
    (z0 < 0.8f ? near : far)++;
  }
  EXPECT_GT(near, 4000u);
  EXPECT_GT(far, 4000u);
}

TEST(OrganizedMeshing, WithoutHolesBothSidesOfTheJumpAreCompletelyTriangulated) {
  const OrganizedGrid g = stepped_ceiling(101, 30, 0.f, 1);
  const TriangleMesh m = mesh_organized_grid(g);
  // Columns 0..49 have angle < 0 (z = 1), 50..100 the near surface: 49 and 50 cells wide, and the
  // column of cells between 49 and 50 spans the jump.
  EXPECT_EQ(m.triangle_count(), 2u * 29u * (49u + 50u));
}

TEST(OrganizedMeshing, AbsoluteEdgeLimitAlsoRejectsTheJump) {
  OrganizedMeshOptions o;
  o.min_edge_ray_angle_deg = 0.f;
  o.max_view_angle_deg = 90.f;
  const OrganizedGrid g = stepped_ceiling(101, 30, 0.f, 1);
  EXPECT_EQ(mesh_organized_grid(g, o).triangle_count(), 2u * 29u * 100u);  // no test: the jump is bridged
  o.max_edge_length = 0.05f;
  EXPECT_EQ(mesh_organized_grid(g, o).triangle_count(), 2u * 29u * (49u + 50u));
}

TEST(OrganizedMeshing, GrazingTrianglesAreDropped) {
  // A plane at 88.5 degrees to the rays from above; 85 degrees tilt is still meshed.
  const float steep = std::tan(88.5f * 3.14159265f / 180.f), ok = std::tan(85.f * 3.14159265f / 180.f);
  OrganizedMeshOptions o;
  o.min_edge_ray_angle_deg = 0.f;
  const auto g_steep = testing::height_field(20, 0.01f, [&](float x, float) { return steep * x; }, 100.f);
  const auto g_ok = testing::height_field(20, 0.01f, [&](float x, float) { return ok * x; }, 100.f);
  EXPECT_EQ(mesh_organized_grid(g_steep, o).triangle_count(), 0u);
  EXPECT_EQ(mesh_organized_grid(g_ok, o).triangle_count(), 2u * 19u * 19u);
  EXPECT_EQ(mesh_organized_grid(g_steep, o).vertex_count(), 400u);
  o.keep_isolated_vertices = false;
  EXPECT_EQ(mesh_organized_grid(g_steep, o).vertex_count(), 0u);
}

TEST(OrganizedMeshing, OneMissingCornerStillGivesTheOtherTriangle) {
  auto g = testing::height_field(2, 1.f, [](float, float) { return 0.f; });
  for (int corner = 0; corner < 4; ++corner) {
    auto h = g;
    h.valid[corner] = 0;
    const TriangleMesh m = mesh_organized_grid(h);
    EXPECT_EQ(m.vertex_count(), 3u);
    ASSERT_EQ(m.triangle_count(), 1u) << corner;
  }
}

TEST(OrganizedMeshing, BadGridAndOptionsAreRejectedWithTheConstraint) {
  OrganizedGrid g(4, 3);
  g.sensor_origins.resize(2);
  try {
    mesh_organized_grid(g);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sensor_origins has 2 entries; valid: 1, height (3) or width*height (12)"),
              std::string::npos)
        << e.what();
  }
  g.sensor_origins.resize(1);
  OrganizedMeshOptions o;
  o.max_view_angle_deg = 120.f;
  try {
    mesh_organized_grid(g, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_view_angle_deg = 120.000000. Violated constraint: 0 < max_view_angle_deg <= 90"),
              std::string::npos)
        << e.what();
  }
}


// The range-mesh plugin keeps one mesher for every image: its buffers carry over from a larger or
// holier grid to the next, and the result must be what a fresh one-shot meshing gives.
TEST(OrganizedMeshing, AReusedMesherGivesWhatOneShotMeshingGives) {
  OrganizedMeshOptions o;
  o.keep_isolated_vertices = false;
  OrganizedMesher mesher(o);
  const OrganizedGrid grids[] = {stepped_ceiling(101, 60, 0.05f, 7), stepped_ceiling(57, 90, 0.3f, 8),
                                 stepped_ceiling(101, 60, 0.f, 9), stepped_ceiling(20, 3, 0.5f, 10)};
  for (const auto& g : grids) {
    std::vector<int> vmap_fresh, vmap_reused;
    const TriangleMesh fresh = mesh_organized_grid(g, o, &vmap_fresh);
    const TriangleMesh& reused = mesher.mesh(g, &vmap_reused);
    EXPECT_EQ(reused.vertices, fresh.vertices);
    EXPECT_EQ(reused.normals, fresh.normals);
    EXPECT_EQ(reused.triangles, fresh.triangles);
    EXPECT_EQ(vmap_reused, vmap_fresh);
    EXPECT_TRUE(reused.is_consistent());
  }
}

// Normals are summed while triangulating; they must equal compute_vertex_normals on the result
// (no isolated vertex here, so none falls back to the sensor direction).
TEST(OrganizedMeshing, NormalsAreTheAreaWeightedTriangleNormals) {
  OrganizedMeshOptions o;
  o.keep_isolated_vertices = false;
  TriangleMesh m = mesh_organized_grid(stepped_ceiling(101, 60, 0.05f, 7), o);
  ASSERT_GT(m.triangle_count(), 8000u);
  const auto normals = m.normals;
  compute_vertex_normals(m);
  EXPECT_EQ(normals, m.normals);
}

TEST(OrganizedMeshing, WriteFillsTheCallersArraysWithTheSameMesh) {
  const OrganizedGrid g = stepped_ceiling(101, 60, 0.05f, 7);
  OrganizedMesher mesher;
  const TriangleMesh m = mesh_organized_grid(g);
  const auto counts = mesher.triangulate(g);
  ASSERT_EQ(counts.vertices, m.vertex_count());
  ASSERT_EQ(counts.triangles, m.triangle_count());
  std::vector<float> xyz(3 * counts.vertices), normals(3 * counts.vertices);
  std::vector<std::uint32_t> indices(3 * counts.triangles);
  std::vector<int> vmap;
  mesher.write(xyz, normals, indices, &vmap);
  for (std::size_t v = 0; v < counts.vertices; ++v)
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(xyz[3 * v + k], m.vertices[v][k]) << v;
      ASSERT_EQ(normals[3 * v + k], m.normals[v][k]) << v;
    }
  for (std::size_t t = 0; t < counts.triangles; ++t)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(indices[3 * t + k], static_cast<std::uint32_t>(m.triangles[t][k])) << t;
  EXPECT_EQ(static_cast<std::size_t>(std::count_if(vmap.begin(), vmap.end(), [](int v) { return v >= 0; })), counts.vertices);
  xyz.pop_back();
  try {
    mesher.write(xyz, normals, indices);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("valid: 3 x the counts triangulate() returned"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sfc::geometry
