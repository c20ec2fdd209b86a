#include "sfc/geometry/point_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace sfc::geometry {

PointCloud normal_space_sample(const PointCloud& cloud, std::size_t target) {
  if (!cloud.has_normals() && !cloud.empty())
    throw std::invalid_argument("normal_space_sample: the cloud has no normals");
  constexpr int kBins = 4;  // per cube-face coordinate: 6 * 16 buckets of directions
  std::vector<std::vector<std::uint32_t>> buckets(6 * kBins * kBins);
  for (std::uint32_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& n = cloud.normals[i];
    int axis;
    n.cwiseAbs().maxCoeff(&axis);
    if (!(std::abs(n[axis]) > 0)) continue;
    const int face = 2 * axis + (n[axis] < 0 ? 1 : 0);
    const float a = n[(axis + 1) % 3] / std::abs(n[axis]), b = n[(axis + 2) % 3] / std::abs(n[axis]);
    auto bin = [](float c) { return std::clamp(static_cast<int>((c + 1.f) * 0.5f * kBins), 0, kBins - 1); };
    buckets[static_cast<std::size_t>((face * kBins + bin(a)) * kBins + bin(b))].push_back(i);
  }
  PointCloud out;
  for (std::size_t round = 0; out.size() < target; ++round) {
    bool any = false;
    for (const auto& bucket : buckets) {
      if (round >= bucket.size() || out.size() >= target) continue;
      any = true;
      // A fixed stride through each bucket spreads its picks over it, repeatably.
      const std::size_t k = (round * 7919u) % bucket.size();
      out.positions.push_back(cloud.positions[bucket[k]]);
      out.normals.push_back(cloud.normals[bucket[k]]);
      if (cloud.has_labels()) out.labels.push_back(cloud.labels[bucket[k]]);
    }
    if (!any) break;
  }
  return out;
}

PointCloud voxel_sample(const PointCloud& cloud, double cell) {
  if (!(cell > 0)) throw std::invalid_argument("voxel_sample: cell = " + std::to_string(cell) + ". Violated constraint: cell > 0");
  struct Cell {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::uint32_t count = 0, best = 0;
    float best_d2 = INFINITY;
  };
  auto key = [&](const Eigen::Vector3f& p) {
    const auto q = [&](float v) { return static_cast<std::int64_t>(std::floor(v / cell)) & 0x1FFFFF; };
    return (q(p.x()) << 42) | (q(p.y()) << 21) | q(p.z());
  };
  std::unordered_map<std::int64_t, Cell> cells;
  cells.reserve(cloud.size() / 4 + 1);
  for (std::uint32_t i = 0; i < cloud.size(); ++i) {
    auto& c = cells[key(cloud.positions[i])];
    c.sum += cloud.positions[i].cast<double>();
    ++c.count;
  }
  for (std::uint32_t i = 0; i < cloud.size(); ++i) {
    auto& c = cells[key(cloud.positions[i])];
    const float d2 = (cloud.positions[i].cast<double>() - c.sum / c.count).cast<float>().squaredNorm();
    if (d2 < c.best_d2) c.best_d2 = d2, c.best = i;
  }
  std::vector<std::uint32_t> keep;
  keep.reserve(cells.size());
  for (const auto& [k, c] : cells) keep.push_back(c.best);
  std::sort(keep.begin(), keep.end());  // the cloud's order, not the hash map's
  PointCloud out;
  for (std::uint32_t i : keep) {
    out.positions.push_back(cloud.positions[i]);
    if (cloud.has_normals()) out.normals.push_back(cloud.normals[i]);
    if (cloud.has_labels()) out.labels.push_back(cloud.labels[i]);
  }
  return out;
}

}  // namespace sfc::geometry
