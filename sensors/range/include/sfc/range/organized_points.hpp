// OrganizedPoints: a calibrated range image as one 3D point per pixel, in the world frame.
//
// This is what meshing consumes: the grid keeps the image's neighbourhood (column, profile), so
// triangulating neighbours is trivial; `origins` holds the laser origin of each pixel's profile
// (the ray a measured point came along runs from origin to point), which volumetric integration
// and grazing-angle tests need. Unmeasured pixels have valid = 0 and a NaN point.
//
//   auto cal = sfc::range::load_calibration_file("calibration.yaml");
//   auto poses = sfc::range::ProfilePoses::constant_speed(Eigen::Isometry3d::Identity(), 0.5, 500);
//   sfc::range::OrganizedPoints grid = sfc::range::to_points(image, cal.calibration, poses);
//   if (grid.is_valid(10, 3)) use(grid.point(10, 3), grid.origin(10, 3));
#pragma once

#include "sfc/range/calibration.hpp"
#include "sfc/range/profile_poses.hpp"
#include "sfc/range/range_image.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sfc::range {

struct OrganizedPoints {
  std::size_t width = 0;   // columns
  std::size_t height = 0;  // profiles
  std::vector<Eigen::Vector3f> points;   // row-major, width * height
  std::vector<Eigen::Vector3f> origins;  // laser origin per pixel, width * height
  std::vector<std::uint8_t> valid;       // 1 where the pixel was measured

  std::size_t index(std::size_t column, std::size_t profile) const { return profile * width + column; }
  bool is_valid(std::size_t column, std::size_t profile) const { return valid[index(column, profile)] != 0; }
  const Eigen::Vector3f& point(std::size_t column, std::size_t profile) const { return points[index(column, profile)]; }
  const Eigen::Vector3f& origin(std::size_t column, std::size_t profile) const { return origins[index(column, profile)]; }
  std::size_t valid_count() const;
};

// Throws std::invalid_argument if the image is wider than the calibration or if per-profile
// poses are fewer than the image's profiles (both are caller errors a user can make by pairing
// the wrong files, so they are reported rather than asserted).
OrganizedPoints to_points(const RangeImage& image, const Calibration& calibration,
                          const ProfilePoses& poses);

// The same points into caller-owned buffers, reused between images (the range-mesh plugin):
// `points` and `valid` per pixel, row-major, and one laser origin per profile (a profile's pixels
// share theirs), which is what sfc::geometry::OrganizedGrid takes as per-row origins. Same checks.
void to_points(const RangeImage& image, const Calibration& calibration, const ProfilePoses& poses,
               std::vector<Eigen::Vector3f>& points, std::vector<std::uint8_t>& valid,
               std::vector<Eigen::Vector3f>& profile_origins);

}  // namespace sfc::range
