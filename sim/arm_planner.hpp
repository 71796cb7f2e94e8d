// Plans arm motions in joint space (OMPL RealVectorStateSpace bounded by the URDF limits)
// with the base and every other joint held where the start state has them. Goals are joint
// values, or a pose of the chain's tip in the world, which IK turns into several goal states.
#pragma once

#include "sim/collision_world.hpp"
#include "sim/ik_solver.hpp"
#include "sim/kinematic_chain.hpp"
#include "sim/motion_options.hpp"
#include "sim/plan_result.hpp"

namespace saycan::sim {

using ArmPlan = Plan<Eigen::VectorXd>;  // chain joint values

inline constexpr double kCartesianStep = 0.005;      // m of tool travel between IK solutions
inline constexpr double kCartesianTurn = 0.02;       // rad of tool rotation between them
inline constexpr double kCartesianJointJump = 0.25;  // rad: more between two steps is a branch switch

class ArmPlanner {
 public:
  ArmPlanner(CollisionWorld& world, const KinematicChain& arm);

  ArmPlan plan_to_joints(const RobotState& start, const Eigen::VectorXd& goal, const MotionOptions& options);
  ArmPlan plan_to_pose(const RobotState& start, const Eigen::Isometry3d& tip_in_world, const MotionOptions& options);
  // Moves the tip along the straight line (and the shortest rotation) to the pose, as an
  // approach, a lift or a pull does; IK follows the line in small steps from the start.
  ArmPlan plan_cartesian(const RobotState& start, const Eigen::Isometry3d& tip_in_world);

  // Collision-free IK solutions for a tip pose in the world at the base pose of `start`, at
  // most `count`, the one nearest the start first. Empty with `reason` set when there is none.
  std::vector<Eigen::VectorXd> goal_configurations(const RobotState& start, const Eigen::Isometry3d& tip_in_world,
                                                   int count, std::uint64_t seed, PlanStatus& status,
                                                   std::string& reason);

 private:
  ArmPlan plan(const RobotState& start, const std::vector<Eigen::VectorXd>& goals, const MotionOptions& options);
  bool start_is_valid(const RobotState& start, ArmPlan& failure);

  CollisionWorld& world_;
  const KinematicChain& arm_;
};

}  // namespace saycan::sim
