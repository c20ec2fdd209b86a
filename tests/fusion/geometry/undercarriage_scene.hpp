// A synthetic undercarriage seen from below by a sheet-of-light pass, with ground-truth part labels:
// a floor pan (label 0) with a muffler (1), an exhaust pipe (2) and a round tank (3) welded to it,
// each with its axis (centre) above the pan's plane, so that it meets the pan along a concave
// crease; only the cut ends of the muffler and pipe are depth jumps.
#pragma once

#include "sfc/geometry/organized_grid.hpp"

#include <cmath>
#include <vector>

namespace sfc::geometry::testing {

struct LabeledGrid {
  OrganizedGrid grid;
  std::vector<int> labels;  // per pixel
};

inline LabeledGrid undercarriage_scene(int n) {
  LabeledGrid out{OrganizedGrid(n, n), std::vector<int>(static_cast<std::size_t>(n) * n, -1)};
  // A profile scanner looking straight up: each ray is vertical, so the end caps of the parts are
  // depth jumps, as the cut ends of real pipes and mufflers are.
  out.grid.sensor_origins.resize(static_cast<std::size_t>(n) * n);
  const float floor_z = 0.5f;
  for (int r = 0; r < n; ++r) {
    const float y = -0.5f + static_cast<float>(r) / static_cast<float>(n - 1);
    for (int c = 0; c < n; ++c) {
      const float x = -0.5f + static_cast<float>(c) / static_cast<float>(n - 1);
      float z = floor_z;
      int label = 0;
      const auto cylinder_x = [&](float yc, float zc, float R, float x0, float x1, int part) {
        const float dy = y - yc;
        if (x < x0 || x > x1 || std::abs(dy) >= R) return;
        const float zs = zc - std::sqrt(R * R - dy * dy);
        if (zs < z) z = zs, label = part;
      };
      cylinder_x(-0.18f, floor_z + 0.04f, 0.11f, -0.35f, 0.3f, 1);  // muffler
      cylinder_x(0.22f, floor_z + 0.01f, 0.04f, -0.45f, 0.45f, 2);  // pipe
      {
        const float dx = x - 0.05f, dy = y - 0.02f, R = 0.08f;
        if (dx * dx + dy * dy < R * R) {
          const float zs = floor_z + 0.02f - std::sqrt(R * R - dx * dx - dy * dy);
          if (zs < z) z = zs, label = 3;
        }
      }
      out.grid.set(c, r, {x, y, z});
      out.grid.sensor_origins[out.grid.index(c, r)] = {x, y, 0.f};
      out.labels[out.grid.index(c, r)] = label;
    }
  }
  return out;
}

}  // namespace sfc::geometry::testing
