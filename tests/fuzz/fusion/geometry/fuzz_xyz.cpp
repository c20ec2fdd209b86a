// Fuzz harness: point clouds as text, "x y z [nx ny nz] [label]" per line, whitespace or comma
// separated (read_points on a file that is neither PLY nor PCD). Bad input is a GeometryIoError;
// nothing else may escape.
#include <cstdint>

#include "fuzz_support.hpp"
#include "sfc/geometry/point_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = sfc::fuzz::scratch().write("points.xyz", data, size);
  try {
    const auto cloud = sfc::geometry::read_points(path);
    if ((!cloud.normals.empty() && cloud.normals.size() != cloud.positions.size()) ||
        (!cloud.labels.empty() && cloud.labels.size() != cloud.positions.size()))
      __builtin_trap();
  } catch (const sfc::geometry::GeometryIoError&) {
  }
  return 0;
}
