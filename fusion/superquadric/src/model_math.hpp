// The model's formulas written once over a scalar type T (double, or Dual<N> for derivatives).
// Parameters enter in the fitter's smooth internal form: bending as the vector b = k (cos a, sin a)
// so that "no bending" is not a singular point of the parametrization.
#pragma once

#include <algorithm>
#include <cmath>

#include "dual.hpp"

namespace sfc::superquadric::detail {

template <class T>
struct Vec3 {
  T x, y, z;
};

// Below this |x / a| a coordinate counts as zero: keeps log finite on the axes and at the centre
// without moving any representable surface point.
inline constexpr double kTinyRatio = 1e-12;
// Bending curvatures below this (1 / unit length) are treated as straight when bending a point.
inline constexpr double kTinyCurvature = 1e-12;
// Below this curvature unbending uses its first-order expansion in b = k (cos a, sin a).
inline constexpr double kSmallCurvature = 1e-7;

// log(e^a + e^b). log(1 + t) rather than log1p(t): t is in (0, 1], where the two differ by far
// less than the fit can see, and log is the cheaper call on the hot path.
template <class T>
T log_sum_exp(const T& a, const T& b) {
  using std::exp;
  using std::log;
  if (value(a) >= value(b)) return a + log(1.0 + exp(b - a));
  return b + log(1.0 + exp(a - b));
}

/// log(e^a + e^b) and the share e^a / (e^a + e^b), from one exp.
inline double log_sum_exp(double a, double b, double& share_a) {
  if (a >= b) {
    const double t = std::exp(b - a);
    share_a = 1 / (1 + t);
    return a + std::log(1 + t);
  }
  const double t = std::exp(a - b);
  share_a = t / (1 + t);
  return b + std::log(1 + t);
}

/// Undo tapering: X = (kx z / a3 + 1) x.  The factor is clamped away from zero so points beyond
/// the apex of a fully tapered model stay finite.
template <class T>
Vec3<T> untaper(const Vec3<T>& p, const T& a3, const T& kx, const T& ky) {
  T fx = kx * p.z / a3 + 1.0;
  T fy = ky * p.z / a3 + 1.0;
  if (value(fx) < 1e-3) fx = T(1e-3);
  if (value(fy) < 1e-3) fy = T(1e-3);
  return {p.x / fx, p.y / fy, p.z};
}

/// Undo Jaklič-Solina bending about z, written without 1/k so it stays accurate as k -> 0.
template <class T>
Vec3<T> unbend(const Vec3<T>& p, const T& bx, const T& by) {
  using std::atan2;
  using std::sqrt;
  const T k2 = bx * bx + by * by;
  if (value(k2) < kSmallCurvature * kSmallCurvature) {
    // First order in b (error O(k^2 L^3)): smooth through k = 0, so the solver sees the gradient
    // that starts a bend from a straight model.
    const T kr = p.x * bx + p.y * by;
    return {p.x - 0.5 * bx * p.z * p.z, p.y - 0.5 * by * p.z * p.z, p.z * (1.0 + kr)};
  }
  const T k = sqrt(k2);
  const T ca = bx / k, sa = by / k;
  const T proj = p.x * ca + p.y * sa;       // R: coordinate in the bending plane
  const T kz = k * p.z;
  const T d = 1.0 - k * proj;               // k (1/k - R)
  const T gamma = atan2(kz, d);
  const T k_rho = sqrt(kz * kz + d * d);    // k * distance from the bending centre
  const T r = (proj * (2.0 - k * proj) - k * p.z * p.z) / (1.0 + k_rho);  // 1/k - rho, stably
  const T z = gamma / k;
  const T shift = proj - r;
  return {p.x - shift * ca, p.y - shift * sa, z};
}

/// log F (eq. 4) of a canonical point, by log-sum-exp so no power of a large ratio is formed.
template <class T>
T log_inside_outside_canonical(const Vec3<T>& c, const T& a1, const T& a2, const T& a3, const T& e1, const T& e2) {
  using std::abs;
  using std::log;
  auto log_ratio = [](const T& x, const T& a) {
    T u = abs(x) / a;
    if (value(u) < kTinyRatio) u = T(kTinyRatio);
    return log(u);
  };
  const T lx = log_ratio(c.x, a1), ly = log_ratio(c.y, a2), lz = log_ratio(c.z, a3);
  const T p2 = 2.0 / e2;
  const T log_xy = log_sum_exp(p2 * lx, p2 * ly);
  return log_sum_exp(log_xy * (e2 / e1), (2.0 / e1) * lz);
}

/// Signed radial distance: r0 (1 - F^(-e1/2)), > 0 outside.
template <class T>
T radial_residual(const Vec3<T>& c, const T& log_f, const T& e1) {
  using std::exp;
  using std::sqrt;
  const T r0 = sqrt(c.x * c.x + c.y * c.y + c.z * c.z + 1e-300);
  return r0 * (1.0 - exp(-0.5 * e1 * log_f));
}

/// Solina's residual (eq. 5): sqrt(a1 a2 a3) (F^e1 - 1).
template <class T>
T solina_residual(const T& log_f, const T& a1, const T& a2, const T& a3, const T& e1) {
  using std::exp;
  using std::sqrt;
  return sqrt(a1 * a2 * a3) * (exp(e1 * log_f) - 1.0);
}

}  // namespace sfc::superquadric::detail
