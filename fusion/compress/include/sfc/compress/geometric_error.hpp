// How far two samplings of the same geometry are apart: the distance from each point of one to
// its nearest point of the other (k-d tree, nanoflann), in both directions.
//
//   auto e = sfc::compress::geometric_error(original, sfc::compress::decode_points(blob));
//   // e.max is the symmetric Hausdorff distance between the two point sets
#pragma once

#include <span>

#include "sfc/compress/draco_codec.hpp"

namespace sfc::compress {

struct GeometricError {
  double max = 0.0;    // symmetric Hausdorff distance
  double rms = 0.0;    // root mean square over both directions
};

// Throws std::invalid_argument when exactly one of the sets is empty.
GeometricError geometric_error(std::span<const Point> a, std::span<const Point> b);

}  // namespace sfc::compress
