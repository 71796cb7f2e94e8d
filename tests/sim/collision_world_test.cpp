// The collision world around the shipped robot: obstacles touching or clear of it, distances,
// an object held in the gripper, and copies that do not share state.
#include "sim/collision_world.hpp"
#include "sim/error.hpp"
#include "sim_test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

using namespace saycan::sim;
using saycan::sim::test::arm_state;
using saycan::sim::test::shipped_matrix;
using saycan::sim::test::shipped_robot;

namespace {

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

std::vector<PlacedShape> box(double x, double y, double z) {
  return {PlacedShape{Shape::box({x, y, z}), Eigen::Isometry3d::Identity()}};
}

// The report does not promise which of the two comes first.
bool names_pair(const CollisionReport& r, const std::string& a, const std::string& b) {
  return (r.first == a && r.second == b) || (r.first == b && r.second == a);
}

bool mentions(const CollisionReport& r, const std::string& a) { return r.first == a || r.second == a; }

class CollisionWorldTest : public ::testing::Test {
 protected:
  CollisionWorldTest() : world_(shipped_robot(), shipped_matrix()) { state_.q = shipped_robot()->neutral_positions(); }

  Eigen::Isometry3d gripper_pose(const RobotState& s) const {
    std::vector<Eigen::Isometry3d> poses;
    shipped_robot()->link_transforms(s.q, poses);
    return s.base.isometry() * poses[shipped_robot()->link_index("gripper_link")];
  }

  CollisionWorld world_;
  RobotState state_;
};

// The chassis box spans x and y in [-0.25, 0.25] and z in [0.05, 0.35] of base_link.

TEST_F(CollisionWorldTest, ABoxOverlappingTheChassisCollidesWithBaseLink) {
  world_.add_obstacle("crate", box(0.2, 0.2, 0.2), at(0.3, 0.0, 0.2));
  EXPECT_TRUE(world_.in_collision(state_));
  const CollisionReport r = world_.check(state_);
  EXPECT_TRUE(r.collision);
  EXPECT_TRUE(names_pair(r, "link base_link", "crate")) << r.first << " / " << r.second;
  EXPECT_LE(world_.min_distance(state_).distance, 0.0);
}

TEST_F(CollisionWorldTest, ABoxAMetreAwayIsClear) {
  world_.add_obstacle("crate", box(0.2, 0.2, 0.2), at(1.35, 0.0, 0.2));
  EXPECT_FALSE(world_.in_collision(state_));
  const CollisionReport r = world_.check(state_);
  EXPECT_FALSE(r.collision);
  EXPECT_TRUE(r.first.empty() && r.second.empty());
}

TEST_F(CollisionWorldTest, MinDistanceNamesTheNearestPair) {
  // 5 cm from the chassis face: nearer than any two of the robot's own checked links.
  world_.add_obstacle("crate", box(0.2, 0.2, 0.2), at(0.40, 0.0, 0.2));
  const DistanceReport d = world_.min_distance(state_);
  EXPECT_NEAR(d.distance, 0.05, 0.005);
  EXPECT_TRUE((d.first == "link base_link" && d.second == "crate") ||
              (d.first == "crate" && d.second == "link base_link"))
      << d.first << " / " << d.second;
}

TEST_F(CollisionWorldTest, MinDistanceCountsTheRobotsOwnPairsToo) {
  // Half a metre away the crate is further than the forearm roll link is from the palm at
  // neutral (9 cm), and min_distance is over every checked pair, self pairs included.
  const DistanceReport alone = world_.min_distance(state_);
  EXPECT_NEAR(alone.distance, 0.09, 0.005);
  EXPECT_TRUE(alone.first.rfind("link ", 0) == 0 && alone.second.rfind("link ", 0) == 0);
  world_.add_obstacle("crate", box(0.2, 0.2, 0.2), at(0.85, 0.0, 0.2));
  EXPECT_DOUBLE_EQ(world_.min_distance(state_).distance, alone.distance);
}

// The shipped robot's chassis alone, so that the distance to an obstacle is not hidden by
// the nearer distances between the robot's own links.
std::shared_ptr<const RobotModel> chassis_only() {
  static const auto model = std::make_shared<const RobotModel>(RobotModel::from_urdf_string(R"(<robot name="chassis">
    <link name="base_link">
      <collision><origin xyz="0 0 0.2"/><geometry><box size="0.5 0.5 0.3"/></geometry></collision>
    </link>
  </robot>)",
                                                                                            ""));
  return model;
}

TEST(CollisionWorldDistance, ABoxHalfAMetreFromTheChassisFace) {
  const auto model = chassis_only();
  CollisionWorld world(model, std::make_shared<SelfCollisionMatrix>(SelfCollisionMatrix::compute(*model, 10)));
  RobotState state;
  state.q = model->neutral_positions();
  world.add_obstacle("crate", box(0.2, 0.2, 0.2), at(0.85, 0.0, 0.2));  // near face at x = 0.75
  DistanceReport d = world.min_distance(state);
  EXPECT_NEAR(d.distance, 0.5, 0.01);
  EXPECT_TRUE((d.first == "link base_link" && d.second == "crate") ||
              (d.first == "crate" && d.second == "link base_link"))
      << d.first << " / " << d.second;
  // Turned by 45 degrees, a corner points at the crate from 0.25 * sqrt(2) away.
  state.base = {0.0, 0.0, std::numbers::pi / 4};
  EXPECT_NEAR(world.min_distance(state).distance, 0.75 - 0.25 * std::sqrt(2.0), 0.01);
  state.base = {0.0, 3.0, 0.0};
  EXPECT_NEAR(world.min_distance(state).distance, std::hypot(0.5, 2.65), 0.01);
}

TEST_F(CollisionWorldTest, TheBasePoseMovesTheRobot) {
  world_.add_obstacle("crate", box(0.2, 0.2, 0.2), at(0.85, 0.0, 0.2));
  EXPECT_FALSE(world_.in_collision(state_));
  state_.base = {0.6, 0.0, 0.0};  // chassis face now at 0.85, into the crate
  EXPECT_TRUE(names_pair(world_.check(state_), "link base_link", "crate"));
  state_.base = {0.85, 0.0, std::numbers::pi / 3};  // on top of it, turned
  EXPECT_TRUE(world_.in_collision(state_));
  state_.base = {0.0, 3.0, 0.0};
  EXPECT_FALSE(world_.in_collision(state_));
}

TEST_F(CollisionWorldTest, AnArmMovedIntoAnObstacleIsReportedByItsLink) {
  // A shelf just in front of the raised arm's wrist: neutral is clear, pitching the arm
  // forward (shoulder_lift) sweeps the upper arm and everything after it through the shelf.
  world_.add_obstacle("shelf", box(0.1, 0.6, 0.05), at(0.5, 0.0, 1.2));
  EXPECT_FALSE(world_.in_collision(state_));
  state_.q = arm_state({0.0, 1.3, 0.0, 0.0, 0.0, 0.0, 0.0});
  const CollisionReport r = world_.check(state_);
  EXPECT_TRUE(r.collision);
  EXPECT_TRUE(mentions(r, "shelf")) << r.first << " / " << r.second;
}

TEST_F(CollisionWorldTest, ObstaclesCanBeMovedRemovedAndListed) {
  world_.add_obstacle("crate", box(0.2, 0.2, 0.2), at(1.35, 0.0, 0.2));
  world_.add_obstacle("bin", box(0.2, 0.2, 0.2), at(-1.35, 0.0, 0.2));
  EXPECT_EQ(world_.obstacle_names(), (std::vector<std::string>{"bin", "crate"}));
  EXPECT_THROW(world_.add_obstacle("crate", box(0.1, 0.1, 0.1), at(3, 3, 3)), SimError);
  EXPECT_THROW(world_.add_obstacle("empty", {}, at(3, 3, 3)), SimError);
  EXPECT_FALSE(world_.in_collision(state_));

  world_.set_obstacle_pose("crate", at(0.3, 0.0, 0.2));
  EXPECT_TRUE(world_.obstacle_pose("crate").isApprox(at(0.3, 0.0, 0.2)));
  EXPECT_TRUE(names_pair(world_.check(state_), "link base_link", "crate"));

  world_.remove_obstacle("crate");
  EXPECT_FALSE(world_.has_obstacle("crate"));
  EXPECT_FALSE(world_.in_collision(state_));
  EXPECT_THROW(world_.remove_obstacle("crate"), SimError);
  EXPECT_THROW(world_.set_obstacle_pose("crate", at(0, 0, 0)), SimError);
  EXPECT_THROW(world_.obstacle_pose("crate"), SimError);
}

TEST_F(CollisionWorldTest, AnObstacleOfSeveralShapesCollidesThroughAnyOfThem) {
  // A table: top and one leg; only the leg reaches the chassis.
  std::vector<PlacedShape> table{{Shape::box({0.6, 0.6, 0.04}), at(0, 0, 0.72)},
                                 {Shape::cylinder(0.03, 0.7), at(-0.27, 0, 0.35)}};
  world_.add_obstacle("table", table, at(1.0, 0.0, 0.0));
  EXPECT_FALSE(world_.in_collision(state_));
  world_.set_obstacle_pose("table", at(0.5, 0.0, 0.0));  // leg at x = 0.23, inside the chassis
  EXPECT_TRUE(names_pair(world_.check(state_), "link base_link", "table"));
}

// A box between the open fingers, pressed onto the palm: it overlaps both fingers and the
// palm, which is how a grasped object sits.
class HeldObjectTest : public CollisionWorldTest {
 protected:
  void SetUp() override {
    // At neutral the gripper frame is at (0.06, 0, 1.84); the palm's top at z = 1.89, the
    // fingers' inner faces at y = +-0.05 from z = 1.89 to 1.97.
    can_pose_ = at(0.06, 0.0, 1.91);
    world_.add_obstacle("can", box(0.04, 0.11, 0.06), can_pose_);
  }
  Eigen::Isometry3d can_pose_;
};

TEST_F(HeldObjectTest, TouchingTheGripperCountsOnlyUntilItIsHeld) {
  const CollisionReport before = world_.check(state_);
  ASSERT_TRUE(before.collision) << "the can should overlap the gripper before it is held";
  EXPECT_TRUE(mentions(before, "can"));

  world_.attach("can", "gripper_link", state_);
  EXPECT_EQ(world_.held(), std::optional<std::string>("can"));
  EXPECT_FALSE(world_.has_obstacle("can"));
  const CollisionReport held = world_.check(state_);
  EXPECT_FALSE(held.collision) << held.first << " / " << held.second;
  EXPECT_TRUE(world_.held_pose(state_).isApprox(can_pose_, 1e-12));
}

TEST_F(HeldObjectTest, ItMovesWithTheGripper) {
  world_.attach("can", "gripper_link", state_);
  const Eigen::Isometry3d offset = gripper_pose(state_).inverse() * can_pose_;
  RobotState moved;
  moved.base = {0.4, -0.2, 0.7};
  moved.q = arm_state({0.5, 1.0, 0.2, 0.8, -0.3, 0.5, 2.0}, 0.01);
  const Eigen::Isometry3d expected = gripper_pose(moved) * offset;
  const Eigen::Isometry3d actual = world_.held_pose(moved);
  EXPECT_TRUE(actual.isApprox(expected, 1e-12));
  EXPECT_GT((actual.translation() - can_pose_.translation()).norm(), 0.3);
  EXPECT_FALSE(world_.in_collision(moved));
}

TEST_F(HeldObjectTest, ItCollidesWithATableItIsLoweredInto) {
  world_.remove_obstacle("can");
  // A bottle held by its top: it reaches 0.21 m past the fingertips.
  world_.add_obstacle("bottle", box(0.04, 0.11, 0.30), at(0.06, 0.0, 2.03));
  world_.attach("bottle", "gripper_link", state_);
  // Arm reaching forward with the tool pointing down (pitches 1.2 + 1.2 + 0.75).
  RobotState down;
  down.q = arm_state({0.0, 1.2, 0.0, 1.2, 0.0, 0.75, 0.0});
  const Eigen::Isometry3d bottle = world_.held_pose(down);
  ASSERT_LT(bottle.linear().col(2).z(), -0.99) << "the bottle should hang straight down";
  const Eigen::Vector3d bottom = bottle.translation() + bottle.linear() * Eigen::Vector3d(0, 0, 0.15);
  // The table top 5 cm above the bottle's bottom: 16 cm below the fingertips.
  world_.add_obstacle("table", box(0.4, 0.4, 0.05), at(bottom.x(), bottom.y(), bottom.z() + 0.025));
  const CollisionReport r = world_.check(down);
  EXPECT_TRUE(names_pair(r, "held bottle", "table")) << r.first << " / " << r.second;
  EXPECT_LT(world_.min_distance(down).distance, 0.0 + 1e-9);

  // Without the bottle the arm itself is clear of the table.
  CollisionWorld empty_handed(world_);
  empty_handed.detach(down);
  empty_handed.remove_obstacle("bottle");
  EXPECT_FALSE(empty_handed.in_collision(down));
}

TEST_F(HeldObjectTest, ItCollidesWithTheRestOfTheRobot) {
  world_.remove_obstacle("can");
  // Reaches below the palm into the wrist's sphere (gripper z -0.08 .. 0), which is not part
  // of the gripper and so may not touch it.
  world_.add_obstacle("stick", box(0.02, 0.02, 0.08), at(0.06, 0.0, 1.84));
  world_.attach("stick", "gripper_link", state_);
  const CollisionReport r = world_.check(state_);
  EXPECT_TRUE(names_pair(r, "held stick", "link wrist_link")) << r.first << " / " << r.second;
}

TEST_F(HeldObjectTest, DetachPutsItBackWhereTheGripperLeftIt) {
  world_.attach("can", "gripper_link", state_);
  RobotState moved;
  moved.q = arm_state({0.5, 1.0, 0.0, 0.8, 0.0, 0.5, 0.3});
  const Eigen::Isometry3d there = world_.held_pose(moved);
  EXPECT_EQ(world_.detach(moved), std::optional<std::string>("can"));
  EXPECT_FALSE(world_.held().has_value());
  EXPECT_THROW(world_.held_pose(moved), SimError);
  ASSERT_TRUE(world_.has_obstacle("can"));
  EXPECT_TRUE(world_.obstacle_pose("can").isApprox(there, 1e-12));

  // An obstacle again: the fingers around it now count.
  const CollisionReport r = world_.check(moved);
  EXPECT_TRUE(r.collision);
  EXPECT_TRUE(mentions(r, "can")) << r.first << " / " << r.second;
  // It stays put when the arm goes back up.
  EXPECT_FALSE(world_.in_collision(state_));
  EXPECT_TRUE(world_.obstacle_pose("can").isApprox(there, 1e-12));
  EXPECT_FALSE(world_.detach(state_).has_value());
}

TEST_F(HeldObjectTest, AttachRefusesWhatItCannotDo) {
  EXPECT_THROW(world_.attach("ghost", "gripper_link", state_), SimError);
  EXPECT_THROW(world_.attach("can", "no_such_link", state_), SimError);
  EXPECT_TRUE(world_.has_obstacle("can"));  // a refused attach leaves the world as it was
  world_.attach("can", "gripper_link", state_);
  world_.add_obstacle("apple", box(0.05, 0.05, 0.05), at(2, 2, 2));
  EXPECT_THROW(world_.attach("apple", "gripper_link", state_), SimError);
  EXPECT_THROW(world_.add_obstacle("can", box(0.05, 0.05, 0.05), at(3, 3, 3)), SimError);
}

TEST_F(HeldObjectTest, ACopyIsIndependent) {
  world_.add_obstacle("crate", box(0.2, 0.2, 0.2), at(1.35, 0.0, 0.2));
  world_.attach("can", "gripper_link", state_);
  CollisionWorld copy(world_);
  EXPECT_EQ(copy.obstacle_names(), world_.obstacle_names());
  EXPECT_EQ(copy.held(), world_.held());
  EXPECT_FALSE(copy.in_collision(state_));
  RobotState moved;
  moved.q = arm_state({0.5, 1.0, 0.0, 0.8, 0.0, 0.5, 0.3});
  EXPECT_TRUE(copy.held_pose(moved).isApprox(world_.held_pose(moved), 1e-12));

  // Changes to one are invisible in the other, both ways.
  copy.set_obstacle_pose("crate", at(0.3, 0.0, 0.2));
  copy.add_obstacle("bin", box(0.2, 0.2, 0.2), at(-0.3, 0.0, 0.2));
  EXPECT_TRUE(copy.in_collision(state_));
  EXPECT_FALSE(world_.in_collision(state_));
  EXPECT_FALSE(world_.has_obstacle("bin"));
  EXPECT_TRUE(world_.obstacle_pose("crate").isApprox(at(1.35, 0.0, 0.2)));

  EXPECT_TRUE(copy.detach(moved).has_value());
  EXPECT_EQ(world_.held(), std::optional<std::string>("can"));
  EXPECT_TRUE(copy.has_obstacle("can"));
  EXPECT_FALSE(world_.has_obstacle("can"));

  world_.remove_obstacle("crate");
  EXPECT_TRUE(copy.has_obstacle("crate"));
  EXPECT_TRUE(copy.in_collision(state_));
}

TEST_F(CollisionWorldTest, LinkPosesAreInTheWorldFrame) {
  state_.base = {1.0, 2.0, std::numbers::pi / 2};
  world_.pose(state_);
  const auto& poses = world_.link_poses_world();
  ASSERT_EQ(poses.size(), shipped_robot()->links().size());
  // The tool frame is 0.06 ahead of the base's centre; the base faces +y.
  EXPECT_TRUE(
      poses[shipped_robot()->link_index("tool_frame")].translation().isApprox(Eigen::Vector3d(1.0, 2.06, 1.96), 1e-12));
}

}  // namespace

namespace {

TEST(CollisionWorldWithoutGeometry, ARobotWithNoCollisionShapesIsNeverInCollision) {
  const auto bare = std::make_shared<const RobotModel>(
      RobotModel::from_urdf_string(R"(<robot name="bare"><link name="a"/></robot>)", ""));
  const auto matrix = std::make_shared<const SelfCollisionMatrix>(SelfCollisionMatrix::compute(*bare, 10));
  CollisionWorld world(bare, matrix);
  world.add_obstacle("crate", box(1, 1, 1), Eigen::Isometry3d::Identity());
  RobotState state;
  state.q = bare->neutral_positions();
  EXPECT_FALSE(world.in_collision(state));
  EXPECT_FALSE(world.check(state).collision);
}

TEST(CollisionWorldWithoutGeometry, AnObstacleShapeWithoutGeometryIsRefused) {
  CollisionWorld world(shipped_robot(), shipped_matrix());
  EXPECT_THROW(world.add_obstacle("hollow", {PlacedShape{}}, Eigen::Isometry3d::Identity()), SimError);
  EXPECT_FALSE(world.has_obstacle("hollow"));
}

}  // namespace
