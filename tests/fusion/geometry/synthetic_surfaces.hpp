// Analytic surfaces sampled as organized grids, for tests with exact ground truth.
#pragma once

#include "sfc/geometry/organized_grid.hpp"

#include <cmath>
#include <functional>
#include <optional>

namespace sfc::geometry::testing {

// Grid over (u, v) in [u0, u1] x [v0, v1]; `surface(u, v)` gives the point or nothing (a hole).
inline OrganizedGrid sample_grid(int width, int height, float u0, float u1, float v0, float v1,
                                 const std::function<std::optional<Eigen::Vector3f>(float, float)>& surface,
                                 const Eigen::Vector3f& origin) {
  OrganizedGrid g(width, height);
  g.sensor_origins = {origin};
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const float u = u0 + (u1 - u0) * static_cast<float>(c) / static_cast<float>(width - 1);
      const float v = v0 + (v1 - v0) * static_cast<float>(r) / static_cast<float>(height - 1);
      if (auto p = surface(u, v)) g.set(c, r, *p);
    }
  return g;
}

// Height field z = f(x, y) seen from straight above.
inline OrganizedGrid height_field(int n, float half_size, const std::function<float(float, float)>& f,
                                  float sensor_height = 10.f) {
  return sample_grid(n, n, -half_size, half_size, -half_size, half_size,
                     [&](float x, float y) { return std::optional<Eigen::Vector3f>({x, y, f(x, y)}); },
                     {0.f, 0.f, sensor_height});
}

}  // namespace sfc::geometry::testing
