// A frame's pose (sfc_pose: position, unit quaternion w x y z) to and from Eigen, for the fusion
// plugins that place points with it.
//
//   Eigen::Isometry3d vehicle_to_brick = sfc::fusion::to_isometry(frame.pose());
#pragma once

#include <Eigen/Geometry>

#include "sfc/frames.h"

namespace sfc::fusion {

inline Eigen::Isometry3d to_isometry(const sfc_pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.orientation[0], p.orientation[1], p.orientation[2], p.orientation[3])
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position[0], p.position[1], p.position[2]);
  return t;
}

inline sfc_pose to_pose(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return {{t.translation().x(), t.translation().y(), t.translation().z()}, {q.w(), q.x(), q.y(), q.z()}};
}

}  // namespace sfc::fusion
