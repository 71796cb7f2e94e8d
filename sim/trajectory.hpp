// Time-parameterised paths. Each straight segment of a planned path gets the shortest
// duration at which no joint (or base axis) exceeds its velocity limit; positions in between
// are interpolated linearly, as the dense check assumed.
#pragma once

#include "sim/robot_state.hpp"

#include <Eigen/Core>

#include <vector>

namespace saycan::sim {

Eigen::VectorXd interpolate(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double s);
BasePose interpolate(const BasePose& a, const BasePose& b, double s);  // the shorter way round

template <class Waypoint> struct Trajectory {
  std::vector<double> times;  // s from the start, one per point, increasing
  std::vector<Waypoint> points;

  double duration() const { return times.empty() ? 0.0 : times.back(); }
  Waypoint at(double t) const {
    if (t <= 0.0 || points.size() == 1) return points.front();
    if (t >= times.back()) return points.back();  // exactly: a + 1.0 * (b - a) can miss b by an ulp
    for (std::size_t i = 1; i < points.size(); ++i) {
      if (t <= times[i]) {
        const double span = times[i] - times[i - 1];
        return interpolate(points[i - 1], points[i], span > 0 ? (t - times[i - 1]) / span : 1.0);
      }
    }
    return points.back();
  }
};

using ArmTrajectory = Trajectory<Eigen::VectorXd>;
using BaseTrajectory = Trajectory<BasePose>;

ArmTrajectory time_parameterize(const std::vector<Eigen::VectorXd>& path, const Eigen::VectorXd& max_velocity);
BaseTrajectory time_parameterize(const std::vector<BasePose>& path, double max_linear, double max_angular);

}  // namespace saycan::sim
