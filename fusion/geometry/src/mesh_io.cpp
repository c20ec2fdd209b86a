#include "sfc/geometry/mesh_io.hpp"

#include <algorithm>
#include <limits>

#include "file_bytes.hpp"
#include "ply_reader.hpp"

namespace sfc::geometry {

TriangleMesh read_mesh(const std::filesystem::path& path) {
  const std::string bytes = detail::read_file_bytes(path);
  return detail::read_ply(path, bytes);
}

bool TriangleMesh::is_consistent() const noexcept {
  if (!vertex_labels.empty() && vertex_labels.size() != vertices.size()) return false;
  if (!face_labels.empty() && face_labels.size() != triangles.size()) return false;
  return MeshArrays(*this).is_consistent();
}

bool MeshArrays::is_consistent() const noexcept {
  if (!normals.empty() && normals.size() != vertices.size()) return false;
  // No branch per index, so the loop vectorizes (a scan has ~1.5 million).
  if (vertices.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) return false;
  const int n = static_cast<int>(vertices.size());
  const int* index = triangles.empty() ? nullptr : triangles.data()->data();
  int bad = 0;
  for (std::size_t i = 0; i < 3 * triangles.size(); ++i) bad |= (index[i] < 0) | (index[i] >= n);
  return bad == 0;
}

PointCloud TriangleMesh::to_point_cloud() const {
  PointCloud cloud;
  cloud.positions = vertices;
  cloud.normals = normals;
  cloud.labels = vertex_labels;
  return cloud;
}

}  // namespace sfc::geometry
