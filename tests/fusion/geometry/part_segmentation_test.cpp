#include "sfc/geometry/part_segmentation.hpp"

#include "sfc/geometry/organized_meshing.hpp"
#include "sfc/geometry/segmentation_scores.hpp"
#include "undercarriage_scene.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>

namespace sfc::geometry {
namespace {

TEST(PartSegmentation, OptionsAreValidated) {
  PartSegmentationOptions o;
  o.cell_size = -1;
  EXPECT_NE(o.check().find("cell_size = -1.000000. Violated constraint: cell_size >= 0"), std::string::npos);
  o = {};
  o.watershed.noise_span = -2;
  EXPECT_NE(o.check().find("noise_span"), std::string::npos);
  EXPECT_THROW(segment_parts(TriangleMesh{}, o), std::invalid_argument);
  EXPECT_TRUE(PartSegmentationOptions{}.check().empty());
}

TEST(PartSegmentation, EmptyMeshHasNoRegions) {
  const PartSegmentation seg = segment_parts(TriangleMesh{});
  EXPECT_TRUE(seg.regions.empty());
  EXPECT_TRUE(seg.vertex_labels.empty());
}

// The noise-free undercarriage (floor pan, muffler, pipe, tank meeting the pan along concave
// creases) at 2 mm sampling: the creases alone separate the parts.
TEST(PartSegmentation, UndercarriageCreasesSeparateTheParts) {
  const auto scene = testing::undercarriage_scene(512);
  std::vector<int> vmap;
  const TriangleMesh mesh = mesh_organized_grid(scene.grid, {}, &vmap);
  std::vector<int> truth(mesh.vertex_count(), -1);
  for (std::size_t p = 0; p < vmap.size(); ++p)
    if (vmap[p] >= 0) truth[vmap[p]] = scene.labels[p];
  PartSegmentationOptions o;
  o.cell_size = 0.008f;
  const PartSegmentation seg = segment_parts(mesh, o);
  const HooverScores s = hoover_measures(truth, seg.vertex_labels, 0.8);
  const double rand = rand_index(truth, seg.vertex_labels);
  std::printf("undercarriage 512x512, 8 mm cells: %d cells, Hoover T=0.8: %s; Rand %.3f\n", seg.coarse_vertices,
              s.summary().c_str(), rand);
  std::map<int, int> part_size;
  for (int t : truth) ++part_size[t];
  for (const auto& [part, size] : part_size) {
    if (size < 0.02 * static_cast<double>(truth.size())) continue;
    EXPECT_TRUE(s.is_correctly_detected(part)) << "part " << part;
  }
  EXPECT_GT(rand, 0.95);
  ASSERT_EQ(seg.face_labels.size(), mesh.triangle_count());
}

// A plane seen from below through a grid, with rows [gap_begin, gap_end) missing and the rows after
// the gap lifted by `step` (a second, parallel plane when step > 0).
TriangleMesh plane_with_gap(int gap_begin, int gap_end, float step) {
  const int n = 120;
  OrganizedGrid g(n, n);
  g.sensor_origins.resize(g.size());
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      if (r >= gap_begin && r < gap_end) continue;
      const float x = 0.002f * static_cast<float>(c), y = 0.002f * static_cast<float>(r);
      g.set(c, r, {x, y, 0.4f + (r >= gap_end ? step : 0.f)});
      g.sensor_origins[g.index(c, r)] = {x, y, 0.f};
    }
  return mesh_organized_grid(g);
}

TEST(PartSegmentation, PiecesOfOnePlaneAreJoined) {
  PartSegmentationOptions o;
  o.cell_size = 0.006f;
  // A 3 cm shadow splits the plane: no mesh path, one surface.
  const PartSegmentation joined = segment_parts(plane_with_gap(50, 65, 0.f), o);
  EXPECT_EQ(joined.regions.size(), 1u);
  EXPECT_GE(joined.joined_pieces, 1);
  // The same pieces 15 mm apart in depth are two surfaces (a heat shield under a floor pan).
  const PartSegmentation apart = segment_parts(plane_with_gap(50, 65, 0.015f), o);
  EXPECT_EQ(apart.regions.size(), 2u);
  o.join_surface_pieces = false;
  EXPECT_EQ(segment_parts(plane_with_gap(50, 65, 0.f), o).regions.size(), 2u);
}

TEST(PartSegmentation, GapsNarrowerThanACellAreBridged) {
  PartSegmentationOptions o;
  o.cell_size = 0.006f;
  o.join_surface_pieces = false;
  // One missing row (y = 122 mm) inside a row of 6 mm cells (120-126 mm): still one surface.
  EXPECT_EQ(segment_parts(plane_with_gap(61, 62, 0.f), o).regions.size(), 1u);
  o.bridge_gaps = false;
  EXPECT_EQ(segment_parts(plane_with_gap(61, 62, 0.f), o).regions.size(), 2u);
}


// What the segment plugin asks for: no per-region statistics, the same labels and counts.
TEST(PartSegmentation, WithoutStatisticsTheLabelsAndCountsAreTheSame) {
  const auto scene = testing::undercarriage_scene(256);
  const TriangleMesh mesh = mesh_organized_grid(scene.grid);
  PartSegmentationOptions o;
  o.cell_size = 0.008f;
  const PartSegmentation full = segment_parts(mesh, o);
  o.region_statistics = false;
  const PartSegmentation lean = segment_parts(mesh, o);
  ASSERT_GE(full.regions.size(), 3u);
  EXPECT_EQ(lean.vertex_labels, full.vertex_labels);
  EXPECT_EQ(lean.face_labels, full.face_labels);
  ASSERT_EQ(lean.regions.size(), full.regions.size());
  for (std::size_t r = 0; r < full.regions.size(); ++r) {
    EXPECT_EQ(lean.regions[r].label, full.regions[r].label);
    EXPECT_EQ(lean.regions[r].vertex_count, full.regions[r].vertex_count);
    EXPECT_EQ(lean.regions[r].face_count, full.regions[r].face_count);
    EXPECT_GT(full.regions[r].area, 0.0);
  }
}

// The segment plugin hands a mesh frame's arrays in place (MeshArrays): same result as the mesh.
TEST(PartSegmentation, ArraysInPlaceGiveTheSameSegmentation) {
  const auto scene = testing::undercarriage_scene(128);
  const TriangleMesh mesh = mesh_organized_grid(scene.grid);
  MeshArrays view;
  view.vertices = mesh.vertices, view.triangles = mesh.triangles, view.normals = mesh.normals;
  const PartSegmentation a = segment_parts(mesh), b = segment_parts(view);
  EXPECT_EQ(a.vertex_labels, b.vertex_labels);
  EXPECT_EQ(a.face_labels, b.face_labels);
  EXPECT_EQ(a.coarse_vertices, b.coarse_vertices);
}

TEST(PartSegmentation, AnInconsistentMeshIsRefusedNamingTheProblem) {
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  try {
    segment_parts(mesh);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("triangle 1 names vertex 3; valid: 0 to 2"), std::string::npos) << e.what();
  }
  mesh.triangles = {{0, 1, 2}};
  mesh.normals = {{0, 0, 1}};
  try {
    segment_parts(mesh);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("1 normals for 3 vertices; valid: none or one per vertex"), std::string::npos)
        << e.what();
  }
}


// Cells much smaller than the sampling: one cell per vertex, so the cell table grows many times
// past its first size and must still give every vertex its own cell, in vertex order.
TEST(PartSegmentation, OneCellPerVertexWhenCellsAreTiny) {
  const auto scene = testing::undercarriage_scene(96);
  const TriangleMesh mesh = mesh_organized_grid(scene.grid);
  PartSegmentationOptions o;
  o.cell_size = 1e-5f;
  const PartSegmentation seg = segment_parts(mesh, o);
  EXPECT_EQ(seg.coarse_vertices, static_cast<int>(mesh.vertex_count()));
  EXPECT_EQ(seg.vertex_labels.size(), mesh.vertex_count());
}

}  // namespace
}  // namespace sfc::geometry
