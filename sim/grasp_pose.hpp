// Tool poses for reaching objects from above: the tool's z axis (its approach direction)
// points down and its x axis points along a yaw in the floor plane; the fingers close along
// the tool's y axis, so a box is taken across its narrow side.
#pragma once

#include "sim/scene.hpp"

#include <Eigen/Geometry>

namespace saycan::sim {

Eigen::Isometry3d top_down_pose(const Eigen::Vector3d& point, double yaw);

// How wide the fingers must open for the object, and how far below its top the tool's
// centre goes when grasping it (shallow enough that the fingertips stay off the surface).
double grasp_width(const SceneObject& object);
double grasp_depth(const SceneObject& object);

// The grasp of `object` standing at `pose` whose yaw is nearest `heading` (the robot's, so
// that the wrist does not twist more than it must).
Eigen::Isometry3d top_down_grasp(const SceneObject& object, const Eigen::Isometry3d& pose, double heading);

}  // namespace saycan::sim
