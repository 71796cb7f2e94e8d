// The simulated mobile manipulator in its scene. It moves only through motions planned by
// OMPL and checked by FCL: a request is planned, time-parameterised within the velocity
// limits and executed, which advances the robot's state and the simulation clock.
#pragma once

#include "sim/arm_planner.hpp"
#include "sim/base_planner.hpp"
#include "sim/collision_world.hpp"
#include "sim/robot.hpp"
#include "sim/scene.hpp"
#include "sim/trajectory.hpp"

#include <string>

namespace saycan::sim {

struct MotionReport {
  bool ok = false;
  std::string reason;             // why it failed, for a person
  double planning_seconds = 0.0;  // wall time spent planning
  double duration = 0.0;          // simulated seconds the motion took
  std::size_t waypoints = 0;
};

class SimulatedRobot {
 public:
  // Populates a collision world from the scene and stands the robot at the scene's start
  // location with the arm tucked and the gripper open.
  SimulatedRobot(const Robot& robot, const Scene& scene);

  const Robot& robot() const { return robot_; }
  const Scene& scene() const { return scene_; }
  CollisionWorld& world() { return world_; }
  const RobotState& state() const { return state_; }
  void set_state(const RobotState& state) { state_ = state; }
  double clock() const { return clock_; }

  MotionReport move_base(const BasePose& goal, const MotionOptions& options = {});
  MotionReport move_arm(const Eigen::VectorXd& arm_goal, const MotionOptions& options = {});
  MotionReport move_arm_to_pose(const Eigen::Isometry3d& tip_in_world, const MotionOptions& options = {});
  MotionReport move_arm_straight(const Eigen::Isometry3d& tip_in_world);

  // Brings the tip `distance` straight above `target`, then down the straight line to it, as a
  // grasp or a placement approaches: `above` says whether it got there, `down` whether it got
  // down. Above is first where the planner finds the arm configuration nearest; where the line
  // down from there is blocked, in configurations chosen at the target itself and traced back
  // up the line, as a grasp planner picks its pre-grasp: the wrist of a 7-joint arm can stand
  // on either side of the tool, and only one side may clear a wall beside the target.
  struct Approach {
    MotionReport above, down;
  };
  Approach approach_from_above(const Eigen::Isometry3d& target, double distance);

  // Closes the fingers on `obstacle` until they touch it (finger_closure.hpp) and holds it:
  // from now on it moves with the gripper.
  void grasp(const std::string& obstacle);
  // Opens the fingers; what was held stays where it is now. Returns its name, if any.
  std::optional<std::string> release();
  const std::optional<std::string>& held() const { return world_.held(); }

  Eigen::Isometry3d tip_pose();  // the arm tip in the world at the current state

 private:
  template <class Waypoint> MotionReport execute(const Plan<Waypoint>& plan, const Trajectory<Waypoint>& trajectory);
  MotionReport execute_arm(const ArmPlan& plan);
  void set_fingers(double value);

  const Robot& robot_;
  const Scene& scene_;
  CollisionWorld world_;
  RobotState state_;
  double clock_ = 0.0;
};

}  // namespace saycan::sim
