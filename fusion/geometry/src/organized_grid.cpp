#include "sfc/geometry/organized_grid.hpp"

namespace sfc::geometry {

std::size_t OrganizedGrid::valid_count() const noexcept {
  std::size_t n = 0;
  for (auto v : valid) n += v != 0;
  return n;
}

std::string OrganizedGrid::check() const {
  if (width < 0 || height < 0)
    return "grid size is " + std::to_string(width) + " x " + std::to_string(height) +
           ". Violated constraint: width >= 0 and height >= 0";
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (points.size() != n)
    return "points has " + std::to_string(points.size()) + " entries. Violated constraint: points.size() == width*height (" +
           std::to_string(n) + ")";
  if (valid.size() != n)
    return "valid has " + std::to_string(valid.size()) + " entries. Violated constraint: valid.size() == width*height (" +
           std::to_string(n) + ")";
  const std::size_t o = sensor_origins.size();
  if (o != 1 && o != static_cast<std::size_t>(height) && o != n)
    return "sensor_origins has " + std::to_string(o) + " entries; valid: 1, height (" + std::to_string(height) +
           ") or width*height (" + std::to_string(n) + ")";
  return {};
}

}  // namespace sfc::geometry
