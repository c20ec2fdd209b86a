#include "sfc/geometry/organized_io.hpp"

#include "file_bytes.hpp"
#include "pcd_reader.hpp"

namespace sfc::geometry {

OrganizedGrid read_organized_grid(const std::filesystem::path& path) {
  const std::string bytes = detail::read_file_bytes(path);
  if (!detail::looks_like_pcd(bytes))
    throw GeometryIoError(path, "", "not a PCD file; an organized grid is read from a PCD with HEIGHT > 1");
  detail::PcdLayout layout;
  const PointCloud cloud = detail::read_pcd(path, bytes, &layout);
  if (layout.height <= 1)
    throw GeometryIoError(path, "header", "HEIGHT = " + std::to_string(layout.height) +
                                              ": an unorganized cloud. Violated constraint: HEIGHT > 1 (one row per scan line)");
  OrganizedGrid grid(static_cast<int>(layout.width), static_cast<int>(layout.height));
  grid.sensor_origins = {layout.viewpoint};
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.positions[i].allFinite()) continue;
    grid.points[i] = cloud.positions[i];
    grid.valid[i] = 1;
  }
  return grid;
}

}  // namespace sfc::geometry
