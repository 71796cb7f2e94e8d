#include "sim/trajectory.hpp"

#include "sim/motion_bound.hpp"

#include <cmath>

namespace saycan::sim {

Eigen::VectorXd interpolate(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double s) { return a + s * (b - a); }

BasePose interpolate(const BasePose& a, const BasePose& b, double s) {
  return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y),
          std::remainder(a.theta + s * angle_difference(b.theta, a.theta), 2.0 * M_PI)};
}

ArmTrajectory time_parameterize(const std::vector<Eigen::VectorXd>& path, const Eigen::VectorXd& max_velocity) {
  ArmTrajectory t;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double dt = i == 0 ? 0.0 : (path[i] - path[i - 1]).cwiseAbs().cwiseQuotient(max_velocity).maxCoeff();
    t.times.push_back((i == 0 ? 0.0 : t.times.back()) + dt);
    t.points.push_back(path[i]);
  }
  return t;
}

BaseTrajectory time_parameterize(const std::vector<BasePose>& path, double max_linear, double max_angular) {
  BaseTrajectory t;
  for (std::size_t i = 0; i < path.size(); ++i) {
    double dt = 0.0;
    if (i > 0) {
      const double linear = std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y) / max_linear;
      const double angular = std::abs(angle_difference(path[i].theta, path[i - 1].theta)) / max_angular;
      dt = std::max(linear, angular);
    }
    t.times.push_back((i == 0 ? 0.0 : t.times.back()) + dt);
    t.points.push_back(path[i]);
  }
  return t;
}

}  // namespace saycan::sim
