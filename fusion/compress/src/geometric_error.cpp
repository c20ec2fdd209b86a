#include "sfc/compress/geometric_error.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sfc::compress {
namespace {

struct Cloud {
  std::span<const Point> points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Cloud>, Cloud, 3, std::uint32_t>;

// Squared distances from every point of `from` to its nearest neighbour in the tree of `to`.
void one_way(std::span<const Point> from, std::span<const Point> to, double& max2, double& sum2) {
  Cloud cloud{to};
  Tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));   // builds the index
  for (const auto& p : from) {
    std::uint32_t index = 0;
    float d2 = 0.0F;
    tree.knnSearch(p.data(), 1, &index, &d2);
    // Recompute in double: float distances lose digits exactly where errors are small.
    const auto& q = to[index];
    const double dx = double(p[0]) - q[0], dy = double(p[1]) - q[1], dz = double(p[2]) - q[2];
    const double e2 = dx * dx + dy * dy + dz * dz;
    max2 = std::max(max2, e2);
    sum2 += e2;
  }
}

}  // namespace

GeometricError geometric_error(std::span<const Point> a, std::span<const Point> b) {
  if (a.empty() != b.empty()) {
    throw std::invalid_argument("geometric_error: sets of " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()) + " points. Violated constraint: both empty or both non-empty");
  }
  if (a.empty()) return {};
  double max2 = 0.0, sum2 = 0.0;
  one_way(a, b, max2, sum2);
  one_way(b, a, max2, sum2);
  return {std::sqrt(max2), std::sqrt(sum2 / static_cast<double>(a.size() + b.size()))};
}

}  // namespace sfc::compress
