// The vehicle frame: a frame defined by the vehicle, not by where the robot happened to start.
//
// z is up, normal to the floor pan (the largest downward-facing plane seen, by area); x runs along
// the vehicle's long axis (the floor's principal direction in its plane), pointing the way the
// robot travelled; the origin lies on the floor plane, at the centre of the seen undercarriage's
// extent. Two inspections of one vehicle parked differently therefore land in frames that differ
// only by how the seen extent differs, which registration to a reference removes.
//
//   auto frame = sfc::vehicle::estimate_vehicle_frame(mesh, travel_direction);
//   Eigen::Vector3d in_vehicle = frame.world_to_vehicle() * world_point;
#pragma once

#include <sfc/geometry/triangle_mesh.hpp>

#include <Eigen/Geometry>

#include <cstddef>

namespace sfc::vehicle {

struct VehicleFrame {
  Eigen::Isometry3d vehicle_to_world = Eigen::Isometry3d::Identity();
  bool floor_found = false;       // false: z is the world's up and the origin the surface's centre
  std::size_t floor_vertices = 0; // vertices on the floor plane
  double floor_rms = 0;           // m, their distance to the plane

  Eigen::Isometry3d world_to_vehicle() const { return vehicle_to_world.inverse(); }
};

// `mesh` in the world (brick) frame with z up and vertex normals facing the scanner below;
// `travel` is the robot's direction of travel in that frame.
VehicleFrame estimate_vehicle_frame(const geometry::TriangleMesh& mesh, const Eigen::Vector3d& travel);

}  // namespace sfc::vehicle
