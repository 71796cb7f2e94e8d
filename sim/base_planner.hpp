// Plans motions of the omnidirectional base in SE(2) over the scene's floor, with the arm
// held as the start state has it; the whole robot (and what it holds) is checked with FCL.
#pragma once

#include "sim/collision_world.hpp"
#include "sim/motion_options.hpp"
#include "sim/plan_result.hpp"

#include <Eigen/Core>

namespace saycan::sim {

using BasePlan = Plan<BasePose>;

class BasePlanner {
 public:
  BasePlanner(CollisionWorld& world, const Eigen::Vector2d& floor_min, const Eigen::Vector2d& floor_max);

  BasePlan plan(const RobotState& start, const BasePose& goal, const MotionOptions& options);
  // How far robot geometry reaches from the base origin at `state`: what a turn sweeps.
  double robot_radius(const RobotState& state);

 private:
  CollisionWorld& world_;
  Eigen::Vector2d floor_min_, floor_max_;
};

}  // namespace saycan::sim
