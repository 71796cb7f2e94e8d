#include "arm_swing.hpp"

#include "sim/error.hpp"

#include <algorithm>

namespace saycan::household {
namespace {

// The joint's index in the arm chain, or -1.
int arm_joint(const sim::KinematicChain& arm, const std::string& name) {
  for (int i = 0; i < arm.dof(); ++i) {
    if (arm.model().joints()[arm.joints()[i]].name == name) return i;
  }
  return -1;
}

// A motion to where the arm already is would be a plan of no length: it is not made.
bool move_to(skills::Execution& run, const Eigen::VectorXd& q, const std::string& what) {
  auto& sim = run.kitchen().sim();
  if ((run.kitchen().robot().arm->extract(sim.state().q) - q).cwiseAbs().maxCoeff() < 1e-6) return true;
  return run.step(sim.move_arm(q), what);
}

}  // namespace

Eigen::VectorXd arm_pose_with(const sim::Robot& robot, const std::string& pose,
                              const std::map<std::string, double>& joints) {
  Eigen::VectorXd q = robot.arm_pose(pose);
  for (const auto& [name, value] : joints) {
    const int index = arm_joint(*robot.arm, name);
    if (index < 0) throw sim::SimError("the arm has no joint " + name);
    q[index] = value;
  }
  return q;
}

bool swing_about(skills::Execution& run, const Eigen::VectorXd& pose, const Swing& swing, const std::string& what) {
  const auto& arm = *run.kitchen().robot().arm;
  const int index = arm_joint(arm, swing.joint);
  if (index < 0) {
    run.fail(what + ": the arm has no joint " + swing.joint);
    return false;
  }
  if (!move_to(run, pose, what)) return false;
  for (int k = 0; k < 2 * swing.swings; ++k) {
    Eigen::VectorXd to = pose;
    to[index] = std::clamp(pose[index] + (k % 2 == 0 ? swing.amplitude : -swing.amplitude), arm.lower()[index],
                           arm.upper()[index]);
    if (!move_to(run, to, what)) return false;
  }
  return move_to(run, pose, what);
}

}  // namespace saycan::household
