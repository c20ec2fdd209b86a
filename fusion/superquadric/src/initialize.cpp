#include "initialize.hpp"

#include <algorithm>

#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace sfc::superquadric::detail {

PrincipalFrame principal_frame(std::span<const Eigen::Vector3d> points) {
  PrincipalFrame f;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  cov /= static_cast<double>(points.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  f.axes = eig.eigenvectors();
  if (f.axes.determinant() < 0) f.axes.col(0) = -f.axes.col(0);
  f.variances = eig.eigenvalues().cwiseMax(0.0);
  // Extents by the 1st and 99th percentiles: a few stray points should not size the model.
  std::array<std::vector<double>, 3> proj;
  for (auto& v : proj) v.reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector3d q = f.axes.transpose() * (p - mean);
    for (int i = 0; i < 3; ++i) proj[i].push_back(q[i]);
  }
  const std::size_t lo = points.size() / 100, hi = points.size() - 1 - points.size() / 100;
  for (int i = 0; i < 3; ++i) {
    std::nth_element(proj[i].begin(), proj[i].begin() + lo, proj[i].end());
    f.low[i] = proj[i][lo];
    std::nth_element(proj[i].begin(), proj[i].begin() + hi, proj[i].end());
    f.high[i] = proj[i][hi];
  }
  // Centre of the box, not the centroid: the centroid of a one-sided scan sits on the seen side.
  f.centre = mean + f.axes * (0.5 * (f.low + f.high));
  const Eigen::Vector3d shift = 0.5 * (f.low + f.high);
  f.low -= shift;
  f.high -= shift;
  return f;
}

std::vector<Parameters> initial_guesses(const PrincipalFrame& f) {
  std::vector<Parameters> guesses;
  const Eigen::Vector3d half = (0.5 * (f.high - f.low)).cwiseMax(1e-3 * (f.high - f.low).maxCoeff());
  for (const double shape : {1.0, 0.5, 1.5})
  for (int z = 0; z < 3; ++z) {
    const int x = (z + 1) % 3, y = (z + 2) % 3;
    Eigen::Matrix3d r;
    r.col(0) = f.axes.col(x);
    r.col(1) = f.axes.col(y);
    r.col(2) = f.axes.col(z);  // cyclic order keeps det = +1
    Parameters p;
    p.size = {half[x], half[y], half[z]};
    p.epsilon1 = p.epsilon2 = shape;
    p.set_rotation_matrix(r);
    p.translation = f.centre;
    guesses.push_back(p);
  }
  return guesses;
}

std::vector<Parameters> shifted_guesses(const PrincipalFrame& f, int axis, double direction) {
  const double extent = std::max(f.high[axis] - f.low[axis], 1e-300);
  PrincipalFrame g = f;
  g.centre = f.centre + (direction >= 0 ? 0.5 : -0.5) * extent * f.axes.col(axis);
  g.high[axis] = extent;
  g.low[axis] = -extent;
  auto guesses = initial_guesses(g);
  guesses.resize(3);   // the ellipsoids come first
  return guesses;
}

std::vector<Parameters> one_sided_guesses(const PrincipalFrame& f, const Eigen::Vector3d& centre) {
  const Eigen::Vector3d shift = f.axes.transpose() * (centre - f.centre);
  const Eigen::Vector3d extent = (f.high - f.low).cwiseMax(1e-300);
  int k = 0;
  shift.cwiseAbs().cwiseQuotient(extent).maxCoeff(&k);
  return shifted_guesses(f, k, shift[k]);
}

Parameters switched_cross_section(const Parameters& p) {
  Parameters q = p;
  q.epsilon2 = std::clamp(2 - p.epsilon2, kMinEpsilon, kMaxEpsilon);
  const double a = std::sqrt(0.5 * (p.size[0] * p.size[0] + p.size[1] * p.size[1])) * std::pow(2.0, 0.5 * (1 - p.epsilon2));
  q.size[0] = q.size[1] = a;
  q.set_rotation_matrix(p.rotation_matrix() * Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  return q;
}

std::vector<Parameters> similar_shapes(const Parameters& p) {
  std::vector<Parameters> out{switched_cross_section(p)};
  const Eigen::Matrix3d r = p.rotation_matrix();
  for (int shift = 1; shift <= 2; ++shift) {
    // New canonical axes (x, y, z) are old axes (shift, shift+1, shift+2) mod 3: a proper rotation.
    Parameters q = p;
    Eigen::Matrix3d rq;
    for (int i = 0; i < 3; ++i) {
      rq.col(i) = r.col((i + shift) % 3);
      q.size[i] = p.size[(i + shift) % 3];
    }
    q.set_rotation_matrix(rq);
    std::swap(q.epsilon1, q.epsilon2);
    q.taper_x = q.taper_y = 0;
    q.bend_curvature = 0;
    out.push_back(q);
  }
  return out;
}

}  // namespace sfc::superquadric::detail
