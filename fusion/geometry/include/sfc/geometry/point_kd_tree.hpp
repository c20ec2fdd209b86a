// A k-d tree over a vector of points (nanoflann): ICP correspondences, normal estimation, outlier
// statistics and the vehicle model's coverage all need nearest neighbours. The points must outlive
// the tree and stay unchanged.
//
//   sfc::geometry::PointKdTree tree(mesh.vertices);
//   std::uint32_t i; float d2;
//   if (tree.nearest(query, i, d2)) use(mesh.vertices[i], std::sqrt(d2));
#pragma once

#include <Eigen/Core>
#include <nanoflann.hpp>

#include <cstdint>
#include <vector>

namespace sfc::geometry {

class PointKdTree {
 public:
  explicit PointKdTree(const std::vector<Eigen::Vector3f>& points)
      : adaptor_{&points}, index_(3, adaptor_, nanoflann::KDTreeSingleIndexAdaptorParams(12)) {}

  // Nearest point index and squared distance; false when the tree is empty.
  bool nearest(const Eigen::Vector3f& q, std::uint32_t& index, float& dist_sq) const {
    return index_.knnSearch(q.data(), 1, &index, &dist_sq) == 1;
  }
  std::size_t knn(const Eigen::Vector3f& q, std::size_t k, std::uint32_t* indices, float* dist_sq) const {
    return index_.knnSearch(q.data(), k, indices, dist_sq);
  }

 private:
  struct Adaptor {
    const std::vector<Eigen::Vector3f>* points;
    std::size_t kdtree_get_point_count() const { return points->size(); }
    float kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)[i][static_cast<int>(dim)]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const { return false; }
  };
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Adaptor>, Adaptor, 3, std::uint32_t>;
  Adaptor adaptor_;
  Index index_;
};

}  // namespace sfc::geometry
