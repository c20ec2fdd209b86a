// The scanner's view of an undercarriage part, generated analytically: parts of the shapes and
// sizes found under a vehicle (pipes, boxes, cans, tanks, thin sheets, tapered mufflers, bent
// pipes), seen from below through the sheet of light of a profile scanner moving along a pass.
// Shared by the benchmark (sfc-bench-superquadric, the "view" rows) and the recovery tests.
//
// What the scanner sees, as the simulator's scenes set it up (configs/scenes/*.yaml): the laser
// sits 0.1 m above the ground and moves along the pass (world x, turned by a small heading); each
// profile is a fan of rays within +-45 degrees of vertical in the plane across the pass, ranged
// from 0.1 to 0.6 m. A surface point is measured from the laser position of the profile whose
// plane contains it, if
//   - its outward normal faces that position (self-occlusion of the convex shapes; deformed ones
//     are also marched along the ray, since a bent pipe can hide part of itself),
//   - the incidence is under 80 degrees (grazing cut-off),
//   - the ray lies within the fan and the range window,
//   - and, with an occluder, the ray misses a horizontal slab (a strip, like a crossmember)
//     hanging between the scanner and the part.
// Kept points are thinned with probability cos(incidence) (a ray grid samples a surface by its
// projected area), their range is quantized into 2-3 mm bins (one bin width and phase per trial)
// and gets Gaussian noise; inter-reflection outliers are seen points displaced along their ray
// (most farther, some nearer). Every point carries the laser position it was measured from.
//
//   std::mt19937 rng(2026);
//   const ViewSetting below{"below", {PartKind::kPipe, PartKind::kBox}};
//   const ScannerView view = make_view(rng, below);
//   fit(view.points, view.origins);   // judged against view.truth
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

enum class PartKind { kPipe, kBox, kCan, kTank, kSheet, kMuffler, kBentPipe };

inline const char* to_string(PartKind k) {
  switch (k) {
    case PartKind::kPipe: return "pipe";
    case PartKind::kBox: return "box";
    case PartKind::kCan: return "can";
    case PartKind::kTank: return "tank";
    case PartKind::kSheet: return "sheet";
    case PartKind::kMuffler: return "muffler";
    case PartKind::kBentPipe: return "bent pipe";
  }
  return "?";
}

inline bool deformed(PartKind k) { return k == PartKind::kMuffler || k == PartKind::kBentPipe; }

struct ViewSetting {
  const char* name;
  std::vector<PartKind> kinds;   // one drawn uniformly per trial
  double noise_sigma = 0.0005;   // Gaussian range noise (m), after quantization
  double outlier_ratio = 0;      // share of the seen points displaced along their ray
  bool occluder = false;         // a slab between the scanner and the part
  bool within_field = true;      // the whole part within the fan and the range window
};

struct ScannerView {
  PartKind kind = PartKind::kPipe;
  Parameters truth;
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> origins;  // the laser position each point was measured from
  std::size_t outliers = 0;              // how many of the points are inter-reflections
};

/// The scanner of configs/scenes (sensor height, fan, range window, grazing limit).
struct ScannerModel {
  double height = 0.1;
  double half_fan = 45 * M_PI / 180;
  double range_near = 0.1, range_far = 0.6;
  double grazing_limit = 80 * M_PI / 180;
};

namespace view_detail {

inline double uniform(std::mt19937& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

inline Eigen::Matrix3d rot(const Eigen::Vector3d& axis, double angle) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

// Canonical z horizontal (pipes, cans on their side, mufflers): yaw about world z, then a tilt.
inline Eigen::Matrix3d lying(std::mt19937& rng) {
  return rot(Eigen::Vector3d::UnitZ(), uniform(rng, -M_PI, M_PI)) * rot(Eigen::Vector3d::UnitX(), uniform(rng, -0.17, 0.17)) *
         rot(Eigen::Vector3d::UnitY(), M_PI / 2) * rot(Eigen::Vector3d::UnitZ(), uniform(rng, -M_PI, M_PI));
}
// Canonical z vertical (boxes, tanks, sheets, upright cans): yaw, and a tilt of up to 10 degrees.
inline Eigen::Matrix3d upright(std::mt19937& rng) {
  return rot(Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), 0) + Eigen::Vector3d(1e-9, 0, 0), uniform(rng, 0, 0.17)) *
         rot(Eigen::Vector3d::UnitZ(), uniform(rng, -M_PI, M_PI));
}

}  // namespace view_detail

/// A part of `kind` at its real size (metres), posed as such parts hang: pipes and mufflers lying
/// in any horizontal direction, boxes, tanks and sheets upright, cans either way; all tilted by
/// up to 10 degrees. Not yet placed (translation 0).
inline Parameters random_part(std::mt19937& rng, PartKind kind) {
  using view_detail::uniform;
  Parameters p;
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  switch (kind) {
    case PartKind::kPipe:
    case PartKind::kBentPipe: {
      const double radius = uniform(rng, 0.012, 0.045);
      p.size = {radius, radius * uniform(rng, 0.95, 1.05), uniform(rng, 0.12, 0.6)};
      p.epsilon1 = uniform(rng, 0.1, 0.3);
      p.epsilon2 = uniform(rng, 0.9, 1.0);
      r = view_detail::lying(rng);
      if (kind == PartKind::kBentPipe) {
        // Half the arc turns through 0.25-1 rad.
        p.bend_curvature = std::min(uniform(rng, 0.25, 1.0) / p.size[2], M_PI / (2 * p.size[2]) * 0.99);
        p.bend_angle = uniform(rng, -M_PI, M_PI);
      }
      break;
    }
    case PartKind::kBox:
      p.size = {uniform(rng, 0.04, 0.25), uniform(rng, 0.04, 0.25), uniform(rng, 0.04, 0.2)};
      p.epsilon1 = uniform(rng, 0.1, 0.4);
      p.epsilon2 = uniform(rng, 0.1, 0.4);
      r = view_detail::upright(rng);
      break;
    case PartKind::kCan: {
      const double radius = uniform(rng, 0.04, 0.13);
      p.size = {radius, radius * uniform(rng, 0.7, 1.0), uniform(rng, 0.05, 0.2)};
      p.epsilon1 = uniform(rng, 0.1, 0.4);
      p.epsilon2 = uniform(rng, 0.8, 1.0);
      r = uniform(rng, 0, 1) < 0.7 ? view_detail::lying(rng) : view_detail::upright(rng);
      break;
    }
    case PartKind::kTank:
      p.size = {uniform(rng, 0.2, 0.45), uniform(rng, 0.15, 0.35), uniform(rng, 0.06, 0.15)};
      p.epsilon1 = uniform(rng, 0.15, 0.5);
      p.epsilon2 = uniform(rng, 0.15, 0.5);
      r = view_detail::upright(rng);
      break;
    case PartKind::kSheet:
      p.size = {uniform(rng, 0.1, 0.5), uniform(rng, 0.08, 0.3), uniform(rng, 0.0015, 0.004)};
      p.epsilon1 = uniform(rng, 0.1, 0.3);
      p.epsilon2 = uniform(rng, 0.1, 0.3);
      r = view_detail::upright(rng);
      break;
    case PartKind::kMuffler:
      p.size = {uniform(rng, 0.07, 0.15), uniform(rng, 0.1, 0.22), uniform(rng, 0.15, 0.35)};
      p.epsilon1 = uniform(rng, 0.2, 0.5);
      p.epsilon2 = uniform(rng, 0.4, 1.0);
      p.taper_x = (uniform(rng, 0, 1) < 0.5 ? -1 : 1) * uniform(rng, 0.15, 0.5);
      p.taper_y = uniform(rng, -0.5, 0.5);
      r = view_detail::lying(rng);
      break;
  }
  p.set_rotation_matrix(r);
  return p;
}

/// The part's view from one pass below it, with the setting's noise, outliers and occluder.
/// Trials whose view keeps fewer than 100 points (a part hidden by the slab, or out of the range
/// window) are drawn again: the segmenter would not hand such a part to the fitter.
inline ScannerView make_view(std::mt19937& rng, const ViewSetting& s, const ScannerModel& scanner = {}) {
  using view_detail::uniform;
  for (;;) {
    ScannerView view;
    view.kind = s.kinds[std::uniform_int_distribution<std::size_t>(0, s.kinds.size() - 1)(rng)];
    Parameters truth = random_part(rng, view.kind);
    // Place it: its lowest point 0.2-0.5 m above the laser, the pass within 0.25 m of it sideways,
    // and (unless the setting says otherwise) all of it within the fan and the range window, as a
    // pass planned to cover it would see it; placements that would not are drawn again, then the
    // part. Without that, much of a long pipe lying across the pass or of a tall tank near the
    // top of the window is never in view, and no fit could recover it.
    const SurfaceMesh coarse = surface_mesh(truth, 8);
    double low = HUGE_VAL;
    for (const auto& v : coarse.vertices) low = std::min(low, v.z());
    Eigen::Vector3d along, across, pass_origin;
    bool placed = false;
    for (int attempt = 0; attempt < 40 && !placed; ++attempt) {
      truth.translation = {uniform(rng, -0.05, 0.05), uniform(rng, -0.05, 0.05), scanner.height + uniform(rng, 0.2, 0.5) - low};
      const double heading = uniform(rng, -0.05, 0.05);
      along = {std::cos(heading), std::sin(heading), 0};
      across = {-std::sin(heading), std::cos(heading), 0};
      pass_origin = Eigen::Vector3d(0, 0, scanner.height) + uniform(rng, -0.25, 0.25) * across;
      placed = true;
      if (!s.within_field) break;
      for (const auto& v : coarse.vertices) {
        const Eigen::Vector3d w = v + truth.translation - pass_origin;
        const Eigen::Vector3d ray = w - w.dot(along) * along;
        if (ray.norm() > 0.98 * scanner.range_far || std::abs(std::atan2(ray.dot(across), ray.z())) > 0.98 * scanner.half_fan) {
          placed = false;
          break;
        }
      }
    }
    if (!placed) continue;
    view.truth = truth;
    double reach = 0;
    for (const auto& v : coarse.vertices) reach = std::max(reach, v.head<2>().norm());
    // The slab: a horizontal strip of random direction, as wide as 30-80 % of the part's reach,
    // somewhere under the part, at a height between the laser and the part.
    const double slab_angle = uniform(rng, -M_PI, M_PI);
    const Eigen::Vector2d slab_normal(std::cos(slab_angle), std::sin(slab_angle));
    const double slab_width = uniform(rng, 0.3, 0.8) * reach;
    const double slab_offset = truth.translation.head<2>().dot(slab_normal) + uniform(rng, -0.6, 0.6) * reach;
    const double slab_height = scanner.height + uniform(rng, 0.03, 0.9) * (truth.translation.z() + low - scanner.height - 0.01);
    const double bin = uniform(rng, 0.002, 0.003), phase = uniform(rng, 0, 1);

    const SurfaceMesh mesh = surface_mesh(truth, 48);
    std::vector<double> cumulative;
    double total = 0;
    for (const auto& t : mesh.triangles) {
      total += (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
      cumulative.push_back(total);
    }
    const double cos_grazing = std::cos(scanner.grazing_limit);
    const double march_step = 0.3 * std::min(truth.size[0], truth.size[1]);
    const double bound = truth.size.norm() * 1.5;
    const int samples = 16000;
    std::normal_distribution<double> noise(0, s.noise_sigma);
    for (int i = 0; i < samples; ++i) {
      const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), uniform(rng, 0, total));
      const auto& t = mesh.triangles[std::min<std::size_t>(it - cumulative.begin(), mesh.triangles.size() - 1)];
      double a = uniform(rng, 0, 1), b = uniform(rng, 0, 1);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      const Eigen::Vector3d& v0 = mesh.vertices[t[0]];
      const Eigen::Vector3d e1 = mesh.vertices[t[1]] - v0, e2 = mesh.vertices[t[2]] - v0;
      const Eigen::Vector3d p = v0 + a * e1 + b * e2;
      const Eigen::Vector3d normal = e1.cross(e2).normalized();
      const Eigen::Vector3d laser = pass_origin + (p - pass_origin).dot(along) * along;
      const Eigen::Vector3d ray = p - laser;
      const double range = ray.norm();
      if (range < scanner.range_near || range > scanner.range_far) continue;
      if (std::abs(std::atan2(ray.dot(across), ray.z())) > scanner.half_fan) continue;
      const Eigen::Vector3d dir = ray / range;
      const double cos_incidence = -dir.dot(normal);
      if (cos_incidence < cos_grazing) continue;
      if (uniform(rng, 0, 1) > cos_incidence) continue;
      if (s.occluder && slab_height < p.z()) {
        const double f = (slab_height - laser.z()) / ray.z();
        if (f > 0 && f < 1 && std::abs((laser + f * ray).head<2>().dot(slab_normal) - slab_offset) < 0.5 * slab_width) continue;
      }
      if (deformed(view.kind)) {
        bool hidden = false;
        for (double d = march_step; d < range && !hidden; d += march_step) {
          const Eigen::Vector3d q = p - d * dir;
          if ((q - truth.translation).norm() > bound) break;
          hidden = inside_outside(truth, q) < 1;
        }
        if (hidden) continue;
      }
      double measured = bin * (std::floor(range / bin - phase) + 0.5 + phase) + noise(rng);
      view.points.push_back(laser + measured * dir);
      view.origins.push_back(laser);
    }
    if (view.points.size() < 100) continue;
    // Inter-reflections: a share of the seen points moved along their ray, 70 % of them farther.
    const std::size_t n = view.points.size();
    const std::size_t count = static_cast<std::size_t>(s.outlier_ratio * static_cast<double>(n));
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t i = order[k];
      const Eigen::Vector3d ray = view.points[i] - view.origins[i];
      const double range = ray.norm();
      const double shift = uniform(rng, 0, 1) < 0.7 ? uniform(rng, 0.01, 0.15) : -uniform(rng, 0.01, 0.1);
      const double moved = std::clamp(range + shift, scanner.range_near, scanner.range_far);
      view.points[i] = view.origins[i] + moved / range * ray;
    }
    view.outliers = count;
    // Scanner order is profile by profile; the fitter must not depend on it, so shuffle.
    for (std::size_t i = n; i > 1; --i) {
      const std::size_t j = std::uniform_int_distribution<std::size_t>(0, i - 1)(rng);
      std::swap(view.points[i - 1], view.points[j]);
      std::swap(view.origins[i - 1], view.origins[j]);
    }
    return view;
  }
}

/// How a fit of a view is judged.
struct ViewScore {
  double chamfer = 0;          // symmetric surface Chamfer distance (m)
  double median_distance = 0;  // the larger of the two medians: fit -> true surface, true -> fit (m)
  double scale = 0;            // the truth's mean semi-axis (m)
  bool ems_success = false;    // Chamfer < 0.1 at the EMS protocol's mean semi-axis of 1.5
  bool median_success = false; // median distance < 1/30 of the mean semi-axis (the EMS criterion's per-direction share)
  double centre_error = 0;     // m
  Eigen::Vector3d size_error{0, 0, 0};  // |sorted fitted - sorted true semi-axes|, ascending order (m)
};

inline ViewScore score_view(const Parameters& truth, const Parameters& fit) {
  ViewScore s;
  const SurfaceMesh t = surface_mesh(truth, 48), f = surface_mesh(fit, 48);
  const auto ts = sample_surface(t, 4000, 11), fs = sample_surface(f, 4000, 12);
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const auto fit_to_truth = distances_to_mesh(fs, t), truth_to_fit = distances_to_mesh(ts, f);
  double sum = 0;
  for (double d : fit_to_truth) sum += d;
  for (double d : truth_to_fit) sum += d;
  s.chamfer = sum / 4000;
  s.median_distance = std::max(median(fit_to_truth), median(truth_to_fit));
  s.scale = truth.size.mean();
  s.ems_success = s.chamfer < 0.1 / 1.5 * s.scale;
  s.median_success = s.median_distance < s.scale / 30;
  s.centre_error = (fit.translation - truth.translation).norm();
  Eigen::Vector3d a = truth.size, b = fit.size;
  std::sort(a.data(), a.data() + 3);
  std::sort(b.data(), b.data() + 3);
  s.size_error = (a - b).cwiseAbs();
  return s;
}

}  // namespace sfc::superquadric::bench
