#include "sfc/range/organized_points.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace sfc::range {

std::size_t OrganizedPoints::valid_count() const {
  return static_cast<std::size_t>(std::count(valid.begin(), valid.end(), std::uint8_t{1}));
}

void to_points(const RangeImage& image, const Calibration& calibration, const ProfilePoses& poses,
               std::vector<Eigen::Vector3f>& points, std::vector<std::uint8_t>& valid,
               std::vector<Eigen::Vector3f>& profile_origins) {
  if (image.width() > static_cast<std::size_t>(calibration.columns()))
    throw std::invalid_argument("range image has " + std::to_string(image.width()) +
                                " columns, the calibration only " + std::to_string(calibration.columns()));
  if (poses.is_per_profile() && poses.size() < image.profiles())
    throw std::invalid_argument("range image has " + std::to_string(image.profiles()) + " profiles but only " +
                                std::to_string(poses.size()) + " poses were given");
  const std::size_t width = image.width(), height = image.profiles();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  points.resize(width * height);
  valid.resize(width * height);
  profile_origins.resize(height);
  // The lookup-table model inline (Calibration::at_bin's arithmetic, so the same values): a call
  // per pixel was a third of this function's time.
  const bool table = calibration.model() == Calibration::Model::lookup_table;
  const int bins = calibration.bins();
  const double codes_per_bin = calibration.codes_per_bin();
  const auto plane_point = [&](int column, std::uint16_t code) -> std::optional<Eigen::Vector2d> {
    if (!table) return calibration.to_plane(column, code);
    const double bin = static_cast<double>(code) / codes_per_bin;
    if (bin > bins - 1) return std::nullopt;
    const int b0 = std::min(static_cast<int>(bin), bins - 2);
    const double t = bin - b0;
    const Eigen::Vector2f* row = calibration.table().data() + static_cast<std::size_t>(column) * bins;
    return Eigen::Vector2d(row[b0].cast<double>() * (1 - t) + row[b0 + 1].cast<double>() * t);
  };
  for (std::size_t p = 0; p < height; ++p) {
    const Eigen::Isometry3d pose = poses.pose(p);
    profile_origins[p] = pose.translation().cast<float>();
    const std::uint16_t* codes = image.codes().data() + p * width;
    Eigen::Vector3f* row_points = points.data() + p * width;
    std::uint8_t* row_valid = valid.data() + p * width;
    for (std::size_t c = 0; c < width; ++c) {
      row_points[c] = Eigen::Vector3f(nan, nan, nan);
      row_valid[c] = 0;
      if (codes[c] == image.no_measurement()) continue;
      const auto xz = plane_point(static_cast<int>(c), codes[c]);
      if (!xz) continue;
      row_points[c] = (pose * Eigen::Vector3d(xz->x(), 0.0, xz->y())).cast<float>();
      row_valid[c] = 1;
    }
  }
}

OrganizedPoints to_points(const RangeImage& image, const Calibration& calibration, const ProfilePoses& poses) {
  OrganizedPoints out;
  std::vector<Eigen::Vector3f> profile_origins;
  to_points(image, calibration, poses, out.points, out.valid, profile_origins);
  out.width = image.width();
  out.height = image.profiles();
  out.origins.resize(out.width * out.height);
  for (std::size_t p = 0; p < out.height; ++p)
    std::fill_n(out.origins.begin() + static_cast<std::ptrdiff_t>(p * out.width), out.width, profile_origins[p]);
  return out;
}

}  // namespace sfc::range
