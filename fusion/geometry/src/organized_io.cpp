#include "sfc/geometry/organized_io.hpp"

#include "file_bytes.hpp"
#include "pcd_reader.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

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

namespace {

// The header's text: PCD headers are a dozen short lines, 4 KB holds any real one.
std::string file_head(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(in ? head.size() : static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return head;
}

}  // namespace

bool is_pcd_file(const std::filesystem::path& path) { return detail::looks_like_pcd(file_head(path)); }

bool is_organized_pcd_file(const std::filesystem::path& path) {
  const std::string head = file_head(path);
  if (!detail::looks_like_pcd(head)) return false;
  std::istringstream lines(head);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string key;
    long long value = 0;
    words >> key;
    if (key == "DATA") break;
    if (key == "HEIGHT") return static_cast<bool>(words >> value) && value > 1;
  }
  return false;
}

}  // namespace sfc::geometry
