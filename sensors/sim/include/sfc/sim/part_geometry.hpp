// Part geometry: the questions a scene generator asks about a scene's parts without casting the
// scanner's rays — where a part is (its box), whether two parts overlap, what surface lies above
// a point, and moving a part rigidly (parking a vehicle somewhere else).
//
// Superquadrics are answered with their inside-outside function F (sfc::superquadric) at points
// of their surface mesh, planes exactly, so a question costs microseconds to milliseconds and
// needs no ray-casting hierarchy. Overlap is tested by sampling: a part's mesh vertices inside
// the other part, or a part crossing a bounded plane; two planes never overlap here (a floor and
// a heat shield meet by design).
//
//   sfc::sim::Box box = sfc::sim::part_bounds(part);
//   if (sfc::sim::parts_overlap(object, part, /*clearance=*/0.003)) reject();
//   auto above = sfc::sim::surface_above(scene.parts, x, y, 0.05, 1.0);  // the first surface up
//   sfc::sim::transform_part(part, parked);                             // world <- nominal
#pragma once

#include "sfc/sim/scene.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <optional>
#include <vector>

namespace sfc::sim {

// An axis-aligned box in the world frame.
struct Box {
  Eigen::Vector3d lo{0, 0, 0}, hi{0, 0, 0};
  Eigen::Vector3d centre() const { return 0.5 * (lo + hi); }
  bool overlaps(const Box& other, double margin = 0) const {
    return ((lo.array() - margin) <= other.hi.array()).all() && ((hi.array() + margin) >= other.lo.array()).all();
  }
};

// The part's world bounding box (a superquadric's from points of its surface, corners included).
Box part_bounds(const Part& part);
// Every part's box, in order, and the box around them all.
std::vector<Box> part_bounds(const std::vector<Part>& parts);
Box parts_bounds(const std::vector<Part>& parts);

// Whether the two parts come closer than `clearance` (m): either's surface samples inside the
// other grown by `clearance`, or a part crossing a plane (within the plane's rectangle). Sampling
// spacing is at most `spacing` on the smaller part, so overlaps thinner than that can be missed.
bool parts_overlap(const Part& a, const Part& b, double clearance = 0, double spacing = 0.005);

struct SurfaceAbove {
  double z = 0;            // height of the first surface met going up
  std::size_t part = 0;    // index into the parts given
};
// The first surface met going straight up from (x, y, z_from) to z_to, or nothing. A point
// already inside a superquadric reports z_from and that part.
std::optional<SurfaceAbove> surface_above(const std::vector<Part>& parts, double x, double y, double z_from,
                                          double z_to);
// The same with the parts' boxes (part_bounds) computed once by the caller, for many queries.
std::optional<SurfaceAbove> surface_above(const std::vector<Part>& parts, const std::vector<Box>& boxes, double x,
                                          double y, double z_from, double z_to);

// Moves the part rigidly: world <- part's current frame.
void transform_part(Part& part, const Eigen::Isometry3d& transform);

// Volume (m^3) of the undeformed superquadric (tapering changes it a little, bending not at all).
double superquadric_volume(const superquadric::Parameters& params);

}  // namespace sfc::sim
