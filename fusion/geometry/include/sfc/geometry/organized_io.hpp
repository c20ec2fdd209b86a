// Reading an organized grid from a file: an organized PCD (HEIGHT > 1, NaN where the sensor had
// no return; the VIEWPOINT translation is the sensor origin of every pixel), as depth cameras and
// PCL write them. Sheet-of-light scans in the project's scan format come through sfc::range
// (to_points), whose OrganizedPoints the tools convert with `to_organized_grid`-style glue.
//
//   sfc::geometry::OrganizedGrid grid = sfc::geometry::read_organized_grid("kinect.pcd");
#pragma once

#include "sfc/geometry/geometry_io_error.hpp"
#include "sfc/geometry/organized_grid.hpp"

#include <filesystem>

namespace sfc::geometry {

// Throws GeometryIoError when the file is not a PCD, is unorganized (HEIGHT 1) or is corrupt.
OrganizedGrid read_organized_grid(const std::filesystem::path& path);

// From the file's first bytes only (false for anything unreadable): a PCD header, and one whose
// HEIGHT line says more than one row, i.e. what read_organized_grid accepts if the body is sound.
bool is_pcd_file(const std::filesystem::path& path);
bool is_organized_pcd_file(const std::filesystem::path& path);

}  // namespace sfc::geometry
