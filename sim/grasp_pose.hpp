// Tool poses for reaching objects from above: the tool's z axis (its approach direction)
// points down and its x axis points along `yaw` in the floor plane.
#pragma once

#include <Eigen/Geometry>

#include <cmath>

namespace saycan::sim {

inline Eigen::Isometry3d top_down_pose(const Eigen::Vector3d& point, double yaw) {
  Eigen::Matrix3d r;
  const Eigen::Vector3d x(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d z(0.0, 0.0, -1.0);
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  pose.translation() = point;
  return pose;
}

}  // namespace saycan::sim
