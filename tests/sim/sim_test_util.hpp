// Helpers shared by the tests of the simulation layer's robot model, kinematics and collision.
#pragma once

#include "sim/kinematic_chain.hpp"
#include "sim/robot_model.hpp"
#include "sim/self_collision_matrix.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace saycan::sim::test {

inline const char* shipped_urdf() { return SAYCAN_MODELS_DIR "/robot/saycan_robot.urdf"; }

// Loading and the self-collision sampling are the slow parts; every test reads the same ones.
inline std::shared_ptr<const RobotModel> shipped_robot() {
  static const auto model = std::make_shared<const RobotModel>(RobotModel::from_urdf_file(shipped_urdf()));
  return model;
}

inline std::shared_ptr<const SelfCollisionMatrix> shipped_matrix() {
  static const auto matrix =
      std::make_shared<const SelfCollisionMatrix>(SelfCollisionMatrix::compute(*shipped_robot()));
  return matrix;
}

inline const KinematicChain& shipped_arm() {
  static const KinematicChain arm(shipped_robot(), "arm_base_link", "tool_frame");
  return arm;
}

// The model orders its variables by joint name, not along the arm, so tests set them by name.
inline void set_joint(const RobotModel& model, Eigen::VectorXd& q, const std::string& joint, double value) {
  const int variable = model.joints()[model.joint_index(joint)].variable;
  ASSERT_GE(variable, 0) << joint << " is not an independent joint";
  q[variable] = value;
}

// The full model vector for 7 arm values (base to tip) and the finger opening.
inline Eigen::VectorXd arm_state(std::initializer_list<double> arm, double fingers = 0.0) {
  const auto& chain = shipped_arm();
  Eigen::VectorXd q = chain.model().neutral_positions();
  Eigen::VectorXd a(static_cast<Eigen::Index>(arm.size()));
  Eigen::Index i = 0;
  for (double v : arm) a[i++] = v;
  chain.insert(a, q);
  q[chain.model().joints()[chain.model().joint_index("left_finger_joint")].variable] = fingers;
  return q;
}

}  // namespace saycan::sim::test
