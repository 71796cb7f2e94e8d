// Forward kinematics against values worked out by hand on a small planar arm, and the shape of
// the shipped robot's model.
#include "sim/robot_model.hpp"
#include "sim/error.hpp"
#include "sim/kinematic_chain.hpp"
#include "sim_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace saycan::sim;
using saycan::sim::test::set_joint;

namespace {

constexpr double kPi = std::numbers::pi;

// A carriage sliding along y (its axis written unnormalised on purpose), then two links of 0.5
// and 0.3 turning about z (the second one continuous), and a tool frame fixed at the end of the
// second link, turned a quarter turn about z. A mimic joint off the first link follows the
// shoulder at -2x + 0.1 and must not take a variable.
const char* const kPlanarArm = R"(<?xml version="1.0"?>
<robot name="planar">
  <link name="base"/>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="carriage"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 2 0"/>
    <limit lower="0" upper="1" effort="1" velocity="0.5"/>
  </joint>
  <link name="carriage"/>
  <joint name="shoulder" type="revolute">
    <parent link="carriage"/><child link="upper"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <link name="upper"/>
  <joint name="elbow" type="continuous">
    <parent link="upper"/><child link="lower"/>
    <origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="lower"/>
  <joint name="tool_joint" type="fixed">
    <parent link="lower"/><child link="tip"/>
    <origin xyz="0.3 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="tip"/>
  <joint name="follower" type="revolute">
    <parent link="upper"/><child link="flag"/>
    <origin xyz="0.25 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-10" upper="10" effort="1" velocity="1"/>
    <mimic joint="shoulder" multiplier="-2" offset="0.1"/>
  </joint>
  <link name="flag"/>
</robot>)";

class PlanarArm : public ::testing::Test {
 protected:
  PlanarArm() : model_(std::make_shared<RobotModel>(RobotModel::from_urdf_string(kPlanarArm, ""))) {}

  Eigen::VectorXd q(double slide, double shoulder, double elbow) const {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(model_->variable_count());
    set_joint(*model_, v, "slide", slide);
    set_joint(*model_, v, "shoulder", shoulder);
    set_joint(*model_, v, "elbow", elbow);
    return v;
  }

  Eigen::Isometry3d link_pose(const Eigen::VectorXd& v, const char* link) const {
    std::vector<Eigen::Isometry3d> poses;
    model_->link_transforms(v, poses);
    return poses[model_->link_index(link)];
  }

  static Eigen::Vector3d expected_tip(double slide, double shoulder, double elbow) {
    return {0.5 * std::cos(shoulder) + 0.3 * std::cos(shoulder + elbow),
            slide + 0.5 * std::sin(shoulder) + 0.3 * std::sin(shoulder + elbow), 0.1};
  }

  static double yaw(const Eigen::Isometry3d& t) { return std::atan2(t.linear()(1, 0), t.linear()(0, 0)); }
  static double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

  std::shared_ptr<RobotModel> model_;
};

TEST_F(PlanarArm, ModelHasOneVariablePerIndependentMovingJoint) {
  EXPECT_EQ(model_->variable_count(), 3);
  EXPECT_EQ(model_->links()[model_->root_link()].name, "base");
  const Joint& follower = model_->joints()[model_->joint_index("follower")];
  EXPECT_EQ(follower.variable, -1);
  EXPECT_EQ(follower.mimic_of, model_->joint_index("shoulder"));
  const Joint& elbow = model_->joints()[model_->joint_index("elbow")];
  EXPECT_EQ(elbow.type, JointType::Continuous);
  EXPECT_DOUBLE_EQ(elbow.lower, -kPi);
  EXPECT_DOUBLE_EQ(elbow.upper, kPi);
  EXPECT_EQ(model_->joints()[model_->joint_index("tool_joint")].variable, -1);
  EXPECT_TRUE(model_->joints()[model_->joint_index("slide")].axis.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_DOUBLE_EQ(model_->joints()[model_->joint_index("slide")].max_velocity, 0.5);
}

TEST_F(PlanarArm, TipPositionMatchesHandComputedValues) {
  struct Case {
    double slide, shoulder, elbow;
    Eigen::Vector3d tip;
  };
  const Case cases[] = {
      {0.0, 0.0, 0.0, {0.8, 0.0, 0.1}},           // stretched along x
      {0.0, kPi / 2, 0.0, {0.0, 0.8, 0.1}},       // stretched along y
      {0.0, kPi / 2, -kPi / 2, {0.3, 0.5, 0.1}},  // elbow square
      {0.4, 0.0, kPi, {0.2, 0.4, 0.1}},           // folded back, carriage moved
      {0.25, -0.3, 0.7, expected_tip(0.25, -0.3, 0.7)},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(testing::Message() << "slide " << c.slide << " shoulder " << c.shoulder << " elbow " << c.elbow);
    const Eigen::Isometry3d tip = link_pose(q(c.slide, c.shoulder, c.elbow), "tip");
    EXPECT_NEAR((tip.translation() - c.tip).norm(), 0.0, 1e-12) << tip.translation().transpose();
    // The fixed joint's quarter turn comes on top of the two joint angles.
    EXPECT_NEAR(wrap(yaw(tip) - (c.shoulder + c.elbow + kPi / 2)), 0.0, 1e-12);
    EXPECT_NEAR(tip.linear()(2, 2), 1.0, 1e-12);
  }
}

TEST_F(PlanarArm, IntermediateLinksAndMimicFollowTheirJoints) {
  const Eigen::VectorXd v = q(0.3, 0.4, -1.1);
  EXPECT_TRUE(link_pose(v, "carriage").translation().isApprox(Eigen::Vector3d(0, 0.3, 0.1), 1e-12));
  const Eigen::Isometry3d lower = link_pose(v, "lower");
  EXPECT_TRUE(
      lower.translation().isApprox(Eigen::Vector3d(0.5 * std::cos(0.4), 0.3 + 0.5 * std::sin(0.4), 0.1), 1e-12));
  EXPECT_NEAR(wrap(yaw(lower) - (0.4 - 1.1)), 0.0, 1e-12);
  // flag sits 0.25 along the upper link and turns by the shoulder angle plus -2 * 0.4 + 0.1.
  const Eigen::Isometry3d flag = link_pose(v, "flag");
  EXPECT_TRUE(
      flag.translation().isApprox(Eigen::Vector3d(0.25 * std::cos(0.4), 0.3 + 0.25 * std::sin(0.4), 0.1), 1e-12));
  EXPECT_NEAR(wrap(yaw(flag) - (0.4 - 0.8 + 0.1)), 0.0, 1e-12);
  EXPECT_NEAR(model_->joint_value(model_->joint_index("follower"), v), -0.7, 1e-15);
}

TEST_F(PlanarArm, ContinuousJointValuesWrap) {
  const Eigen::Isometry3d a = link_pose(q(0.1, 0.2, 0.7), "tip");
  const Eigen::Isometry3d b = link_pose(q(0.1, 0.2, 0.7 + 2 * kPi), "tip");
  const Eigen::Isometry3d c = link_pose(q(0.1, 0.2, 0.7 - 4 * kPi), "tip");
  EXPECT_TRUE(a.isApprox(b, 1e-12));
  EXPECT_TRUE(a.isApprox(c, 1e-12));
}

TEST_F(PlanarArm, ChainTipPoseAgreesWithLinkTransforms) {
  const KinematicChain chain(model_, "base", "tip");
  ASSERT_EQ(chain.dof(), 3);
  EXPECT_EQ(chain.joints()[0], model_->joint_index("slide"));
  EXPECT_EQ(chain.joints()[1], model_->joint_index("shoulder"));
  EXPECT_EQ(chain.joints()[2], model_->joint_index("elbow"));
  EXPECT_TRUE(chain.is_continuous(2));
  EXPECT_FALSE(chain.is_continuous(1));
  EXPECT_DOUBLE_EQ(chain.upper()[0], 1.0);
  EXPECT_DOUBLE_EQ(chain.lower()[1], -3.0);

  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), slide(0.0, 1.0);
  for (int i = 0; i < 20; ++i) {
    const Eigen::VectorXd v = q(slide(rng), angle(rng), angle(rng));
    const Eigen::VectorXd c = chain.extract(v);
    const Eigen::Isometry3d from_chain = chain.tip_pose(c);
    EXPECT_TRUE(from_chain.isApprox(link_pose(v, "tip"), 1e-12));
    EXPECT_TRUE(from_chain.translation().isApprox(expected_tip(c[0], c[1], c[2]), 1e-12));
    Eigen::VectorXd back = Eigen::VectorXd::Zero(model_->variable_count());
    chain.insert(c, back);
    EXPECT_TRUE(back.isApprox(v));
  }
}

TEST_F(PlanarArm, ChainFromAnInnerLinkIsRelativeToThatLink) {
  const KinematicChain forearm(model_, "upper", "tip");
  ASSERT_EQ(forearm.dof(), 1);
  Eigen::VectorXd c(1);
  c << kPi / 2;
  const Eigen::Isometry3d tip = forearm.tip_pose(c);
  EXPECT_TRUE(tip.translation().isApprox(Eigen::Vector3d(0.5, 0.3, 0.0), 1e-12));
}

TEST_F(PlanarArm, WrongSizedJointVectorsAreRefused) {
  std::vector<Eigen::Isometry3d> poses;
  EXPECT_THROW(model_->link_transforms(Eigen::VectorXd::Zero(2), poses), SimError);
  const KinematicChain chain(model_, "base", "tip");
  EXPECT_THROW(chain.tip_pose(Eigen::VectorXd::Zero(4)), SimError);
  Eigen::VectorXd model_q = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(chain.insert(Eigen::VectorXd::Zero(2), model_q), SimError);
}

TEST(RobotModel, LoadsTheShippedRobot) {
  const auto& m = *saycan::sim::test::shipped_robot();
  EXPECT_EQ(m.name(), "saycan_robot");
  EXPECT_EQ(m.variable_count(), 8);  // 7 arm joints and the left finger; the right one mimics it
  EXPECT_EQ(m.links()[m.root_link()].name, "base_link");
  EXPECT_EQ(m.links().size(), 13u);
  EXPECT_EQ(m.joints()[m.joint_index("right_finger_joint")].variable, -1);
  EXPECT_EQ(m.joints()[m.joint_index("right_finger_joint")].mimic_of, m.joint_index("left_finger_joint"));
  EXPECT_EQ(m.joints()[m.joint_index("wrist_roll_joint")].type, JointType::Continuous);
  EXPECT_TRUE(m.links()[m.link_index("tool_frame")].collisions.empty());
  EXPECT_EQ(m.links()[m.link_index("base_link")].collisions.size(), 1u);
  EXPECT_TRUE(m.is_ancestor(m.link_index("torso_link"), m.link_index("right_finger_link")));
  EXPECT_FALSE(m.is_ancestor(m.link_index("left_finger_link"), m.link_index("right_finger_link")));
  EXPECT_EQ(m.find_link("no_such_link"), -1);
  EXPECT_THROW(m.joint_index("no_such_joint"), SimError);

  const Eigen::VectorXd neutral = m.neutral_positions();
  ASSERT_EQ(neutral.size(), 8);
  EXPECT_TRUE(neutral.isZero());  // every arm joint's range holds zero and the fingers start at 0
}

TEST(RobotModel, ShippedArmPointsStraightUpAtZero) {
  const auto& m = *saycan::sim::test::shipped_robot();
  std::vector<Eigen::Isometry3d> poses;
  m.link_transforms(m.neutral_positions(), poses);
  // torso 0.35 + mount 0.6 + 0.06 + 0.1 + 0.18 + 0.17 + 0.16 + 0.16 + 0.06 + tool 0.12 up, 0.06 forward
  const Eigen::Vector3d tool = poses[m.link_index("tool_frame")].translation();
  EXPECT_TRUE(tool.isApprox(Eigen::Vector3d(0.06, 0.0, 1.96), 1e-12)) << tool.transpose();
  // Opening the fingers moves them towards each other along the palm's y axis.
  Eigen::VectorXd q = m.neutral_positions();
  set_joint(m, q, "left_finger_joint", 0.04);
  m.link_transforms(q, poses);
  EXPECT_NEAR(poses[m.link_index("left_finger_link")].translation().y(), 0.0575 - 0.04, 1e-12);
  EXPECT_NEAR(poses[m.link_index("right_finger_link")].translation().y(), -0.0575 + 0.04, 1e-12);
}

}  // namespace
