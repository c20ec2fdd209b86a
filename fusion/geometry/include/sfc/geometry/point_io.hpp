// Reading and writing point clouds: PLY (ascii, binary little and big endian), PCD v0.7 (ascii,
// binary, binary_compressed) and whitespace- or comma-separated text whose first three columns are
// x y z. Normals (PLY nx ny nz, PCD normal_x normal_y normal_z) and an integer `label` property are
// kept when present. Points with a non-finite coordinate (the "no return" NaNs of organized PCD
// files) are dropped together with their attributes.
//
//   auto cloud = sfc::geometry::read_points("cup.pcd");           // throws GeometryIoError
//   sfc::geometry::write_ply("cup.ply", cloud);                    // binary little endian
//   sfc::geometry::write_ply("cup_ascii.ply", cloud, /*binary=*/false);
#pragma once

#include "sfc/geometry/geometry_io_error.hpp"
#include "sfc/geometry/point_cloud.hpp"

#include <filesystem>

namespace sfc::geometry {

// The format is chosen from the file's first bytes ("ply", a PCD header), else from the extension
// (.ply, .pcd); anything else is read as text.
PointCloud read_points(const std::filesystem::path& path);

void write_ply(const std::filesystem::path& path, const PointCloud& cloud, bool binary = true);
void write_obj(const std::filesystem::path& path, const PointCloud& cloud);
// Whitespace text: "x y z" per line, then "nx ny nz" and the label when present.
void write_xyz(const std::filesystem::path& path, const PointCloud& cloud);

}  // namespace sfc::geometry
