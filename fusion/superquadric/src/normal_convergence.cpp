#include "normal_convergence.hpp"

#include <algorithm>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "point_tree.hpp"

namespace sfc::superquadric::detail {

Eigen::Vector3d normal_convergence_centre(std::span<const Eigen::Vector3d> points) {
  PointSpan cloud{points};
  PointTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  const int k = std::min<int>(10, static_cast<int>(points.size()));
  std::vector<unsigned> idx(k);
  std::vector<double> d2(k);
  // Sum over lines (p, n) of P = w (I - n n^T): the centre c minimises sum |P (c - p)|^2.
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& p : points) {
    const std::size_t found = tree.knnSearch(p.data(), k, idx.data(), d2.data());
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::size_t j = 0; j < found; ++j) mean += points[idx[j]];
    mean /= static_cast<double>(found);
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (std::size_t j = 0; j < found; ++j) cov += (points[idx[j]] - mean) * (points[idx[j]] - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const Eigen::Vector3d normal = eig.eigenvectors().col(0);
    // 1 for a flat neighbourhood, 0 where the smallest two spreads are alike (no normal).
    const double planarity = 1 - eig.eigenvalues()[0] / (eig.eigenvalues()[1] + 1e-300);
    const Eigen::Matrix3d projector = planarity * (Eigen::Matrix3d::Identity() - normal * normal.transpose());
    a += projector;
    b += projector * p;
  }
  return a.ldlt().solve(b);
}

}  // namespace sfc::superquadric::detail
