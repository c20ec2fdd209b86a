// Areas the vehicle model weighs surfaces by: a third of each adjacent triangle per vertex, so a
// densely sampled patch does not outweigh a larger sparse one.
#pragma once

#include <sfc/geometry/triangle_mesh.hpp>

#include <vector>

namespace sfc::vehicle {

std::vector<double> vertex_areas(const geometry::TriangleMesh& mesh);

}  // namespace sfc::vehicle
