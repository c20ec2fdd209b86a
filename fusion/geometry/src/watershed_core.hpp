// The two halves of Fast Marching Watersheds, shared by segment_watersheds (one mesh) and
// segment_parts (flooded on a coarse mesh, finished on the fine one).
#pragma once

#include "sfc/geometry/watershed_segmentation.hpp"
#include "sfc/geometry/vertex_adjacency.hpp"

#include <vector>

namespace sfc::geometry::detail {

struct FloodResult {
  std::vector<int> region;  // per vertex: merged region id (not compact), or -1 if never reached
  std::vector<int> level;   // per vertex: the level at which the flood reached it
  int minima = 0, merged_regions = 0;
  float height_min = 0, height_max = 0;
};

// Steps 1-5: directional heights, eq. (2) quantization, minima, flooding, merging.
FloodResult flood_watersheds(const TriangleMesh& mesh, const Curvature& curvature, const VertexAdjacency& adjacency,
                             const WatershedOptions& options);

// Where finish_segmentation's per-vertex values come from when they were computed on cells of
// vertices (segment_parts): the cell of each vertex, and optionally each cell's vertex count.
struct CellMap {
  const std::vector<int>* cell_of = nullptr;
  const std::vector<int>* members = nullptr;
};

// Step 6 and statistics: regions under `min_size` vertices become -1, the others are renumbered by
// decreasing size; face labels by majority; per-region statistics with the given curvatures
// (without `statistics`, only the vertex and face counts). region, level, k1 and k2 are per
// vertex, or per cell when `cells.cell_of` is given.
void finish_segmentation(const MeshArrays& mesh, const std::vector<int>& region, const std::vector<int>& level,
                         const std::vector<float>& k1, const std::vector<float>& k2, int min_size, Segmentation& seg,
                         const CellMap& cells = {}, bool statistics = true);

int min_region_size(const WatershedOptions& options, std::size_t vertex_count);

}  // namespace sfc::geometry::detail
