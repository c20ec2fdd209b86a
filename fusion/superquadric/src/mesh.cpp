#include "sfc/superquadric/mesh.hpp"

#include <cassert>
#include <random>
#include <unordered_map>

namespace sfc::superquadric {

SurfaceMesh surface_mesh(const Parameters& params, int resolution) {
  assert(resolution >= 1);
  const int n = resolution;
  SurfaceMesh mesh;
  // Vertices on cube edges are shared by two or three faces: key them by grid coordinates.
  std::unordered_map<long long, int> index_of;
  auto vertex = [&](std::array<int, 3> g) {
    const long long key = (static_cast<long long>(g[0]) * (n + 1) + g[1]) * (n + 1) + g[2];
    auto [it, inserted] = index_of.try_emplace(key, static_cast<int>(mesh.vertices.size()));
    if (inserted) {
      const Eigen::Vector3d dir((2.0 * g[0] / n - 1) * params.size[0], (2.0 * g[1] / n - 1) * params.size[1],
                                (2.0 * g[2] / n - 1) * params.size[2]);
      mesh.vertices.push_back(from_canonical(params, radial_surface_point(params, dir)));
    }
    return it->second;
  };
  for (int d = 0; d < 3; ++d) {
    const int u = (d + 1) % 3, v = (d + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          auto at = [&](int di, int dj) {
            std::array<int, 3> g{};
            g[d] = side ? n : 0;
            g[u] = i + di;
            g[v] = j + dj;
            return vertex(g);
          };
          const int v00 = at(0, 0), v10 = at(1, 0), v11 = at(1, 1), v01 = at(0, 1);
          // e_u x e_v = e_d: counter-clockwise on the + face, reversed on the - face.
          if (side) {
            mesh.triangles.push_back({v00, v10, v11});
            mesh.triangles.push_back({v00, v11, v01});
          } else {
            mesh.triangles.push_back({v00, v11, v10});
            mesh.triangles.push_back({v00, v01, v11});
          }
        }
      }
    }
  }
  return mesh;
}

void append(SurfaceMesh& mesh, const SurfaceMesh& other) {
  const int offset = static_cast<int>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

double area(const SurfaceMesh& mesh) {
  double total = 0;
  for (const auto& t : mesh.triangles) {
    total += 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
  }
  return total;
}

std::vector<Eigen::Vector3d> sample_surface(const SurfaceMesh& mesh, int count, std::uint32_t seed) {
  std::vector<double> cumulative;
  cumulative.reserve(mesh.triangles.size());
  double total = 0;
  for (const auto& t : mesh.triangles) {
    total += (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
    cumulative.push_back(total);
  }
  std::vector<Eigen::Vector3d> points;
  if (mesh.triangles.empty() || count <= 0) return points;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0, 1);
  points.reserve(count);
  for (int i = 0; i < count; ++i) {
    const double pick = uniform(rng) * total;
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), pick);
    const auto& t = mesh.triangles[std::min<std::size_t>(it - cumulative.begin(), mesh.triangles.size() - 1)];
    double s = uniform(rng), r = uniform(rng);
    if (s + r > 1) { s = 1 - s; r = 1 - r; }
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    points.push_back(a + s * (mesh.vertices[t[1]] - a) + r * (mesh.vertices[t[2]] - a));
  }
  return points;
}

}  // namespace sfc::superquadric
