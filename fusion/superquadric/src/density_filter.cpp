#include "density_filter.hpp"

#include <algorithm>
#include <cmath>

#include "point_tree.hpp"

namespace sfc::superquadric::detail {

std::vector<std::size_t> dense_points(std::span<const Eigen::Vector3d> points, int k, double factor) {
  PointSpan cloud{points};
  PointTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  const int kk = std::min<int>(k + 1, static_cast<int>(points.size()));
  std::vector<unsigned> idx(kk);
  std::vector<double> d2(kk);
  std::vector<double> spacing(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::size_t found = tree.knnSearch(points[i].data(), kk, idx.data(), d2.data());
    double sum = 0;
    for (std::size_t j = 1; j < found; ++j) sum += std::sqrt(d2[j]);  // j = 0 is the point itself
    spacing[i] = found > 1 ? sum / (found - 1) : 0;
  }
  std::vector<double> sorted = spacing;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double limit = factor * sorted[sorted.size() / 2];
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (spacing[i] <= limit) keep.push_back(i);
  return keep;
}

}  // namespace sfc::superquadric::detail
