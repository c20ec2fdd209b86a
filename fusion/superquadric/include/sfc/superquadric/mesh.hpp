// A closed triangle mesh of a superquadric's surface, fine and even enough to render and to
// measure distances on, and small PLY/OBJ writers for it.
//
// The mesh is a cube-sphere: each face of the box [-a1,a1]x[-a2,a2]x[-a3,a3] is cut into a
// resolution x resolution grid and every grid vertex is pushed along its ray from the centre onto
// the undeformed surface (exact, since F is homogeneous), then deformed and posed. Box-like shapes
// keep their edges on grid lines; the mesh is watertight with outward-facing triangles.
//
//   auto mesh = sfc::superquadric::surface_mesh(part, 32);   // 6 * 32 * 32 * 2 triangles
//   sfc::superquadric::write_ply(mesh, "part.ply");
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sfc/superquadric/model.hpp"

namespace sfc::superquadric {

struct SurfaceMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise seen from outside
};

/// Closed mesh with 6 * resolution^2 quads (two triangles each); resolution >= 1.
SurfaceMesh surface_mesh(const Parameters& params, int resolution);

/// Appends `other` to `mesh` (for writing several parts into one file).
void append(SurfaceMesh& mesh, const SurfaceMesh& other);

/// Total surface area.
double area(const SurfaceMesh& mesh);

/// `count` points uniformly distributed by area over the triangles (deterministic for a seed).
std::vector<Eigen::Vector3d> sample_surface(const SurfaceMesh& mesh, int count, std::uint32_t seed = 1);

/// Writers throw std::runtime_error naming the file when it cannot be written.
void write_ply(const SurfaceMesh& mesh, const std::string& path, bool binary = true);
void write_obj(const SurfaceMesh& mesh, const std::string& path);

}  // namespace sfc::superquadric
