// Where the fingers stop when they close: on what the gripper holds, where they first touch
// it, as a real gripper stops against an object; all the way to the profile's `closed` only
// when nothing is between them. Closing to `closed` whatever is held drove the fingers of a
// Panda-like hand into each other, and every later motion then started in collision.
#pragma once

#include "sim/collision_world.hpp"
#include "sim/robot.hpp"

#include <vector>

namespace saycan::sim {

// The links of each finger the finger joint moves: first its own child link and the links
// below it, then those of each joint that mimics it (the other fingers).
std::vector<std::vector<int>> finger_sides(const RobotModel& model, int finger_joint);
// All of them together.
std::vector<int> finger_links(const RobotModel& model, int finger_joint);

// The finger joint's value closed on the object `world` holds, from the robot's `state` with
// the fingers open: the nearest value to the profile's `closed` at which no finger meets the
// object (never past the first contact), `closed` if none meets it on the way, `open` if
// one meets it already there.
double finger_value_closed_on_held(CollisionWorld& world, const Robot& robot, RobotState state);

}  // namespace saycan::sim
