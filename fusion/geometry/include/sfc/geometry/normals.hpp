// Vertex normals of a triangle mesh and unit triangle normals.
//
// Vertex normals are the sum of the incident triangles' (b-a)x(c-a), i.e. area-weighted, which
// is cheap and stable on the near-regular grids scans give. A vertex without triangles gets a
// zero normal, so callers can tell and substitute (e.g. the direction to the sensor).
//
//   sfc::geometry::compute_vertex_normals(mesh);   // fills mesh.normals
#pragma once

#include "sfc/geometry/triangle_mesh.hpp"

#include <vector>

namespace sfc::geometry {

void compute_vertex_normals(TriangleMesh& mesh);
std::vector<Eigen::Vector3f> triangle_normals(const TriangleMesh& mesh);
// Twice the triangle area (the norm of the cross product) for each triangle.
std::vector<float> triangle_double_areas(const TriangleMesh& mesh);

}  // namespace sfc::geometry

namespace sfc::geometry {

// Normals of an unorganized cloud: the smallest principal axis of each point's k nearest
// neighbours, turned towards `viewpoint`. Fills cloud.normals.
void estimate_point_normals(PointCloud& cloud, int neighbours = 12,
                            const Eigen::Vector3f& viewpoint = Eigen::Vector3f::Zero());

}  // namespace sfc::geometry
