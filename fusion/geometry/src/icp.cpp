#include "sfc/geometry/icp.hpp"

#include <Eigen/Eigenvalues>

#include "sfc/geometry/point_kd_tree.hpp"
#include "sfc/geometry/normals.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sfc::geometry {

std::string IcpOptions::check() const {
  if (max_iterations < 1) return "max_iterations = " + std::to_string(max_iterations) + ". Violated constraint: max_iterations >= 1";
  if (!(max_correspondence_distance > 0))
    return "max_correspondence_distance = " + std::to_string(max_correspondence_distance) +
           ". Violated constraint: max_correspondence_distance > 0";
  if (!(outlier_sigmas >= 0)) return "outlier_sigmas = " + std::to_string(outlier_sigmas) + ". Violated constraint: outlier_sigmas >= 0";
  if (!(max_normal_angle_deg > 0 && max_normal_angle_deg <= 180))
    return "max_normal_angle_deg = " + std::to_string(max_normal_angle_deg) +
           ". Violated constraint: 0 < max_normal_angle_deg <= 180";
  if (!(min_constraint_ratio >= 0 && min_constraint_ratio < 1))
    return "min_constraint_ratio = " + std::to_string(min_constraint_ratio) + ". Violated constraint: 0 <= min_constraint_ratio < 1";
  if (normal_neighbours < 3) return "normal_neighbours = " + std::to_string(normal_neighbours) + ". Violated constraint: normal_neighbours >= 3";
  if (!(overlap_fraction_of_distance > 0 && overlap_fraction_of_distance <= 1))
    return "overlap_fraction_of_distance = " + std::to_string(overlap_fraction_of_distance) +
           ". Violated constraint: 0 < overlap_fraction_of_distance <= 1";
  if (!(min_overlap >= 0 && min_overlap <= 1)) return "min_overlap = " + std::to_string(min_overlap) + ". Violated constraint: 0 <= min_overlap <= 1";
  return {};
}

double rotation_difference_deg(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  const Eigen::Matrix3d r = a.topLeftCorner<3, 3>().transpose() * b.topLeftCorner<3, 3>();
  return Eigen::AngleAxisd(r).angle() * 180.0 / std::numbers::pi;
}

double translation_difference(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  return (a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).norm();
}

namespace {

struct Pair {
  Eigen::Vector3d p, q, n;
  double r;
};

// One linearized step solved only along the motions the pairs constrain: rotations about the
// pairs' centroid c, scaled by their radius s so that both kinds of motion are in metres; the
// eigen-directions of the normal equations under `ratio` of the largest eigenvalue get no update.
// Returns (w, t) with the rotation about the origin and fills `step` (rotation about c).
Eigen::Matrix<double, 6, 1> constrained_step(const std::vector<Pair>& pairs, double ratio, Eigen::Matrix4d& step,
                                             int& directions) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& pr : pairs) c += pr.p;
  c /= static_cast<double>(pairs.size());
  double s = 0;
  for (const auto& pr : pairs) s += (pr.p - c).squaredNorm();
  s = std::max(std::sqrt(s / static_cast<double>(pairs.size())), 1e-9);
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  for (const auto& pr : pairs) {
    Eigen::Matrix<double, 6, 1> J;
    J << (pr.p - c).cross(pr.n) / s, pr.n;
    A += J * J.transpose();
    b -= J * pr.r;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(A);
  const double largest = eig.eigenvalues()(5);
  Eigen::Matrix<double, 6, 1> scaled = Eigen::Matrix<double, 6, 1>::Zero();
  directions = 0;
  for (int i = 0; i < 6; ++i) {
    const double lambda = eig.eigenvalues()(i);
    if (!(lambda > ratio * largest) || !(lambda > 0)) continue;
    scaled += (eig.eigenvectors().col(i).dot(b) / lambda) * eig.eigenvectors().col(i);
    ++directions;
  }
  const Eigen::Vector3d w = scaled.head<3>() / s, t = scaled.tail<3>();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (w.norm() > 0) R = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  step = Eigen::Matrix4d::Identity();
  step.topLeftCorner<3, 3>() = R;
  step.topRightCorner<3, 1>() = c - R * c + t;
  Eigen::Matrix<double, 6, 1> x;
  x << w, step.topRightCorner<3, 1>();
  return x;
}

}  // namespace

IcpResult register_point_to_plane(const PointCloud& source, const PointCloud& target, const Eigen::Matrix4d& initial,
                                  const IcpOptions& options) {
  if (const std::string e = options.check(); !e.empty()) throw std::invalid_argument("register_point_to_plane: " + e);
  if (source.empty() || target.size() < 3)
    throw std::invalid_argument("register_point_to_plane: source has " + std::to_string(source.size()) +
                                " points, target " + std::to_string(target.size()) +
                                ". Violated constraint: source >= 1 and target >= 3 points");

  PointCloud target_with_normals;
  const PointCloud* tgt = &target;
  if (!target.has_normals()) {
    target_with_normals = target;
    estimate_point_normals(target_with_normals, options.normal_neighbours);
    tgt = &target_with_normals;
  }
  const PointKdTree tree(tgt->positions);
  const bool normal_test = source.has_normals() && options.max_normal_angle_deg < 180;
  // Scan normals may be flipped relative to each other; compare |cos|.
  const double min_abs_cos = std::cos(std::min(options.max_normal_angle_deg, 90.0) * std::numbers::pi / 180.0);
  const double max_d2 = options.max_correspondence_distance * options.max_correspondence_distance;

  IcpResult result;
  Eigen::Matrix4d T = initial;
  std::vector<Pair> pairs;
  pairs.reserve(source.size());
  std::vector<double> abs_r;
  abs_r.reserve(source.size());

  // The robust cut starts once the distance-gated alignment has settled: while misaligned, the
  // informative pairs are exactly the few with large residuals, and a median rule would drop them.
  bool robust_phase = options.outlier_sigmas <= 0;
  for (int it = 0; it < options.max_iterations; ++it) {
    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
    const Eigen::Vector3d t = T.topRightCorner<3, 1>();
    pairs.clear();
    for (std::size_t i = 0; i < source.size(); ++i) {
      const Eigen::Vector3d p = R * source.positions[i].cast<double>() + t;
      std::uint32_t j;
      float d2;
      if (!tree.nearest(p.cast<float>(), j, d2) || d2 > max_d2) continue;
      const Eigen::Vector3d n = tgt->normals[j].cast<double>();
      if (normal_test && std::abs((R * source.normals[i].cast<double>()).dot(n)) < min_abs_cos) continue;
      const Eigen::Vector3d q = tgt->positions[j].cast<double>();
      pairs.push_back({p, q, n, (p - q).dot(n)});
    }
    if (robust_phase && options.outlier_sigmas > 0 && pairs.size() >= 8) {
      abs_r.clear();
      for (const auto& pr : pairs) abs_r.push_back(std::abs(pr.r));
      std::nth_element(abs_r.begin(), abs_r.begin() + abs_r.size() / 2, abs_r.end());
      const double sigma = 1.4826 * abs_r[abs_r.size() / 2];
      // A floor keeps noise-free data (residuals at rounding level) from losing its good pairs.
      const double cut = std::max(options.outlier_sigmas * sigma, 0.01 * options.max_correspondence_distance);
      std::erase_if(pairs, [&](const Pair& pr) { return std::abs(pr.r) > cut; });
    }
    // Overlap by point distance: on planes the point-to-plane residual is ~0 far past the
    // target's border, which would count non-overlapping source as overlap.
    const double overlap_d2 = std::pow(options.overlap_fraction_of_distance * options.max_correspondence_distance, 2);
    std::size_t overlapping = 0;
    for (const auto& pr : pairs) overlapping += (pr.p - pr.q).squaredNorm() <= overlap_d2;
    result.overlap = static_cast<double>(overlapping) / static_cast<double>(source.size());
    double sum_sq = 0;
    for (const auto& pr : pairs) sum_sq += pr.r * pr.r;
    result.rms = pairs.empty() ? 0 : std::sqrt(sum_sq / static_cast<double>(pairs.size()));
    result.rms_per_iteration.push_back(result.rms);
    result.iterations = it + 1;
    if (pairs.size() < 6) {
      result.message = "only " + std::to_string(pairs.size()) + " correspondences within max_correspondence_distance = " +
                       std::to_string(options.max_correspondence_distance) + "; a better initial guess or a larger distance is needed";
      result.transform = T;
      return result;
    }

    Eigen::Matrix<double, 6, 1> x;
    Eigen::Matrix4d step = Eigen::Matrix4d::Identity();
    if (options.min_constraint_ratio > 0) {
      x = constrained_step(pairs, options.min_constraint_ratio, step, result.constrained_directions);
    } else {
      Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
      Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
      for (const auto& pr : pairs) {
        Eigen::Matrix<double, 6, 1> J;
        J << pr.p.cross(pr.n), pr.n;
        A.selfadjointView<Eigen::Lower>().rankUpdate(J);
        b -= J * pr.r;
      }
      A = A.selfadjointView<Eigen::Lower>();
      x = A.ldlt().solve(b);
      if (x.allFinite()) {
        const Eigen::Vector3d w = x.head<3>();
        if (w.norm() > 0) step.topLeftCorner<3, 3>() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
        step.topRightCorner<3, 1>() = x.tail<3>();
      }
    }
    if (!x.allFinite()) {
      result.message = "degenerate geometry: the point-to-plane system is singular (a plane or a cylinder slides)";
      result.transform = T;
      return result;
    }
    const Eigen::Vector3d w = x.head<3>();
    T = step * T;
    if (w.norm() < options.convergence_rotation && x.tail<3>().norm() < options.convergence_translation) {
      if (!robust_phase) {
        robust_phase = true;
        continue;
      }
      result.converged = true;
      result.message = "converged";
      break;
    }
  }
  // Re-orthonormalize: many small steps accumulate rounding.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(T.topLeftCorner<3, 3>(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  T.topLeftCorner<3, 3>() = svd.matrixU() * svd.matrixV().transpose();
  result.transform = T;
  if (!result.converged) {
    // Residual change below a tenth of a percent counts as converged too.
    const auto& h = result.rms_per_iteration;
    result.converged = h.size() >= 2 && std::abs(h[h.size() - 1] - h[h.size() - 2]) <= 1e-3 * std::max(h.back(), 1e-12);
    result.message = result.converged ? "converged (residual stable)" : "iteration limit reached";
  }
  if (result.overlap < options.min_overlap) {
    result.converged = false;
    result.message = "overlap " + std::to_string(result.overlap) + " below min_overlap = " + std::to_string(options.min_overlap);
  }
  return result;
}

}  // namespace sfc::geometry
