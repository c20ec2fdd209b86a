// Principal curvatures and directions at every vertex of a triangle mesh.
//
// Method: at each vertex, a quadratic height function z = a x^2 + b xy + c y^2 + d x + e y is fitted
// by least squares to the vertex's k-ring neighbours in a tangent frame whose z axis is the vertex
// normal (Monge patch, as in Cazals & Pouget's jet fitting of degree 2); the shape operator of the
// patch gives the curvatures and directions.
//
// Sign convention: convex is positive for the mesh's normals. With outward normals a sphere of
// radius R has k1 = k2 = +1/R, a cylinder k1 = +1/R (around) and k2 = 0 (along); flip the normals
// and the signs flip. k1 >= k2 always; d1, d2 are unit tangent vectors.
//
//   auto curv = sfc::geometry::compute_curvature(mesh);   // uses mesh.normals (computed if empty)
//   float mean = 0.5f * (curv.k1[v] + curv.k2[v]);
#pragma once

#include "sfc/geometry/triangle_mesh.hpp"
#include "sfc/geometry/vertex_adjacency.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace sfc::geometry {

struct CurvatureOptions {
  int rings = 2;  // neighbourhood depth of the fit; 1 is noisier, 3 smoother
  std::string check() const;
};

struct Curvature {
  std::vector<float> k1, k2;            // max, min principal curvature
  std::vector<Eigen::Vector3f> d1, d2;  // their directions
  std::vector<std::uint8_t> estimated;  // 0 where too few neighbours (curvatures left at 0)

  // Normal curvature along tangent direction t at vertex v (Euler's formula).
  float normal_curvature(int v, const Eigen::Vector3f& t) const;
};

// Throws std::invalid_argument on bad options or an inconsistent mesh.
Curvature compute_curvature(const TriangleMesh& mesh, const CurvatureOptions& options = {});
// The same with the mesh's adjacency built once by the caller (shared with segmentation).
Curvature compute_curvature(const TriangleMesh& mesh, const VertexAdjacency& adjacency,
                            const CurvatureOptions& options = {});

}  // namespace sfc::geometry
