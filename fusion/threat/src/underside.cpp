#include "sfc/threat/underside.hpp"

#include <algorithm>
#include <limits>

namespace sfc::threat {

UndersideGrid UndersideGrid::covering(std::initializer_list<std::span<const Eigen::Vector3f>> sets, double cell) {
  UndersideGrid g;
  g.cell_ = cell;
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto& set : sets)
    for (const auto& p : set) x0 = std::min<double>(x0, p.x()), y0 = std::min<double>(y0, p.y()), x1 = std::max<double>(x1, p.x()), y1 = std::max<double>(y1, p.y());
  if (!(x1 >= x0)) return g;
  g.x0_ = x0, g.y0_ = y0;
  g.width_ = static_cast<int>(std::floor((x1 - x0) / cell)) + 1;
  g.height_ = static_cast<int>(std::floor((y1 - y0) / cell)) + 1;
  return g;
}

long UndersideGrid::index(const Eigen::Vector3f& p) const {
  const long i = static_cast<long>(std::floor((p.x() - x0_) / cell_)), j = static_cast<long>(std::floor((p.y() - y0_) / cell_));
  if (i < 0 || j < 0 || i >= width_ || j >= height_) return -1;
  return j * width_ + i;
}

Eigen::Vector2d UndersideGrid::centre(std::size_t index) const {
  const auto i = static_cast<double>(index % static_cast<std::size_t>(width_));
  const auto j = static_cast<double>(index / static_cast<std::size_t>(width_));
  return {x0_ + (i + 0.5) * cell_, y0_ + (j + 0.5) * cell_};
}

std::vector<float> UndersideGrid::lowest(std::span<const Eigen::Vector3f> points) const {
  std::vector<float> z(size(), std::numeric_limits<float>::quiet_NaN());
  for (const auto& p : points) {
    const long k = index(p);
    if (k < 0) continue;
    float& cell = z[static_cast<std::size_t>(k)];
    if (std::isnan(cell) || p.z() < cell) cell = p.z();
  }
  return z;
}

}  // namespace sfc::threat
