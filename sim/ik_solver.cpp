#include "sim/ik_solver.hpp"

#include "sim/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace saycan::sim {

Eigen::Vector3d orientation_error(const Eigen::Matrix3d& to, const Eigen::Matrix3d& from) {
  const Eigen::AngleAxisd aa(to * from.transpose());
  return aa.axis() * aa.angle();
}

IkSolver::IkSolver(const KinematicChain& chain, IkOptions options) : chain_(chain), options_(options) {}

Eigen::VectorXd IkSolver::random_configuration(std::mt19937_64& rng) const {
  Eigen::VectorXd q(chain_.dof());
  for (int i = 0; i < chain_.dof(); ++i) {
    q[i] = std::uniform_real_distribution<double>(chain_.lower()[i], chain_.upper()[i])(rng);
  }
  return q;
}

bool IkSolver::descend(const Eigen::Isometry3d& target, Eigen::VectorXd& q, double& position_error,
                       double& orientation_err) const {
  const int n = chain_.dof();
  Eigen::Isometry3d pose;
  Jacobian J(6, n);
  Eigen::Matrix<double, 6, 1> e;
  double lambda = options_.damping;
  double last_norm = std::numeric_limits<double>::infinity();
  for (int it = 0; it < options_.max_iterations; ++it) {
    chain_.tip_pose_and_jacobian(q, pose, J);
    e.head<3>() = target.translation() - pose.translation();
    e.tail<3>() = orientation_error(target.linear(), pose.linear());
    position_error = e.head<3>().norm();
    orientation_err = e.tail<3>().norm();
    if (position_error < options_.position_tolerance && orientation_err < options_.orientation_tolerance) return true;
    // Adapt the damping: shrink it while the error falls (Gauss-Newton speed near the goal),
    // grow it when a step made things worse (stability near singularities and limits).
    const double norm = position_error + 0.3 * orientation_err;
    lambda = norm < last_norm ? std::max(1e-4, lambda * 0.5) : std::min(1.0, lambda * 4.0);
    last_norm = norm;
    // dq = J^T (J J^T + lambda^2 I)^-1 e   [n x 6][6 x 6][6]
    const Eigen::Matrix<double, 6, 6> A = J * J.transpose() + lambda * lambda * Eigen::Matrix<double, 6, 6>::Identity();
    Eigen::VectorXd dq = J.transpose() * A.ldlt().solve(e);
    const double step = dq.cwiseAbs().maxCoeff();
    if (step > 0.5) dq *= 0.5 / step;  // a linearisation is only good so far
    q += dq;
    for (int i = 0; i < n; ++i) {
      if (chain_.is_continuous(i)) {
        q[i] = std::remainder(q[i], 2.0 * std::numbers::pi);
      } else {
        q[i] = std::clamp(q[i], chain_.lower()[i], chain_.upper()[i]);
      }
    }
  }
  chain_.tip_pose_and_jacobian(q, pose, J);
  position_error = (target.translation() - pose.translation()).norm();
  orientation_err = orientation_error(target.linear(), pose.linear()).norm();
  return position_error < options_.position_tolerance && orientation_err < options_.orientation_tolerance;
}

std::optional<IkSolution> IkSolver::solve(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                                          std::mt19937_64& rng) const {
  if (seed.size() != chain_.dof()) {
    throw SimError("IK seed has " + std::to_string(seed.size()) + " joint values, the chain " +
                   std::to_string(chain_.dof()));
  }
  IkSolution s;
  for (int attempt = 0; attempt <= options_.restarts; ++attempt) {
    s.q = attempt == 0 ? seed : random_configuration(rng);
    s.attempts = attempt + 1;
    if (descend(target, s.q, s.position_error, s.orientation_error)) return s;
  }
  return std::nullopt;
}

}  // namespace saycan::sim
