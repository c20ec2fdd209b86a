// A nanoflann k-d tree over a span of points, as the density filter, the normal convergence
// centre and the distance measures use it:
//   PointSpan cloud{points};
//   PointTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
//   tree.buildIndex();
#pragma once

#include <span>

#include <Eigen/Core>
#include <nanoflann.hpp>

namespace sfc::superquadric::detail {

struct PointSpan {
  std::span<const Eigen::Vector3d> pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return pts[i][static_cast<int>(d)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const { return false; }
};

using PointTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointSpan>, PointSpan, 3>;

}  // namespace sfc::superquadric::detail
