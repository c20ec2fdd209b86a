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

/// Radial distance scaled by the cosine between the ray from the centre and the surface normal:
/// the distance to the tangent plane at the radial surface point, a first-order Euclidean
/// distance that is never larger than the radial one. F is homogeneous, so the normal there is
/// the direction of grad log F at c itself, and c . grad log F = 2 / e1 (Euler), which gives
///   d = (1 - F^(-e1/2)) / |g|,  g_i = s_i / c_i,
/// with s_i the shares of the three terms in F (they sum to 1). Why: under noise the plain radial
/// cost prefers models whose rays meet the surface square on (rounder, shorter where unseen),
/// because its expected square grows as sigma^2 / cos^2; this residual does not.
// Outside the model the residual is the larger of two lower bounds of the Euclidean distance:
// the tangent-plane distance (the model is convex for e1, e2 <= 2, so that plane supports it) and
// the distance to the model's box [-a1, a1] x [-a2, a2] x [-a3, a3] (it contains the model). Far
// from a thin or pointed model the tangent plane can pass close to a point that is far from the
// surface (a plate seen edge-on would explain anything); the box distance is right there. Until
// 2026-12 the cosine was floored at 0.25 instead, which made the residual of a thin sheet's own
// points, whose rays from the centre meet it at a few degrees, 0.25 x their radial distance: tens
// of times their distance, so that sheets were fitted as thick boxes (from the truth, 0 of 30
// scanner-view sheets kept their thickness). The floor that remains only keeps the division safe.
inline constexpr double kMinNormalCosine = 0.01;

/// Distance from a canonical point to the box [-a1, a1] x [-a2, a2] x [-a3, a3] (0 inside).
template <class T>
T box_distance(const Vec3<T>& c, const T& a1, const T& a2, const T& a3) {
  using std::abs;
  using std::sqrt;
  auto excess = [](const T& x, const T& a) { return value(abs(x)) > value(a) ? T(abs(x) - a) : T(0.0); };
  const T ex = excess(c.x, a1), ey = excess(c.y, a2), ez = excess(c.z, a3);
  const T sq = ex * ex + ey * ey + ez * ez;
  return value(sq) > 0 ? T(sqrt(sq)) : T(0.0);
}

template <class T>
T normal_scaled_radial_residual(const Vec3<T>& c, const T& a1, const T& a2, const T& a3, const T& e1, const T& e2) {
  using std::abs;
  using std::exp;
  using std::log;
  using std::sqrt;
  auto log_ratio = [](const T& x, const T& a) {
    T u = abs(x) / a;
    if (value(u) < kTinyRatio) u = T(kTinyRatio);
    return log(u);
  };
  const T lx = log_ratio(c.x, a1), ly = log_ratio(c.y, a2), lz = log_ratio(c.z, a3);
  const T p2 = 2.0 / e2;
  const T log_xy = log_sum_exp(p2 * lx, p2 * ly);
  const T b = log_xy * (e2 / e1), cz = (2.0 / e1) * lz;
  const T log_f = log_sum_exp(b, cz);
  const T s_xy = exp(b - log_f);
  // g_i = s_i / c_i; a coordinate at the tiny-ratio floor contributes nothing (its share is ~0).
  auto term = [&](const T& share, const T& x, const T& a) {
    return value(abs(x) / a) < kTinyRatio ? T(0.0) : share / x;
  };
  const T gx = term(s_xy * exp(p2 * lx - log_xy), c.x, a1);
  const T gy = term(s_xy * exp(p2 * ly - log_xy), c.y, a2);
  const T gz = term(exp(cz - log_f), c.z, a3);
  const T g = sqrt(gx * gx + gy * gy + gz * gz + 1e-300);
  const T r0 = sqrt(c.x * c.x + c.y * c.y + c.z * c.z + 1e-300);
  const T n = 1.0 - exp(-0.5 * e1 * log_f);
  const T d = value(r0) * value(g) * kMinNormalCosine > 1 ? T(kMinNormalCosine * r0 * n) : T(n / g);
  if (value(n) > 0) {
    const T box = box_distance(c, a1, a2, a3);
    if (value(box) > value(d)) return box;
  }
  return d;
}

/// The same for plain doubles with fewer transcendental calls (the hot path of every cost
/// evaluation): each log-sum-exp also yields its share from the same exp.
inline double normal_scaled_radial_residual(const Vec3<double>& c, const double& a1, const double& a2, const double& a3,
                                            const double& e1, const double& e2) {
  const double ux = std::abs(c.x) / a1, uy = std::abs(c.y) / a2, uz = std::abs(c.z) / a3;
  const double lx = std::log(std::max(ux, kTinyRatio)), ly = std::log(std::max(uy, kTinyRatio)),
               lz = std::log(std::max(uz, kTinyRatio));
  const double p2 = 2 / e2, p1 = 2 / e1;
  double sx = 0, sa = 0;
  const double a = log_sum_exp(p2 * lx, p2 * ly, sx);
  const double log_f = log_sum_exp((e2 / e1) * a, p1 * lz, sa);
  const double gx = ux < kTinyRatio ? 0 : sa * sx / c.x, gy = uy < kTinyRatio ? 0 : sa * (1 - sx) / c.y,
               gz = uz < kTinyRatio ? 0 : (1 - sa) / c.z;
  const double g = std::sqrt(gx * gx + gy * gy + gz * gz + 1e-300);
  const double r0 = std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z + 1e-300);
  const double n = 1 - std::exp(-0.5 * e1 * log_f);
  const double d = r0 * g * kMinNormalCosine > 1 ? kMinNormalCosine * r0 * n : n / g;
  return n > 0 ? std::max(d, box_distance(c, a1, a2, a3)) : d;
}

/// Solina's residual (eq. 5): sqrt(a1 a2 a3) (F^e1 - 1).
template <class T>
T solina_residual(const T& log_f, const T& a1, const T& a2, const T& a3, const T& e1) {
  using std::exp;
  using std::sqrt;
  return sqrt(a1 * a2 * a3) * (exp(e1 * log_f) - 1.0);
}

}  // namespace sfc::superquadric::detail
