#include "sim/trajectory.hpp"

#include "sim/motion_bound.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

using namespace saycan::sim;

namespace {

constexpr double kPi = std::numbers::pi;

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

// The arm's limits differ per joint, so a time law using one shared limit would show.
const Eigen::VectorXd kArmLimits = vec({1.4, 1.4, 1.7, 1.7, 2.2, 2.3, 2.3});

std::vector<Eigen::VectorXd> arm_path() {
  return {
      vec({0.0, -0.35, 0.0, 2.5, 0.0, 1.0, 0.0}),    vec({0.5, -0.35, 0.0, 2.5, 0.0, 1.0, 0.0}),  // one joint
      vec({0.5, 0.2, -0.8, 1.2, 0.3, -0.4, 2.0}),  // all of them, at different rates
      vec({0.5, 0.2, -0.8, 1.2, 0.3, -0.4, 2.0}),  // a repeated point: no motion, no time
      vec({-0.2, 0.25, -0.8, 1.1, 0.3, -0.4, -1.0}),
  };
}

TEST(Trajectory, ArmSegmentsRunAtTheSlowestJointsLimit) {
  const auto path = arm_path();
  const auto t = time_parameterize(path, kArmLimits);
  ASSERT_EQ(t.points.size(), path.size());
  ASSERT_EQ(t.times.size(), path.size());
  EXPECT_EQ(t.times[0], 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(t.points[i], path[i]);
    const double dt = t.times[i] - t.times[i - 1];
    ASSERT_GE(dt, 0.0);
    const Eigen::VectorXd step = (path[i] - path[i - 1]).cwiseAbs();
    if (step.maxCoeff() == 0.0) {
      EXPECT_EQ(dt, 0.0);
      continue;
    }
    ASSERT_GT(dt, 0.0);
    const Eigen::VectorXd speed = step / dt;
    for (Eigen::Index j = 0; j < speed.size(); ++j) EXPECT_LE(speed[j], kArmLimits[j] + 1e-9) << "joint " << j;
    // Time-optimal: some joint is at its limit, else the segment could have been faster.
    EXPECT_NEAR(speed.cwiseQuotient(kArmLimits).maxCoeff(), 1.0, 1e-9);
  }
  // Segment 1 moves joint 0 by 0.5 rad at 1.4 rad/s; segment 4 is led by joint 6 (3 rad at 2.3).
  EXPECT_NEAR(t.times[1], 0.5 / 1.4, 1e-12);
  EXPECT_NEAR(t.times[4] - t.times[3], 3.0 / 2.3, 1e-12);
}

TEST(Trajectory, ArmSampling) {
  const auto path = arm_path();
  const auto t = time_parameterize(path, kArmLimits);
  EXPECT_EQ(t.at(0.0), path.front());
  EXPECT_EQ(t.at(-1.0), path.front());
  EXPECT_EQ(t.at(t.duration()), path.back());
  EXPECT_EQ(t.at(t.duration() + 5.0), path.back());
  for (std::size_t i = 1; i < path.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_TRUE(t.at(t.times[i]).isApprox(path[i], 1e-12));
    const double span = t.times[i] - t.times[i - 1];
    if (span == 0.0) continue;
    for (double s : {0.25, 0.5, 0.9}) {
      const Eigen::VectorXd expected = path[i - 1] + s * (path[i] - path[i - 1]);
      EXPECT_LT((t.at(t.times[i - 1] + s * span) - expected).cwiseAbs().maxCoeff(), 1e-12) << "s " << s;
    }
  }
}

TEST(Trajectory, SinglePointArmPath) {
  const auto t = time_parameterize({vec({0.1, 0.2})}, vec({1.0, 1.0}));
  EXPECT_EQ(t.duration(), 0.0);
  EXPECT_EQ(t.at(0.0), vec({0.1, 0.2}));
  EXPECT_EQ(t.at(3.0), vec({0.1, 0.2}));
}

TEST(Trajectory, BaseSpeedLimitsHold) {
  const double v = 0.6, w = 1.2;
  const std::vector<BasePose> path = {
      {1.2, 4.0, 1.5708}, {1.2, 4.0, 0.0},  // turn on the spot
      {3.2, 4.0, 0.0},                      // straight drive
      {3.5, 3.6, -0.3},                     // both; the drive leads
      {3.5, 3.6, 3.0},                      // the short way from -0.3 is across +-pi: 2.98 rad, not 3.3
      {3.8, 3.6, -3.0},                     // 0.28 rad across +-pi, not 6 rad: the 0.3 m drive leads
  };
  const auto t = time_parameterize(path, v, w);
  ASSERT_EQ(t.times.size(), path.size());
  EXPECT_EQ(t.times[0], 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) {
    SCOPED_TRACE(i);
    const double dt = t.times[i] - t.times[i - 1];
    ASSERT_GT(dt, 0.0);
    const double linear = std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y) / dt;
    const double angular = std::abs(angle_difference(path[i].theta, path[i - 1].theta)) / dt;
    EXPECT_LE(linear, v + 1e-9);
    EXPECT_LE(angular, w + 1e-9);
    EXPECT_NEAR(std::max(linear / v, angular / w), 1.0, 1e-9);
  }
  EXPECT_NEAR(t.times[4] - t.times[3], (2 * kPi - 3.3) / w, 1e-12);
  EXPECT_NEAR(t.times[5] - t.times[4], 0.3 / v, 1e-12);
}

TEST(Trajectory, BaseAngleInterpolatesTheShortWay) {
  const BasePose a{0.0, 0.0, 3.0}, b{1.0, 0.0, -3.0};
  for (double s : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    SCOPED_TRACE(s);
    const BasePose p = interpolate(a, b, s);
    EXPECT_NEAR(p.x, s, 1e-12);
    EXPECT_GE(std::abs(p.theta), 3.0 - 1e-12);  // near pi all the way, never through 0
    EXPECT_LE(std::abs(p.theta), kPi + 1e-12);  // and reported within (-pi, pi]
    EXPECT_NEAR(std::abs(angle_difference(p.theta, a.theta)), s * (2 * kPi - 6.0), 1e-12);
  }
  EXPECT_NEAR(std::abs(interpolate(a, b, 0.5).theta), kPi, 1e-12);
  EXPECT_NEAR(std::abs(interpolate(b, a, 0.5).theta), kPi, 1e-12);
  EXPECT_NEAR(interpolate(a, b, 1.0).theta, -3.0, 1e-12);
  // Without a wrap it is plain linear interpolation.
  EXPECT_NEAR(interpolate(BasePose{0, 0, -1.0}, BasePose{0, 0, 2.0}, 0.5).theta, 0.5, 1e-12);
}

TEST(Trajectory, BaseSamplingAcrossPi) {
  const std::vector<BasePose> path = {{0.0, 0.0, 3.0}, {0.0, 0.0, -3.0}};
  const auto t = time_parameterize(path, 0.6, 1.2);
  EXPECT_NEAR(t.duration(), (2 * kPi - 6.0) / 1.2, 1e-12);
  EXPECT_NEAR(std::abs(t.at(0.5 * t.duration()).theta), kPi, 1e-12);
  EXPECT_EQ(t.at(0.0).theta, 3.0);
  EXPECT_NEAR(t.at(t.duration()).theta, -3.0, 1e-12);
}

}  // namespace
