#include "sim/arm_planner.hpp"

#include "sim/motion_bound.hpp"
#include "sim/ompl_solver.hpp"
#include "sim/planner_factory.hpp"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <chrono>
#include <random>

namespace saycan::sim {
namespace ob = ompl::base;

namespace {

std::string describe(const CollisionReport& c) { return c.first + " with " + c.second; }

}  // namespace

ArmPlanner::ArmPlanner(CollisionWorld& world, const KinematicChain& arm) : world_(world), arm_(arm) {}

ArmPlan ArmPlanner::plan_to_joints(const RobotState& start, const Eigen::VectorXd& goal, const MotionOptions& options) {
  require_planner(options.planner);
  if (goal.size() != arm_.dof()) {
    ArmPlan p;
    p.reason = "goal has " + std::to_string(goal.size()) + " joint values for an arm of " + std::to_string(arm_.dof());
    return p;
  }
  for (int i = 0; i < arm_.dof(); ++i) {
    if (goal[i] < arm_.lower()[i] - 1e-9 || goal[i] > arm_.upper()[i] + 1e-9) {
      ArmPlan p;
      p.status = PlanStatus::GoalUnreachable;
      p.reason = "goal unreachable (joint '" + arm_.model().joints()[arm_.joints()[i]].name + "' beyond its limits)";
      return p;
    }
  }
  return plan(start, {goal}, options);
}

std::vector<Eigen::VectorXd> ArmPlanner::goal_configurations(const RobotState& start, const Eigen::Isometry3d& tip_in_world,
                                                            int count, std::uint64_t seed, PlanStatus& status, std::string& reason) {
  world_.pose(start);
  const Eigen::Isometry3d target = world_.link_poses_world()[arm_.base_link()].inverse() * tip_in_world;
  IkSolver ik(arm_);
  std::mt19937_64 rng(seed);
  const Eigen::VectorXd from = arm_.extract(start.q);
  std::vector<Eigen::VectorXd> found;
  int solved = 0;
  CollisionReport last_contact;
  RobotState probe = start;
  // A few descents from the start, then random ones: near solutions make short motions.
  for (int attempt = 0; attempt < 12 * count && static_cast<int>(found.size()) < count; ++attempt) {
    Eigen::VectorXd q = attempt == 0 ? from : ik.random_configuration(rng);
    double pe = 0.0, oe = 0.0;
    if (!ik.descend(target, q, pe, oe)) continue;
    ++solved;
    arm_.insert(q, probe.q);
    const auto contact = world_.check(probe);
    if (contact.collision) {
      last_contact = contact;
      continue;
    }
    const bool duplicate = std::any_of(found.begin(), found.end(), [&](const auto& f) { return (f - q).cwiseAbs().maxCoeff() < 0.05; });
    if (!duplicate) found.push_back(q);
  }
  if (found.empty()) {
    status = solved == 0 ? PlanStatus::GoalUnreachable : PlanStatus::GoalInCollision;
    reason = solved == 0 ? "goal unreachable (IK failed)" : "goal in collision (" + describe(last_contact) + ")";
  }
  std::sort(found.begin(), found.end(), [&](const auto& a, const auto& b) { return (a - from).norm() < (b - from).norm(); });
  return found;
}

ArmPlan ArmPlanner::plan_to_pose(const RobotState& start, const Eigen::Isometry3d& tip_in_world, const MotionOptions& options) {
  require_planner(options.planner);
  const auto began = std::chrono::steady_clock::now();
  ArmPlan failed;
  if (!start_is_valid(start, failed)) return failed;
  auto goals = goal_configurations(start, tip_in_world, options.ik_goals, options.seed, failed.status, failed.reason);
  if (goals.empty()) {
    failed.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    return failed;
  }
  ArmPlan p = plan(start, goals, options);
  p.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return p;
}

bool ArmPlanner::start_is_valid(const RobotState& start, ArmPlan& failure) {
  if (start.q.size() != world_.robot().variable_count()) {
    failure.status = PlanStatus::InvalidRequest;
    failure.reason = "start state has " + std::to_string(start.q.size()) + " joint values for a robot of " + std::to_string(world_.robot().variable_count());
    return false;
  }
  if (const auto contact = world_.check(start); contact.collision) {
    failure.status = PlanStatus::StartInCollision;
    failure.reason = "start in collision (" + describe(contact) + ")";
    return false;
  }
  return true;
}

ArmPlan ArmPlanner::plan(const RobotState& start, const std::vector<Eigen::VectorXd>& goals, const MotionOptions& options) {
  ArmPlan result;
  if (!start_is_valid(start, result)) return result;
  RobotState probe = start;
  std::vector<std::vector<double>> goal_reals;
  CollisionReport goal_contact;
  for (const auto& g : goals) {
    arm_.insert(g, probe.q);
    if (const auto contact = world_.check(probe); contact.collision) {
      goal_contact = contact;
      continue;
    }
    goal_reals.emplace_back(g.data(), g.data() + g.size());
  }
  if (goal_reals.empty()) {
    result.status = PlanStatus::GoalInCollision;
    result.reason = "goal in collision (" + describe(goal_contact) + ")";
    return result;
  }

  const int n = arm_.dof();
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (int i = 0; i < n; ++i) {
    bounds.setLow(i, arm_.lower()[i]);
    bounds.setHigh(i, arm_.upper()[i]);
  }
  space->setBounds(bounds);
  const ArmMotionBound motion(arm_, world_.held_reach(arm_.tip_link(), start));

  Eigen::VectorXd a(n), b(n);
  auto to_vector = [n](const ob::State* s, Eigen::VectorXd& out) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < n; ++i) out[i] = v[i];
  };
  OmplProblem problem;
  problem.space = space;
  problem.valid = [&](const ob::State* s) {
    to_vector(s, a);
    arm_.insert(a, probe.q);
    return !world_.in_collision(probe);
  };
  problem.segments = [&](const ob::State* s1, const ob::State* s2) {
    to_vector(s1, a);
    to_vector(s2, b);
    return motion.segments(a, b);
  };
  probe = start;
  const Eigen::VectorXd from = arm_.extract(start.q);
  const auto solved = solve_ompl(problem, std::vector<double>(from.data(), from.data() + n), goal_reals, options);
  result.status = solved.status;
  result.reason = solved.reason;
  result.planning_seconds = solved.planning_seconds;
  result.states_checked = solved.states_checked;
  for (const auto& w : solved.waypoints) result.waypoints.push_back(Eigen::Map<const Eigen::VectorXd>(w.data(), n));
  return result;
}

}  // namespace saycan::sim
