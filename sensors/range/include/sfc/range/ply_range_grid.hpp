// Organized PLY scans: the range_grid element of Cyberware-style PLY files (the format of the
// raw range scans in the Stanford 3D Scanning Repository).
//
// Such a file holds a `vertex` element (x, y, z and possibly more properties) and an element
// `range_grid` with num_rows * num_cols entries, each a list of zero or one vertex index: entry
// i is grid cell (column i % num_cols, row i / num_cols), empty where the scanner saw nothing.
// The grid size comes from the header lines `obj_info num_cols N` and `obj_info num_rows M`.
// The points are already 3D (the scanner's own frame): there is no sheet-of-light calibration
// to turn them back into range codes, so the reader gives an OrganizedPoints grid (what meshing
// consumes) rather than a RangeImage. ascii, binary_little_endian and binary_big_endian are read.
//
// The format has no standard field for where the rays came from, which meshing (depth jumps,
// grazing triangles) and integration (the side of the surface that is free space) need; the
// reader sets every pixel's origin from what the file says (RangeGridViewpoint, below).
//
//   sfc::range::RangeGridScan scan = sfc::range::read_ply_range_grid("bun000.ply");
//   // scan.points.width == num_cols, scan.points.height == num_rows
//   if (scan.points.is_valid(10, 3)) use(scan.points.point(10, 3), scan.points.origin(10, 3));
#pragma once

#include "sfc/range/organized_points.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace sfc::range {

// Where a scan's rays start, in the order the reader looks for it:
enum class RangeGridViewpoint {
  // A `camera` element with view_px, view_py, view_pz (PCL's organized PLY writer by default), or
  // `obj_info echo_rgb_offset_x|y|z` in a file that is not Cyberware data (PCL's writer without
  // a camera; PCL's reader takes these as the sensor origin): one origin for every pixel.
  sensor_origin,
  // `obj_info is_cyberware_data 1` (the Stanford repository's raw scans): the scanner looks along
  // -z from +z in the scan's frame, so the rays are taken parallel to +z: one origin a hundred
  // times the scan's extent above its centre (every ray within 0.3 degrees of +z). The scanner is
  // a linear sweep, so rays really are parallel along the sweep; across it they fan by a few
  // degrees (3 median, 6 at most on the bunny's ten scans, docs/replay.md), which this ignores.
  // Such files' echo_rgb_offset lines are not where their rays come from.
  line_of_sight_z,
  // Neither: the scan frame's origin (0, 0, 0), where PCL puts a sensor it knows nothing about.
  unknown,
};

struct RangeGridScan {
  // width = num_cols, height = num_rows, row-major in file order; every pixel's origin is
  // sensor_origin, chosen as `viewpoint` says.
  OrganizedPoints points;
  RangeGridViewpoint viewpoint = RangeGridViewpoint::unknown;
  Eigen::Vector3f sensor_origin = Eigen::Vector3f::Zero();  // the origin every pixel's ray starts from
  std::size_t vertex_count = 0;           // vertices in the file (some may be on no grid cell)
  std::map<std::string, std::string> obj_info;  // every `obj_info KEY VALUE` header line
};

// True if the file starts like a PLY file with an `element range_grid` in its header (reads the
// header only; false for anything unreadable).
bool is_ply_range_grid(const std::filesystem::path& file);

// Throws InputError naming the file and what is wrong: not PLY, an unknown format or type, no
// num_cols/num_rows, a grid whose size is not num_rows * num_cols, a cell listing more than one
// vertex or an index outside the vertices, a truncated or malformed body (with the byte offset for
// binary files, the line for ascii ones).
RangeGridScan read_ply_range_grid(const std::filesystem::path& file);

// "sensor origin (x, y, z)", "line of sight +z" or "no viewpoint in the file: origin (0, 0, 0)".
std::string describe(const RangeGridScan& scan);

}  // namespace sfc::range
