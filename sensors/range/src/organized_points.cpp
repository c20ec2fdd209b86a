#include "sfc/range/organized_points.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace sfc::range {

std::size_t OrganizedPoints::valid_count() const {
  return static_cast<std::size_t>(std::count(valid.begin(), valid.end(), std::uint8_t{1}));
}

OrganizedPoints to_points(const RangeImage& image, const Calibration& calibration, const ProfilePoses& poses) {
  if (image.width() > static_cast<std::size_t>(calibration.columns()))
    throw std::invalid_argument("range image has " + std::to_string(image.width()) +
                                " columns, the calibration only " + std::to_string(calibration.columns()));
  if (poses.is_per_profile() && poses.size() < image.profiles())
    throw std::invalid_argument("range image has " + std::to_string(image.profiles()) + " profiles but only " +
                                std::to_string(poses.size()) + " poses were given");
  OrganizedPoints out;
  out.width = image.width();
  out.height = image.profiles();
  const std::size_t n = out.width * out.height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  out.points.assign(n, Eigen::Vector3f(nan, nan, nan));
  out.origins.resize(n);
  out.valid.assign(n, 0);
  for (std::size_t p = 0; p < out.height; ++p) {
    const Eigen::Isometry3d pose = poses.pose(p);
    const Eigen::Vector3f origin = pose.translation().cast<float>();
    for (std::size_t c = 0; c < out.width; ++c) {
      const std::size_t i = out.index(c, p);
      out.origins[i] = origin;
      if (!image.is_measured(c, p)) continue;
      const auto xz = calibration.to_plane(static_cast<int>(c), image.at(c, p));
      if (!xz) continue;
      out.points[i] = (pose * Eigen::Vector3d(xz->x(), 0.0, xz->y())).cast<float>();
      out.valid[i] = 1;
    }
  }
  return out;
}

}  // namespace sfc::range
