// The 15-parameter superquadric with global deformations (seed paper §2.2.2, Solina & Bajcsy;
// Jaklič & Solina bending) and the quantities every other part of the library is built on: the
// inside-outside function F (eq. 4), the radial Euclidean distance (eq. 6, with the errata from
// docs/superquadrics.md) and the explicit surface (eq. 3) with signed powers.
//
// A world point is modelled as  p = R · bend(taper(c)) + t,  with c on the undeformed superquadric
// in its own (canonical) frame; to_canonical() undoes the three steps in reverse order.
//
//   sfc::superquadric::Parameters part;
//   part.size = {0.3, 0.3, 1.2};            // a pipe-like part ...
//   part.epsilon1 = 0.2;                    // ... with flat ends
//   part.bend_curvature = 0.5;              // bent with a 2 m radius
//   double f = sfc::superquadric::inside_outside(part, {0.1, 0, 0});  // < 1: inside
//
// Everything here is numerically safe for epsilon in [0.1, 1.9] and for points on the axes or at
// the centre: powers are taken of |x| in the log domain, never of a signed value.
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sfc::superquadric {

/// Bounds the fitter keeps and the model is safe within.
inline constexpr double kMinEpsilon = 0.1;
inline constexpr double kMaxEpsilon = 1.9;

struct Parameters {
  Eigen::Vector3d size{1, 1, 1};      ///< a1 a2 a3, half-extents along canonical x y z (> 0)
  double epsilon1 = 1;                ///< shape along z (north-south), in [0.1, 1.9]
  double epsilon2 = 1;                ///< shape of the xy cross-section, in [0.1, 1.9]
  Eigen::Vector3d rotation{0, 0, 0};  ///< Euler angles phi, theta, psi (Z-Y-Z, as Solina), radians
  Eigen::Vector3d translation{0, 0, 0};
  double taper_x = 0;                 ///< kx in [-1, 1]: x scales by (kx z / a3 + 1)
  double taper_y = 0;                 ///< ky in [-1, 1]
  double bend_curvature = 0;          ///< k >= 0, 1 / bending radius (Jaklič-Solina, about z)
  double bend_angle = 0;              ///< alpha: the bending plane contains z and (cos a, sin a, 0)

  /// R = Rz(phi) Ry(theta) Rz(psi): canonical -> world.
  Eigen::Matrix3d rotation_matrix() const;
  /// Sets `rotation` to the Z-Y-Z angles of a proper rotation matrix (theta in [0, pi]).
  void set_rotation_matrix(const Eigen::Matrix3d& r);

  /// Order: a1 a2 a3 e1 e2 phi theta psi tx ty tz kx ky k alpha (the seed paper's Lambda).
  std::array<double, 15> to_array() const;
  static Parameters from_array(const std::array<double, 15>& values);
};

/// World -> canonical frame of the undeformed superquadric (undo pose, then bending, then tapering).
Eigen::Vector3d to_canonical(const Parameters& params, const Eigen::Vector3d& world);
/// Canonical (undeformed) -> world: taper, bend, rotate, translate.
Eigen::Vector3d from_canonical(const Parameters& params, const Eigen::Vector3d& canonical);

/// F of eq. 4 at a world point: < 1 inside, 1 on the surface, > 1 outside (may be +inf far away).
double inside_outside(const Parameters& params, const Eigen::Vector3d& world);
/// log F, finite for every finite point (use it where F itself would overflow).
double log_inside_outside(const Parameters& params, const Eigen::Vector3d& world);

/// Radial Euclidean distance (eq. 6 with the errata): |r0| · |1 - F^(-e1/2)|, measured in the
/// undeformed canonical frame along the ray from the centre through the point.
double radial_distance(const Parameters& params, const Eigen::Vector3d& world);

/// Explicit surface (eq. 3) in the world frame, eta in [-pi/2, pi/2], omega in [-pi, pi], with
/// signed powers sgn(c)|c|^e so every octant is covered.
Eigen::Vector3d surface_point(const Parameters& params, double eta, double omega);

/// The surface point of the undeformed canonical superquadric on the ray from the centre through
/// `direction` (canonical frame, non-zero).
Eigen::Vector3d radial_surface_point(const Parameters& params, const Eigen::Vector3d& direction);

/// Signed power sgn(c) |c|^e.
double signed_power(double c, double e);

}  // namespace sfc::superquadric
