// Reading and writing triangle meshes: PLY (ascii, binary little and big endian; polygons are
// fanned into triangles; `label` properties on vertex and face elements are kept) and Wavefront
// OBJ (write only; labels are not part of OBJ, so they are dropped there).
//
//   auto mesh = sfc::geometry::read_mesh("scan.ply");   // throws GeometryIoError
//   sfc::geometry::write_obj("scan.obj", mesh);
//   sfc::geometry::write_ply("labeled.ply", mesh);      // binary, with labels if present
#pragma once

#include "sfc/geometry/geometry_io_error.hpp"
#include "sfc/geometry/triangle_mesh.hpp"

#include <filesystem>

namespace sfc::geometry {

// A PLY file without a face element gives a mesh without triangles.
TriangleMesh read_mesh(const std::filesystem::path& path);

void write_ply(const std::filesystem::path& path, const TriangleMesh& mesh, bool binary = true);
void write_obj(const std::filesystem::path& path, const TriangleMesh& mesh);

}  // namespace sfc::geometry
