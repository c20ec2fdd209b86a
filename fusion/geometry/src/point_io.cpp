#include "sfc/geometry/point_io.hpp"

#include "file_bytes.hpp"
#include "pcd_reader.hpp"
#include "ply_reader.hpp"
#include "text_points_reader.hpp"

#include <cmath>

namespace sfc::geometry {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Missing returns (NaN) carry no geometry; keeping them would poison every consumer.
void drop_non_finite(PointCloud& cloud) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < cloud.positions.size(); ++i) {
    if (!cloud.positions[i].allFinite()) continue;
    cloud.positions[out] = cloud.positions[i];
    if (cloud.has_normals()) cloud.normals[out] = cloud.normals[i];
    if (cloud.has_labels()) cloud.labels[out] = cloud.labels[i];
    ++out;
  }
  cloud.positions.resize(out);
  if (cloud.has_normals()) cloud.normals.resize(out);
  if (cloud.has_labels()) cloud.labels.resize(out);
}

}  // namespace

PointCloud read_points(const std::filesystem::path& path) {
  const std::string bytes = detail::read_file_bytes(path);
  const std::string ext = lower_extension(path);
  PointCloud cloud;
  if (detail::looks_like_ply(bytes) || ext == ".ply") {
    cloud = detail::read_ply(path, bytes).to_point_cloud();
  } else if (detail::looks_like_pcd(bytes) || ext == ".pcd") {
    cloud = detail::read_pcd(path, bytes);
  } else {
    cloud = detail::read_text_points(path, bytes);
  }
  drop_non_finite(cloud);
  return cloud;
}

}  // namespace sfc::geometry
