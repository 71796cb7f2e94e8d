// A grasp closes the fingers on the held object and no further: checked with FCL directly,
// finger against finger and finger against object, on the shipped gripper and on one whose
// `closed` drives the fingers into each other, as a Panda's does.
#include "sim/finger_closure.hpp"
#include "sim/kitchen.hpp"
#include "sim/robot_bodies.hpp"
#include "support/file_text.hpp"
#include "support/scoped_env.hpp"
#include "support/shipped_kitchen.hpp"
#include "support/temp_dir.hpp"

#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <string>

using namespace saycan::sim;
using saycan::test::file_text;
using saycan::test::ScopedEnv;
using saycan::test::shipped_robot;
using saycan::test::shipped_scene;
using saycan::test::TempDir;

namespace {

const std::filesystem::path kShipped = SAYCAN_MODELS_DIR "/robot";

// How far a finger may reach into the object or the other finger.
constexpr double kPenetration = 1e-4;

double finger_value(const Robot& robot, const RobotState& state) {
  return state.q[robot.model->joints()[robot.model->joint_index(robot.profile.finger_joint)].variable];
}

// The robot's bodies and the held object, posed at `state` outside any collision world, so
// that what is measured does not go through the code under test.
class Bodies {
 public:
  Bodies(const Robot& robot, CollisionWorld& world, const RobotState& state, const SceneObject& held)
      : bodies_(*robot.model), held_(held.shape.geometry) {
    std::vector<Eigen::Isometry3d> links;
    robot.model->link_transforms(state.q, links);
    bodies_.update(state.base.isometry(), links);
    set_pose(held_, world.held_pose(state));
  }

  // The deepest contact between a body of `a` and one of `b`, or the held object if `b` is empty;
  // 0 where they do not meet.
  double penetration(const std::vector<int>& a, const std::vector<int>& b = {}) {
    double deepest = 0.0;
    for (auto& x : bodies_.bodies()) {
      if (std::find(a.begin(), a.end(), x.link) == a.end()) continue;
      const auto measure = [&](const fcl::CollisionObjectd& other) {
        fcl::CollisionRequestd request(1, true);
        fcl::CollisionResultd result;
        if (fcl::collide(x.object.get(), &other, request, result) == 0) return;
        deepest = std::max(deepest, result.numContacts() > 0 ? result.getContact(0).penetration_depth : 1.0);
      };
      if (b.empty()) measure(held_);
      for (auto& y : bodies_.bodies()) {
        if (std::find(b.begin(), b.end(), y.link) != b.end()) measure(*y.object);
      }
    }
    return deepest;
  }

  bool touches_held(const std::vector<int>& links) {
    for (auto& x : bodies_.bodies()) {
      if (std::find(links.begin(), links.end(), x.link) == links.end()) continue;
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      if (fcl::collide(x.object.get(), &held_, request, result) != 0) return true;
    }
    return false;
  }

 private:
  RobotBodies bodies_;
  fcl::CollisionObjectd held_;
};

// Holds `object` in `kitchen` and checks that the fingers stopped on it: neither finger in the
// object or in the other finger, and both on it (a millimetre more and they would be in it),
// and that the arm moves on from there. Returns the finger joint's value it was held with.
double expect_closed_on(Kitchen& kitchen, const std::string& object) {
  SCOPED_TRACE(object);
  const Robot& robot = kitchen.robot();
  const bool held_it = kitchen.hold(object);
  EXPECT_TRUE(held_it);
  if (!held_it) return 0.0;
  const RobotState held = kitchen.sim().state();
  const double value = finger_value(robot, held);
  const double open = robot.profile.gripper_open;
  const double closed = robot.profile.gripper_closed;
  EXPECT_GT(std::abs(value - open), 1e-3) << "the fingers did not close";
  EXPECT_GT(std::abs(closed - value), 1e-3) << "the fingers closed all the way";

  const int joint = robot.model->joint_index(robot.profile.finger_joint);
  const std::vector<int> fingers = finger_links(*robot.model, joint);
  EXPECT_EQ(fingers.size(), 2u);  // the mimic's link moves with the finger joint too
  const std::vector<int> left{robot.model->link_index("left_finger_link")};
  const std::vector<int> right{robot.model->link_index("right_finger_link")};
  Bodies at(robot, kitchen.world(), held, kitchen.scene().object(object));
  EXPECT_LE(at.penetration(fingers), kPenetration) << "a finger is in the object";
  EXPECT_LE(at.penetration(left, right), kPenetration) << "the fingers are in each other";

  RobotState further = held;
  further.q[robot.model->joints()[joint].variable] += (closed > open ? 1e-3 : -1e-3);
  Bodies beyond(robot, kitchen.world(), further, kitchen.scene().object(object));
  EXPECT_TRUE(beyond.touches_held(left)) << "the left finger stopped short of the object";
  EXPECT_TRUE(beyond.touches_held(right)) << "the right finger stopped short of the object";

  const auto contact = kitchen.world().check(held);
  EXPECT_FALSE(contact.collision) << contact.first << " with " << contact.second;
  // The next motion starts from here.
  Eigen::VectorXd goal = robot.arm->extract(held.q);
  goal[robot.arm->dof() - 1] += 0.3;
  const auto report = kitchen.sim().move_arm(goal);
  EXPECT_TRUE(report.ok) << report.reason;
  kitchen.sim().release();
  EXPECT_EQ(finger_value(robot, kitchen.sim().state()), open);
  return value;
}

TEST(FingerClosure, TheFingersStopAtTheHeldObjectsWidth) {
  // A box across its narrow side, a cylinder and a sphere across their diameters.
  for (const char* object : {"energy bar", "sponge", "coke can", "water bottle", "apple", "lime"}) {
    Kitchen kitchen(shipped_robot(), shipped_scene());
    const double value = expect_closed_on(kitchen, object);
    // The shipped fingers close by the joint's value each, from 0.1 m apart at 0.
    const auto& o = shipped_scene().object(object);
    const double width = o.shape.kind == Shape::Kind::Box ? std::min(o.shape.dimensions.x(), o.shape.dimensions.y())
                                                          : 2.0 * o.shape.dimensions.x();
    EXPECT_NEAR(value, 0.5 * (0.1 - width), 1e-4) << object;
  }
}

TEST(FingerClosure, WithNothingBetweenTheFingersTheyCloseAllTheWay) {
  Kitchen kitchen(shipped_robot(), shipped_scene());
  auto& world = kitchen.world();
  // The lime far from the gripper: held, but not between the fingers.
  world.set_obstacle_pose("lime", Eigen::Isometry3d(Eigen::Translation3d(kitchen.sim().tip_pose().translation() +
                                                                         Eigen::Vector3d(0, 0, 0.5))));
  kitchen.sim().grasp("lime");
  EXPECT_EQ(finger_value(shipped_robot(), kitchen.sim().state()), shipped_robot().profile.gripper_closed);
}

class FingersThatMeet : public ::testing::Test {
 protected:
  // The shipped robot with fingers that travel 6 cm each: `closed` puts them 2 cm into each other.
  FingersThatMeet() {
    auto profile = nlohmann::json::parse(file_text(kShipped / "saycan_robot.json"));
    profile.erase("srdf");  // an edited URDF would make the shipped SRDF stale
    profile["gripper"]["closed"] = 0.06;
    std::string urdf = file_text(kShipped / "saycan_robot.urdf");
    for (std::size_t at; (at = urdf.find("upper=\"0.045\"")) != std::string::npos;)
      urdf.replace(at, 13, "upper=\"0.06\"");
    dir_.write("saycan_robot.urdf", urdf);
    robot_ = Robot::load(dir_.write("saycan_robot.json", profile.dump(2)));
  }

  TempDir dir_;
  ScopedEnv cache_{"SAYCAN_CACHE_DIR", (dir_ / "cache").string()};
  Robot robot_;
};

TEST_F(FingersThatMeet, ClosedAllTheWayTheFingersCollide) {
  Kitchen kitchen(robot_, shipped_scene());
  RobotState shut = kitchen.sim().state();
  shut.q[robot_.model->joints()[robot_.model->joint_index("left_finger_joint")].variable] = 0.06;
  const auto contact = kitchen.world().check(shut);
  EXPECT_TRUE(contact.collision) << "the test's fingers must meet when closed";
}

TEST_F(FingersThatMeet, HoldingSomethingTheyStopOnIt) {
  for (const char* object : {"energy bar", "coke can", "apple"}) {
    Kitchen kitchen(robot_, shipped_scene());
    expect_closed_on(kitchen, object);
  }
}

}  // namespace
