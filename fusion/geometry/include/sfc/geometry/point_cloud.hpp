// PointCloud: an unordered set of 3D points with optional per-point normals and integer labels.
//
// It is the exchange type between readers (PLY, PCD, text), the registration code and the
// superquadric fitter. Optional attributes are either empty or exactly as long as `positions`;
// `is_consistent()` checks that invariant.
//
//   sfc::geometry::PointCloud cloud;
//   cloud.positions.push_back({0.f, 0.f, 1.f});
//   cloud.labels.push_back(3);          // part 3
//   assert(cloud.is_consistent() && cloud.has_labels());
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

namespace sfc::geometry {

struct PointCloud {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  // empty, or one unit vector per position
  std::vector<int> labels;               // empty, or one label per position

  std::size_t size() const noexcept { return positions.size(); }
  bool empty() const noexcept { return positions.empty(); }
  bool has_normals() const noexcept { return !normals.empty(); }
  bool has_labels() const noexcept { return !labels.empty(); }
  bool is_consistent() const noexcept {
    return (normals.empty() || normals.size() == positions.size()) &&
           (labels.empty() || labels.size() == positions.size());
  }
};

}  // namespace sfc::geometry
