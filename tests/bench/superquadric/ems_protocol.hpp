// Synthetic superquadric clouds following the EMS evaluation protocol (Liu et al., CVPR 2022):
// random shapes, partial views, noise and outliers, judged by Chamfer distance to the truth.
// Shared by the benchmark and the recovery tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "sfc/superquadric/distance.hpp"
#include "sfc/superquadric/mesh.hpp"
#include "sfc/superquadric/model.hpp"

namespace sfc::superquadric::bench {

enum class View { kFull, kPatch, kHalf };

struct Setting {
  const char* name;
  View view;
  double noise;          // uniform noise of width a1 * noise per coordinate
  double outlier_ratio;  // outliers N(t, 2 I), count = ratio * N
};

struct Shape {
  Parameters truth;
  std::vector<Eigen::Vector3d> points;
};

inline Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

/// Random truth; `deformed` adds kx, ky ~ U(-0.5, 0.5) and bending k ~ U(0, 1 / (2 a3)).
inline Parameters random_truth(std::mt19937& rng, bool deformed) {
  std::uniform_real_distribution<double> eps(0.004, 2.004), size(0.5, 2.5), t(-0.1, 0.1), taper(-0.5, 0.5),
      unit(0, 1), angle(-M_PI, M_PI);
  Parameters p;
  p.epsilon1 = eps(rng);
  p.epsilon2 = eps(rng);
  p.size = {size(rng), size(rng), size(rng)};
  p.set_rotation_matrix(random_rotation(rng));
  p.translation = {t(rng), t(rng), t(rng)};
  if (deformed) {
    p.taper_x = taper(rng);
    p.taper_y = taper(rng);
    p.bend_curvature = unit(rng) / (2 * p.size[2]);
    p.bend_angle = angle(rng);
  }
  return p;
}

/// Points at about `spacing` on the truth's surface, then the setting's view, noise and outliers.
inline Shape make_shape(std::mt19937& rng, const Setting& s, bool deformed, double spacing = 0.2) {
  Shape shape;
  shape.truth = random_truth(rng, deformed);
  const SurfaceMesh mesh = surface_mesh(shape.truth, 48);
  const int n = std::max(50, static_cast<int>(area(mesh) / (spacing * spacing)));
  std::vector<Eigen::Vector3d> pts = sample_surface(mesh, n, rng());
  if (s.view == View::kPatch) {
    const Eigen::Vector3d seed = pts[std::uniform_int_distribution<std::size_t>(0, pts.size() - 1)(rng)];
    std::sort(pts.begin(), pts.end(), [&](const auto& a, const auto& b) { return (a - seed).squaredNorm() < (b - seed).squaredNorm(); });
    pts.resize(pts.size() * 6 / 10);
  } else if (s.view == View::kHalf) {
    std::normal_distribution<double> g(0, 1);
    const Eigen::Vector3d normal = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    std::vector<Eigen::Vector3d> kept;
    for (const auto& p : pts)
      if ((p - shape.truth.translation).dot(normal) >= 0) kept.push_back(p);
    pts = kept;
  }
  if (s.noise > 0) {
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    const double width = shape.truth.size[0] * s.noise;
    for (auto& p : pts) p += width * Eigen::Vector3d(u(rng), u(rng), u(rng));
  }
  const int outliers = static_cast<int>(s.outlier_ratio * pts.size());
  std::normal_distribution<double> o(0, std::sqrt(2.0));
  for (int i = 0; i < outliers; ++i) pts.push_back(shape.truth.translation + Eigen::Vector3d(o(rng), o(rng), o(rng)));
  std::shuffle(pts.begin(), pts.end(), rng);
  shape.points = std::move(pts);
  return shape;
}

/// Symmetric surface Chamfer distance (mean both ways, summed) between two superquadrics.
inline double surface_chamfer(const Parameters& a, const Parameters& b, int samples = 4000) {
  return surface_chamfer_distance(surface_mesh(a, 48), surface_mesh(b, 48), samples);
}

}  // namespace sfc::superquadric::bench
