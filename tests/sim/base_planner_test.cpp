// Base planning in SE(2) over the kitchen floor, with the whole robot checked.
#include "sim/base_planner.hpp"
#include "sim/motion_bound.hpp"
#include "sim/robot.hpp"
#include "sim/scene.hpp"
#include "sim/simulated_robot.hpp"
#include "support/shipped_kitchen.hpp"

#include <gtest/gtest.h>

using namespace saycan::sim;
using saycan::test::shipped_robot;
using saycan::test::shipped_scene;

namespace {

class BasePlannerTest : public ::testing::Test {
 protected:
  void SetUp() override { sim_ = std::make_unique<SimulatedRobot>(shipped_robot(), shipped_scene()); }

  std::unique_ptr<SimulatedRobot> sim_;
};

TEST_F(BasePlannerTest, PlansBetweenEveryPairOfLocationsWithoutTouchingAnything) {
  auto& world = sim_->world();
  BasePlanner planner(world, shipped_scene().floor_min(), shipped_scene().floor_max());
  for (const auto& from : shipped_scene().locations()) {
    for (const auto& to : shipped_scene().locations()) {
      if (&from == &to) continue;
      RobotState start = sim_->state();
      start.base = from.nav;
      const auto plan = planner.plan(start, to.nav, {});
      ASSERT_TRUE(plan.ok()) << from.name << " -> " << to.name << ": " << plan.reason;
      EXPECT_NEAR(plan.waypoints.back().x, to.nav.x, 1e-9);
      EXPECT_NEAR(plan.waypoints.back().y, to.nav.y, 1e-9);
      EXPECT_NEAR(angle_difference(plan.waypoints.back().theta, to.nav.theta), 0.0, 1e-9);
      // Re-checked at 2 mm and 2 mrad, five times finer than the planner.
      RobotState probe = start;
      for (std::size_t i = 1; i < plan.waypoints.size(); ++i) {
        const auto& a = plan.waypoints[i - 1];
        const auto& b = plan.waypoints[i];
        const int n =
            base_segments(a, b, 0.0) * 5 + static_cast<int>(std::abs(angle_difference(b.theta, a.theta)) / 0.002);
        for (int k = 0; k <= n; ++k) {
          const double s = static_cast<double>(k) / n;
          probe.base = {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), a.theta + s * angle_difference(b.theta, a.theta)};
          ASSERT_FALSE(world.in_collision(probe)) << from.name << " -> " << to.name << " segment " << i;
        }
      }
    }
  }
}

TEST_F(BasePlannerTest, GoalInsideTheTableIsAGoalInCollision) {
  BasePlanner planner(sim_->world(), shipped_scene().floor_min(), shipped_scene().floor_max());
  const auto plan = planner.plan(sim_->state(), BasePose{3.2, 1.4, 0.0}, {});
  EXPECT_EQ(plan.status, PlanStatus::GoalInCollision);
  EXPECT_EQ(plan.reason.rfind("goal in collision (link", 0), 0u) << plan.reason;
  EXPECT_NE(plan.reason.find("table"), std::string::npos) << plan.reason;
}

TEST_F(BasePlannerTest, GoalOffTheFloorIsUnreachable) {
  BasePlanner planner(sim_->world(), shipped_scene().floor_min(), shipped_scene().floor_max());
  const auto plan = planner.plan(sim_->state(), BasePose{9.0, 1.0, 0.0}, {});
  EXPECT_EQ(plan.status, PlanStatus::GoalUnreachable);
}

TEST_F(BasePlannerTest, StartInsideFurnitureNamesIt) {
  BasePlanner planner(sim_->world(), shipped_scene().floor_min(), shipped_scene().floor_max());
  RobotState start = sim_->state();
  start.base = {5.4, 1.2, 0.0};  // in the trash can
  const auto plan = planner.plan(start, shipped_scene().location("table").nav, {});
  EXPECT_EQ(plan.status, PlanStatus::StartInCollision);
  EXPECT_NE(plan.reason.find("trash can"), std::string::npos) << plan.reason;
}

TEST_F(BasePlannerTest, DrivesAroundTheTable) {
  // From one side of the table to the other: the straight line crosses it.
  BasePlanner planner(sim_->world(), shipped_scene().floor_min(), shipped_scene().floor_max());
  RobotState start = sim_->state();
  start.base = {3.2, 2.25, -1.5708};
  const auto plan = planner.plan(start, BasePose{3.2, 0.45, 1.5708}, {});
  ASSERT_TRUE(plan.ok()) << plan.reason;
  EXPECT_GT(plan.waypoints.size(), 2u);
}

}  // namespace
