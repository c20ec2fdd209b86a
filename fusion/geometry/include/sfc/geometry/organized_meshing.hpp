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

#include <cstdint>
#include <span>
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

// The same meshing for a stream of scans (the range-mesh plugin): the mesher keeps its buffers and
// its last mesh between calls, so images of one size allocate nothing after the first. Results are
// those of mesh_organized_grid.
//
//   sfc::geometry::OrganizedMesher mesher(options);            // throws on bad options
//   for (const auto& grid : grids) use(mesher.mesh(grid));     // valid until the next call
class OrganizedMesher {
 public:
  explicit OrganizedMesher(const OrganizedMeshOptions& options = {});
  // Throws std::invalid_argument when grid.check() fails.
  const TriangleMesh& mesh(const OrganizedGrid& grid, std::vector<int>* vertex_of_pixel = nullptr);
  // Moves the last mesh out (the next call allocates afresh).
  TriangleMesh take();

  // The same in two steps, to write the mesh straight into the caller's arrays (a mesh frame's)
  // rather than into a TriangleMesh: triangulate() says how large they must be, write() fills
  // them (3 floats per vertex and normal, 3 indices per triangle; std::invalid_argument when the
  // sizes differ). `grid` must live until write() returns.
  struct Counts {
    std::size_t vertices = 0, triangles = 0;
  };
  Counts triangulate(const OrganizedGrid& grid);
  void write(std::span<float> xyz, std::span<float> normals, std::span<std::uint32_t> indices,
             std::vector<int>* vertex_of_pixel = nullptr) const;

 private:
  template <class Index>
  void write_arrays(float* xyz, float* normals, Index* indices, std::vector<int>* vertex_of_pixel) const;

  OrganizedMeshOptions options_;
  TriangleMesh mesh_;
  const OrganizedGrid* grid_ = nullptr;
  std::vector<std::uint8_t> right_ok_, down_ok_;
  std::vector<int> vmap_;                       // per pixel: its vertex, or -1
  std::vector<Triangle> triangles_;             // pixel indices
  std::vector<Eigen::Vector3f> pixel_normals_;  // per pixel: sum of its triangles' normals
};

// Throws std::invalid_argument when grid.check() or options.check() fails. `vertex_of_pixel`
// (if given) receives, per pixel, its vertex index or -1.
TriangleMesh mesh_organized_grid(const OrganizedGrid& grid, const OrganizedMeshOptions& options = {},
                                 std::vector<int>* vertex_of_pixel = nullptr);

}  // namespace sfc::geometry
