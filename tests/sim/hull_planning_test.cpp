// The planning loop checks meshes' convex hulls, but what it returns has passed the exact
// check: a start that only the hull finds blocked still plans, and a path that an approximation
// let through where the mesh collides is never returned.
#include "sim/arm_planner.hpp"
#include "sim/collision_world.hpp"
#include "sim/robot_model.hpp"
#include "support/meshed_robot.hpp"
#include "support/temp_dir.hpp"

#include <fcl/geometry/shape/sphere.h>
#include <gtest/gtest.h>

#include <cmath>

using namespace saycan::sim;
using saycan::test::TempDir;
using saycan::test::Triangles;

namespace {

Triangles moved(Triangles t, const Eigen::Vector3f& by) {
  for (auto& corner : t) corner += by;
  return t;
}

// A fork on a turntable: a bar across at x = 0.1 and two prongs along x at y = +-0.125, one
// mesh, so that its hull fills the gap between the prongs, which the mesh leaves open.
class Fork : public testing::Test {
 protected:
  Fork() {
    Triangles fork = moved(saycan::test::box_mesh({0.05f, 0.3f, 0.05f}, 4), {0.1f, 0, 0});
    for (float side : {-1.0f, 1.0f}) {
      const auto prong = moved(saycan::test::box_mesh({0.55f, 0.05f, 0.05f}, 4), {0.4f, side * 0.125f, 0});
      fork.insert(fork.end(), prong.begin(), prong.end());
    }
    dir_.write("fork.stl", saycan::test::binary_stl(fork));
    const auto urdf = dir_.write("fork.urdf", R"(<?xml version="1.0"?>
<robot name="fork">
  <link name="base"/>
  <joint name="swing" type="revolute"><parent link="base"/><child link="fork"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="fork"><collision><geometry><mesh filename="fork.stl"/></geometry></collision></link>
  <joint name="tip_joint" type="fixed"><parent link="fork"/><child link="tip"/><origin xyz="0.7 0 0"/></joint>
  <link name="tip"/>
</robot>)");
    model_ = std::make_shared<const RobotModel>(RobotModel::from_urdf_file(urdf));
    arm_ = std::make_unique<KinematicChain>(model_, "base", "tip");
    world_ = std::make_unique<CollisionWorld>(
        model_, std::make_shared<const SelfCollisionMatrix>(SelfCollisionMatrix::compute(*model_, 10)));
  }

  RobotState at(double swing) const {
    RobotState s{BasePose{}, model_->neutral_positions()};
    arm_->insert(Eigen::VectorXd::Constant(1, swing), s.q);
    return s;
  }

  // Every state along the path, at a finer step than the planner's, is free on the mesh.
  void expect_free_on_the_mesh(const ArmPlan& plan) {
    ASSERT_FALSE(plan.waypoints.empty());
    for (std::size_t i = 1; i < plan.waypoints.size(); ++i) {
      const double a = plan.waypoints[i - 1][0], b = plan.waypoints[i][0];
      const int n = std::max(1, static_cast<int>(std::ceil(std::abs(b - a) / 0.001)));
      for (int k = 0; k <= n; ++k) {
        ASSERT_FALSE(world_->in_collision(at(a + (b - a) * k / n))) << "segment " << i << " step " << k;
      }
    }
  }

  TempDir dir_;
  std::shared_ptr<const RobotModel> model_;
  std::unique_ptr<KinematicChain> arm_;
  std::unique_ptr<CollisionWorld> world_;
};

}  // namespace

TEST_F(Fork, AStartOnlyTheHullFindsBlockedStillPlans) {
  ASSERT_TRUE(world_->has_hulls());
  // A post between the prongs: clear of the mesh while the fork turns less than 0.15 rad.
  world_->add_obstacle("post", {PlacedShape{Shape::cylinder(0.03, 0.4), Eigen::Isometry3d::Identity()}},
                       Eigen::Isometry3d(Eigen::Translation3d(0.45, 0, 0)));
  ASSERT_FALSE(world_->in_collision(at(0.0)));
  ASSERT_TRUE(world_->in_collision(at(0.0), CollisionWorld::Geometry::Hulls));

  ArmPlanner planner(*world_, *arm_);
  const auto plan = planner.plan_to_joints(at(0.0), Eigen::VectorXd::Constant(1, 0.1), {});
  ASSERT_TRUE(plan.ok()) << plan.reason;
  expect_free_on_the_mesh(plan);
  EXPECT_NEAR(plan.waypoints.back()[0], 0.1, 1e-9);
}

TEST_F(Fork, APathPlannedOnHullsPassesTheExactCheck) {
  // A block beyond where the swing ends, so that the start and the goal are free for the hull
  // and the search runs on it: its path must be free on the mesh too.
  world_->add_obstacle("block", {PlacedShape{Shape::box({0.05, 0.05, 0.05}), Eigen::Isometry3d::Identity()}},
                       Eigen::Isometry3d(Eigen::Translation3d(0.6 * std::cos(0.9), 0.6 * std::sin(0.9), 0)));
  ASSERT_FALSE(world_->in_collision(at(-0.5), CollisionWorld::Geometry::Hulls));
  ASSERT_FALSE(world_->in_collision(at(0.5), CollisionWorld::Geometry::Hulls));
  ArmPlanner planner(*world_, *arm_);
  const auto plan = planner.plan_to_joints(at(-0.5), Eigen::VectorXd::Constant(1, 0.5), {});
  ASSERT_TRUE(plan.ok()) << plan.reason;
  expect_free_on_the_mesh(plan);
}

TEST_F(Fork, AnApproximationThatMissesTheMeshIsCaughtBeforeThePathIsReturned) {
  // A small box where a prong's tip passes as the fork swings through 0; the only way from
  // -0.5 to 0.7 for a turntable goes through it.
  world_->add_obstacle("block", {PlacedShape{Shape::box({0.05, 0.05, 0.05}), Eigen::Isometry3d::Identity()}},
                       Eigen::Isometry3d(Eigen::Translation3d(0.6, 0.125, 0)));
  ASSERT_TRUE(world_->in_collision(at(0.0)));
  // An approximation too small to be one: a bead at the turntable's axis.
  world_->set_planning_geometry("fork", std::make_shared<fcl::Sphered>(0.01));
  ASSERT_FALSE(world_->in_collision(at(0.0), CollisionWorld::Geometry::Hulls));

  ArmPlanner planner(*world_, *arm_);
  MotionOptions options;
  options.time_limit = 0.2;
  const auto plan = planner.plan_to_joints(at(-0.5), Eigen::VectorXd::Constant(1, 0.7), options);
  EXPECT_FALSE(plan.ok());
  EXPECT_TRUE(plan.waypoints.empty());
}
