// One surface, several parameter sets: swapping the canonical x and y axes (with a quarter turn
// about z), turning the model half a turn about any canonical axis, and Euler-angle wraparound all
// leave the surface unchanged. canonicalize() picks one representative so fits can be compared and
// reports are stable: a1 >= a2, the canonical z axis in the upper half-space (world z >= 0, then y,
// then x), angles wrapped to (-pi, pi] and theta in [0, pi], bend angle in (-pi, pi].
// Equivalences that are only approximate (e2 <-> 2 - e2 with a 45 degree turn) are not applied:
// compare fits by surface distance (chamfer_distance) instead of raw parameters.
//
//   auto p = sfc::superquadric::canonicalize(fit.parameters);
#pragma once

#include "sfc/superquadric/model.hpp"

namespace sfc::superquadric {

Parameters canonicalize(const Parameters& params);

}  // namespace sfc::superquadric
