// Cleaning a scanned mesh before segmentation: the floating bits (small connected components,
// outlier vertices), sensor noise (Taubin lambda|mu smoothing, which does not shrink the way plain
// Laplacian smoothing does) and the small holes specular dropouts leave.
//
//   sfc::geometry::remove_small_components(mesh, 500);        // fewer than 500 vertices
//   sfc::geometry::remove_outlier_vertices(mesh, 8, 3.0);     // 3 sigma of the k=8 mean distance
//   sfc::geometry::taubin_smooth(mesh, {.iterations = 10});
//   sfc::geometry::fill_small_holes(mesh, 30);                 // boundary loops of <= 30 edges
//
// Every function keeps vertex attributes (normals, labels) aligned with the vertices it keeps and
// returns how many elements it removed or added. Normals are not recomputed: call
// compute_vertex_normals afterwards when positions moved.
#pragma once

#include "sfc/geometry/triangle_mesh.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace sfc::geometry {

// Keeps the vertices with keep[v] != 0 and the triangles whose three vertices are kept.
void keep_vertices(TriangleMesh& mesh, const std::vector<std::uint8_t>& keep);

// Connected components (by shared vertices) as a label per vertex, 0 = largest.
std::vector<int> connected_components(const TriangleMesh& mesh, int* component_count = nullptr);

// Removes components with fewer than `min_vertices` vertices; returns the vertices removed.
std::size_t remove_small_components(TriangleMesh& mesh, int min_vertices);

// Statistical outlier removal: drops vertices whose mean distance to their k nearest vertices
// exceeds the mean of that statistic by `sigmas` standard deviations. Returns vertices removed.
std::size_t remove_outlier_vertices(TriangleMesh& mesh, int neighbours = 8, double sigmas = 3.0);

struct TaubinOptions {
  int iterations = 10;  // lambda/mu pairs
  float lambda = 0.5f;
  float mu = -0.53f;    // |mu| > lambda: the pass-band frequency k_PB = 1/lambda + 1/mu ~ 0.1
  bool keep_boundary = true;
  std::string check() const;
};
// Throws std::invalid_argument on bad options.
void taubin_smooth(TriangleMesh& mesh, const TaubinOptions& options = {});

// Closes boundary loops of at most `max_edges` edges with a fan around their centroid (one new
// vertex per hole, labels and normals interpolated). The longest loop of each component is its
// outer border and is never closed. Returns the number of holes filled.
std::size_t fill_small_holes(TriangleMesh& mesh, int max_edges);

}  // namespace sfc::geometry
