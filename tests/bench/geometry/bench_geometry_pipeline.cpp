// Figures for docs/benchmarks.md: an N x N scan (default 512, the Ranger's image) through
// organized meshing, curvature and Fast Marching Watersheds on one core, and volumetric
// integration of P passes (default 11, the seed's exhaust-system model).
//
//   bench_geometry_pipeline [--size 512] [--passes 11] [--repeat 5]
#include "sfc/geometry/curvature.hpp"
#include "sfc/geometry/organized_meshing.hpp"
#include "sfc/geometry/volumetric_integration.hpp"
#include "sfc/geometry/watershed_segmentation.hpp"
#include "undercarriage_scene.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <vector>

namespace {

// Thread CPU time, not wall time: CI and shared build machines run several jobs per core, and the
// figure to report is what this work costs one core.
struct Clock {
  using time_point = double;
  static double now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
  }
};
double ms_since(double t) { return Clock::now() - t; }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int size = 512, passes = 11, repeat = 5, rings = 2;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--size")) size = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--passes")) passes = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--repeat")) repeat = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--rings")) rings = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "unknown option %s; valid: --size N --passes P --repeat R --rings K\n", argv[i]);
      return 2;
    }
  }
  if (size < 8 || passes < 1 || repeat < 1) {
    std::fprintf(stderr, "size = %d, passes = %d, repeat = %d. Violated constraint: size >= 8, passes >= 1, repeat >= 1\n",
                 size, passes, repeat);
    return 2;
  }
  using namespace sfc::geometry;
  const auto scene = testing::undercarriage_scene(size);
  std::vector<double> t_mesh, t_curv, t_seg;
  std::size_t vertices = 0, triangles = 0, regions = 0;
  for (int r = 0; r < repeat; ++r) {
    auto t = Clock::now();
    const TriangleMesh mesh = mesh_organized_grid(scene.grid);
    t_mesh.push_back(ms_since(t));
    t = Clock::now();
    const VertexAdjacency adjacency(mesh);
    CurvatureOptions co;
    co.rings = rings;
    const Curvature k = compute_curvature(mesh, adjacency, co);
    t_curv.push_back(ms_since(t));
    t = Clock::now();
    const Segmentation seg = segment_watersheds(mesh, k, adjacency);
    t_seg.push_back(ms_since(t));
    vertices = mesh.vertex_count(), triangles = mesh.triangle_count(), regions = seg.regions.size();
  }
  const double total = median(t_mesh) + median(t_curv) + median(t_seg);
  std::printf("scan %dx%d: %zu vertices, %zu triangles, %zu regions\n", size, size, vertices, triangles, regions);
  std::printf("  meshing %.1f ms, adjacency + curvature (%d rings) %.1f ms, segmentation %.1f ms: total %.1f ms (median of %d, CPU time of one core; target < 100 ms at 512)\n",
              median(t_mesh), rings, median(t_curv), median(t_seg), total, repeat);

  // Integration: P passes of a size x size/2 band, stepping along y, each in its own frame.
  std::vector<OrganizedGrid> grids;
  std::vector<Eigen::Matrix4d> poses;
  for (int p = 0; p < passes; ++p) {
    OrganizedGrid g(size, size / 2);
    g.sensor_origins.resize(g.size());
    const int row0 = passes > 1 ? p * (size / 2) / (passes - 1) : 0;
    for (int r = 0; r < g.height && row0 + r < size; ++r)
      for (int c = 0; c < size; ++c) {
        g.set(c, r, scene.grid.at(c, row0 + r));
        g.sensor_origins[g.index(c, r)] = scene.grid.origin(c, row0 + r);
      }
    grids.push_back(std::move(g));
    poses.push_back(Eigen::Matrix4d::Identity());
  }
  IntegrationOptions o;
  o.voxel_size = 1.5f / static_cast<float>(size - 1);  // 1.5 pixel spacings
  std::vector<double> t_int;
  std::size_t fused_vertices = 0;
  for (int r = 0; r < std::min(repeat, 3); ++r) {
    const auto t = Clock::now();
    const TriangleMesh fused = integrate_passes(grids, poses, o);
    t_int.push_back(ms_since(t));
    fused_vertices = fused.vertex_count();
  }
  std::printf("integration of %d passes of %dx%d (voxel %.2f mm): %zu vertices in %.0f ms (target < 2000 ms for 11 x 512)\n",
              passes, size, size / 2, o.voxel_size * 1e3, fused_vertices, median(t_int));
  return 0;
}
