// PLY parsing shared by read_points and read_mesh.
#pragma once

#include "sfc/geometry/triangle_mesh.hpp"

#include <filesystem>

namespace sfc::geometry::detail {

bool looks_like_ply(const std::string& bytes);
// Vertices (positions, normals, labels) and, when the file has a face element, triangles and face
// labels. Non-finite vertices are kept here; read_points drops them.
TriangleMesh read_ply(const std::filesystem::path& path, const std::string& bytes);

}  // namespace sfc::geometry::detail
