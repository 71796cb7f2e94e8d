// Arm planning in the default kitchen: paths are collision-free when re-checked far finer
// than the planner checked them, failures carry the reasons a person can act on, and a seed
// fixes the path.
#include "sim/arm_planner.hpp"
#include "sim/error.hpp"
#include "sim/grasp_pose.hpp"
#include "sim/motion_bound.hpp"
#include "sim/planner_factory.hpp"
#include "sim/robot.hpp"
#include "sim/scene.hpp"
#include "sim/simulated_robot.hpp"
#include "support/shipped_kitchen.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

using namespace saycan::sim;
using saycan::test::shipped_robot;
using saycan::test::shipped_scene;

namespace {

class ArmPlannerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sim_ = std::make_unique<SimulatedRobot>(shipped_robot(), shipped_scene());
    const auto& can = shipped_scene().object("coke can");
    start_ = sim_->state();
    start_.base = shipped_scene().approach_pose(shipped_scene().location(can.place), can.pose.translation().head<2>());
  }

  Eigen::Isometry3d above(const std::string& object, double standoff = 0.1) const {
    const auto& o = shipped_scene().object(object);
    return top_down_pose(o.pose.translation() + Eigen::Vector3d(0, 0, 0.5 * o.height() + standoff), start_.base.theta);
  }

  // Re-checks a path at 1 mrad joint steps, ten times finer than the planner's bound, and
  // checks that the planner's own subdivision keeps link origins within 1 cm per step.
  void expect_dense_valid(const ArmPlan& plan, const RobotState& start) {
    const auto& arm = *shipped_robot().arm;
    auto& world = sim_->world();
    RobotState probe = start;
    const ArmMotionBound bound(arm, world.held_reach(arm.tip_link(), start));
    for (std::size_t i = 1; i < plan.waypoints.size(); ++i) {
      const auto& a = plan.waypoints[i - 1];
      const auto& b = plan.waypoints[i];
      const int fine = std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / 0.001)));
      for (int k = 0; k <= fine; ++k) {
        arm.insert(interpolate(a, b, static_cast<double>(k) / fine), probe.q);
        ASSERT_FALSE(world.in_collision(probe)) << "segment " << i << " step " << k << ": " << world.check(probe).first;
      }
      const int coarse = bound.segments(a, b);
      std::vector<Eigen::Isometry3d> before, after;
      for (int k = 1; k <= coarse; ++k) {
        arm.insert(interpolate(a, b, static_cast<double>(k - 1) / coarse), probe.q);
        shipped_robot().model->link_transforms(probe.q, before);
        arm.insert(interpolate(a, b, static_cast<double>(k) / coarse), probe.q);
        shipped_robot().model->link_transforms(probe.q, after);
        for (std::size_t l = 0; l < before.size(); ++l) {
          EXPECT_LE((after[l].translation() - before[l].translation()).norm(), kMaxLinkMotion + 1e-9);
        }
        EXPECT_LE((interpolate(a, b, 1.0 / coarse) - a).cwiseAbs().maxCoeff(), kMaxJointStep + 1e-9);
      }
    }
  }

  // A collision-free IK goal above the coke can, with a block put where the wrist passes
  // halfway along the straight joint-space line to it, so that the planner must go around.
  Eigen::VectorXd goal_behind_block() {
    auto& world = sim_->world();
    ArmPlanner planner(world, *shipped_robot().arm);
    PlanStatus status;
    std::string reason;
    const auto goals = planner.goal_configurations(start_, above("coke can"), 1, 7, status, reason);
    EXPECT_FALSE(goals.empty()) << reason;
    if (goals.empty()) return {};
    // The first spot along the line (and link) where a block stops the line but neither end.
    RobotState goal = start_;
    shipped_robot().arm->insert(goals[0], goal.q);
    for (double t : {0.5, 0.4, 0.6, 0.3, 0.7}) {
      for (const char* link : {"wrist_link", "forearm_roll_link", "gripper_link"}) {
        RobotState mid = start_;
        shipped_robot().arm->insert(interpolate(shipped_robot().arm->extract(start_.q), goals[0], t), mid.q);
        world.pose(mid);
        Eigen::Isometry3d block = Eigen::Isometry3d::Identity();
        block.translation() = world.link_poses_world()[shipped_robot().model->link_index(link)].translation();
        world.add_obstacle("block", {PlacedShape{Shape::box({0.05, 0.05, 0.05}), Eigen::Isometry3d::Identity()}},
                           block);
        if (world.in_collision(mid) && !world.in_collision(goal) && !world.in_collision(start_)) return goals[0];
        world.remove_obstacle("block");
      }
    }
    ADD_FAILURE() << "no place for a block on the straight line";
    return {};
  }

  std::unique_ptr<SimulatedRobot> sim_;
  RobotState start_;
};

TEST_F(ArmPlannerTest, ReachesAPregraspPoseAlongACollisionFreePath) {
  ArmPlanner planner(sim_->world(), *shipped_robot().arm);
  const auto target = above("coke can");
  const auto plan = planner.plan_to_pose(start_, target, {});
  ASSERT_TRUE(plan.ok()) << plan.reason;
  ASSERT_GE(plan.waypoints.size(), 2u);
  EXPECT_TRUE(plan.waypoints.front().isApprox(shipped_robot().arm->extract(start_.q)));
  sim_->world().pose(start_);
  const Eigen::Isometry3d reached = sim_->world().link_poses_world()[shipped_robot().arm->base_link()] *
                                    shipped_robot().arm->tip_pose(plan.waypoints.back());
  EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-3);
  expect_dense_valid(plan, start_);
}

TEST_F(ArmPlannerTest, GoesAroundAnObstacleOnTheStraightLine) {
  const Eigen::VectorXd goal = goal_behind_block();
  ASSERT_GT(goal.size(), 0);
  ArmPlanner planner(sim_->world(), *shipped_robot().arm);
  const auto plan = planner.plan_to_joints(start_, goal, {});
  ASSERT_TRUE(plan.ok()) << plan.reason;
  EXPECT_GT(plan.waypoints.size(), 2u);
  expect_dense_valid(plan, start_);
}

TEST_F(ArmPlannerTest, SameSeedSamePath) {
  const Eigen::VectorXd goal = goal_behind_block();
  ASSERT_GT(goal.size(), 0);
  ArmPlanner planner(sim_->world(), *shipped_robot().arm);
  MotionOptions options;
  options.seed = 42;
  const auto a = planner.plan_to_joints(start_, goal, options);
  const auto b = planner.plan_to_joints(start_, goal, options);
  ASSERT_TRUE(a.ok()) << a.reason;
  ASSERT_TRUE(b.ok()) << b.reason;
  ASSERT_GT(a.waypoints.size(), 2u);
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  for (std::size_t i = 0; i < a.waypoints.size(); ++i) EXPECT_EQ(a.waypoints[i], b.waypoints[i]) << "waypoint " << i;
}

// The rollout workers plan in parallel: a query's path must not depend on what other threads
// plan meanwhile (OMPL seeds its RNGs from one process-wide generator).
TEST_F(ArmPlannerTest, SameSeedSamePathWhileOtherThreadsPlan) {
  const Eigen::VectorXd goal = goal_behind_block();
  ASSERT_GT(goal.size(), 0);
  MotionOptions options;
  options.seed = 42;
  const auto alone = ArmPlanner(sim_->world(), *shipped_robot().arm).plan_to_joints(start_, goal, options);
  ASSERT_TRUE(alone.ok()) << alone.reason;
  std::vector<SimulatedRobot> kitchens(4, *sim_);  // the block included; one world per thread
  std::atomic<int> differing{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      ArmPlanner planner(kitchens[static_cast<std::size_t>(t)].world(), *shipped_robot().arm);
      for (int k = 0; k < 60; ++k) {
        MotionOptions other = options;
        other.seed = 100 + static_cast<std::uint64_t>(t * 10 + k);
        planner.plan_to_joints(start_, goal, other);
        const auto again = planner.plan_to_joints(start_, goal, options);
        if (again.waypoints != alone.waypoints) ++differing;
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(differing.load(), 0) << "of 240 plans with the same seed";
}

TEST_F(ArmPlannerTest, StartInCollisionNamesThePair) {
  auto& world = sim_->world();
  world.add_obstacle("crate", {PlacedShape{Shape::box({0.2, 0.2, 0.2}), Eigen::Isometry3d::Identity()}},
                     Eigen::Isometry3d(Eigen::Translation3d(start_.base.x, start_.base.y, 0.2)));
  ArmPlanner planner(world, *shipped_robot().arm);
  const auto plan = planner.plan_to_pose(start_, above("coke can"), {});
  EXPECT_EQ(plan.status, PlanStatus::StartInCollision);
  EXPECT_EQ(plan.reason, "start in collision (link base_link with crate)");
}

TEST_F(ArmPlannerTest, UnreachablePoseSaysIkFailed) {
  ArmPlanner planner(sim_->world(), *shipped_robot().arm);
  Eigen::Isometry3d far = above("coke can");
  far.translation().y() -= 2.0;
  const auto plan = planner.plan_to_pose(start_, far, {});
  EXPECT_EQ(plan.status, PlanStatus::GoalUnreachable);
  EXPECT_EQ(plan.reason, "goal unreachable (IK failed)");
}

TEST_F(ArmPlannerTest, PoseInsideTheCounterIsAGoalInCollision) {
  // Only the counter there: which of several contacts a check names first is not fixed.
  for (const auto& o : shipped_scene().objects()) sim_->world().remove_obstacle(o.name);
  ArmPlanner planner(sim_->world(), *shipped_robot().arm);
  const auto& can = shipped_scene().object("coke can");
  const auto inside = top_down_pose(
      Eigen::Vector3d(can.pose.translation().x() + 0.12, can.pose.translation().y(), 0.85), start_.base.theta);
  const auto plan = planner.plan_to_pose(start_, inside, {});
  EXPECT_EQ(plan.status, PlanStatus::GoalInCollision);
  EXPECT_EQ(plan.reason.rfind("goal in collision (", 0), 0u) << plan.reason;
  EXPECT_NE(plan.reason.find("close counter"), std::string::npos) << plan.reason;
}

TEST_F(ArmPlannerTest, ReportsATimeoutAsNoPlanWithinTheLimit) {
  const Eigen::VectorXd goal = goal_behind_block();
  ASSERT_GT(goal.size(), 0);
  ArmPlanner planner(sim_->world(), *shipped_robot().arm);
  MotionOptions options;
  options.time_limit = 1e-6;
  const auto plan = planner.plan_to_joints(start_, goal, options);
  EXPECT_EQ(plan.status, PlanStatus::Timeout);
  // The budget is the one asked, or ten times it in a sanitizer build.
  EXPECT_TRUE(plan.reason == "no plan within 1e-06 s (RRTConnect)" ||
              plan.reason == "no plan within 1e-05 s (RRTConnect)")
      << plan.reason;
}

TEST_F(ArmPlannerTest, EveryNamedPlannerSolvesAShortArmMotion) {
  // A short turn of the shoulder: what is tested is that each planner runs and its path is
  // sound, not how fast an optimising planner closes a long gap (sanitizer builds are slow).
  Eigen::VectorXd goal = shipped_robot().arm->extract(start_.q);
  goal[0] += 0.3;
  for (const std::string name : {"RRTConnect", "RRTstar", "PRM", "BITstar", "KPIECE1"}) {
    ArmPlanner planner(sim_->world(), *shipped_robot().arm);
    MotionOptions options;
    options.planner = name;
    options.time_limit = 12.0;  // RRT* checks every rewiring
    const auto plan = planner.plan_to_joints(start_, goal, options);
    ASSERT_TRUE(plan.ok()) << name << ": " << plan.reason;
    expect_dense_valid(plan, start_);
  }
}

TEST_F(ArmPlannerTest, UnknownPlannerListsTheKnownOnes) {
  ArmPlanner planner(sim_->world(), *shipped_robot().arm);
  MotionOptions options;
  options.planner = "Dijkstra";
  try {
    planner.plan_to_pose(start_, above("apple"), options);
    FAIL() << "expected SimError";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown planner 'Dijkstra'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("RRTConnect"), std::string::npos) << e.what();
  }
}

TEST_F(ArmPlannerTest, JointGoalBeyondLimitsIsUnreachable) {
  ArmPlanner planner(sim_->world(), *shipped_robot().arm);
  Eigen::VectorXd goal = shipped_robot().arm->extract(start_.q);
  goal[1] = 3.5;
  const auto plan = planner.plan_to_joints(start_, goal, {});
  EXPECT_EQ(plan.status, PlanStatus::GoalUnreachable);
  EXPECT_NE(plan.reason.find("shoulder_lift_joint"), std::string::npos) << plan.reason;
}

}  // namespace
