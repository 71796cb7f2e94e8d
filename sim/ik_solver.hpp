// Inverse kinematics for a 6-D tip pose: damped least squares within the joint limits, from
// the given seed first and then from seeded random restarts.
#pragma once

#include "sim/kinematic_chain.hpp"

#include <cstdint>
#include <optional>
#include <random>

namespace saycan::sim {

struct IkOptions {
  double position_tolerance = 1e-4;     // m; the contract is 1 mm, the margin is for callers
  double orientation_tolerance = 1e-3;  // rad; the contract is 0.01 rad
  int max_iterations = 80;              // per attempt
  int restarts = 40;                    // random starts after the seed
  double damping = 0.05;
};

struct IkSolution {
  Eigen::VectorXd q;
  double position_error = 0.0;
  double orientation_error = 0.0;
  int attempts = 0;
};

class IkSolver {
 public:
  explicit IkSolver(const KinematicChain& chain, IkOptions options = {});

  // `target` is the tip pose in the chain's base frame. Returns nothing when no attempt met
  // the tolerances: the pose is out of reach or beyond the limits.
  std::optional<IkSolution> solve(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                                  std::mt19937_64& rng) const;
  // One descent from `q`, which it updates; true when it converged.
  bool descend(const Eigen::Isometry3d& target, Eigen::VectorXd& q, double& position_error,
               double& orientation_error) const;

  Eigen::VectorXd random_configuration(std::mt19937_64& rng) const;
  const KinematicChain& chain() const { return chain_; }

 private:
  const KinematicChain& chain_;
  IkOptions options_;
};

// The rotation that takes `from` to `to`, as an axis times angle in the frame of both.
Eigen::Vector3d orientation_error(const Eigen::Matrix3d& to, const Eigen::Matrix3d& from);

}  // namespace saycan::sim
