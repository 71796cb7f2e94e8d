#include "sim/simulated_robot.hpp"

#include "sim/motion_bound.hpp"
#include "support/shipped_kitchen.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace saycan::sim;

namespace {

class SimulatedRobotTest : public ::testing::Test {
 protected:
  static const Robot& robot() { return saycan::test::shipped_robot(); }
  static const Scene& scene() { return saycan::test::shipped_scene(); }

  static void expect_same_state(const RobotState& a, const RobotState& b) {
    EXPECT_EQ(a.base.x, b.base.x);
    EXPECT_EQ(a.base.y, b.base.y);
    EXPECT_EQ(a.base.theta, b.base.theta);
    EXPECT_EQ(a.q, b.q);
  }
};

TEST_F(SimulatedRobotTest, StartsTuckedAtTheStartLocation) {
  SimulatedRobot sim(robot(), scene());
  const BasePose nav = scene().location(scene().start_location()).nav;
  EXPECT_EQ(sim.state().base.x, nav.x);
  EXPECT_EQ(sim.state().base.y, nav.y);
  EXPECT_EQ(sim.state().base.theta, nav.theta);
  ASSERT_EQ(sim.state().q.size(), robot().model->variable_count());
  EXPECT_EQ(robot().arm->extract(sim.state().q), robot().arm_pose("tucked"));
  const int finger = robot().model->joints()[robot().model->joint_index(robot().profile.finger_joint)].variable;
  EXPECT_EQ(sim.state().q[finger], robot().profile.gripper_open);
  EXPECT_EQ(sim.clock(), 0.0);
  // Every object and piece of furniture is in the world, and the start is free.
  for (const auto& o : scene().objects()) EXPECT_TRUE(sim.world().has_obstacle(o.name)) << o.name;
  for (const auto& f : scene().furniture()) EXPECT_TRUE(sim.world().has_obstacle(f.name)) << f.name;
  const auto contact = sim.world().check(sim.state());
  EXPECT_FALSE(contact.collision) << contact.first << " with " << contact.second;
}

TEST_F(SimulatedRobotTest, MoveBaseReachesTheGoalAndAdvancesTheClock) {
  SimulatedRobot sim(robot(), scene());
  const RobotState before = sim.state();
  const BasePose goal = scene().location("far counter").nav;
  const auto report = sim.move_base(goal);
  ASSERT_TRUE(report.ok) << report.reason;
  EXPECT_NEAR(sim.state().base.x, goal.x, 1e-6);
  EXPECT_NEAR(sim.state().base.y, goal.y, 1e-6);
  EXPECT_NEAR(angle_difference(sim.state().base.theta, goal.theta), 0.0, 1e-6);
  EXPECT_EQ(sim.state().q, before.q);  // driving does not move the arm
  EXPECT_GT(report.waypoints, 1u);
  EXPECT_EQ(sim.clock(), report.duration);
  // No faster than the straight line at the speed limit.
  const double distance = std::hypot(goal.x - before.base.x, goal.y - before.base.y);
  EXPECT_GE(report.duration, distance / robot().profile.base_max_linear_velocity - 1e-9);
  const auto contact = sim.world().check(sim.state());
  EXPECT_FALSE(contact.collision) << contact.first << " with " << contact.second;

  // The clock accumulates over motions.
  const double after_first = sim.clock();
  const auto back = sim.move_base(before.base);
  ASSERT_TRUE(back.ok) << back.reason;
  EXPECT_DOUBLE_EQ(sim.clock(), after_first + back.duration);
}

TEST_F(SimulatedRobotTest, BaseGoalInsideTheTableFailsWithoutMoving) {
  SimulatedRobot sim(robot(), scene());
  const RobotState before = sim.state();
  const auto report = sim.move_base({3.2, 1.4, 0.0});
  EXPECT_FALSE(report.ok);
  EXPECT_EQ(report.reason.rfind("goal in collision", 0), 0u) << report.reason;
  EXPECT_NE(report.reason.find("table"), std::string::npos) << report.reason;
  EXPECT_EQ(report.duration, 0.0);
  expect_same_state(sim.state(), before);
  EXPECT_EQ(sim.clock(), 0.0);
}

TEST_F(SimulatedRobotTest, ArmGoalBeyondTheLimitsIsUnreachable) {
  SimulatedRobot sim(robot(), scene());
  const RobotState before = sim.state();
  Eigen::VectorXd goal = robot().arm_pose("tucked");
  goal[1] = robot().arm->upper()[1] + 0.3;
  const auto report = sim.move_arm(goal);
  EXPECT_FALSE(report.ok);
  EXPECT_EQ(report.reason.rfind("goal unreachable", 0), 0u) << report.reason;
  const std::string joint = robot().model->joints()[robot().arm->joints()[1]].name;
  EXPECT_NE(report.reason.find(joint), std::string::npos) << report.reason;
  expect_same_state(sim.state(), before);
  EXPECT_EQ(sim.clock(), 0.0);

  goal = robot().arm_pose("tucked");
  goal[3] = robot().arm->lower()[3] - 0.01;  // the lower limit counts as much as the upper
  EXPECT_EQ(sim.move_arm(goal).reason.rfind("goal unreachable", 0), 0u);
  expect_same_state(sim.state(), before);
}

TEST_F(SimulatedRobotTest, MoveArmReachesAJointGoal) {
  SimulatedRobot sim(robot(), scene());
  Eigen::VectorXd goal = robot().arm_pose("tucked");
  const int last = robot().arm->dof() - 1;
  goal[last] += 0.5;  // a wrist roll cannot hit anything
  const RobotState before = sim.state();
  const auto report = sim.move_arm(goal);
  ASSERT_TRUE(report.ok) << report.reason;
  EXPECT_LT((robot().arm->extract(sim.state().q) - goal).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(sim.state().base.x, before.base.x);
  EXPECT_EQ(sim.state().base.theta, before.base.theta);
  EXPECT_GE(report.duration, 0.5 / robot().arm->max_velocity()[last] - 1e-9);
  EXPECT_EQ(sim.clock(), report.duration);
}

}  // namespace
