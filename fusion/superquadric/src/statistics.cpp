#include "sfc/superquadric/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sfc::superquadric {

ResidualStatistics residual_statistics(const Parameters& params, std::span<const Eigen::Vector3d> points) {
  ResidualStatistics s;
  s.count = points.size();
  if (points.empty()) return s;
  std::vector<double> d;
  d.reserve(points.size());
  double sum = 0, sum2 = 0;
  for (const auto& p : points) {
    d.push_back(radial_distance(params, p));
    sum += d.back();
    sum2 += d.back() * d.back();
  }
  s.mean = sum / d.size();
  s.rms = std::sqrt(sum2 / d.size());
  auto quantile = [&d](double q) {
    const std::size_t k = std::min(d.size() - 1, static_cast<std::size_t>(q * (d.size() - 1) + 0.5));
    std::nth_element(d.begin(), d.begin() + k, d.end());
    return d[k];
  };
  s.median = quantile(0.5);
  s.p95 = quantile(0.95);
  s.max = *std::max_element(d.begin(), d.end());
  return s;
}

}  // namespace sfc::superquadric
