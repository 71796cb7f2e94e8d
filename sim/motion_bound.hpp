// How finely a motion must be checked. A straight step in joint space, or of the base in
// SE(2), is split so that between two checked states no point of the robot (or of what it
// holds) moves more than 1 cm and no joint turns more than 0.01 rad. The bound on point motion
// is conservative: each joint's step times the farthest any geometry below it can be from it.
#pragma once

#include "sim/kinematic_chain.hpp"
#include "sim/robot_state.hpp"

#include <Eigen/Core>

namespace saycan::sim {

inline constexpr double kMaxLinkMotion = 0.01;  // m between checked states
inline constexpr double kMaxJointStep = 0.01;   // rad (or m for prismatic joints)

class ArmMotionBound {
 public:
  // `held_reach`: how far the held object reaches from the tip link's origin (0 if none).
  explicit ArmMotionBound(const KinematicChain& chain, double held_reach = 0.0);

  // Upper bound on how far any robot point moves along the straight step a -> b.
  double point_motion(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
  // Segments the step needs so that each stays within the limits above (at least 1).
  int segments(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
  const Eigen::VectorXd& lever_arms() const { return lever_; }

 private:
  Eigen::VectorXd lever_;  // per chain joint, metres of point motion per radian
};

// The same for the base: `radius` is how far robot geometry reaches from the base origin.
int base_segments(const BasePose& a, const BasePose& b, double radius);
double angle_difference(double to, double from);  // in (-pi, pi]

}  // namespace saycan::sim
