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

using Geometry = CollisionWorld::Geometry;

// The arm's joint space as an OMPL problem: the chain's joints move, everything else stays
// as in the start state, and steps are checked at the resolution of the arm's motion bound,
// against the links' exact shapes or their hulls.
struct ArmProblem {
  RobotState probe;
  Eigen::VectorXd a, b;
  ArmMotionBound bound;
  OmplProblem ompl;

  ArmProblem(CollisionWorld& world, const KinematicChain& arm, const RobotState& start,
             Geometry geometry = Geometry::Exact)
      : probe(start), a(arm.dof()), b(arm.dof()), bound(arm, world.held_reach(arm.tip_link(), start)) {
    const int n = arm.dof();
    auto space = std::make_shared<ob::RealVectorStateSpace>(n);
    ob::RealVectorBounds bounds(n);
    for (int i = 0; i < n; ++i) {
      bounds.setLow(i, arm.lower()[i]);
      bounds.setHigh(i, arm.upper()[i]);
    }
    space->setBounds(bounds);
    ompl.space = space;
    ompl.valid = [this, &world, &arm, geometry](const ob::State* s) {
      read(s, a);
      arm.insert(a, probe.q);
      return !world.in_collision(probe, geometry);
    };
    ompl.segments = [this](const ob::State* s1, const ob::State* s2) {
      read(s1, a);
      read(s2, b);
      return bound.segments(a, b);
    };
  }
  ArmProblem(const ArmProblem&) = delete;  // the callbacks point at this object
  ArmProblem& operator=(const ArmProblem&) = delete;

  static void read(const ob::State* s, Eigen::VectorXd& out) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = v[i];
  }
};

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

std::vector<Eigen::VectorXd> ArmPlanner::goal_configurations(const RobotState& start,
                                                             const Eigen::Isometry3d& tip_in_world, int count,
                                                             std::uint64_t seed, PlanStatus& status,
                                                             std::string& reason) {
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
    const bool duplicate =
        std::any_of(found.begin(), found.end(), [&](const auto& f) { return (f - q).cwiseAbs().maxCoeff() < 0.05; });
    if (!duplicate) found.push_back(q);
  }
  if (found.empty()) {
    status = solved == 0 ? PlanStatus::GoalUnreachable : PlanStatus::GoalInCollision;
    reason = solved == 0 ? "goal unreachable (IK failed)" : "goal in collision (" + describe(last_contact) + ")";
  }
  std::sort(found.begin(), found.end(),
            [&](const auto& a, const auto& b) { return (a - from).norm() < (b - from).norm(); });
  return found;
}

ArmPlan ArmPlanner::plan_to_pose(const RobotState& start, const Eigen::Isometry3d& tip_in_world,
                                 const MotionOptions& options) {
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
    failure.reason = "start state has " + std::to_string(start.q.size()) + " joint values for a robot of " +
                     std::to_string(world_.robot().variable_count());
    return false;
  }
  if (const auto contact = world_.check(start); contact.collision) {
    failure.status = PlanStatus::StartInCollision;
    failure.reason = "start in collision (" + describe(contact) + ")";
    return false;
  }
  return true;
}

ArmPlan ArmPlanner::plan(const RobotState& start, const std::vector<Eigen::VectorXd>& goals,
                         const MotionOptions& options) {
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
  const Eigen::VectorXd from = arm_.extract(start.q);
  const std::vector<double> from_reals(from.data(), from.data() + n);
  ArmProblem exact(world_, arm_, start);
  auto solved = Plan<std::vector<double>>{};
  // The search checks hulls where the links have meshes, towards the goals that are free for
  // the hulls too. A start the hulls find blocked (a concave link around an obstacle), or a
  // search on them that fails (a passage only the meshes fit through), searches again on the
  // exact shapes. A path found on hulls is checked densely on the exact shapes, and one that
  // fails is planned again on them: no path is returned that the exact check has not passed.
  std::vector<std::vector<double>> hull_goals;
  if (world_.has_hulls() && !world_.in_collision(start, Geometry::Hulls)) {
    for (const auto& g : goal_reals) {
      arm_.insert(Eigen::Map<const Eigen::VectorXd>(g.data(), n), probe.q);
      if (!world_.in_collision(probe, Geometry::Hulls)) hull_goals.push_back(g);
    }
  }
  double seconds = 0.0;
  int checks = 0;
  bool search_exact = true;
  if (!hull_goals.empty()) {
    ArmProblem hulls(world_, arm_, start, Geometry::Hulls);
    solved = solve_ompl(hulls.ompl, from_reals, hull_goals, options, &exact.ompl);
    seconds += solved.planning_seconds;
    checks += solved.states_checked;
    search_exact = !solved.ok();
  }
  if (search_exact) {
    solved = solve_ompl(exact.ompl, from_reals, goal_reals, options);
    seconds += solved.planning_seconds;
    checks += solved.states_checked;
  }
  result.status = solved.status;
  result.reason = solved.reason;
  result.planning_seconds = seconds;
  result.states_checked = checks;
  for (const auto& w : solved.waypoints) result.waypoints.push_back(Eigen::Map<const Eigen::VectorXd>(w.data(), n));
  return result;
}

ArmPlan ArmPlanner::plan_cartesian(const RobotState& start, const Eigen::Isometry3d& tip_in_world) {
  const auto began = std::chrono::steady_clock::now();
  ArmPlan result;
  auto finish = [&](PlanStatus status, std::string reason) {
    result.status = status;
    result.reason = std::move(reason);
    result.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    if (status != PlanStatus::Success) result.waypoints.clear();
    return result;
  };
  if (!start_is_valid(start, result)) return result;
  world_.pose(start);
  const Eigen::Isometry3d target = world_.link_poses_world()[arm_.base_link()].inverse() * tip_in_world;
  Eigen::VectorXd q = arm_.extract(start.q);
  const Eigen::Isometry3d from = arm_.tip_pose(q);
  const Eigen::Quaterniond r0(from.linear()), r1(target.linear());
  const double distance = (target.translation() - from.translation()).norm();
  const double turn = r0.angularDistance(r1);
  const int steps =
      std::max(1, static_cast<int>(std::ceil(std::max(distance / kCartesianStep, turn / kCartesianTurn))));

  IkSolver ik(arm_);
  result.waypoints.push_back(q);
  for (int i = 1; i <= steps; ++i) {
    const double s = static_cast<double>(i) / steps;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = from.translation() + s * (target.translation() - from.translation());
    pose.linear() = r0.slerp(s, r1).toRotationMatrix();
    double pe = 0.0, oe = 0.0;
    const int percent = static_cast<int>(100.0 * s);
    if (!ik.descend(pose, q, pe, oe)) {
      return finish(PlanStatus::GoalUnreachable,
                    "straight-line motion impossible (IK failed at " + std::to_string(percent) + "%)");
    }
    // A straight line of the tool is a short walk in joint space; a jump means IK switched
    // branches and the arm would swing through space nobody checked as a line.
    if ((q - result.waypoints.back()).cwiseAbs().maxCoeff() > kCartesianJointJump) {
      return finish(PlanStatus::GoalUnreachable,
                    "straight-line motion impossible (the arm would swing at " + std::to_string(percent) + "%)");
    }
    result.waypoints.push_back(q);
  }
  ArmProblem problem(world_, arm_, start);
  std::vector<std::vector<double>> reals;
  for (const auto& w : result.waypoints) reals.emplace_back(w.data(), w.data() + w.size());
  if (const int bad = check_path_dense(problem.ompl, reals); bad >= 0) {
    RobotState probe = start;
    arm_.insert(result.waypoints[static_cast<std::size_t>(bad)], probe.q);
    const auto contact = world_.check(probe);
    return finish(PlanStatus::InvalidPath, "straight-line motion blocked" +
                                               (contact.collision ? " (" + describe(contact) + ")" : std::string()));
  }
  return finish(PlanStatus::Success, "");
}

}  // namespace saycan::sim
