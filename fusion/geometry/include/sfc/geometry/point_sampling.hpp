// Fewer points that say as much: for registration and comparison, where every point costs a
// nearest-neighbour search.
//
//  * normal_space_sample (Rusinkiewicz & Levoy 2001): as many points from each bucket of normal
//    directions as it can give, up to `target` in all. An undercarriage is mostly floor pan,
//    whose point-to-plane pairs say nothing about sliding along it; taken uniformly, they would
//    let ICP slide the pipes. Deterministic: the same cloud gives the same sample.
//  * voxel_sample: one point per cubic cell of `cell` (the one nearest the cell's mean, with its
//    normal), so a surface is sampled evenly however densely it was measured.
//
//   auto few = sfc::geometry::normal_space_sample(cloud, 3000);   // cloud with normals
//   auto even = sfc::geometry::voxel_sample(mesh.to_point_cloud(), 0.005);
#pragma once

#include "sfc/geometry/point_cloud.hpp"

#include <cstddef>

namespace sfc::geometry {

// `cloud` must have normals (std::invalid_argument otherwise).
PointCloud normal_space_sample(const PointCloud& cloud, std::size_t target);

// Keeps normals and labels when the cloud has them. Throws std::invalid_argument unless cell > 0.
PointCloud voxel_sample(const PointCloud& cloud, double cell);

}  // namespace sfc::geometry
