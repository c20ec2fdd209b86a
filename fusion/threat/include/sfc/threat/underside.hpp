// The underside of a vehicle as the scanner sees it: on a grid over the vehicle frame's floor
// plane, the lowest surface in each cell, the first one a ray from below meets. Two undersides of
// one vehicle, registered, differ where something was added (the new one is lower: it stands in
// space the reference saw empty) or taken away (the new one is higher: the scanner now sees past
// where the reference had a surface). Cells only one of them saw are a difference of coverage,
// never a finding.
//
//   auto grid = sfc::threat::UndersideGrid::covering({reference_points, inspection_points}, 0.01);
//   auto ref = grid.lowest(reference_points), now = grid.lowest(inspection_points);
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

namespace sfc::threat {

class UndersideGrid {
 public:
  // A grid of `cell` metres over the xy extent of every point set.
  static UndersideGrid covering(std::initializer_list<std::span<const Eigen::Vector3f>> sets, double cell);

  int width() const { return width_; }
  int height() const { return height_; }
  double cell() const { return cell_; }
  std::size_t size() const { return static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_); }
  // Cell of a point, or -1 outside the grid.
  long index(const Eigen::Vector3f& p) const;
  Eigen::Vector2d centre(std::size_t index) const;

  // Per cell, the lowest z of the points in it; NaN where none.
  std::vector<float> lowest(std::span<const Eigen::Vector3f> points) const;

 private:
  double cell_ = 0.01;
  double x0_ = 0, y0_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace sfc::threat
