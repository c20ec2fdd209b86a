// OrganizedGrid: a width x height raster of optional 3D points together with where the sensor was
// when it measured them. It is what every range sensor produces before meshing: a sheet-of-light
// scanner gives one row per profile and one sensor origin per row; a depth camera gives one origin
// for the whole grid. Sensor-specific types (range images, calibrations) convert to this grid, so
// meshing, normals and volumetric integration need to know nothing about the sensor.
//
//   sfc::geometry::OrganizedGrid grid(640, 480);
//   grid.set(12, 7, {0.1f, 0.2f, 1.5f});        // column 12, row 7 measured
//   grid.sensor_origins = {{0.f, 0.f, 0.f}};     // one viewpoint for every pixel
//   auto mesh = sfc::geometry::mesh_organized_grid(grid);   // organized_meshing.hpp
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sfc::geometry {

struct OrganizedGrid {
  int width = 0;
  int height = 0;
  std::vector<Eigen::Vector3f> points;  // width * height, row-major; meaningless where !valid
  std::vector<std::uint8_t> valid;      // width * height; 1 where the sensor measured a point
  // Where each ray started: one origin for the whole grid, one per row (sheet-of-light profiles)
  // or one per pixel.
  std::vector<Eigen::Vector3f> sensor_origins;

  OrganizedGrid() = default;
  OrganizedGrid(int w, int h)
      : width(w), height(h), points(static_cast<std::size_t>(w) * h, Eigen::Vector3f::Zero()),
        valid(static_cast<std::size_t>(w) * h, 0), sensor_origins{Eigen::Vector3f::Zero()} {}

  std::size_t size() const noexcept { return points.size(); }
  std::size_t index(int col, int row) const noexcept {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(col);
  }
  bool is_valid(int col, int row) const noexcept { return valid[index(col, row)] != 0; }
  const Eigen::Vector3f& at(int col, int row) const noexcept { return points[index(col, row)]; }
  void set(int col, int row, const Eigen::Vector3f& p) {
    points[index(col, row)] = p;
    valid[index(col, row)] = 1;
  }
  const Eigen::Vector3f& origin(int col, int row) const noexcept {
    assert(!sensor_origins.empty());
    if (sensor_origins.size() == 1) return sensor_origins[0];
    if (sensor_origins.size() == static_cast<std::size_t>(height)) return sensor_origins[row];
    return sensor_origins[index(col, row)];
  }
  std::size_t valid_count() const noexcept;

  // Empty when the sizes agree; otherwise what is wrong and what would be valid, e.g.
  // "sensor_origins has 7 entries; valid: 1, height (480) or width*height (307200)".
  std::string check() const;
};

}  // namespace sfc::geometry
