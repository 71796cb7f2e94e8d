#include "sim/motion_bound.hpp"

#include <cmath>
#include <numbers>

namespace saycan::sim {
namespace {

// How far geometry of `link` or any link below it can be from `link`'s origin, whatever the
// joints below do: offsets along the tree add up, then the widest body is added on top.
double reach_below(const RobotModel& model, int link) {
  double best = 0.0;
  for (const auto& c : model.links()[link].collisions) {
    best = std::max(best, c.origin.translation().norm() + c.shape.bounding_radius);
  }
  for (int j : model.links()[link].child_joints) {
    const Joint& joint = model.joints()[j];
    double offset = joint.origin.translation().norm();
    if (joint.type == JointType::Prismatic) offset += std::max(std::abs(joint.lower), std::abs(joint.upper));
    best = std::max(best, offset + reach_below(model, joint.child_link));
  }
  return best;
}

}  // namespace

double angle_difference(double to, double from) { return std::remainder(to - from, 2.0 * std::numbers::pi); }

ArmMotionBound::ArmMotionBound(const KinematicChain& chain, double held_reach) : lever_(chain.dof()) {
  const auto& model = chain.model();
  // The tip's distance below each joint, for the held object, which hangs off the tip.
  for (int i = 0; i < chain.dof(); ++i) {
    const Joint& joint = model.joints()[chain.joints()[i]];
    if (joint.type == JointType::Prismatic) {
      lever_[i] = 1.0;  // a prismatic step moves every point below it by exactly the step
      continue;
    }
    double tip_distance = 0.0;
    for (int l = chain.tip_link(); l != joint.child_link;) {
      const int pj = model.links()[l].parent_joint;
      tip_distance += model.joints()[pj].origin.translation().norm();
      l = model.joints()[pj].parent_link;
    }
    lever_[i] = std::max(reach_below(model, joint.child_link), tip_distance + held_reach);
  }
}

double ArmMotionBound::point_motion(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  return (b - a).cwiseAbs().dot(lever_);
}

int ArmMotionBound::segments(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  const double joint = (b - a).cwiseAbs().maxCoeff() / kMaxJointStep;
  const double point = point_motion(a, b) / kMaxLinkMotion;
  return std::max(1, static_cast<int>(std::ceil(std::max(joint, point))));
}

int base_segments(const BasePose& a, const BasePose& b, double radius) {
  const double turn = std::abs(angle_difference(b.theta, a.theta));
  const double motion = std::hypot(b.x - a.x, b.y - a.y) + radius * turn;
  const double n = std::max(motion / kMaxLinkMotion, turn / kMaxJointStep);
  return std::max(1, static_cast<int>(std::ceil(n)));
}

}  // namespace saycan::sim
