// Surface-to-surface distance for judging fits: the symmetric Chamfer distance between two point
// sets (e.g. dense samples of a ground-truth and a fitted surface), used by the tests and the
// benchmark because one surface has several parameter sets.
//
//   auto a = sample_surface(surface_mesh(truth, 48), 5000);
//   auto b = sample_surface(surface_mesh(fit, 48), 5000);
//   double cd = sfc::superquadric::chamfer_distance(a, b);   // mean(a->b) + mean(b->a)
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "sfc/superquadric/mesh.hpp"

namespace sfc::superquadric {

/// mean over a of the distance to the nearest point of b, plus the same from b to a.
double chamfer_distance(std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b);

/// mean over `from` of the distance to the nearest point of `to`.
double mean_nearest_distance(std::span<const Eigen::Vector3d> from, std::span<const Eigen::Vector3d> to);

}  // namespace sfc::superquadric

namespace sfc::superquadric {

/// The exact distance of each of `points` to the nearest triangle of `mesh`, in order (e.g. a
/// median of a fitted surface's samples to the true surface); +inf for every point when `mesh`
/// has no triangles.
std::vector<double> distances_to_mesh(std::span<const Eigen::Vector3d> points, const SurfaceMesh& mesh);

/// mean over `points` of the exact distance to the nearest triangle of `mesh`.
double mean_distance_to_mesh(std::span<const Eigen::Vector3d> points, const SurfaceMesh& mesh);

/// Symmetric surface Chamfer distance between two meshes: area-uniform samples of each against the
/// other's triangles (free of the sampling floor a point-to-point Chamfer has).
double surface_chamfer_distance(const SurfaceMesh& a, const SurfaceMesh& b, int samples = 4000);

}  // namespace sfc::superquadric
