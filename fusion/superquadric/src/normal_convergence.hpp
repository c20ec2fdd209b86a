// Where the surface normals of a cloud converge: for points on a convex surface, near its centre
// even when only one side of it was seen (where the box of the points is centred on that side).
#pragma once

#include <span>

#include <Eigen/Core>

namespace sfc::superquadric::detail {

/// The point nearest, in least squares, to every point's normal line. Normals come from each
/// point's 10 nearest neighbours, and each line is weighted by how planar its neighbourhood is.
Eigen::Vector3d normal_convergence_centre(std::span<const Eigen::Vector3d> points);

}  // namespace sfc::superquadric::detail
