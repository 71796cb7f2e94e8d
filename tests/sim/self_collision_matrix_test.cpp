// Which link pairs the shipped robot checks against each other, and the self-collisions the
// collision world finds with that matrix: the rest poses are free, a folded arm is not.
#include "sim/self_collision_matrix.hpp"
#include "sim/collision_world.hpp"
#include "sim/error.hpp"
#include "sim/robot_bodies.hpp"
#include "sim_test_util.hpp"
#include "support/meshed_robot.hpp"

#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>

using namespace saycan::sim;
using saycan::sim::test::arm_state;
using saycan::sim::test::shipped_matrix;
using saycan::sim::test::shipped_robot;

namespace {

SelfCollisionMatrix::Reason reason(const RobotModel& model, const SelfCollisionMatrix& m, const char* a,
                                   const char* b) {
  const int i = model.link_index(a), k = model.link_index(b);
  for (const auto& p : m.pairs()) {
    if ((p.first == i && p.second == k) || (p.first == k && p.second == i)) return p.reason;
  }
  ADD_FAILURE() << a << " / " << b << " is not among the pairs";
  return SelfCollisionMatrix::Reason::Enabled;
}

// Whether the two links' geometry overlaps at `q`, whatever the matrix says.
bool links_touch(const RobotModel& model, const Eigen::VectorXd& q, const char* a, const char* b) {
  RobotBodies bodies(model);
  std::vector<Eigen::Isometry3d> poses;
  model.link_transforms(q, poses);
  bodies.update(Eigen::Isometry3d::Identity(), poses);
  const int i = model.link_index(a), k = model.link_index(b);
  for (const auto& x : bodies.bodies()) {
    for (const auto& y : bodies.bodies()) {
      if (x.link != i || y.link != k) continue;
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      if (fcl::collide(x.object.get(), y.object.get(), request, result) > 0) return true;
    }
  }
  return false;
}

bool is_link(const std::string& name) { return name.rfind("link ", 0) == 0; }

TEST(SelfCollisionMatrix, PairsJoinedByAJointAreAdjacentAndUnchecked) {
  const auto& model = *shipped_robot();
  const auto& m = *shipped_matrix();
  using R = SelfCollisionMatrix::Reason;
  const std::pair<const char*, const char*> adjacent[] = {
      {"upper_arm_link", "upper_arm_roll_link"}, {"base_link", "torso_link"},           {"torso_link", "arm_base_link"},
      {"gripper_link", "left_finger_link"},      {"gripper_link", "right_finger_link"}, {"wrist_link", "gripper_link"}};
  for (auto [a, b] : adjacent) {
    EXPECT_EQ(reason(model, m, a, b), R::Adjacent) << a << " / " << b;
    EXPECT_FALSE(m.enabled(model.link_index(a), model.link_index(b))) << a << " / " << b;
    EXPECT_FALSE(m.enabled(model.link_index(b), model.link_index(a))) << a << " / " << b;
  }
  // Two joints apart: checked if they can meet at all.
  EXPECT_NE(reason(model, m, "base_link", "arm_base_link"), R::Adjacent);
  // The torso can be hit by the forearm folded down in front of it.
  EXPECT_EQ(reason(model, m, "forearm_link", "torso_link"), R::Enabled);
  EXPECT_TRUE(m.enabled(model.link_index("forearm_link"), model.link_index("torso_link")));
  // Links without geometry are not in any pair.
  const int tool = model.link_index("tool_frame");
  for (const auto& p : m.pairs()) EXPECT_TRUE(p.first != tool && p.second != tool);
  EXPECT_GT(m.enabled_count(), 0);
}

struct RareContact {
  const char* a;
  const char* b;
  std::initializer_list<double> arm;
};

// Each of these pairs touches only in a sliver of joint space, which a few thousand uniform
// samples tend to miss (with 4000 samples, every seed tried missed at least one of them);
// a matrix that called them "never" would let these poses through.
const RareContact kRareContacts[] = {
    {"gripper_link", "shoulder_link", {0.0, -2.13188, -0.0557992, -2.49638, 0.136881, -1.95377, -0.280937}},
    {"arm_base_link", "wrist_link", {0.0, 1.69075, -2.87607, -2.46862, -0.171866, -1.69579, 1.16905}},
    {"arm_base_link", "forearm_roll_link", {0.0, 1.89157, -0.291724, 2.49589, -2.66657, -0.216103, 2.4094}},
    {"left_finger_link", "upper_arm_link", {0.0, -1.88518, -2.15429, -2.49214, -0.33366, -1.91712, -2.88885}},
};

TEST(SelfCollisionMatrix, PairsThatTouchOnlyInRareFoldsAreStillChecked) {
  const auto& model = *shipped_robot();
  for (const auto& c : kRareContacts) {
    ASSERT_TRUE(links_touch(model, arm_state(c.arm), c.a, c.b)) << c.a << " / " << c.b << " should touch in this pose";
    EXPECT_TRUE(shipped_matrix()->enabled(model.link_index(c.a), model.link_index(c.b))) << c.a << " / " << c.b;
  }
  // And whatever the seed.
  for (std::uint64_t seed : {2u, 3u, 4u}) {
    const auto m = SelfCollisionMatrix::compute(model, 10000, seed);
    for (const auto& c : kRareContacts) {
      EXPECT_TRUE(m.enabled(model.link_index(c.a), model.link_index(c.b)))
          << "seed " << seed << ": " << c.a << " / " << c.b;
    }
  }
}

// Meshes are sampled as their hulls first, their BVHs walked only where the hulls meet: the
// matrix of the shipped robot with each primitive a tessellated mesh must still be the
// primitives' own, the rare folds above checked.
TEST(SelfCollisionMatrix, AMeshedRobotSampledOnHullsFirstKeepsThePrimitivesMatrix) {
  const saycan::test::TempDir dir;
  const auto profile = saycan::test::write_meshed_shipped_robot(dir);
  const auto meshed = RobotModel::from_urdf_file(profile.parent_path() / "meshed_robot.urdf");
  const auto& shipped = *shipped_robot();
  const auto& exact = *shipped_matrix();
  const auto sampled = SelfCollisionMatrix::compute(meshed);
  ASSERT_EQ(exact.pairs().size(), sampled.pairs().size());
  for (const auto& p : exact.pairs()) {
    const auto& a = shipped.links()[p.first].name;
    const auto& b = shipped.links()[p.second].name;
    EXPECT_EQ(reason(meshed, sampled, a.c_str(), b.c_str()), p.reason) << a << " / " << b;
  }
  for (const auto& c : kRareContacts)
    EXPECT_TRUE(sampled.enabled(meshed.link_index(c.a), meshed.link_index(c.b))) << c.a << " / " << c.b;
}

TEST(SelfCollisionMatrix, WithoutSamplesNothingIsDisabledButAdjacentPairs) {
  const auto& model = *shipped_robot();
  const auto m = SelfCollisionMatrix::compute(model, 0);
  for (const auto& p : m.pairs()) {
    EXPECT_EQ(p.reason == SelfCollisionMatrix::Reason::Adjacent, !m.enabled(p.first, p.second));
  }
}

TEST(SelfCollisionMatrix, AskingAboutLinksItDoesNotHaveIsAnError) {
  const auto& m = *shipped_matrix();
  const int links = static_cast<int>(shipped_robot()->links().size());
  EXPECT_THROW(m.enabled(0, links), SimError);
  EXPECT_THROW(m.enabled(-1, 0), SimError);
  EXPECT_NO_THROW(m.enabled(0, links - 1));
}

TEST(SelfCollisionMatrix, ChildrenOfALinkWithoutGeometryAreAdjacent) {
  // A bare mount carrying a palm and a finger that rest against each other: nothing between
  // them could keep them apart, so checking them would only ever report the resting contact.
  const auto model = RobotModel::from_urdf_string(R"(<robot name="hand">
    <link name="arm"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
    <joint name="mount_joint" type="revolute">
      <parent link="arm"/><child link="mount"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/>
    </joint>
    <link name="mount"/>
    <joint name="palm_joint" type="fixed"><parent link="mount"/><child link="palm"/><origin xyz="0 0 0.05"/></joint>
    <link name="palm"><collision><geometry><box size="0.1 0.1 0.02"/></geometry></collision></link>
    <joint name="finger_joint" type="prismatic">
      <parent link="mount"/><child link="finger"/><origin xyz="0 0 0.1"/><axis xyz="1 0 0"/>
      <limit lower="-0.04" upper="0.04" effort="1" velocity="1"/>
    </joint>
    <link name="finger"><collision><geometry><box size="0.02 0.02 0.1"/></geometry></collision></link>
    <joint name="far_joint" type="fixed"><parent link="arm"/><child link="far"/><origin xyz="1 0 0"/></joint>
    <link name="far"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  </robot>)",
                                                  "");
  const auto m = SelfCollisionMatrix::compute(model, 200);
  using R = SelfCollisionMatrix::Reason;
  EXPECT_EQ(reason(model, m, "palm", "finger"), R::Adjacent);
  EXPECT_EQ(reason(model, m, "arm", "palm"), R::Adjacent);
  EXPECT_EQ(reason(model, m, "arm", "finger"), R::Adjacent);
  EXPECT_EQ(reason(model, m, "arm", "far"), R::Adjacent);
  EXPECT_EQ(reason(model, m, "far", "palm"), R::Never);  // a metre apart, always
}

class SelfCollisionTest : public ::testing::Test {
 protected:
  SelfCollisionTest() : world_(shipped_robot(), shipped_matrix()) {}
  RobotState state(std::initializer_list<double> arm, double fingers = 0.0) {
    RobotState s;
    s.q = arm_state(arm, fingers);
    return s;
  }
  CollisionWorld world_;
};

TEST_F(SelfCollisionTest, NeutralAndTuckedPosesAreFree) {
  RobotState neutral;
  neutral.q = shipped_robot()->neutral_positions();
  const CollisionReport n = world_.check(neutral);
  EXPECT_FALSE(n.collision) << n.first << " / " << n.second;
  const CollisionReport t = world_.check(state({0.0, -0.35, 0.0, 2.5, 0.0, 1.0, 0.0}));
  EXPECT_FALSE(t.collision) << "tucked pose collides: " << t.first << " / " << t.second;
  // Closing the fingers changes nothing.
  EXPECT_FALSE(world_.in_collision(state({0.0, -0.35, 0.0, 2.5, 0.0, 1.0, 0.0}, 0.045)));
  EXPECT_GT(world_.min_distance(state({0.0, -0.35, 0.0, 2.5, 0.0, 1.0, 0.0})).distance, 0.0);
}

TEST_F(SelfCollisionTest, AnArmFoldedIntoTheTorsoCollides) {
  // Shoulder pitched forward and down, elbow folded back: the forearm comes back level
  // through the top of the torso column.
  const RobotState folded = state({0.0, 2.2, 0.0, 2.5, 0.0, 0.0, 0.0});
  const CollisionReport r = world_.check(folded);
  ASSERT_TRUE(r.collision);
  EXPECT_TRUE(is_link(r.first) && is_link(r.second)) << r.first << " / " << r.second;
  const auto body = [](const std::string& n) {
    return n == "link torso_link" || n == "link arm_base_link" || n == "link base_link";
  };
  EXPECT_TRUE(body(r.first) || body(r.second)) << r.first << " / " << r.second;
  EXPECT_TRUE(world_.in_collision(folded));
  EXPECT_LE(world_.min_distance(folded).distance, 0.0);
  EXPECT_TRUE(links_touch(*shipped_robot(), folded.q, "forearm_roll_link", "torso_link"));
}

TEST_F(SelfCollisionTest, RareFoldsCollide) {
  for (const auto& c : kRareContacts) {
    RobotState folded;
    folded.q = arm_state(c.arm);
    const CollisionReport r = world_.check(folded);
    EXPECT_TRUE(r.collision) << c.a << " / " << c.b;
    EXPECT_TRUE(is_link(r.first) && is_link(r.second)) << r.first << " / " << r.second;
  }
}

}  // namespace
