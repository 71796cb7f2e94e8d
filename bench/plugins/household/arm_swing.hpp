// A gesture made of joint motions: the arm goes to a pose, then swings one joint to either side
// of it and back, each swing a motion planned and checked for collisions like any other (what
// the gripper holds swings with it).
#pragma once

#include "skills/execution.hpp"

#include <Eigen/Core>

#include <map>
#include <string>

namespace saycan::household {

// A named pose of the robot's profile ("tucked", "carry") with some joints, by URDF name, set
// otherwise; throws SimError naming a joint the arm does not have.
Eigen::VectorXd arm_pose_with(const sim::Robot& robot, const std::string& pose,
                              const std::map<std::string, double>& joints);

struct Swing {
  std::string joint;     // the joint that swings, by its URDF name
  double amplitude = 0;  // rad to either side of the pose, within the joint's limits
  int swings = 2;        // out to one side and to the other, this many times
};

// Returns false after recording the failure in `run` as "WHAT: the motion's reason".
bool swing_about(skills::Execution& run, const Eigen::VectorXd& pose, const Swing& swing, const std::string& what);

}  // namespace saycan::household
