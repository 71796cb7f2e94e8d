#include "sim/simulated_robot.hpp"

#include "sim/finger_closure.hpp"

namespace saycan::sim {
namespace {

constexpr int kApproachConfigurations = 4;   // tried at the target when the first line down is blocked
constexpr double kSameConfiguration = 0.05;  // rad: no joint further apart than this is the same

}  // namespace

SimulatedRobot::SimulatedRobot(const Robot& robot, const Scene& scene)
    : robot_(robot), scene_(scene), world_(robot.model, robot.self_collision) {
  scene.populate(world_);
  state_.base = scene.location(scene.start_location()).nav;
  state_.q = robot.model->neutral_positions();
  if (robot.profile.arm_poses.count("tucked")) robot.arm->insert(robot.arm_pose("tucked"), state_.q);
  set_fingers(robot.profile.gripper_open);
}

void SimulatedRobot::set_fingers(double value) {
  state_.q[robot_.model->joints()[robot_.model->joint_index(robot_.profile.finger_joint)].variable] = value;
}

void SimulatedRobot::grasp(const std::string& obstacle) {
  world_.attach(obstacle, robot_.profile.gripper_link, state_);
  set_fingers(finger_value_closed_on_held(world_, robot_, state_));
  world_.pose(state_);  // the search left the world posed with the fingers where it last tried
}

std::optional<std::string> SimulatedRobot::release() {
  auto name = world_.detach(state_);
  set_fingers(robot_.profile.gripper_open);
  return name;
}

template <class Waypoint>
MotionReport SimulatedRobot::execute(const Plan<Waypoint>& plan, const Trajectory<Waypoint>& trajectory) {
  MotionReport report;
  report.ok = plan.ok();
  report.reason = plan.reason;
  report.planning_seconds = plan.planning_seconds;
  report.waypoints = plan.waypoints.size();
  if (!plan.ok()) return report;
  report.duration = trajectory.duration();
  clock_ += trajectory.duration();
  return report;
}

MotionReport SimulatedRobot::move_base(const BasePose& goal, const MotionOptions& options) {
  BasePlanner planner(world_, scene_.floor_min(), scene_.floor_max());
  const auto plan = planner.plan(state_, goal, options);
  if (!plan.ok()) return execute(plan, BaseTrajectory{});
  const auto trajectory = time_parameterize(plan.waypoints, robot_.profile.base_max_linear_velocity,
                                            robot_.profile.base_max_angular_velocity);
  state_.base = trajectory.points.back();
  return execute(plan, trajectory);
}

MotionReport SimulatedRobot::execute_arm(const ArmPlan& plan) {
  if (!plan.ok()) return execute(plan, ArmTrajectory{});
  const auto trajectory = time_parameterize(plan.waypoints, robot_.arm->max_velocity());
  robot_.arm->insert(trajectory.points.back(), state_.q);
  return execute(plan, trajectory);
}

MotionReport SimulatedRobot::move_arm(const Eigen::VectorXd& arm_goal, const MotionOptions& options) {
  ArmPlanner planner(world_, *robot_.arm);
  return execute_arm(planner.plan_to_joints(state_, arm_goal, options));
}

MotionReport SimulatedRobot::move_arm_to_pose(const Eigen::Isometry3d& tip_in_world, const MotionOptions& options) {
  ArmPlanner planner(world_, *robot_.arm);
  return execute_arm(planner.plan_to_pose(state_, tip_in_world, options));
}

MotionReport SimulatedRobot::move_arm_straight(const Eigen::Isometry3d& tip_in_world) {
  ArmPlanner planner(world_, *robot_.arm);
  return execute_arm(planner.plan_cartesian(state_, tip_in_world));
}

SimulatedRobot::Approach SimulatedRobot::approach_from_above(const Eigen::Isometry3d& target, double distance) {
  const Eigen::Isometry3d above = Eigen::Translation3d(0, 0, distance) * target;
  Approach a;
  a.above = move_arm_to_pose(above);
  if (!a.above.ok) return a;
  a.down = move_arm_straight(target);
  if (a.down.ok) return a;

  ArmPlanner planner(world_, *robot_.arm);
  PlanStatus status = PlanStatus::Success;
  std::string reason;
  const auto at_target =
      planner.goal_configurations(state_, target, kApproachConfigurations, MotionOptions{}.seed, status, reason);
  for (const Eigen::VectorXd& q : at_target) {
    RobotState there = state_;
    robot_.arm->insert(q, there.q);
    const ArmPlan up = planner.plan_cartesian(there, above);
    if (!up.ok()) continue;
    const Eigen::VectorXd& pre = up.waypoints.back();
    if ((pre - robot_.arm->extract(state_.q)).cwiseAbs().maxCoeff() < kSameConfiguration) continue;
    if (!move_arm(pre).ok) continue;
    if (const auto down = move_arm_straight(target); down.ok) {
      a.down = down;
      return a;
    }
  }
  return a;  // the first line down's failure says why
}

Eigen::Isometry3d SimulatedRobot::tip_pose() {
  world_.pose(state_);
  return world_.link_poses_world()[robot_.arm->tip_link()];
}

}  // namespace saycan::sim
