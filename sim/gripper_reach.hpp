// How far a gripper's fingers reach past its palm, read from its links' collision geometry:
// what a grasp may ask of the hand. A top-down grasp goes no deeper below an object's top than
// the palm allows (the palm stays off the object) and no lower than the fingertips allow (they
// stay off the surface). Both are measured along the tool frame's z axis, the direction the
// hand approaches in, at the robot's neutral joint values.
#pragma once

#include "sim/robot_model.hpp"

#include <string>

namespace saycan::sim {

struct GripperReach {
  double palm_clearance = 0.0;    // m from the tool frame back to the nearest geometry of the palm
  double fingertip_extent = 0.0;  // m the fingertips reach past the tool frame (negative: short of it)
};

// The palm is `gripper_link` with every link fixed to it; the fingers are the links below it
// through a moving joint.
GripperReach gripper_reach(const RobotModel& model, const std::string& gripper_link, const std::string& tool_link);

}  // namespace saycan::sim
