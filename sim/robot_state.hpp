// A full robot state: the mobile base's planar pose in the world and the value of every joint
// variable of the robot model. What the gripper holds belongs to the collision world.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace saycan::sim {

struct BasePose {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Eigen::Isometry3d isometry() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(x, y, 0.0);
    t.linear() = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return t;
  }
};

struct RobotState {
  BasePose base;
  Eigen::VectorXd q;
};

}  // namespace saycan::sim
