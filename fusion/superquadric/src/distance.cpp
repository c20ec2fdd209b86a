#include "sfc/superquadric/distance.hpp"

#include <algorithm>
#include <cmath>

#include "point_tree.hpp"

namespace sfc::superquadric {
using detail::PointSpan;
using detail::PointTree;

double mean_nearest_distance(std::span<const Eigen::Vector3d> from, std::span<const Eigen::Vector3d> to) {
  if (from.empty() || to.empty()) return HUGE_VAL;
  PointSpan cloud{to};
  PointTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  double sum = 0;
  for (const auto& p : from) {
    unsigned index = 0;
    double d2 = 0;
    tree.knnSearch(p.data(), 1, &index, &d2);
    sum += std::sqrt(d2);
  }
  return sum / from.size();
}

double chamfer_distance(std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b) {
  return mean_nearest_distance(a, b) + mean_nearest_distance(b, a);
}

}  // namespace sfc::superquadric

namespace sfc::superquadric {
namespace {

// Closest point on triangle (a, b, c) to p, by Voronoi regions (Ericson, Real-Time Collision Detection 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace

std::vector<double> distances_to_mesh(std::span<const Eigen::Vector3d> points, const SurfaceMesh& mesh) {
  std::vector<double> out;
  if (mesh.triangles.empty()) {
    out.assign(points.size(), HUGE_VAL);
    return out;
  }
  out.reserve(points.size());
  // Candidate triangles: those around the nearest few vertices (exact for a fine, even mesh).
  std::vector<std::vector<int>> around(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int v : mesh.triangles[t]) around[v].push_back(static_cast<int>(t));
  PointSpan cloud{mesh.vertices};
  PointTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  constexpr int kNear = 6;
  for (const auto& p : points) {
    unsigned idx[kNear];
    double d2[kNear];
    const std::size_t found = tree.knnSearch(p.data(), kNear, idx, d2);
    double best = d2[0];
    for (std::size_t k = 0; k < found; ++k) {
      for (int t : around[idx[k]]) {
        const auto& tri = mesh.triangles[t];
        const Eigen::Vector3d q = closest_on_triangle(p, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
        best = std::min(best, (q - p).squaredNorm());
      }
    }
    out.push_back(std::sqrt(best));
  }
  return out;
}

double mean_distance_to_mesh(std::span<const Eigen::Vector3d> points, const SurfaceMesh& mesh) {
  if (points.empty() || mesh.triangles.empty()) return HUGE_VAL;
  double sum = 0;
  for (double d : distances_to_mesh(points, mesh)) sum += d;
  return sum / static_cast<double>(points.size());
}

double surface_chamfer_distance(const SurfaceMesh& a, const SurfaceMesh& b, int samples) {
  return mean_distance_to_mesh(sample_surface(a, samples, 11), b) + mean_distance_to_mesh(sample_surface(b, samples, 12), a);
}

}  // namespace sfc::superquadric
