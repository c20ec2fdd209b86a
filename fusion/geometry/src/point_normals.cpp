#include "sfc/geometry/point_kd_tree.hpp"
#include "sfc/geometry/normals.hpp"

#include <Eigen/Eigenvalues>

#include <stdexcept>

namespace sfc::geometry {

void estimate_point_normals(PointCloud& cloud, int neighbours, const Eigen::Vector3f& viewpoint) {
  if (neighbours < 3)
    throw std::invalid_argument("estimate_point_normals: neighbours = " + std::to_string(neighbours) +
                                ". Violated constraint: neighbours >= 3");
  const PointKdTree tree(cloud.positions);
  cloud.normals.assign(cloud.size(), Eigen::Vector3f::UnitZ());
  std::vector<std::uint32_t> idx(neighbours);
  std::vector<float> d2(neighbours);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const std::size_t found = tree.knn(cloud.positions[i], static_cast<std::size_t>(neighbours), idx.data(), d2.data());
    if (found < 3) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < found; ++k) mean += cloud.positions[idx[k]].cast<double>();
    mean /= static_cast<double>(found);
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (std::size_t k = 0; k < found; ++k) {
      const Eigen::Vector3d d = cloud.positions[idx[k]].cast<double>() - mean;
      cov += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    Eigen::Vector3f n = es.eigenvectors().col(0).cast<float>();
    if (n.dot(viewpoint - cloud.positions[i]) < 0.f) n = -n;
    cloud.normals[i] = n;
  }
}

}  // namespace sfc::geometry
