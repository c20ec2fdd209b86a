// Range image frames into calibrated organized grids, shared by the fusion plugins that take range
// images (range-mesh, vehicle-model). Every pixel goes into the brick frame through the frame's
// per-profile poses or, without them, the calibration file's constant motion from the frame's
// pose; each profile keeps its laser origin (the grid's per-row origins), which meshing's
// depth-jump test and integration along the rays need. Buffers live on between frames.
//
//   sfc::fusion::RangeGridder gridder(sfc::range::load_calibration_file(path));
//   const sfc::geometry::OrganizedGrid& grid = gridder.grid(frame);   // valid until the next call
#pragma once

#include <sfc/geometry/organized_grid.hpp>
#include <sfc/range/calibration.hpp>
#include <sfc/range/organized_points.hpp>

#include <algorithm>
#include <vector>

#include "poses.hpp"
#include "sfc/plugin.hpp"

namespace sfc::fusion {

class RangeGridder {
 public:
  explicit RangeGridder(range::CalibrationFile calibration) : calibration_(std::move(calibration)) {}

  // Throws std::invalid_argument when the image does not fit the calibration.
  const geometry::OrganizedGrid& grid(const Frame& in) {
    auto view = in.range_image();
    if (image_.width() != view.width() || image_.profiles() != view.height() ||
        image_.no_measurement() != view.no_measurement())
      image_ = range::RangeImage(view.width(), view.height(), view.no_measurement());
    std::copy(view.range().begin(), view.range().end(), image_.codes().begin());
    range::ProfilePoses poses;
    if (!view.profile_poses().empty()) {
      std::vector<Eigen::Isometry3d> per_profile;
      per_profile.reserve(view.profile_poses().size());
      for (const auto& p : view.profile_poses()) per_profile.push_back(to_isometry(p));
      poses = range::ProfilePoses::per_profile(std::move(per_profile));
    } else {
      auto motion = calibration_.motion.value_or(range::ConstantMotion{});
      poses = range::ProfilePoses::constant_speed(to_isometry(in.pose()), motion.speed, motion.profile_rate);
    }
    range::to_points(image_, calibration_.calibration, poses, grid_.points, grid_.valid, grid_.sensor_origins);
    grid_.width = static_cast<int>(view.width());
    grid_.height = static_cast<int>(view.height());
    return grid_;
  }

 private:
  range::CalibrationFile calibration_;
  range::RangeImage image_;
  geometry::OrganizedGrid grid_;
};

}  // namespace sfc::fusion
