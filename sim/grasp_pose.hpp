// Tool poses for reaching objects from above: the tool's z axis (its approach direction)
// points down and its x axis points along a yaw in the floor plane; the fingers close along
// the tool's y axis, so a box is taken across its narrow side.
#pragma once

#include "sim/gripper_reach.hpp"
#include "sim/scene.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace saycan::sim {

Eigen::Isometry3d top_down_pose(const Eigen::Vector3d& point, double yaw);

// How wide the fingers must open for the object, and how far below its top the tool's
// centre goes when grasping it: shallow enough that the fingertips stay off the surface and
// the palm off the object's top.
double grasp_width(const SceneObject& object);
double grasp_depth(const SceneObject& object, const GripperReach& gripper);

// The grasp of `object` standing at `pose` whose yaw is nearest `heading` (the robot's, so
// that the wrist does not twist more than it must).
Eigen::Isometry3d top_down_grasp(const SceneObject& object, const Eigen::Isometry3d& pose, double heading,
                                 const GripperReach& gripper);

// The turns about the vertical after which the fingers hold `object` as before, none first:
// half a turn (the fingers are symmetric, the arm configuration is not), and for a round
// shape, as wide every way, the quarter turns too.
std::vector<double> holding_turns(const SceneObject& object);

// Every top-down grasp that holds `object` as top_down_grasp's does, that one first: it
// turned about the object's vertical by each of holding_turns; a quarter turn closes the
// fingers along the other axis, clear of a neighbour beside it.
std::vector<Eigen::Isometry3d> top_down_grasps(const SceneObject& object, const Eigen::Isometry3d& pose, double heading,
                                               const GripperReach& gripper);

}  // namespace saycan::sim
