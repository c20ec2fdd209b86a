// Fuzz harness: PCD v0.7 files, ascii, binary and binary_compressed (read_points, and
// read_organized_grid for organized ones). Bad input is a GeometryIoError; nothing else may escape.
#include <cstdint>

#include "fuzz_support.hpp"
#include "sfc/geometry/organized_io.hpp"
#include "sfc/geometry/point_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = sfc::fuzz::scratch().write("cloud.pcd", data, size);
  try {
    const auto cloud = sfc::geometry::read_points(path);
    if ((!cloud.normals.empty() && cloud.normals.size() != cloud.positions.size()) ||
        (!cloud.labels.empty() && cloud.labels.size() != cloud.positions.size()))
      __builtin_trap();
  } catch (const sfc::geometry::GeometryIoError&) {
  }
  try {
    const auto grid = sfc::geometry::read_organized_grid(path);
    if (grid.points.size() != grid.width * grid.height || grid.valid.size() != grid.points.size()) __builtin_trap();
  } catch (const sfc::geometry::GeometryIoError&) {
  }
  return 0;
}
