// A k-d tree over a vector of points (nanoflann), private to the library: ICP correspondences,
// normal estimation and outlier statistics all need nearest neighbours.
#pragma once

#include <Eigen/Core>
#include <nanoflann.hpp>

#include <cstdint>
#include <vector>

namespace sfc::geometry::detail {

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

}  // namespace sfc::geometry::detail
