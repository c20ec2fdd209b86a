#include "mesh_measures.hpp"

#include <sfc/geometry/normals.hpp>

namespace sfc::vehicle {

std::vector<double> vertex_areas(const geometry::TriangleMesh& mesh) {
  std::vector<double> areas(mesh.vertex_count(), 0.0);
  const auto double_areas = geometry::triangle_double_areas(mesh);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int v : mesh.triangles[t]) areas[static_cast<std::size_t>(v)] += double_areas[t] / 6.0;
  return areas;
}

}  // namespace sfc::vehicle
