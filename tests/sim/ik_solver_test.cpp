// IK round trips on the shipped arm: poses that some configuration within the limits reaches
// are solved to the 1 mm / 0.01 rad contract, checked by forward kinematics rather than by the
// errors the solver reports about itself.
#include "sim/ik_solver.hpp"
#include "sim/error.hpp"
#include "sim_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace saycan::sim;
using saycan::sim::test::shipped_arm;

namespace {

double position_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

double rotation_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle();
}

void expect_within_limits(const KinematicChain& arm, const Eigen::VectorXd& q) {
  for (int i = 0; i < arm.dof(); ++i) {
    EXPECT_GE(q[i], arm.lower()[i] - 1e-12) << "joint " << i;
    EXPECT_LE(q[i], arm.upper()[i] + 1e-12) << "joint " << i;
  }
}

TEST(IkSolver, RoundTripsRandomReachablePoses) {
  const auto& arm = shipped_arm();
  const IkSolver ik(arm);
  std::mt19937_64 targets(2024), solver_rng(7);
  const int trials = 200;
  int solved = 0;
  for (int t = 0; t < trials; ++t) {
    const Eigen::VectorXd truth = ik.random_configuration(targets);
    const Eigen::Isometry3d target = arm.tip_pose(truth);
    // Seed from another random configuration, not from the answer.
    const Eigen::VectorXd seed = ik.random_configuration(targets);
    const auto solution = ik.solve(target, seed, solver_rng);
    if (!solution) continue;
    ++solved;
    SCOPED_TRACE(testing::Message() << "trial " << t);
    ASSERT_EQ(solution->q.size(), 7);
    const Eigen::Isometry3d reached = arm.tip_pose(solution->q);
    EXPECT_LT(position_error(reached, target), 1e-3);
    EXPECT_LT(rotation_error(reached, target), 0.01);
    // What it says about itself must be what forward kinematics says.
    EXPECT_NEAR(solution->position_error, position_error(reached, target), 1e-9);
    EXPECT_NEAR(solution->orientation_error, rotation_error(reached, target), 1e-6);
    EXPECT_GE(solution->attempts, 1);
    expect_within_limits(arm, solution->q);
  }
  EXPECT_GE(solved, trials * 99 / 100) << solved << " of " << trials << " reachable poses solved";
}

TEST(IkSolver, ContinuousWristRollIsReportedWithinItsInterval) {
  const auto& arm = shipped_arm();
  const IkSolver ik(arm);
  std::mt19937_64 rng(5);
  Eigen::VectorXd truth(7);
  truth << 0.3, 0.6, -0.4, 1.2, 0.5, -0.7, 3.0;
  // A seed wound almost a full turn the other way must still come back into [-pi, pi].
  Eigen::VectorXd seed(7);
  seed << 0.3, 0.6, -0.4, 1.2, 0.5, -0.7, -3.1;
  const auto solution = ik.solve(arm.tip_pose(truth), seed, rng);
  ASSERT_TRUE(solution);
  EXPECT_LE(std::abs(solution->q[6]), std::numbers::pi + 1e-12);
  EXPECT_LT(position_error(arm.tip_pose(solution->q), arm.tip_pose(truth)), 1e-3);
}

TEST(IkSolver, AnUnreachablePoseHasNoSolution) {
  const auto& arm = shipped_arm();
  const IkSolver ik(arm);
  std::mt19937_64 rng(1);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2.0, 0.0, 0.2);  // the arm reaches 0.85 m from the shoulder
  EXPECT_FALSE(ik.solve(far, Eigen::VectorXd::Zero(7), rng).has_value());
}

TEST(IkSolver, TheSameRngSeedGivesTheSameSolution) {
  const auto& arm = shipped_arm();
  const IkSolver ik(arm);
  std::mt19937_64 targets(99);
  for (int t = 0; t < 10; ++t) {
    const Eigen::Isometry3d target = arm.tip_pose(ik.random_configuration(targets));
    // A seed at a joint limit makes the first attempt likely to fail, so the random restarts
    // (where the rng matters) are exercised too.
    const Eigen::VectorXd seed = arm.upper();
    std::mt19937_64 a(123), b(123);
    const auto first = ik.solve(target, seed, a);
    const auto second = ik.solve(target, seed, b);
    ASSERT_EQ(first.has_value(), second.has_value());
    if (!first) continue;
    EXPECT_EQ(first->attempts, second->attempts);
    EXPECT_EQ(first->q, second->q);  // bit for bit
  }
}

TEST(IkSolver, ReachesAHandWrittenTopDownGrasp) {
  // Tool z axis pointing down at a point in front of the robot, as a pick would ask for.
  const auto& arm = shipped_arm();
  const IkSolver ik(arm);
  std::mt19937_64 rng(4);
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix();
  target.translation() = Eigen::Vector3d(0.55, 0.1, -0.15);
  const auto solution = ik.solve(target, Eigen::VectorXd::Zero(7), rng);
  ASSERT_TRUE(solution);
  const Eigen::Isometry3d reached = arm.tip_pose(solution->q);
  EXPECT_LT(position_error(reached, target), 1e-3);
  EXPECT_LT(rotation_error(reached, target), 0.01);
  EXPECT_NEAR(reached.linear().col(2).z(), -1.0, 1e-3);
}

TEST(IkSolver, RefusesASeedOfTheWrongSize) {
  const IkSolver ik(shipped_arm());
  std::mt19937_64 rng(1);
  EXPECT_THROW(ik.solve(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(8), rng), SimError);
}

TEST(IkSolver, OrientationErrorIsTheRotationBetween) {
  const Eigen::Matrix3d from = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d step = Eigen::AngleAxisd(0.5, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  const Eigen::Vector3d e = orientation_error(step * from, from);
  EXPECT_TRUE(e.isApprox(0.5 * Eigen::Vector3d(0, 1, 1).normalized(), 1e-12));
  EXPECT_TRUE(orientation_error(from, from).isZero(1e-12));
  // Half a turn: the angle is pi whatever axis Eigen picks.
  const Eigen::Matrix3d half = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(orientation_error(half, Eigen::Matrix3d::Identity()).norm(), std::numbers::pi, 1e-9);
}

}  // namespace
