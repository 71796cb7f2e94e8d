// The shipped arm as a chain: the geometric Jacobian against finite differences of the tip
// pose, agreement with the whole-model forward kinematics, and the chains it must refuse.
#include "sim/kinematic_chain.hpp"
#include "sim/error.hpp"
#include "sim/ik_solver.hpp"
#include "sim_test_util.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace saycan::sim;
using saycan::sim::test::shipped_arm;
using saycan::sim::test::shipped_robot;

namespace {

TEST(KinematicChain, ShippedArmHasSevenJointsFromShoulderToWrist) {
  const auto& arm = shipped_arm();
  ASSERT_EQ(arm.dof(), 7);
  const char* names[] = {"shoulder_pan_joint", "shoulder_lift_joint", "upper_arm_roll_joint", "elbow_joint",
                         "forearm_roll_joint", "wrist_flex_joint",    "wrist_roll_joint"};
  for (int i = 0; i < 7; ++i) EXPECT_EQ(arm.model().joints()[arm.joints()[i]].name, names[i]);
  EXPECT_TRUE(arm.is_continuous(6));
  for (int i = 0; i < 6; ++i) EXPECT_FALSE(arm.is_continuous(i));
  EXPECT_DOUBLE_EQ(arm.lower()[3], -2.5);
  EXPECT_DOUBLE_EQ(arm.upper()[1], 2.2);
  EXPECT_DOUBLE_EQ(arm.max_velocity()[0], 1.4);
}

TEST(KinematicChain, TipPoseIsTheToolFrameRelativeToTheArmBase) {
  const auto& arm = shipped_arm();
  const auto& model = arm.model();
  IkSolver sampler(arm);
  std::mt19937_64 rng(3);
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < 25; ++i) {
    const Eigen::VectorXd c = sampler.random_configuration(rng);
    Eigen::VectorXd q = model.neutral_positions();
    arm.insert(c, q);
    model.link_transforms(q, poses);
    const Eigen::Isometry3d expected =
        poses[model.link_index("arm_base_link")].inverse() * poses[model.link_index("tool_frame")];
    EXPECT_TRUE(arm.tip_pose(c).isApprox(expected, 1e-12));
    Eigen::Isometry3d pose;
    Jacobian J;
    arm.tip_pose_and_jacobian(c, pose, J);
    EXPECT_TRUE(pose.isApprox(expected, 1e-12));
    EXPECT_TRUE(arm.extract(q).isApprox(c));
  }
}

TEST(KinematicChain, JacobianMatchesFiniteDifferences) {
  const auto& arm = shipped_arm();
  IkSolver sampler(arm);
  std::mt19937_64 rng(17);
  const double h = 1e-6;
  for (int sample = 0; sample < 30; ++sample) {
    const Eigen::VectorXd q = sampler.random_configuration(rng);
    Eigen::Isometry3d pose;
    Jacobian J;
    arm.tip_pose_and_jacobian(q, pose, J);
    ASSERT_EQ(J.cols(), 7);
    for (int k = 0; k < arm.dof(); ++k) {
      Eigen::VectorXd plus = q, minus = q;
      plus[k] += h;
      minus[k] -= h;
      const Eigen::Isometry3d a = arm.tip_pose(plus), b = arm.tip_pose(minus);
      const Eigen::Vector3d linear = (a.translation() - b.translation()) / (2 * h);
      // The rotation from b to a, in the base frame, over the step: the angular velocity.
      const Eigen::Vector3d angular = orientation_error(a.linear(), b.linear()) / (2 * h);
      SCOPED_TRACE(testing::Message() << "sample " << sample << " joint " << k);
      EXPECT_LT((J.col(k).head<3>() - linear).norm(), 1e-6)
          << J.col(k).head<3>().transpose() << " vs " << linear.transpose();
      EXPECT_LT((J.col(k).tail<3>() - angular).norm(), 1e-6)
          << J.col(k).tail<3>().transpose() << " vs " << angular.transpose();
    }
  }
}

TEST(KinematicChain, PrismaticJacobianColumnIsItsAxis) {
  // The finger chain has a prismatic joint last: its column is pure translation.
  const KinematicChain finger(shipped_robot(), "wrist_link", "left_finger_link");
  ASSERT_EQ(finger.dof(), 2);
  Eigen::VectorXd q(2);
  q << 0.8, 0.02;
  Eigen::Isometry3d pose;
  Jacobian J;
  finger.tip_pose_and_jacobian(q, pose, J);
  const double h = 1e-6;
  for (int k = 0; k < 2; ++k) {
    Eigen::VectorXd plus = q, minus = q;
    plus[k] += h;
    minus[k] -= h;
    const Eigen::Vector3d linear =
        (finger.tip_pose(plus).translation() - finger.tip_pose(minus).translation()) / (2 * h);
    EXPECT_LT((J.col(k).head<3>() - linear).norm(), 1e-6);
  }
  EXPECT_TRUE(J.col(1).tail<3>().isZero());
  // The finger closes along the palm's -y, which wrist_roll has turned by 0.8 about z.
  EXPECT_TRUE(J.col(1).head<3>().isApprox(Eigen::Vector3d(std::sin(0.8), -std::cos(0.8), 0.0), 1e-12));
}

TEST(KinematicChain, RefusesUnknownLinks) {
  try {
    KinematicChain(shipped_robot(), "arm_base_link", "no_such_tip");
    FAIL() << "expected SimError";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_tip"), std::string::npos) << e.what();
  }
  try {
    KinematicChain(shipped_robot(), "no_such_base", "tool_frame");
    FAIL() << "expected SimError";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_base"), std::string::npos) << e.what();
  }
}

TEST(KinematicChain, RefusesATipThatDoesNotDescendFromTheBase) {
  // Reversed, and sideways between the two fingers.
  for (auto [base, tip] :
       {std::pair{"tool_frame", "arm_base_link"}, std::pair{"left_finger_link", "right_finger_link"}}) {
    try {
      KinematicChain(shipped_robot(), base, tip);
      FAIL() << "expected SimError for " << base << " -> " << tip;
    } catch (const SimError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(base), std::string::npos) << message;
      EXPECT_NE(message.find(tip), std::string::npos) << message;
      EXPECT_NE(message.find("does not descend"), std::string::npos) << message;
    }
  }
}

TEST(KinematicChain, RefusesAMimicJointOnThePath) {
  try {
    KinematicChain(shipped_robot(), "gripper_link", "right_finger_link");
    FAIL() << "expected SimError";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("right_finger_joint"), std::string::npos) << e.what();
  }
}

}  // namespace
