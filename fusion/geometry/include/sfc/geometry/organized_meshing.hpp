// Triangulating an organized grid (a range scan) into a mesh, the way PCL's OrganizedFastMesh does
// but with explicit, sensor-aware rejection rules:
//
//  * every valid pixel becomes a vertex (pixel -> vertex map returned), isolated ones included, so
//    no measurement is lost;
//  * each 2x2 cell is split along its shorter diagonal; a cell with one invalid corner gives the
//    triangle of the other three;
//  * an edge is a depth discontinuity when it runs almost along the viewing ray (the angle between
//    the edge and the ray from the sensor is under `min_edge_ray_angle_deg`) or is longer than
//    `max_edge_length`; triangles with such an edge are dropped;
//  * a triangle is grazing when its normal is more than `max_view_angle_deg` away from the
//    direction to the sensor; it is dropped;
//  * triangles face the sensor (counter-clockwise seen from it) and vertex normals are the
//    area-weighted triangle normals (towards the sensor for isolated vertices).
//
//   sfc::geometry::OrganizedMeshOptions options;
//   options.max_edge_length = 0.02f;                       // 2 cm, in the grid's units
//   std::vector<int> vertex_of_pixel;
//   auto mesh = sfc::geometry::mesh_organized_grid(grid, options, &vertex_of_pixel);
#pragma once

#include "sfc/geometry/organized_grid.hpp"
#include "sfc/geometry/triangle_mesh.hpp"

#include <string>
#include <vector>

namespace sfc::geometry {

struct OrganizedMeshOptions {
  float max_edge_length = 0.f;          // 0: no absolute limit
  float min_edge_ray_angle_deg = 8.f;   // 0: no discontinuity test along rays
  float max_view_angle_deg = 87.f;      // 90: keep every non-degenerate triangle
  bool keep_isolated_vertices = true;   // false: vertices without a triangle are removed

  // Empty when valid; otherwise the Ceres-style message naming the violated constraint.
  std::string check() const;
};

// Throws std::invalid_argument when grid.check() or options.check() fails. `vertex_of_pixel`
// (if given) receives, per pixel, its vertex index or -1.
TriangleMesh mesh_organized_grid(const OrganizedGrid& grid, const OrganizedMeshOptions& options = {},
                                 std::vector<int>* vertex_of_pixel = nullptr);

}  // namespace sfc::geometry
