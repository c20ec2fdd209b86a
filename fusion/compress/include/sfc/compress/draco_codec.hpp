// Draco encoding and decoding of point clouds and triangle meshes (positions only).
//
// Draco quantizes positions to `position_bits` per coordinate over the cloud's bounding cube, so a
// decoded point is within position_error_bound() of an original one per coordinate (the
// Euclidean distance is at most sqrt(3) times that); the rest of the saving is lossless entropy
// coding. The blobs are standard Draco bitstreams: Debian's `draco_decoder` and three.js /
// glTF's KHR_draco_mesh_compression read them. Draco may reorder points and vertices; compare
// geometry with geometric_error.hpp, not index by index.
//
//   std::vector<std::uint8_t> blob = sfc::compress::encode_points(points, {.position_bits = 14});
//   std::vector<sfc::compress::Point> back = sfc::compress::decode_points(blob);
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

namespace sfc::compress {

using Point = std::array<float, 3>;
using Triangle = std::array<std::uint32_t, 3>;

struct TriangleMesh {
  std::vector<Point> vertices;
  std::vector<Triangle> faces;
};

struct DracoOptions {
  int position_bits = 14;       // 1..30; 14 bits over a 2 m car underside: 0.06 mm per coordinate
  int compression_level = 7;    // 0 (fastest) .. 10 (smallest), Draco's speed is 10 - level
  void validate() const;        // throws std::invalid_argument
};

// A blob Draco could not make or read, with Draco's own message.
class DracoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::vector<std::uint8_t> encode_points(std::span<const Point> points, const DracoOptions& options = {});
std::vector<Point> decode_points(std::span<const std::uint8_t> blob);

std::vector<std::uint8_t> encode_mesh(const TriangleMesh& mesh, const DracoOptions& options = {});
TriangleMesh decode_mesh(std::span<const std::uint8_t> blob);

// Per-coordinate bound of Draco's position quantization for geometry whose largest bounding-box
// side is `extent`: half a quantization step, extent / (2^bits - 1) / 2.
double position_error_bound(double extent, int position_bits);
// The largest side of the axis-aligned bounding box of `points`.
double bounding_extent(std::span<const Point> points);

}  // namespace sfc::compress
