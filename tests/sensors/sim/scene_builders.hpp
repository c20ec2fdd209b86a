// Small analytic scenes for the simulator tests: the sensor drives along world +x at 0.1 m
// height, 1 mm per profile, without noise unless a test adds it.
#pragma once

#include <sfc/sim/scene.hpp>

namespace sfc::sim::testing {

inline Scene empty_scene(double length) {
  Scene scene;
  scene.name = "test";
  scene.noise.range_sigma = 0;
  scene.noise.dropout = 0;
  scene.noise.grazing_limit_deg = 89.5;
  scene.noise.inter_reflections = false;
  scene.trajectory.speed = 0.5;
  scene.trajectory.sensor_height = 0.1;
  scene.trajectory.start = {-length / 2, 0};
  scene.trajectory.length = length;
  return scene;
}

inline Part plate(std::uint16_t id, double z, double size_x, double size_y, double x = 0, double y = 0) {
  Part p;
  p.id = id;
  p.name = "plate-" + std::to_string(id);
  p.kind = Part::Kind::plane;
  p.plane.center = {x, y, z};
  p.plane.normal = {0, 0, -1};
  p.plane.axis = {1, 0, 0};
  p.plane.size = {size_x, size_y};
  return p;
}

inline Part sphere(std::uint16_t id, const Eigen::Vector3d& centre, double radius) {
  Part p;
  p.id = id;
  p.name = "sphere-" + std::to_string(id);
  p.kind = Part::Kind::superquadric;
  p.superquadric.size = Eigen::Vector3d::Constant(radius);
  p.superquadric.epsilon1 = 1;
  p.superquadric.epsilon2 = 1;
  p.superquadric.translation = centre;
  return p;
}

}  // namespace sfc::sim::testing
