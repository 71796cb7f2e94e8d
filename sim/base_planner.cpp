#include "sim/base_planner.hpp"

#include "sim/motion_bound.hpp"
#include "sim/ompl_solver.hpp"
#include "sim/planner_factory.hpp"

#include <ompl/base/spaces/SE2StateSpace.h>

#include <sstream>

namespace saycan::sim {
namespace ob = ompl::base;

BasePlanner::BasePlanner(CollisionWorld& world, const Eigen::Vector2d& floor_min, const Eigen::Vector2d& floor_max)
    : world_(world), floor_min_(floor_min), floor_max_(floor_max) {}

double BasePlanner::robot_radius(const RobotState& state) {
  world_.pose(state);
  const Eigen::Vector2d base(state.base.x, state.base.y);
  double radius = 0.0;
  const auto& model = world_.robot();
  for (std::size_t l = 0; l < model.links().size(); ++l) {
    for (const auto& c : model.links()[l].collisions) {
      const Eigen::Vector3d centre = world_.link_poses_world()[l] * c.origin.translation();
      radius = std::max(radius, (centre.head<2>() - base).norm() + c.shape.bounding_radius);
    }
  }
  return std::max(radius, world_.held_reach(model.root_link(), state));
}

BasePlan BasePlanner::plan(const RobotState& start, const BasePose& goal, const MotionOptions& options) {
  require_planner(options.planner);
  BasePlan result;
  auto on_floor = [&](const BasePose& p) {
    return p.x >= floor_min_.x() && p.x <= floor_max_.x() && p.y >= floor_min_.y() && p.y <= floor_max_.y();
  };
  if (!on_floor(goal)) {
    std::ostringstream reason;
    reason << "goal unreachable (" << goal.x << ", " << goal.y << ") is off the floor";
    result.status = PlanStatus::GoalUnreachable;
    result.reason = reason.str();
    return result;
  }
  if (const auto c = world_.check(start); c.collision) {
    result.status = PlanStatus::StartInCollision;
    result.reason = "start in collision (" + c.first + " with " + c.second + ")";
    return result;
  }
  RobotState probe = start;
  probe.base = goal;
  if (const auto c = world_.check(probe); c.collision) {
    result.status = PlanStatus::GoalInCollision;
    result.reason = "goal in collision (" + c.first + " with " + c.second + ")";
    return result;
  }

  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, floor_min_.x());
  bounds.setHigh(0, floor_max_.x());
  bounds.setLow(1, floor_min_.y());
  bounds.setHigh(1, floor_max_.y());
  space->setBounds(bounds);
  const double radius = robot_radius(start);

  auto pose_of = [](const ob::State* s) {
    const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
    return BasePose{se2->getX(), se2->getY(), se2->getYaw()};
  };
  OmplProblem problem;
  problem.space = space;
  problem.valid = [&](const ob::State* s) {
    probe.base = pose_of(s);
    return !world_.in_collision(probe);
  };
  problem.segments = [&](const ob::State* a, const ob::State* b) {
    return base_segments(pose_of(a), pose_of(b), radius);
  };
  const auto solved =
      solve_ompl(problem, {start.base.x, start.base.y, start.base.theta}, {{goal.x, goal.y, goal.theta}}, options);
  result.status = solved.status;
  result.reason = solved.reason;
  result.planning_seconds = solved.planning_seconds;
  result.states_checked = solved.states_checked;
  for (const auto& w : solved.waypoints) result.waypoints.push_back({w[0], w[1], w[2]});
  return result;
}

}  // namespace saycan::sim
