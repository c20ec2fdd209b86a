// Segmenting a scanned mesh into visual parts at the scale of the parts, not of the sensor's noise.
//
// A sheet-of-light scan samples the surface every millimetre but quantizes range into bins of a few
// millimetres: at the scale of one or two rings the mesh is a staircase, and every step is a crease
// as sharp as a real one between two parts. Curvature fitted over a neighbourhood of radius s falls
// as 1/s^2 on such steps (height step / s^2) but only as 1/s on a real crease (its turning angle /
// s), so the parts separate from the noise once s spans several steps. segment_parts therefore:
//
//  1. clusters the vertices into cubic cells of `cell_size` (default `cell_factor` median edge
//     lengths): the coarse vertex is its cell's mean point and mean normal, and coarse vertices are
//     neighbours where a mesh edge joins their cells, so a depth jump the meshing cut stays a
//     boundary unless its sides come within one cell of each other;
//  2. computes principal curvatures on that coarse graph (`curvature.rings` rings of cells);
//  3. floods Fast Marching Watersheds there (eqs. 1-2; see watershed_segmentation.hpp), with the
//     quantization range of eq. (2) set from the noise of the heights (`watershed.noise_below` and
//     `watershed.noise_span` robust standard deviations around the median, the deviation at least
//     `noise_floor_per_cell`), so that one level means the same saliency on every scan;
//  4. joins regions that are pieces of one plane or one cylinder cut apart by occlusion (a floor
//     pan in the shadow of a pipe, an axle beam behind its differential): no mesh path links them;
//  5. gives every fine vertex its cell's region, drops regions under the size threshold (counted in
//     fine vertices) and reports the statistics on the fine mesh.
//
//   sfc::geometry::PartSegmentationOptions options;          // defaults suit the simulated Ranger
//   auto seg = sfc::geometry::segment_parts(mesh, options);  // mesh with vertex normals
//   mesh.vertex_labels = seg.vertex_labels;
#pragma once

#include "sfc/geometry/curvature.hpp"
#include "sfc/geometry/watershed_segmentation.hpp"

#include <string>

namespace sfc::geometry {

struct PartSegmentationOptions {
  float cell_size = 0.f;      // metres; 0: cell_factor x the median edge length
  float cell_factor = 4.f;
  // Cells ignore the mesh's connected components: where a cell straddles a gap narrower than a
  // cell (a line of dropouts, a missed profile) it joins both sides, so the gap does not split the
  // surface. false: a cell never joins two components.
  bool bridge_gaps = true;
  CurvatureOptions curvature; // fitted on the coarse graph
  // The least height noise assumed, as a turning angle per cell (radians): watershed.noise_floor is
  // this / cell size unless set. Only noise-free meshes (synthetic surfaces) fall back to it.
  float noise_floor_per_cell = 0.01f;
  // Eq. (2)'s range runs from 4 robust standard deviations of the heights below their median to 20
  // above (a level is 1.5 sigma; convex ground needs few levels, concave creases many) and basins
  // shallower than 8 levels (12 sigma) merge: tuned on the simulator's three scenes, where every
  // part is found for merge depths 5 to 10 (cell factor 4) and seeds 1 to 3 (docs/geometry.md).
  WatershedOptions watershed = default_watershed();
  // Joining occluded pieces of one surface (step 4): flat regions on one plane, cylindrical ones on
  // one cylinder. Tolerances: piece_distance metres (0: one cell), piece_angle_deg, and regions are
  // flat under flat_curvature (1/m; 0: 0.05 / cell).
  bool join_surface_pieces = true;
  float piece_distance = 0.f;
  float piece_angle_deg = 8.f;
  float flat_curvature = 0.f;
  // Per-region area, centroid, box and mean curvatures; false: only the vertex and face counts
  // (the segment plugin: its parts frame carries the labels alone). Labels are the same either way.
  bool region_statistics = true;
  std::string check() const;

  static WatershedOptions default_watershed() {
    WatershedOptions o;
    o.noise_span = 20.f;
    o.noise_below = 4.f;
    o.merge_depth = 8;
    return o;
  }
};

struct PartSegmentation : Segmentation {
  float cell_size = 0;     // what was used
  int coarse_vertices = 0;
  int joined_pieces = 0;   // joins made by step 4
};

// Throws std::invalid_argument on bad options or an inconsistent mesh. Normals are computed when
// the mesh has none. Takes a TriangleMesh, or any mesh's arrays in place (MeshArrays).
PartSegmentation segment_parts(const MeshArrays& mesh, const PartSegmentationOptions& options = {});

}  // namespace sfc::geometry
