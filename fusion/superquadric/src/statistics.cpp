#include "sfc/superquadric/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "problem.hpp"

namespace sfc::superquadric {

ResidualStatistics residual_statistics(const Parameters& params, std::span<const Eigen::Vector3d> points) {
  ResidualStatistics s;
  s.count = points.size();
  if (points.empty()) return s;
  // Through the solver's kernel: the pose is set up once, not per point (same numbers as
  // radial_distance()).
  detail::Problem problem;
  problem.points.assign(points.begin(), points.end());
  std::vector<double> d;
  detail::radial_residuals(problem, params, d);
  return detail::statistics_of_residuals(std::move(d));
}

ResidualStatistics distance_statistics(std::vector<double> distances) {
  return detail::statistics_of_residuals(std::move(distances));
}

ResidualStatistics detail::statistics_of_residuals(std::vector<double> d) {
  ResidualStatistics s;
  s.count = d.size();
  if (d.empty()) return s;
  double sum = 0, sum2 = 0;
  for (auto& v : d) {
    v = std::abs(v);
    sum += v;
    sum2 += v * v;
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
