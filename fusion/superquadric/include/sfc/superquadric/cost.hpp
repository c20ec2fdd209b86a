// The two fitting costs of the seed paper and their derivatives, one residual per data point:
//
//   Solina (eq. 5):      r = sqrt(a1 a2 a3) (F^e1 - 1)         G = sum r^2
//   radial (eq. 9):      r = |r0| (1 - F^(-e1/2))              G = sum r^2  (signed: > 0 outside)
//
// Derivatives are exact (forward-mode automatic differentiation) with respect to the solver's
// local coordinates around a parameter set: `retract(p, delta)` is the parameter set the solver
// steps to. In those coordinates the rotation is a small rotation vector applied on the right
// (R exp[w]) and bending is the vector b = k (cos alpha, sin alpha), so neither "no rotation" nor
// "no bending" is a singular point the way they are in Euler angles and (k, alpha).
//
//   Eigen::Matrix<double, 15, 1> g;
//   double r = sfc::superquadric::residual(part, point, Cost::kRadial, &g);
#pragma once

#include <string_view>

#include <Eigen/Core>

#include "sfc/superquadric/model.hpp"

namespace sfc::superquadric {

enum class Cost { kSolina, kRadial };
/// Which global deformations the fit may use; the others stay at their current values.
enum class Deformation { kNone, kTaper, kBend, kAll };

std::string_view to_string(Cost cost);
std::string_view to_string(Deformation deformation);

/// Local coordinates, in this order.
enum LocalIndex : int {
  kLocalA1, kLocalA2, kLocalA3, kLocalE1, kLocalE2,
  kLocalRotX, kLocalRotY, kLocalRotZ,     // rotation vector w, canonical frame: R -> R exp[w]
  kLocalTx, kLocalTy, kLocalTz,
  kLocalTaperX, kLocalTaperY,
  kLocalBendX, kLocalBendY,               // b = k (cos alpha, sin alpha)
  kLocalCount
};
using LocalVector = Eigen::Matrix<double, kLocalCount, 1>;

/// The parameter set reached by a step `delta` in local coordinates (no bounds applied).
Parameters retract(const Parameters& params, const LocalVector& delta);

/// Residual of one point; with `gradient`, also its derivative in local coordinates.
double residual(const Parameters& params, const Eigen::Vector3d& point, Cost cost, LocalVector* gradient = nullptr);

/// The radial residual scaled by the cosine between the ray from the centre and the surface
/// normal, (1 - F^(-e1/2)) / |grad log F| * 2 / e1: the distance to the tangent plane at the radial
/// surface point (never more than the radial distance). The fitter's default radial residual
/// (FitOptions::normal_scaled): unlike eq. 9 it has no bias towards rounder, shorter models
/// under noise.
double normal_scaled_residual(const Parameters& params, const Eigen::Vector3d& point, LocalVector* gradient = nullptr);

}  // namespace sfc::superquadric

namespace sfc::superquadric::detail {
/// The solver's hand-derived Jacobian row for an undeformed model (exposed for the tests that
/// check it against the automatic derivatives); fills the first 11 local coordinates.
double undeformed_residual(const Parameters& params, const Eigen::Vector3d& point, Cost cost, LocalVector& gradient);
/// The solver's hand-chained row for a tapered and bent model (all 15 local coordinates).
double deformed_residual(const Parameters& params, const Eigen::Vector3d& point, Cost cost, LocalVector& gradient);
/// The same for the normal-scaled radial residual.
double undeformed_normal_scaled_residual(const Parameters& params, const Eigen::Vector3d& point, LocalVector& gradient);
}  // namespace sfc::superquadric::detail
