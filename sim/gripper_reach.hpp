// How far a gripper's fingers reach past its palm, read from its links' collision geometry:
// what a grasp may ask of the hand. A top-down grasp goes no deeper below an object's top than
// the palm allows (the palm stays off the object) and no lower than the fingertips allow (they
// stay off the surface). Both are measured along the tool frame's z axis, the direction the
// hand approaches in, at the robot's neutral joint values; so is how far the hand spreads to
// either side, which decides where it fits between walls.
#pragma once

#include "sim/robot_model.hpp"

#include <string>

namespace saycan::sim {

struct GripperReach {
  double palm_clearance = 0.0;    // m from the tool frame back to the nearest geometry of the palm
  double fingertip_extent = 0.0;  // m the fingertips reach past the tool frame (negative: short of it)
  double half_width = 0.0;        // m the hand spreads either way along the tool's y axis, where the fingers close
  double half_depth = 0.0;        // m it spreads either way along the tool's x axis
};

// The palm is `gripper_link` with every link fixed to it; the fingers are the links below it
// through a moving joint.
GripperReach gripper_reach(const RobotModel& model, const std::string& gripper_link, const std::string& tool_link);

}  // namespace saycan::sim
