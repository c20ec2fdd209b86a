#include "sfc/geometry/mesh_io.hpp"

#include "file_bytes.hpp"
#include "ply_reader.hpp"

namespace sfc::geometry {

TriangleMesh read_mesh(const std::filesystem::path& path) {
  const std::string bytes = detail::read_file_bytes(path);
  return detail::read_ply(path, bytes);
}

bool TriangleMesh::is_consistent() const noexcept {
  if (!normals.empty() && normals.size() != vertices.size()) return false;
  if (!vertex_labels.empty() && vertex_labels.size() != vertices.size()) return false;
  if (!face_labels.empty() && face_labels.size() != triangles.size()) return false;
  const int n = static_cast<int>(vertices.size());
  for (const auto& t : triangles)
    for (int v : t)
      if (v < 0 || v >= n) return false;
  return true;
}

PointCloud TriangleMesh::to_point_cloud() const {
  PointCloud cloud;
  cloud.positions = vertices;
  cloud.normals = normals;
  cloud.labels = vertex_labels;
  return cloud;
}

}  // namespace sfc::geometry
