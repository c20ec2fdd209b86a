// Fuzz harness: PLY meshes and point clouds (read_mesh, read_points on a .ply). Bad input is a
// GeometryIoError; nothing else may escape. What loads must be consistent: every triangle's corners
// are vertices, and normals and labels, when present, come one per vertex (or face).
#include <cstdint>

#include "fuzz_support.hpp"
#include "sfc/geometry/mesh_io.hpp"
#include "sfc/geometry/point_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = sfc::fuzz::scratch().write("model.ply", data, size);
  try {
    const auto mesh = sfc::geometry::read_mesh(path);
    const auto n = static_cast<long long>(mesh.vertices.size());
    for (const auto& t : mesh.triangles)
      for (int k = 0; k < 3; ++k)
        if (t[k] < 0 || t[k] >= n) __builtin_trap();
    if ((!mesh.normals.empty() && mesh.normals.size() != mesh.vertices.size()) ||
        (!mesh.vertex_labels.empty() && mesh.vertex_labels.size() != mesh.vertices.size()) ||
        (!mesh.face_labels.empty() && mesh.face_labels.size() != mesh.triangles.size()))
      __builtin_trap();
  } catch (const sfc::geometry::GeometryIoError&) {
  }
  try {
    const auto cloud = sfc::geometry::read_points(path);
    if ((!cloud.normals.empty() && cloud.normals.size() != cloud.positions.size()) ||
        (!cloud.labels.empty() && cloud.labels.size() != cloud.positions.size()))
      __builtin_trap();
  } catch (const sfc::geometry::GeometryIoError&) {
  }
  return 0;
}
