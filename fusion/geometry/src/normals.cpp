#include "sfc/geometry/normals.hpp"

namespace sfc::geometry {

void compute_vertex_normals(TriangleMesh& mesh) {
  std::vector<Eigen::Vector3f> acc(mesh.vertices.size(), Eigen::Vector3f::Zero());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f n =
        (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    for (int v : t) acc[v] += n;
  }
  for (auto& n : acc) {
    const float len = n.norm();
    if (len > 0.f) n /= len;
  }
  mesh.normals = std::move(acc);
}

std::vector<Eigen::Vector3f> triangle_normals(const TriangleMesh& mesh) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    Eigen::Vector3f n = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    const float len = n.norm();
    out.push_back(len > 0.f ? Eigen::Vector3f(n / len) : Eigen::Vector3f::Zero());
  }
  return out;
}

std::vector<float> triangle_double_areas(const TriangleMesh& mesh) {
  std::vector<float> out;
  out.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    out.push_back((mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm());
  return out;
}

}  // namespace sfc::geometry
