// PCD v0.7 (Point Cloud Library) parsing for read_points.
#pragma once

#include "sfc/geometry/point_cloud.hpp"

#include <filesystem>
#include <string>

namespace sfc::geometry::detail {

bool looks_like_pcd(const std::string& bytes);
// All points, non-finite ones included (organized files mark missing returns with NaN).
struct PcdLayout {
  long long width = 0, height = 1;
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
};
PointCloud read_pcd(const std::filesystem::path& path, const std::string& bytes, PcdLayout* layout = nullptr);

}  // namespace sfc::geometry::detail
