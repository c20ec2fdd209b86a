// Plain-text point lists: x y z as the first three columns, whitespace or comma separated.
#pragma once

#include "sfc/geometry/point_cloud.hpp"

#include <filesystem>
#include <string>

namespace sfc::geometry::detail {

PointCloud read_text_points(const std::filesystem::path& path, const std::string& bytes);

}  // namespace sfc::geometry::detail
