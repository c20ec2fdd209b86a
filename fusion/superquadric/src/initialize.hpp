// Initial guesses from the principal axes of the points (the seed's oriented bounding box).
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "sfc/superquadric/model.hpp"

namespace sfc::superquadric::detail {

struct PrincipalFrame {
  Eigen::Vector3d centre;
  Eigen::Matrix3d axes;           // columns, ascending variance
  Eigen::Vector3d variances;
  Eigen::Vector3d low, high;      // extents along the axes (robust percentiles), relative to centre
};

PrincipalFrame principal_frame(std::span<const Eigen::Vector3d> points);

/// Per choice of principal axis as the model's z axis, three shapes sized to the extents: the
/// ellipsoid (e1 = e2 = 1), a rounded box (0.5) and a pinched shape (1.5); ellipsoids first.
std::vector<Parameters> initial_guesses(const PrincipalFrame& frame);

/// Starts for a view of one side of the part: the box doubled along principal axis `axis` and
/// moved half its extent towards the high (direction >= 0) or low side; the three ellipsoid axis
/// assignments.
std::vector<Parameters> shifted_guesses(const PrincipalFrame& frame, int axis, double direction);

/// shifted_guesses along the principal axis on which `centre` lies furthest from the box centre
/// (relative to the box's extent there), towards it.
std::vector<Parameters> one_sided_guesses(const PrincipalFrame& frame, const Eigen::Vector3d& centre);

/// The same surface (nearly) with the xy cross-section's exponent mirrored, e2 -> 2 - e2, the
/// model turned 45 degrees about z and the xy sizes rescaled (exact for a square <-> a diamond).
Parameters switched_cross_section(const Parameters& params);

/// Candidates that describe (nearly) the same surface with other parameters: the switched cross
/// section, and the two cyclic axis permutations with e1 and e2 exchanged.
std::vector<Parameters> similar_shapes(const Parameters& params);

}  // namespace sfc::superquadric::detail
