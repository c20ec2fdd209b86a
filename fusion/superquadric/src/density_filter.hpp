// Sparse-point rejection before initialisation: surface samples are dense, glints and
// inter-reflections are scattered through the volume, so a point whose nearest neighbours are far
// compared with the typical point is probably not on the part.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

namespace sfc::superquadric::detail {

/// Indices of points whose mean distance to their k nearest neighbours is at most `factor` times
/// the median of that distance over all points.
std::vector<std::size_t> dense_points(std::span<const Eigen::Vector3d> points, int k = 8, double factor = 2.0);

}  // namespace sfc::superquadric::detail
